"""The three learners: ``GpsNet`` (FC on the GPS 7-vector) and ``CameraNet`` (Dropout-VGG16 on a
64x128x3 image). Each outputs the mean and log-variance ``s`` of [steer, throttle] and has
Concrete Dropout on every weight layer. Inputs are normalised inside the model with buffers
set from the training data, so a checkpoint is self-contained. For ablations a learner can
instead use fixed-p MC dropout, a bounded log-variance head, or be a deep ensemble
(``DeepEnsemble``) of dropout-free nets.

Every net's ``forward(x, noise=None)`` takes the dropout noise from outside when given: one
uniform tensor per drawing ConcreteDropout layer, in definition order, of the shapes
``concrete_dropout.noise_shapes(model, len(x))``; for given noise the pass is deterministic
(learning/onnx_inference.py exports it that way). Without it each layer draws its own.

With ``readings`` h > 1 (temporal context, docs/design.md §4) a learner reads its sensor's
last h readings stacked along the last axis, newest first (systems/reading_history.py in the
loop, dataset.stack_history in training): GPS (N, 7h), images (N, H, W, 3h). Besides the
newest reading it sees how the newest differs from each older one, so a fix that does not move
at 5 m/s, or a frame that does not change, is unlike anything it was trained on; and a camera
net can tell its speed, which one frame does not show.

An architecture is a plain dict (a "spec", see :func:`model_spec`), stored in checkpoints.
"""

import itertools
import math

import numpy as np
import torch
from torch import nn

from ebnn_drake.config import LEARNERS
from ebnn_drake.dynamics import NUM_STATES
from ebnn_drake.learning.concrete_dropout import ConcreteDropout, run_layers

GPS_FEATURES = 8  # [p_x, p_y, sin yaw, cos yaw, roll, V_x, V_y, yaw_rate]
TRACK_FEATURES = 3  # [lateral error, sin heading error, cos heading error]
# A GPS net with ``track: "input"`` reads the oval it drives on after the fix (the map:
# [straight_length_m, radius_m, width_m]) and sees the track's curvature at these distances
# ahead of the car instead of its position and yaw.
MAP_SIZE = 3
LOOKAHEAD_M = tuple(float(d) for d in range(10))
OUTPUTS = 2       # [steer, throttle]
VGG16_BLOCKS = (2, 2, 3, 3, 3)
VGG16_WIDTHS = (64, 128, 256, 512, 512)
IMAGE_SHAPE = (64, 128, 3)

# Camera width multiplier and FC width per profile; "cpu" is sized so that all three learners
# at n_MC = 10 fit a 20 Hz tick on 2 cores (benchmarks/learning.py); "tiny" is for tests.
PROFILES = {
    "paper": {"camera_width": 1.0, "camera_fc": 4096, "gps_hidden": (1024, 512, 256, 128)},
    "cpu": {"camera_width": 1 / 16, "camera_fc": 256, "gps_hidden": (1024, 512, 256, 128)},
    "tiny": {"camera_width": 1 / 32, "camera_fc": 16, "gps_hidden": (32, 16)},
}


