import numpy as np
import pytest
import torch

from ebnn_drake.learning.models import build_model, model_spec
from ebnn_drake.systems.bnn_policy import OUTPUTS, BnnPolicy

GPS = np.array([1.0, -6.0, 0.1, 0.0, 5.0, 0.0, 0.1])


def make(learner, n_mc=10, runtime="onnx"):
    torch.manual_seed(0)
    policy = BnnPolicy(build_model(model_spec(learner, "tiny")), n_mc, runtime)
    return policy, policy.CreateDefaultContext()


def update(policy, context, observation):
    policy.GetInputPort("observation").FixValue(context, observation)
    context.get_mutable_discrete_state().SetFrom(policy.EvalUniquePeriodicDiscreteUpdate(context))
    return {name: policy.GetOutputPort(name).Eval(context).copy()
            for name in OUTPUTS}


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
@pytest.mark.parametrize("learner, observation", [
    ("gps", GPS), ("left", np.full((64, 128, 3), 90, np.uint8))])
def test_outputs_and_variance_parts(learner, observation, runtime):
    policy, context = make(learner, runtime=runtime)
    assert np.all(policy.GetOutputPort("control").Eval(context) == 0)  # Held until the first tick.
    out = update(policy, context, observation)
    for value in out.values():
        assert value.shape == (2,) and np.isfinite(value).all()
    np.testing.assert_allclose(out["variance"], out["epistemic"] + out["aleatoric"], rtol=1e-6)
    assert np.all(out["epistemic"] > 0)  # Each MC copy drew its own dropout masks.


def test_mc_batch_is_one_forward_call():
    policy, context = make("left", n_mc=7, runtime="torch")
    batches = []
    policy.model.register_forward_hook(lambda module, args, output: batches.append(
        args[0].shape[0]))
    update(policy, context, np.zeros((64, 128, 3), np.uint8))
    assert batches == [7]


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
def test_non_finite_gps_is_never_trusted(runtime):
    policy, context = make("gps", runtime=runtime)
    out = update(policy, context, np.full(7, np.nan))
    assert np.isnan(out["control"]).all() and np.isinf(out["variance"]).all()


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
def test_wrong_image_shape_is_a_clear_error(runtime):
    policy, context = make("right", runtime=runtime)
    with pytest.raises(ValueError, match=r"\(32, 32, 3\).*\(64, 128, 3\)"):
        update(policy, context, np.zeros((32, 32, 3), np.uint8))


def test_a_fix_without_the_map_is_a_clear_error_for_a_track_reading_net():
    from ebnn_drake.learning.checkpoint import load_models
    from ebnn_drake.weights import shipped_models

    gps = BnnPolicy(load_models(shipped_models("cpu_ovals"), ["gps"])["gps"], runtime="torch")
    with pytest.raises(ValueError, match=r"GpsNet: .*\(7,\), expected \(10,\).*track_map"):
        gps.predict(np.zeros(7))


@pytest.fixture(scope="module")
def shipped():
    from ebnn_drake.config import LEARNERS
    from ebnn_drake.learning.checkpoint import load_models
    from ebnn_drake.weights import shipped_models
    return load_models(shipped_models(), LEARNERS)


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
def test_shipped_gps_learner_knows_when_the_fix_is_off_the_track(shipped, runtime):
    """On the line at speed the shipped GPS net is confident and steers straight; with the fix
    3 m outside the track its steering variance is above its calibrated fail-safe threshold
    (the median of 9 MC predictions). A net that reads the track gets the default oval's map
    after the fix, as builder.add_policy wires it."""
    from ebnn_drake.builder import gps_observation
    from ebnn_drake.config import TrackConfig
    from ebnn_drake.learning.calibration import fail_safe_thresholds
    from ebnn_drake.weights import shipped_models

    threshold = fail_safe_thresholds({"gps": shipped_models() / "gps"}, "steer")["gps"]
    torch.manual_seed(0)
    gps = BnnPolicy(shipped["gps"], runtime=runtime)
    reading = lambda y: gps_observation(shipped["gps"], [1.0, y, 0.0, 0.0, 5.0, 0.0, 0.0],
                                        TrackConfig())
    steering = lambda fix: np.median([gps.predict(fix)["variance"][0] for _ in range(9)])
    assert abs(gps.predict(reading(-6.0))["control"][0]) < 0.15
    assert steering(reading(-6.0)) < threshold / 5
    assert steering(reading(-10.5)) > threshold


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
@pytest.mark.parametrize("side", ["left", "right"])
def test_shipped_camera_learners_see_the_gray_bars(shipped, side, runtime):
    """On the straights, rendered frames of the default oval: gray bars (the paper's fault, at
    every phase) raise each shipped camera net's steering variance 2x+ (at the first
    straight, over many draws: left 5x, right 2.5x, in either runtime).
    In the turns the clean variance is already high and the GPS net drives there."""
    from ebnn_drake.camera_scene import build_camera_scene, render
    from ebnn_drake.config import Config
    from ebnn_drake.fault_effects import add_bars
    from ebnn_drake.track import OvalTrack

    config = Config()
    track = OvalTrack(config.track)
    diagram = build_camera_scene(config)
    context = diagram.CreateDefaultContext()
    policy = BnnPolicy(shipped[side], runtime=runtime)
    torch.manual_seed(0)
    for s in (0.0, track.straight_length + np.pi * track.radius):  # Mid-straight, both.
        frame = render(diagram, context, track.start_state(5.0, s))[side].copy()
        # Medians over 8 ticks each: one tick's n_MC = 10 variance is itself noisy.
        clean = np.median([policy.predict(frame)["variance"][0] for _ in range(8)])
        barred = np.median([policy.predict(add_bars(frame, config.cameras, phase))["variance"][0]
                            for phase in range(config.cameras.bar_period_px)])
        assert barred > 2 * clean, (s, clean, barred)


