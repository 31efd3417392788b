"""CameraImage: RGBA → (H, W, 3) uint8, resizing, and the intermittent camera faults."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.systems.sensors import ImageRgba8U

from ebnn_drake.config import TICK_S, CameraConfig
from ebnn_drake.faults import CameraFault
from ebnn_drake.systems.camera_image import CameraImage, add_bars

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
