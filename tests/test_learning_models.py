import math

import numpy as np
import pytest
import torch
from torch import nn

from ebnn_drake.learning.concrete_dropout import ConcreteDropout, concrete_layers, noise_shapes
from ebnn_drake.learning.loss import dropout_regularizer, heteroscedastic_nll, imitation_loss
from ebnn_drake.learning.models import (
    PROFILES,
    CameraNet,
    DeepEnsemble,
    GpsNet,
    build_model,
    conv_linear_flops,
    mc_forward,
    members_of,
    model_spec,
    parameter_count,
)
from ebnn_drake.learning.train import train_step
from ebnn_drake.track import OvalTrack


def layer_input(module, x):
    """What ``module``'s wrapped layer receives (the masked input)."""
    seen = []
    handle = module.layer.register_forward_pre_hook(lambda m, args: seen.append(args[0]))
    with torch.no_grad():
        module(x)
    handle.remove()
    return seen[0]


def test_elementwise_masks_differ_across_copies_of_one_input():
    torch.manual_seed(0)
    cd = ConcreteDropout(nn.Linear(50, 3))
    masked = layer_input(cd, torch.ones(10, 50))
    assert len({tuple(row.tolist()) for row in masked}) == 10
    # Near-binary masks (t = 0.1): about p = 0.1 of the entries dropped, the rest scaled 1/(1-p).
    assert 0.03 < float((masked < 0.5).float().mean()) < 0.2
    assert float(masked.max()) <= 1 / 0.9 + 1e-5


def test_spatial_masks_are_per_channel_and_per_sample():
    torch.manual_seed(0)
    cd = ConcreteDropout(nn.Conv2d(16, 4, 3, padding=1))
    assert math.isclose(cd.temperature, 2 / 3)
    masked = layer_input(cd, torch.ones(10, 16, 5, 7))
    per_channel = masked[:, :, :1, :1]
    assert torch.equal(masked, per_channel.expand_as(masked))  # Constant over H and W.
    assert len({tuple(row.flatten().tolist()) for row in per_channel}) == 10


def test_dropout_probability_starts_at_0_1_and_respects_the_floor():
    cd = ConcreteDropout(nn.Linear(4, 2), min_p=0.05)
    assert math.isclose(cd.p.item(), 0.1, rel_tol=1e-6)
    with torch.no_grad():
        cd.p_logit.fill_(-30.0)
    assert math.isclose(cd.p.item(), 0.05, rel_tol=1e-6)


def test_regularizer_matches_hand_computation():
    layer = nn.Linear(3, 2)
    with torch.no_grad():
        layer.weight.copy_(torch.tensor([[1.0, -2.0, 0.5], [0.0, 1.0, 3.0]]))
        layer.bias.copy_(torch.tensor([0.5, -1.0]))
    cd = ConcreteDropout(layer, init_p=0.2)
    squares = 1 + 4 + 0.25 + 0 + 1 + 9 + 0.25 + 1
    p = 0.2
    expected = 0.01 * squares / (1 - p) + 0.5 * 3 * (p * math.log(p) + (1 - p) * math.log(1 - p))
    assert math.isclose(cd.regularizer(0.01, 0.5).item(), expected, rel_tol=1e-5)
    # The loss uses w_r = l^2 / (2N), d_r = 1 / N (0.5-NLL form).
    model = nn.Sequential(cd)
    n, length = 1000, 0.1
    reg = dropout_regularizer(model, n, length)
    assert math.isclose(reg.item(), cd.regularizer(length ** 2 / (2 * n), 1 / n).item())


def test_heteroscedastic_loss_value_and_gradient_signs():
    mean = torch.tensor([[0.0, 1.0]], requires_grad=True)
    log_var = torch.tensor([[0.0, math.log(4.0)]], requires_grad=True)
    target = torch.tensor([[0.5, 1.0]])
    loss = heteroscedastic_nll(mean, log_var, target)
    assert math.isclose(loss.item(), 0.5 * (0.25 + 0.0) + 0.5 * (0.0 + math.log(4.0)),
                        rel_tol=1e-6)
    loss.backward()
    assert mean.grad[0, 0] < 0 and mean.grad[0, 1] == 0  # Descent moves the mean to the target.
    # Error^2 < exp(s): descent lowers s; a large error raises it.
    assert log_var.grad[0, 0] > 0 and log_var.grad[0, 1] > 0
    s = torch.zeros(1, 2, requires_grad=True)
    heteroscedastic_nll(torch.zeros(1, 2), s, torch.full((1, 2), 3.0)).backward()
    assert (s.grad < 0).all()


