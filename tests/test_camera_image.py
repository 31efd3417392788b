"""CameraImage: RGBA → (H, W, 3) uint8, resizing, and the intermittent camera faults."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.systems.analysis import Simulator
from pydrake.systems.sensors import ImageRgba8U

from ebnn_drake.config import TICK_S, CameraConfig
from ebnn_drake.fault_effects import add_bars
from ebnn_drake.faults import CameraFault
from ebnn_drake.systems.camera_image import CameraImage

CONFIG = CameraConfig()
SHAPE = (CONFIG.height_px, CONFIG.width_px, 3)
BARS, BLACKOUT = float(CameraFault.BARS), float(CameraFault.BLACKOUT)


def rgba(height=CONFIG.height_px, width=CONFIG.width_px, value=None, seed=0):
    image = ImageRgba8U(width, height)
    data = (np.random.default_rng(seed).integers(0, 256, (height, width, 4)) if value is None
            else np.full((height, width, 4), value))
    image.mutable_data[:] = data.astype(np.uint8)
    return image


def evaluate(fault=(0.0, 0.0), image=None, time=0.0, stream=0):
    system = CameraImage(CONFIG, seed=3, stream=stream)
    context = system.CreateDefaultContext()
    context.SetTime(time)
    system.GetInputPort("rgba").FixValue(context, AbstractValue.Make(image or rgba()))
    system.GetInputPort("fault").FixValue(context, np.asarray(fault, dtype=float))
    return system.GetOutputPort("image").Eval(context)


def bar_rows(image):
    return np.all(image == CONFIG.bar_gray, axis=(1, 2))


def test_shape_dtype_and_alpha_dropped():
    source = rgba()
    image = evaluate(image=source)
    assert image.shape == SHAPE and image.dtype == np.uint8
    np.testing.assert_array_equal(image, source.data[:, :, :3])


def test_larger_render_is_area_resized():
    image = evaluate(image=rgba(2 * SHAPE[0], 2 * SHAPE[1], value=77))
    assert image.shape == SHAPE
    assert np.all(image == 77)


@pytest.mark.parametrize("height, width", [(100, 30), (64, 64)])
def test_wrong_shape_raises(height, width):
    with pytest.raises(ValueError, match="aspect"):
        evaluate(image=rgba(height, width))


def test_bars_with_probability_one():
    image = evaluate((BARS, 1.0), rgba(value=10))
    rows = bar_rows(image)
    phases = [p for p in range(CONFIG.bar_period_px)
              if np.array_equal(rows, bar_rows(add_bars(np.zeros(SHAPE, np.uint8), CONFIG, p)))]
    assert len(phases) == 1
    assert rows.sum() == pytest.approx(SHAPE[0] * CONFIG.bar_thickness_px / CONFIG.bar_period_px,
                                       abs=CONFIG.bar_thickness_px)
    assert np.all(image[~rows] == 10)


@pytest.mark.parametrize("code", [BARS, BLACKOUT])
def test_probability_zero_is_clean(code):
    np.testing.assert_array_equal(evaluate((code, 0.0)), evaluate())


def test_blackout_is_zeros():
    assert not np.any(evaluate((BLACKOUT, 1.0)))


def faulted_ticks(stream, probability=0.5, ticks=200):
    return np.array([bar_rows(evaluate((BARS, probability), rgba(value=10), i * TICK_S,
                                       stream)).any() for i in range(ticks)])


def test_intermittent_fraction_and_independent_streams():
    left, right = faulted_ticks(101), faulted_ticks(102)
    assert 0.4 < left.mean() < 0.6 and 0.4 < right.mean() < 0.6
    assert not np.array_equal(left, right)


def test_same_tick_same_draw():
    times = [4 * TICK_S, 4 * TICK_S + 0.3 * TICK_S]
    images = [evaluate((BARS, 0.5), time=t) for t in times]
    np.testing.assert_array_equal(*images)


def test_unknown_fault_code_raises():
    with pytest.raises(ValueError, match="unknown camera fault"):
        evaluate((9.0, 1.0))


def test_bar_phases_are_those_of_main():
    """Bar phase per tick (-1: no bars) for seed 3, stream 101, p = 0.5, computed once with the
    code on main at 4f5688c (before the new camera faults)."""
    main = [1, 1, 1, 6, -1, -1, -1, -1, -1, 0, -1, -1, -1, -1, 3, 4, -1, 7, 1, -1]
    zeros = np.zeros(SHAPE, np.uint8)
    masks = [bar_rows(add_bars(zeros, CONFIG, p)) for p in range(CONFIG.bar_period_px)]
    phases = []
    for k in range(len(main)):
        rows = bar_rows(evaluate((BARS, 0.5), rgba(value=10), k * TICK_S, stream=101))
        phases.append(next(p for p, m in enumerate(masks) if np.array_equal(rows, m))
                      if rows.any() else -1)
    assert phases == main


def high_frequency_energy(image):
    return np.mean(np.diff(image.astype(float), axis=1) ** 2)


def test_blur_lowers_high_frequency_energy_and_keeps_the_mean():
    clean, blurred = evaluate(), evaluate((CameraFault.BLUR, 1.0))
    assert blurred.shape == SHAPE and blurred.dtype == np.uint8
    assert high_frequency_energy(blurred) < 0.05 * high_frequency_energy(clean)
    assert blurred.mean() == pytest.approx(clean.mean(), abs=1.0)


def test_overexposure_raises_the_mean_and_clips_at_255():
    clean, bright = evaluate(), evaluate((CameraFault.OVEREXPOSURE, 1.0))
    expected = np.minimum(clean * CONFIG.overexposure_gain, 255).astype(np.uint8)
    np.testing.assert_array_equal(bright, expected)
    saturated = clean * CONFIG.overexposure_gain >= 255
    assert saturated.any() and np.all(bright[saturated] == 255)  # Clipped, not wrapped.
    assert bright.mean() > clean.mean() + 50


def test_noise_has_the_configured_std_and_is_seeded_per_tick():
    gray = rgba(value=128)
    noisy = [evaluate((CameraFault.NOISE, 1.0), gray, time=t) for t in (0.0, 0.0, TICK_S)]
    error = noisy[0].astype(float) - 128
    assert error.std() == pytest.approx(CONFIG.noise_std, rel=0.05)
    assert abs(error.mean()) < 1.0
    np.testing.assert_array_equal(noisy[0], noisy[1])
    assert not np.array_equal(noisy[0], noisy[2])
    assert not np.array_equal(noisy[0], evaluate((CameraFault.NOISE, 1.0), gray, stream=1))


def simulate(faults, deviation=None):
    """(images, fault_present) of a CameraImage under a Simulator over ticks 0, 1, ... with
    ``faults[k]`` on tick k and a new frame each tick (uniform, value 2 k); ``deviation``, a
    list, receives the fault_deviation of each tick."""
    system = CameraImage(CONFIG, seed=3, stream=101)
    context = system.CreateDefaultContext()
    simulator = Simulator(system, context)
    images, present = [], []
    for k, fault in enumerate(faults):
        system.GetInputPort("rgba").FixValue(context, AbstractValue.Make(rgba(value=2 * k)))
        system.GetInputPort("fault").FixValue(context, np.asarray(fault, dtype=float))
        images.append(int(system.GetOutputPort("image").Eval(context)[0, 0, 0]) // 2)
        present.append(system.GetOutputPort("fault_present").Eval(context)[0] == 1.0)
        if deviation is not None:
            deviation.append(system.GetOutputPort("fault_deviation").Eval(context)[0])
        simulator.AdvanceTo((k + 1) * TICK_S)  # The 20 Hz update of tick k.
    return images, present


def test_fault_deviation_is_the_mean_gray_level_change():
    deviation = []
    simulate([(0, 0)] * 2 + [(float(CameraFault.FROZEN), 1.0)] * 4 + [(BLACKOUT, 1.0)], deviation)
    # Frames are uniform at 2 k: frozen at tick 2, it is 0, 2, 4, 6 levels off; black, 12.
    assert deviation == [0.0, 0.0, 0.0, 2.0, 4.0, 6.0, 12.0]


def test_frozen_repeats_the_first_faulted_frame_and_updates_after_the_window():
    frozen = (float(CameraFault.FROZEN), 1.0)
    images, present = simulate([(0, 0)] * 3 + [frozen] * 4 + [(0, 0)] * 2 + [frozen] * 2)
    assert images == [0, 1, 2, 3, 3, 3, 3, 7, 8, 9, 9]  # Frame index shown on each tick.
    assert present == [False] * 3 + [True] * 4 + [False] * 2 + [True] * 2


def test_intermittent_frozen_holds_each_run_of_faulted_ticks():
    images, present = simulate([(float(CameraFault.FROZEN), 0.5)] * 60)
    assert 0.3 < np.mean(present) < 0.7
    for k, image in enumerate(images):
        run_start = k
        while present[run_start] and run_start > 0 and present[run_start - 1]:
            run_start -= 1
        assert image == run_start


def test_sensor_noise_is_drawn_per_tick_and_a_frozen_fault_holds_it():
    """With CameraConfig.sensor_noise_std every frame carries the sensor's own noise: the same
    within a tick, new each tick (a standing car's frames differ), held exactly by a frozen
    fault, and drawn apart from the faults' draws (the bars' phases are as without it)."""
    noisy = CameraConfig(sensor_noise_std=2.0)
    system = CameraImage(noisy, seed=3, stream=101)
    context = system.CreateDefaultContext()
    simulator = Simulator(system, context)
    system.GetInputPort("rgba").FixValue(context, AbstractValue.Make(rgba(value=128)))
    frames = []
    for k, fault in enumerate([(0, 0)] * 2 + [(float(CameraFault.FROZEN), 1.0)] * 3):
        system.GetInputPort("fault").FixValue(context, np.asarray(fault, dtype=float))
        frames.append(system.GetOutputPort("image").Eval(context).astype(float))
        np.testing.assert_array_equal(frames[-1], system.GetOutputPort("image").Eval(context))
        simulator.AdvanceTo((k + 1) * TICK_S)
    assert (frames[0] - 128).std() == pytest.approx(2.0, rel=0.05)
    assert not np.array_equal(frames[0], frames[1])
    np.testing.assert_array_equal(frames[2], frames[3])  # Frozen at tick 2, noise and all.
    np.testing.assert_array_equal(frames[3], frames[4])
    system = CameraImage(noisy, seed=3, stream=101)
    context = system.CreateDefaultContext()
    system.GetInputPort("rgba").FixValue(context, AbstractValue.Make(rgba(value=10)))
    system.GetInputPort("fault").FixValue(context, np.array([BARS, 1.0]))
    barred = system.GetOutputPort("image").Eval(context)
    np.testing.assert_array_equal(barred == CONFIG.bar_gray, evaluate(
        (BARS, 1.0), rgba(value=10), stream=101) == CONFIG.bar_gray)