def model_spec(learner, profile="cpu", image_shape=IMAGE_SHAPE, track=None, min_p=0.0,
               input_min_p=0.0, fixed_p=None, log_var_bounds=None, ensemble_members=1,
               readings=1, camera_width=None):
    """The architecture dict of a learner ("gps", "left" or "right") in a named profile.
    ``track`` (a TrackConfig as a dict) adds the GPS network's track-relative features;
    ``track="input"``: the GPS network reads the track as an input (see GpsNet);
    ``min_p`` is the dropout-probability floor of every layer but the first, which has
    ``input_min_p`` (see ConcreteDropout). The ablation options, written to the spec only
    when not at their defaults (so a default spec is the same as before they existed):
    ``fixed_p`` (MC dropout at that fixed p in every layer), ``log_var_bounds`` ([lo, hi],
    see _Heads) and ``ensemble_members`` (> 1: a DeepEnsemble of that many nets, each with
    fixed_p 0, i.e. no dropout) and ``readings`` (> 1: how many of its sensor's last readings
    the learner reads at once, see the module docstring); ``camera_width`` replaces the
    profile's width multiplier of a camera net's VGG16 channels."""
    if learner not in LEARNERS:
        raise ValueError(f"learner must be one of {LEARNERS}, got {learner!r}")
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {sorted(PROFILES)}, got {profile!r}")
    if ensemble_members != int(ensemble_members) or ensemble_members < 1:
        raise ValueError(f"ensemble_members must be an integer >= 1, got {ensemble_members!r}")
    if ensemble_members > 1:
        if fixed_p not in (None, 0):
            raise ValueError(f"the members of a deep ensemble have no dropout; got fixed_p "
                             f"{fixed_p} with ensemble_members {ensemble_members}")
        fixed_p = 0.0
    p = PROFILES[profile]
    if learner == "gps":
        oval = track if track in (None, "input") else {
            k: float(track[k]) for k in ("straight_length_m", "radius_m")}
        if oval == "input" and readings > 1:
            raise ValueError("a GPS net that reads the track takes one reading (readings: 1)")
        spec = {"kind": "gps", "profile": profile, "hidden": list(p["gps_hidden"]),
                "track": oval, "min_p": min_p, "input_min_p": input_min_p}
    else:
        if camera_width is not None and not camera_width > 0:
            raise ValueError(f"camera_width must be > 0, got {camera_width!r}")
        spec = {"kind": "camera", "profile": profile, "width": camera_width or p["camera_width"],
                "fc": p["camera_fc"], "image_shape": list(image_shape), "min_p": min_p,
                "input_min_p": input_min_p}
    if fixed_p is not None:
        spec["fixed_p"] = float(fixed_p)
    if log_var_bounds is not None:
        spec["log_var_bounds"] = [float(b) for b in log_var_bounds]
    if ensemble_members > 1:
        spec["ensemble_members"] = int(ensemble_members)
    if readings != int(readings) or readings < 1:
        raise ValueError(f"readings must be an integer >= 1, got {readings!r}")
    if readings > 1:
        spec["readings"] = int(readings)
    return spec


def build_model(spec):
    """A freshly initialised model for an architecture dict (one written before the ablation
    options existed builds as before)."""
    members = spec.get("ensemble_members", 1)
    if members > 1:
        member = {**spec, "ensemble_members": 1}
        return ENSEMBLES[spec["kind"]]([build_model(member) for _ in range(members)])
    options = {"fixed_p": spec.get("fixed_p"), "log_var_bounds": spec.get("log_var_bounds"),
               "readings": spec.get("readings", 1)}
    if spec["kind"] == "gps":
        return GpsNet(spec["hidden"], spec["track"], spec["min_p"], spec["input_min_p"],
                      **options)
    if spec["kind"] == "camera":
        return CameraNet(spec["width"], spec["fc"], tuple(spec["image_shape"]), spec["min_p"],
                         spec["input_min_p"], **options)
    raise ValueError(f"unknown model kind {spec['kind']!r}")


def members_of(model):
    """The member nets of a DeepEnsemble, or [model] for a single net."""
    return list(model.members) if isinstance(model, DeepEnsemble) else [model]