def test_an_unknown_runtime_is_a_clear_error():
    with pytest.raises(ValueError, match="inference runtime must be one of"):
        BnnPolicy(build_model(model_spec("gps", "tiny")), runtime="tensorrt")


def test_seeded_onnx_policies_repeat_and_seeds_differ():
    model = build_model(model_spec("gps", "tiny"))
    a, b, c = (BnnPolicy(model, runtime="onnx", seed=seed).predict(GPS)["control"]
               for seed in (3, 3, 4))
    assert np.array_equal(a, b) and not np.array_equal(a, c)


JUMPED = GPS + np.array([0.0, 5.0, 0, 0, 0, 0, 0])  # 5 m off: out of distribution.


def gps_with_density():
    """A tiny GPS net and the FeatureDensity of its activations on fixes near GPS."""
    from ebnn_drake.learning.density import FeatureDensity
    torch.manual_seed(0)
    model = build_model(model_spec("gps", "tiny"))
    clean = (GPS + 0.05 * np.random.default_rng(0).standard_normal((300, 7))).astype(np.float32)
    return model, FeatureDensity.fit(model, clean[:200], clean[200:])


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
def test_with_a_density_it_scores_the_observation_and_flags_it_out_of_distribution(runtime):
    model, density = gps_with_density()
    policy = BnnPolicy(model, 10, runtime, density=density)
    context = policy.CreateDefaultContext()
    outputs = lambda: {n: policy.GetOutputPort(n).Eval(context)[0]
                       for n in ("density", "out_of_distribution")}
    update(policy, context, GPS)
    assert outputs()["density"] < 1.0 and outputs()["out_of_distribution"] == 0.0
    update(policy, context, JUMPED)
    assert outputs()["density"] > 1.0 and outputs()["out_of_distribution"] == 1.0
    update(policy, context, np.full(7, np.nan))
    assert outputs() == {"density": np.inf, "out_of_distribution": 1.0}


@pytest.mark.parametrize("runtime", ["torch", "onnx"])
def test_out_of_distribution_the_density_adds_the_prior_variance_to_the_epistemic(runtime):
    from ebnn_drake.learning.density import PRIOR_VARIANCE
    model, density = gps_with_density()
    with_term, without = (BnnPolicy(model, 10, runtime, seed=1, density=density,
                                    density_variance=on) for on in (True, False))

    def predict(policy, observation):
        torch.manual_seed(2)  # The torch runtime's masks: the same draws for both.
        return policy.predict(observation)

    for observation in (GPS, JUMPED):
        a, b = predict(with_term, observation), predict(without, observation)
        ood = density.ood_variance(a["density"][0])
        np.testing.assert_allclose(a["epistemic"], b["epistemic"] + ood, rtol=1e-6)
        np.testing.assert_allclose(a["variance"], a["epistemic"] + a["aleatoric"], rtol=1e-6)
        np.testing.assert_array_equal(a["control"], b["control"])  # The mean is the net's.
    assert density.ood_variance(with_term.predict(GPS)["density"][0]) < 1e-6
    assert np.all(with_term.predict(JUMPED)["variance"] > PRIOR_VARIANCE)


def test_without_a_density_there_are_no_density_ports():
    policy, _ = make("gps")
    assert not policy.HasOutputPort("density") and policy.density is None


@pytest.mark.parametrize("side", ["left", "right"])
def test_shipped_camera_densities_see_a_blind_camera(shipped, side):
    """A rendered clean frame of the default oval is inside the shipped camera net's feature
    density; the same frame with any camera fault (bars, blackout, blur, overexposure, noise)
    is outside it: at least twice the threshold (blur, the mildest, 5x on the right)."""
    from ebnn_drake.camera_scene import build_camera_scene, render
    from ebnn_drake.config import Config
    from ebnn_drake.fault_effects import CAMERA_EFFECTS
    from ebnn_drake.learning.density import FeatureDensity
    from ebnn_drake.track import OvalTrack
    from ebnn_drake.weights import shipped_models

    config = Config()
    diagram = build_camera_scene(config)
    density = FeatureDensity.load(shipped_models() / side)
    frame = render(diagram, diagram.CreateDefaultContext(),
                   OvalTrack(config.track).start_state(5.0, 2.0))[side].copy()
    assert density.score(shipped[side], frame[None])[0] < 1.0
    rng = np.random.default_rng(0)
    faulted = np.stack([effect(frame, config.cameras, rng) for effect in CAMERA_EFFECTS.values()])
    assert np.all(density.score(shipped[side], faulted) > 2.0)