def test_imitation_loss_adds_the_regularizer():
    model = GpsNet((8,))
    mean, log_var = model(torch.zeros(4, 7))
    terms = imitation_loss(model, mean, log_var, torch.zeros(4, 2), dataset_size=100)
    assert math.isclose(terms.total.item(), (terms.nll + terms.regularizer).item(), rel_tol=1e-6)
    assert len(concrete_layers(model)) == 2  # Hidden layer and heads.


def test_gps_net_shapes_normalization_and_size():
    model = build_model(model_spec("gps", "cpu"))
    assert 0.6e6 < parameter_count(model) < 0.8e6
    gps = np.random.default_rng(0).normal(size=(100, 7)).astype(np.float32) * 5 + 3
    model.set_normalization(gps)
    assert torch.allclose(model.feature_mean[:2], torch.tensor(gps[:, :2].mean(0), dtype=torch.float32),
                          atol=1e-4)
    mean, log_var = model(torch.from_numpy(gps))
    assert mean.shape == log_var.shape == (100, 2)


def test_gps_track_features_match_the_track_projection():
    track = OvalTrack()
    model = GpsNet((8,), {"straight_length_m": 15.0, "radius_m": 6.0})
    rng = np.random.default_rng(0)
    gps = np.zeros((50, 7))
    gps[:, :2] = rng.uniform(-15, 15, (50, 2))
    gps[:, 2] = rng.uniform(-7, 7, 50)
    _, lateral, heading_error = track.frenet(gps)
    f = model.features(torch.from_numpy(gps)).numpy()
    assert f.shape == (50, 11)
    assert np.allclose(f[:, 8], lateral)
    assert np.allclose(np.arctan2(f[:, 9], f[:, 10]), heading_error)


def test_a_gps_net_that_reads_the_track_sees_each_rows_oval():
    """With track "input" each fix carries its oval's map: the features are that oval's
    lateral and heading errors and its curvature ahead of the car, not the position."""
    from ebnn_drake.config import TrackConfig
    from ebnn_drake.learning.models import LOOKAHEAD_M, MAP_SIZE
    model = build_model(model_spec("gps", "tiny", track="input"))
    assert model.input_shape == (7 + MAP_SIZE,)
    rng = np.random.default_rng(0)
    rows, expected = [], []
    for straight, radius in ((15.0, 6.0), (10.0, 4.5), (22.0, 8.0)):
        track = OvalTrack(TrackConfig(straight, radius, 3.0))
        s = rng.uniform(0, track.lap_length, 40)
        gps = np.zeros((40, 7))
        gps[:, :2] = track.point(s, rng.uniform(-1.5, 1.5, 40))
        gps[:, 2] = track.tangent_angle(s) + rng.uniform(-0.3, 0.3, 40)
        gps[:, 4] = 5.0
        progress, lateral, heading_error = track.frenet(gps)
        curvature = np.stack([track.curvature(progress + d) for d in LOOKAHEAD_M], 1)
        rows.append(np.c_[gps, np.tile([straight, radius, 3.0], (40, 1))])
        expected.append(np.c_[lateral, heading_error, curvature])
    f = model.features(torch.from_numpy(np.concatenate(rows))).numpy()
    expected = np.concatenate(expected)
    assert np.allclose(f[:, 0], expected[:, 0])
    assert np.allclose(np.arctan2(f[:, 1], f[:, 2]), expected[:, 1])
    assert np.array_equal(f[:, 3:3 + len(LOOKAHEAD_M)], expected[:, 2:])
    assert np.allclose(f[:, -3], 5.0)  # V_x; the position and yaw are not features.
    with pytest.raises(ValueError, match="one reading"):
        model_spec("gps", "tiny", track="input", readings=2)