def parameter_count(model):
    """Trainable parameters (the dropout logits included)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)


def he_init(model):
    """He (Kaiming-normal, fan-in) weights and zero biases for every conv/linear layer. With
    the PyTorch default the image-dependent part of the activations shrinks at every layer of
    this unnormalised VGG and training stalls at a constant prediction (docs/design.md §8)."""
    for m in model.modules():
        if isinstance(m, (nn.Conv2d, nn.Linear)):
            nn.init.kaiming_normal_(m.weight, nonlinearity="relu")
            nn.init.zeros_(m.bias)
    return model


def _fc_stack(sizes, min_p, first_min_p=None, fixed_p=None):
    """Concrete-dropout Linear + ReLU layers through ``sizes`` (the first layer's p floor is
    ``first_min_p``, default ``min_p``)."""
    layers = []
    for n_in, n_out in itertools.pairwise(sizes):
        floor = min_p if layers or first_min_p is None else first_min_p
        layers += [ConcreteDropout(nn.Linear(n_in, n_out), min_p=floor, fixed_p=fixed_p),
                   nn.ReLU()]
    return layers


class _Heads(nn.Module):
    """One Concrete-dropout Linear to [mean (2), log-variance s (2)]. With ``log_var_bounds``
    [lo, hi] the s outputs are squashed: s = lo + (hi - lo) * sigmoid(raw)."""

    def __init__(self, n_in, min_p, fixed_p=None, log_var_bounds=None):
        super().__init__()
        self.out = ConcreteDropout(nn.Linear(n_in, 2 * OUTPUTS), min_p=min_p, fixed_p=fixed_p)
        # Start near mean 0 and s = 0 (unit variance), whatever the width of the input.
        nn.init.normal_(self.out.layer.weight, std=0.01 / n_in ** 0.5)
        nn.init.zeros_(self.out.layer.bias)
        self.bounds = None
        if log_var_bounds is not None:
            lo, hi = map(float, log_var_bounds)
            if not -math.inf < lo < hi < math.inf:
                raise ValueError(f"log_var_bounds must be finite [lo, hi] with lo < hi, got "
                                 f"{log_var_bounds}")
            self.bounds = lo, hi
            # The raw output starts near 0; a bias puts s at 0 there like the unbounded head
            # if 0 is inside the bounds, else at their middle (sigmoid(0) = 1/2, bias 0).
            start = 0.5 if not lo < 0 < hi else -lo / (hi - lo)
            nn.init.constant_(self.out.layer.bias[OUTPUTS:], math.log(start / (1 - start)))

    def forward(self, h, noise=None):
        """``noise``: an iterator of noise tensors (see run_layers), or None."""
        y = run_layers([self.out], h, noise)
        mean, s = y[:, :OUTPUTS], y[:, OUTPUTS:]
        if self.bounds:
            lo, hi = self.bounds
            s = lo + (hi - lo) * torch.sigmoid(s)
        return mean, s


def _oval_frenet(fix, straight, radius, lookahead=()):
    """OvalTrack.project in torch, for an oval given by its straight length and radius
    (floats, or (N, 1) tensors: one oval per fix): (lateral error, heading error, and the
    centre line's curvature at each ``lookahead`` distance ahead of the car's arc length),
    each (N, 1), (N, 1), (N, len(lookahead))."""
    x, y, yaw = fix[:, 0:1], fix[:, 1:2], fix[:, 2:3]
    half = 0.5 * straight
    if isinstance(half, float):
        dx = x - x.clamp(-half, half)
    else:
        dx = x - torch.minimum(torch.maximum(x, -half), half)
    angle = torch.atan2(y, dx)
    lateral = radius - torch.hypot(dx, y)
    heading_error = yaw - angle - 0.5 * math.pi
    if not lookahead:
        return lateral, heading_error, None
    turn = math.pi * radius
    lap = 2 * straight + 2 * turn
    s = torch.where(x > half, half + radius * (angle + 0.5 * math.pi), torch.where(
        x < -half, half + turn + straight
        + radius * (torch.remainder(angle, 2 * math.pi) - 0.5 * math.pi),
        torch.where(y >= 0, half + turn + half - x, x)))
    ahead = torch.remainder(s + torch.tensor(lookahead, dtype=fix.dtype), lap)
    on_turn = (((ahead >= half) & (ahead < half + turn))
               | ((ahead >= half + turn + straight) & (ahead < half + 2 * turn + straight)))
    return lateral, heading_error, on_turn.to(fix.dtype) / radius


class GpsNet(nn.Module):
    """FC policy on the measured GPS 7-vector; ``forward(gps (N, 7))`` → (mean, s), each (N, 2).

    Features: [p_x, p_y, sin yaw, cos yaw, roll, V_x, V_y, yaw_rate], and with ``track`` (the
    oval's ``{"straight_length_m", "radius_m"}``) also the track-relative [lateral error,
    sin, cos of heading error]. Each is standardised with the training mean/std. The track
    features matter for the uncertainty: normalised by the global spread of positions (~9 m
    and 5 m) a GPS jump 1-6 m off the track is well inside the input range, but its lateral
    error is 10+ standard deviations out, where the dropout sub-networks disagree.

    With ``readings`` h > 1 the input is (N, 7h), the newest fix first, and the features also
    hold the newest fix minus each older one (yaw wrapped to (-pi, pi]).

    With ``track="input"`` the net drives any oval: its input is the fix followed by the map of
    the oval it is on, (N, 7 + MAP_SIZE) (builder.add_policy appends the world's), and its
    features are the track-relative ones, the curvature at LOOKAHEAD_M ahead along the centre
    line, roll and the velocities; not the position or yaw, which tie a net to one oval.
    """

    def __init__(self, hidden=(1024, 512, 256, 128), track=None, min_p=0.0, input_min_p=0.0,
                 fixed_p=None, log_var_bounds=None, readings=1):
        super().__init__()
        self.track_input = track == "input"
        self.track = None if self.track_input or not track else dict(track)
        self.readings = int(readings)
        self.reading_shape = (NUM_STATES,)  # One reading; input_shape holds them all.
        self.input_shape = (NUM_STATES * self.readings + MAP_SIZE * self.track_input,)
        if self.track_input:  # Track errors, curvature ahead, [roll, V_x, V_y, yaw_rate].
            n_features = TRACK_FEATURES + len(LOOKAHEAD_M) + NUM_STATES - 3
        else:
            n_features = (GPS_FEATURES + (TRACK_FEATURES if track else 0)
                          + NUM_STATES * (self.readings - 1))
        self.register_buffer("feature_mean", torch.zeros(n_features))
        self.register_buffer("feature_std", torch.ones(n_features))
        self.body = nn.Sequential(*_fc_stack([n_features, *hidden], min_p, input_min_p,
                                             fixed_p))
        self.heads = _Heads(hidden[-1], min_p, fixed_p, log_var_bounds)
        he_init(self.body)

    def features(self, gps):
        """(N, 7h) GPS tensor → (N, 8 or 11, + 7(h - 1)) unnormalised features."""
        now = gps[:, :NUM_STATES]
        yaw = now[:, 2:3]
        if self.track_input:
            oval = gps[:, NUM_STATES:NUM_STATES + 2]
            lateral, heading_error, curvature = _oval_frenet(now, oval[:, :1], oval[:, 1:2],
                                                             LOOKAHEAD_M)
            return torch.cat([lateral, torch.sin(heading_error), torch.cos(heading_error),
                              curvature, now[:, 3:]], 1)
        parts = [now[:, :2], torch.sin(yaw), torch.cos(yaw), now[:, 3:]]
        if self.track:
            lateral, heading_error, _ = _oval_frenet(now, self.track["straight_length_m"],
                                                     self.track["radius_m"])
            parts += [lateral, torch.sin(heading_error), torch.cos(heading_error)]
        for j in range(1, self.readings):
            change = now - gps[:, NUM_STATES * j:NUM_STATES * (j + 1)]
            turn = change[:, 2:3]
            parts.append(torch.cat([change[:, :2], torch.atan2(torch.sin(turn), torch.cos(turn)),
                                    change[:, 3:]], 1))
        return torch.cat(parts, 1)

    def set_normalization(self, gps):
        """Sets the feature mean/std from training GPS samples (N, 7)."""
        f = self.features(torch.as_tensor(np.asarray(gps), dtype=torch.float64))
        self.feature_mean.copy_(f.mean(0))
        self.feature_std.copy_(f.std(0).clamp(min=1e-3))

    def normalized(self, gps):
        """(N, 7) GPS tensor → (N, 8 or 11) standardised features: the first layer's input."""
        return (self.features(gps.float()) - self.feature_mean) / self.feature_std

    def forward(self, gps, noise=None):
        noise = None if noise is None else iter(noise)
        return self.heads(run_layers(self.body, self.normalized(gps), noise), noise)


class CameraNet(nn.Module):
    """Dropout-VGG16: 13 conv3x3 in blocks (2, 2, 3, 3, 3), max-pool after each block, one FC
    layer, heads. ``forward(image (N, H, W, 3) uint8)`` → (mean, s), each (N, 2).

    ``width`` multiplies the VGG16 channel widths 64-128-256-512-512; ``fc`` is the FC width
    (4096 in the paper profile). With ``readings`` h > 1 the input is (N, H, W, 3h), the
    newest frame first, and the first convolution sees 3h channels: the newest frame and its
    difference from each older one, each standardised with its training mean/std.
    """

    track_input = False  # Only a GpsNet reads the track (GpsNet).

    def __init__(self, width=1.0, fc=4096, image_shape=IMAGE_SHAPE, min_p=0.0, input_min_p=0.0,
                 fixed_p=None, log_var_bounds=None, readings=1):
        super().__init__()
        height, img_width, channels = image_shape
        self.readings = int(readings)
        self.reading_shape = (height, img_width, channels)
        self.input_shape = (height, img_width, channels * self.readings)
        self.register_buffer("pixel_mean", torch.full((1, channels, 1, 1), 127.5))
        self.register_buffer("pixel_std", torch.full((1, channels, 1, 1), 64.0))
        if self.readings > 1:
            self.register_buffer("difference_std", torch.full((1, channels, 1, 1), 16.0))
        layers, c_in = [], channels * self.readings
        for repeats, base in zip(VGG16_BLOCKS, VGG16_WIDTHS):
            c_out = max(1, round(base * width))
            for _ in range(repeats):
                conv = nn.Conv2d(c_in, c_out, 3, padding=1)
                floor = min_p if layers else input_min_p
                layers += [ConcreteDropout(conv, min_p=floor, fixed_p=fixed_p), nn.ReLU()]
                c_in = c_out
            layers.append(nn.MaxPool2d(2))
        self.features = nn.Sequential(*layers)
        pooled = 2 ** len(VGG16_BLOCKS)
        flat = c_in * (height // pooled) * (img_width // pooled)
        self.classifier = nn.Sequential(nn.Flatten(), *_fc_stack([flat, fc], min_p,
                                                                 fixed_p=fixed_p))
        self.heads = _Heads(fc, min_p, fixed_p, log_var_bounds)
        he_init(self.features)
        he_init(self.classifier)

    def set_normalization(self, images):
        """Sets the per-channel pixel mean/std (and the frame differences' RMS) from training
        images (N, H, W, 3h) uint8."""
        c = self.pixel_mean.shape[1]
        mean, mean_square = _channel_moments(images, lambda x: x[..., :c], c)
        std = np.sqrt(np.maximum(mean_square - mean ** 2, 0.0))
        self.pixel_mean.copy_(torch.as_tensor(mean).view_as(self.pixel_mean))
        self.pixel_std.copy_(torch.as_tensor(np.maximum(std, 1.0)).view_as(self.pixel_std))
        if self.readings > 1:
            def differences(x):
                now = x[..., :c].astype(np.int16)
                return np.concatenate([now - x[..., c * j:c * (j + 1)]
                                       for j in range(1, self.readings)])
            _, mean_square = _channel_moments(images, differences, c)  # Differences: mean ~0.
            self.difference_std.copy_(torch.as_tensor(np.maximum(np.sqrt(mean_square), 1.0))
                                      .view_as(self.difference_std))

    def normalized(self, image):
        """(N, H, W, 3h) uint8 → (N, 3h, H, W) standardised float: the first layer's input.
        For h = 1 the permuted view is already channels_last in memory."""
        x = image.permute(0, 3, 1, 2).float()
        if self.readings == 1:
            return (x - self.pixel_mean) / self.pixel_std
        c = self.pixel_mean.shape[1]
        now = x[:, :c]
        return torch.cat([(now - self.pixel_mean) / self.pixel_std] + [
            (now - x[:, c * j:c * (j + 1)]) / self.difference_std
            for j in range(1, self.readings)], 1)

    def forward(self, image, noise=None):
        noise = None if noise is None else iter(noise)
        return self.heads(run_layers([*self.features, *self.classifier],
                                     self.normalized(image), noise), noise)


def _channel_moments(images, part, channels, chunk=512):
    """Per-channel mean and mean square of ``part(images chunk)`` (..., channels), over chunks
    of ``chunk`` images: a float64 copy of 28 000 frames at once is 5.5 GB."""
    total, squares, count = np.zeros(channels), np.zeros(channels), 0
    for start in range(0, len(images), chunk):
        x = part(np.asarray(images[start:start + chunk])).reshape(-1, channels).astype(np.float64)
        total += x.sum(0)
        squares += (x * x).sum(0)
        count += len(x)
    return total / count, squares / count


def mc_forward(net, x, n_mc, noise):
    """``net(x repeated n_mc times, noise)`` for ONE observation ``x`` (1, ...): the MC pass.

    A CameraNet's copies differ in its first convolution only by their per-channel masks
    m_c, and conv(sum_c m_c x_c) = sum_c m_c conv(x_c): that layer runs once per input channel
    on the one image (a grouped convolution) and each copy mixes the results with its mask.
    The same function as the repeated pass, to float32 rounding, for a tenth of that layer's
    work at n_MC = 10 (it was the costliest layer of the cpu profile).
    """
    if type(net) is not CameraNet or not net.features[0].draws:
        return net(x.expand(n_mc, *x.shape[1:]), noise)
    noise = iter(noise)
    first, conv = net.features[0], net.features[0].layer
    c_in, c_out = conv.in_channels, conv.out_channels
    per_channel = nn.functional.conv2d(
        net.normalized(x), conv.weight.transpose(0, 1).reshape(c_in * c_out, 1, *conv.kernel_size),
        None, conv.stride, conv.padding, groups=c_in)
    height, width = per_channel.shape[2:]
    masks = first.mask(next(noise)).reshape(n_mc, c_in)
    h = (masks @ per_channel.reshape(c_in, c_out * height * width)).reshape(
        n_mc, c_out, height, width) + conv.bias.reshape(1, c_out, 1, 1)
    return net.heads(run_layers([*net.features[1:], *net.classifier], h, noise), noise)


class DeepEnsemble(nn.Module):
    """A deep ensemble (Lakshminarayanan et al. 2017) of heteroscedastic nets of one kind,
    each with its own initialisation and no dropout. Training fits every member to every
    batch (loss.training_loss). ``forward(x)`` sends row i to member i % M, so that
    mc_predict's n_MC copies of an observation (consecutive rows), n_MC a multiple of M, go
    to each member n_MC / M times and its MC moments are exactly the ensemble's (the variance
    of the members' means plus the mean of their variances). Every member holds the same
    input normalisation.
    """

    def __init__(self, members):
        # Not super().__init__(): the subclasses below also derive from the member class.
        nn.Module.__init__(self)
        self.members = nn.ModuleList(members)
        self.readings, self.input_shape = members[0].readings, members[0].input_shape
        self.reading_shape = members[0].reading_shape
        self.track_input = members[0].track_input

    def set_normalization(self, inputs):
        for member in self.members:
            member.set_normalization(inputs)

    def features(self, x):
        return self.members[0].features(x)

    def forward(self, x, noise=()):
        # The members draw no masks: there is no noise to take.
        if noise:
            raise ValueError("a deep ensemble's members have no dropout noise")
        m = len(self.members)
        # Members without rows are skipped (conv_linear_flops passes one input).
        outputs = [member(x[j::m]) for j, member in enumerate(self.members[:max(len(x), 1)])]
        return tuple(_interleave(parts, m) for parts in zip(*outputs))


def _interleave(chunks, step):
    """Rows j::step of the result from chunks[j]."""
    out = chunks[0].new_empty((sum(map(len, chunks)), *chunks[0].shape[1:]))
    for j, chunk in enumerate(chunks):
        out[j::step] = chunk
    return out


# An ensemble is an instance of its member class too, for code that dispatches on the kind
# of learner (BnnPolicy picks its observation port by isinstance(model, GpsNet)). The member
# class's __init__ is not run; forward, set_normalization and features are DeepEnsemble's.
class GpsEnsemble(DeepEnsemble, GpsNet):
    """A DeepEnsemble of GpsNets."""


class CameraEnsemble(DeepEnsemble, CameraNet):
    """A DeepEnsemble of CameraNets."""


ENSEMBLES = {"gps": GpsEnsemble, "camera": CameraEnsemble}


def conv_linear_flops(model, input_shape, layers=(nn.Conv2d, nn.Linear)):
    """Multiply-add FLOPs (2 per MAC) of the conv and linear layers (or those of ``layers``'
    types) for one input of ``input_shape`` (without the batch dimension), counted
    analytically."""
    flops = []

    def hook(module, inputs, output):
        if isinstance(module, nn.Conv2d):
            k = module.in_channels // module.groups * module.kernel_size[0] * module.kernel_size[1]
            flops.append(2 * k * output[0].numel())
        else:
            flops.append(2 * module.in_features * module.out_features)

    handles = [m.register_forward_hook(hook) for m in model.modules()
               if isinstance(m, tuple(layers))]
    dtype = torch.uint8 if isinstance(model, CameraNet) else torch.float32
    with torch.inference_mode():
        model(torch.zeros((1, *input_shape), dtype=dtype))
    for h in handles:
        h.remove()
    return sum(flops)