def test_camera_net_layer_structure_and_paper_size():
    tiny = build_model(model_spec("left", "tiny"))
    convs = [m for m in tiny.modules() if isinstance(m, nn.Conv2d)]
    assert len(convs) == 13
    assert all(isinstance(m, ConcreteDropout) and m.spatial
               for m in concrete_layers(tiny)[:13])
    mean, log_var = tiny(torch.zeros(3, 64, 128, 3, dtype=torch.uint8))
    assert mean.shape == log_var.shape == (3, 2)
    paper = CameraNet(width=1.0, fc=4096)
    assert abs(parameter_count(paper) - 30e6) < 0.25 * 30e6
    conv = sum(p.numel() for m in paper.modules() if isinstance(m, nn.Conv2d)
               for p in m.parameters())
    assert conv == pytest.approx(14.7e6, rel=0.01)
    assert conv_linear_flops(paper, (64, 128, 3)) == pytest.approx(5.1e9, rel=0.02)


def test_fixed_p_is_a_buffer_that_training_leaves_alone():
    torch.manual_seed(0)
    model = build_model(model_spec("gps", "tiny", fixed_p=0.2))
    layers = concrete_layers(model)
    assert all(not m.learned and m.p.item() == pytest.approx(0.2) for m in layers)
    assert not any("p_logit" in name for name, _ in model.named_parameters())
    assert sum(name.endswith("fixed_p") for name in model.state_dict()) == len(layers)
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-2)
    trainable = {id(p) for group in optimizer.param_groups for p in group["params"]}
    assert not trainable & {id(m.p) for m in layers}
    before = [p.clone() for p in model.parameters()]
    x, y = torch.randn(16, 7), torch.randn(16, 2)
    for _ in range(3):
        train_step(model, optimizer, x, y, dataset_size=100)
    assert all(m.p.item() == pytest.approx(0.2) for m in layers)
    assert all(not torch.equal(a, b) for a, b in zip(before, model.parameters()))
    # The regulariser is the weight term alone (no dropout entropy).
    squares = sum(p.pow(2).sum() for m in layers for p in m.layer.parameters())
    reg = dropout_regularizer(model, 100, length_scale=0.1)
    assert reg.item() == pytest.approx(0.01 / 200 * squares.item() / 0.8, rel=1e-5)


def test_fixed_p_masks_are_bernoulli():
    torch.manual_seed(0)
    masked = layer_input(ConcreteDropout(nn.Linear(100, 3), fixed_p=0.3), torch.ones(200, 100))
    assert torch.allclose(masked.unique(), torch.tensor([0.0, 1 / 0.7]))
    assert float((masked == 0).float().mean()) == pytest.approx(0.3, abs=0.02)


def test_fixed_p_zero_is_the_identity():
    layer = nn.Linear(5, 3)
    cd = ConcreteDropout(layer, fixed_p=0.0)
    x = torch.randn(4, 5)
    rng = torch.get_rng_state()
    assert torch.equal(cd(x), layer(x))
    assert torch.equal(torch.get_rng_state(), rng)  # No mask drawn.
    for learner, shape, dtype in (("gps", (6, 7), torch.float32),
                                  ("left", (2, 64, 128, 3), torch.uint8)):
        model = build_model(model_spec(learner, "tiny", fixed_p=0))
        x = torch.randint(0, 255, shape).to(dtype)
        first, second = model(x), model(x)
        assert all(torch.equal(a, b) for a, b in zip(first, second))


@pytest.mark.parametrize("bounds, start", [([-6.0, 2.0], 0.0), ([1.0, 3.0], 2.0)])
def test_bounded_log_variance_stays_inside_the_bounds(bounds, start):
    torch.manual_seed(0)
    model = build_model(model_spec("gps", "tiny", log_var_bounds=bounds))
    _, s = model(torch.randn(100, 7))
    assert torch.allclose(s, torch.full_like(s, start), atol=0.1)  # 0 if inside, else middle.
    extreme = torch.randn(500, 7) * 1e6
    _, s = model(extreme)
    assert bounds[0] <= s.min() and s.max() <= bounds[1]
    assert s.min() < bounds[0] + 0.1 and s.max() > bounds[1] - 0.1  # It does saturate.
    torch.manual_seed(0)
    _, unbounded = build_model(model_spec("gps", "tiny"))(extreme)
    assert unbounded.min() < bounds[0] and unbounded.max() > bounds[1]
    with pytest.raises(ValueError, match="log_var_bounds"):
        build_model(model_spec("gps", "tiny", log_var_bounds=[2.0, 1.0]))


def test_camera_width_replaces_the_profiles_channel_widths():
    narrow, wide = (build_model(model_spec("left", "tiny", camera_width=w)) for w in (None, 1 / 8))
    convs = lambda m: [c.out_channels for c in m.modules() if isinstance(c, torch.nn.Conv2d)]
    assert convs(narrow)[0] == 2 and convs(wide)[0] == 8  # VGG16's 64 at 1/32 and at 1/8.
    assert model_spec("left", "tiny")["width"] == PROFILES["tiny"]["camera_width"]
    with pytest.raises(ValueError, match="camera_width"):
        model_spec("left", "tiny", camera_width=0)


def test_deep_ensemble_members_differ_and_are_dropout_free():
    torch.manual_seed(0)
    spec = model_spec("gps", "tiny", ensemble_members=3)
    assert spec["ensemble_members"] == 3 and spec["fixed_p"] == 0.0
    model = build_model(spec)
    assert isinstance(model, DeepEnsemble) and isinstance(model, GpsNet)  # BnnPolicy's port.
    members = members_of(model)
    assert len(members) == 3 and all(not m.learned and m.identity
                                     for m in concrete_layers(model))
    weights = [m.body[0].layer.weight for m in members]
    assert not torch.equal(weights[0], weights[1]) and not torch.equal(weights[1], weights[2])
    gps = np.random.default_rng(0).normal(size=(50, 7)) * 4
    model.set_normalization(gps)
    assert all(torch.equal(m.feature_mean, members[0].feature_mean) for m in members)
    assert model.features(torch.zeros(2, 7)).shape == (2, 11 if spec["track"] else 8)
    x = torch.randn(7, 7)
    mean, log_var = model(x)
    for i in range(7):  # Row i through member i % 3.
        expected = members[i % 3](x[i:i + 1])
        assert torch.allclose(mean[i], expected[0][0]) and torch.allclose(log_var[i], expected[1][0])
    with pytest.raises(ValueError, match="no dropout"):
        model_spec("gps", "tiny", fixed_p=0.1, ensemble_members=3)


def test_ensemble_training_loss_is_the_mean_over_members_on_the_whole_batch():
    torch.manual_seed(0)
    model = build_model(model_spec("gps", "tiny", ensemble_members=2))
    x, y = torch.randn(9, 7), torch.randn(9, 2)
    per_member = [imitation_loss(m, *m(x), y, dataset_size=100) for m in members_of(model)]
    before = [p.clone() for p in model.parameters()]
    terms = train_step(model, torch.optim.Adam(model.parameters()), x, y, dataset_size=100)
    for name in ("total", "nll", "regularizer"):
        expected = sum(getattr(t, name).item() for t in per_member) / 2
        assert getattr(terms, name).item() == pytest.approx(expected, rel=1e-6)
    assert all(not torch.equal(a, b) for a, b in zip(before, model.parameters()))  # Both.


def test_a_spec_without_the_ablation_keys_builds_the_learned_dropout_net():
    old = {"kind": "gps", "profile": "tiny", "hidden": [32, 16],
           "track": {"straight_length_m": 15.0, "radius_m": 6.0}, "min_p": 0.05,
           "input_min_p": 0.0}
    assert model_spec("gps", "tiny", track=old["track"], min_p=0.05) == old  # Defaults add none.
    model = build_model(old)
    assert type(model) is GpsNet and model.heads.bounds is None
    assert all(m.learned for m in concrete_layers(model))
    assert [m.min_p for m in concrete_layers(model)] == [0.0, 0.05, 0.05]


@pytest.mark.parametrize("learner, options", [("left", {}), ("left", {"fixed_p": 0.2}),
                                              ("gps", {}), ("right", {"ensemble_members": 2})])
def test_mc_forward_is_the_repeated_pass(learner, options):
    """The MC pass of one observation (a camera's first conv once per input channel, mixed
    by each copy's mask) computes what the pass over n_MC copies computes."""
    torch.manual_seed(0)
    model = build_model(model_spec(learner, "tiny", **options)).requires_grad_(False)
    x = (torch.randint(0, 256, (1, 64, 128, 3), dtype=torch.uint8) if learner != "gps"
         else torch.randn(1, 7))
    noise = [torch.rand(shape) for shape in noise_shapes(model, 5)]
    with torch.no_grad():
        shared = mc_forward(model, x, 5, noise)
        repeated = model(x.expand(5, *x.shape[1:]), noise)
    for a, b in zip(shared, repeated):
        torch.testing.assert_close(a, b, rtol=1e-4, atol=1e-5)
