"""The three learners: ``GpsNet`` (FC on the GPS 7-vector) and ``CameraNet`` (Dropout-VGG16 on a
64x128x3 image). Each outputs the mean and log-variance ``s`` of [steer, throttle] and has
Concrete Dropout on every weight layer. Inputs are normalised inside the model with buffers
set from the training data, so a checkpoint is self-contained.

An architecture is a plain dict (a "spec", see :func:`model_spec`), stored in checkpoints.
"""


import numpy as np
import torch
from torch import nn

from ebnn_drake.learning.concrete_dropout import ConcreteDropout

LEARNERS = ("gps", "left", "right")
GPS_FEATURES = 8  # [p_x, p_y, sin yaw, cos yaw, roll, V_x, V_y, yaw_rate]
OUTPUTS = 2       # [steer, throttle]
VGG16_BLOCKS = (2, 2, 3, 3, 3)
VGG16_WIDTHS = (64, 128, 256, 512, 512)
IMAGE_SHAPE = (64, 128, 3)

# Camera width multiplier and FC width per profile; "cpu" is sized so that all three learners
# at n_MC = 10 fit 25 ms per 20 Hz tick on 2 cores (benchmarks/learning.py); "tiny" is for tests.
PROFILES = {
    "paper": {"camera_width": 1.0, "camera_fc": 4096, "gps_hidden": (1024, 512, 256, 128)},
    "cpu": {"camera_width": 1 / 16, "camera_fc": 256, "gps_hidden": (1024, 512, 256, 128)},
    "tiny": {"camera_width": 1 / 32, "camera_fc": 16, "gps_hidden": (32, 16)},
}


def model_spec(learner, profile="cpu", image_shape=IMAGE_SHAPE):
    """The architecture dict of a learner ("gps", "left" or "right") in a named profile."""
    if learner not in LEARNERS:
        raise ValueError(f"learner must be one of {LEARNERS}, got {learner!r}")
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {sorted(PROFILES)}, got {profile!r}")
    p = PROFILES[profile]
    if learner == "gps":
        return {"kind": "gps", "profile": profile, "hidden": list(p["gps_hidden"])}
    return {"kind": "camera", "profile": profile, "width": p["camera_width"],
            "fc": p["camera_fc"], "image_shape": list(image_shape)}


def build_model(spec):
    """A freshly initialised model for an architecture dict."""
    if spec["kind"] == "gps":
        return GpsNet(spec["hidden"])
    if spec["kind"] == "camera":
        return CameraNet(spec["width"], spec["fc"], tuple(spec["image_shape"]))
    raise ValueError(f"unknown model kind {spec['kind']!r}")


def parameter_count(model):
    """Trainable parameters (the dropout logits included)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)


def _fc_stack(sizes):
    """Concrete-dropout Linear + ReLU layers through ``sizes``."""
    layers = []
    for n_in, n_out in zip(sizes[:-1], sizes[1:]):
        layers += [ConcreteDropout(nn.Linear(n_in, n_out)), nn.ReLU()]
    return layers


class _Heads(nn.Module):
    """One Concrete-dropout Linear to [mean (2), log-variance s (2)]."""

    def __init__(self, n_in):
        super().__init__()
        self.out = ConcreteDropout(nn.Linear(n_in, 2 * OUTPUTS))

    def forward(self, h):
        y = self.out(h)
        return y[:, :OUTPUTS], y[:, OUTPUTS:]


class GpsNet(nn.Module):
    """FC policy on the measured GPS 7-vector; ``forward(gps (N, 7))`` → (mean, s), each (N, 2)."""

    def __init__(self, hidden=(1024, 512, 256, 128)):
        super().__init__()
        self.register_buffer("feature_mean", torch.zeros(GPS_FEATURES))
        self.register_buffer("feature_std", torch.ones(GPS_FEATURES))
        self.body = nn.Sequential(*_fc_stack([GPS_FEATURES, *hidden]))
        self.heads = _Heads(hidden[-1])

    @staticmethod
    def features(gps):
        """(N, 7) GPS → (N, 8) with yaw as sin/cos (works on torch tensors and numpy)."""
        lib = torch if isinstance(gps, torch.Tensor) else np
        yaw = gps[:, 2:3]
        return lib.concatenate([gps[:, :2], lib.sin(yaw), lib.cos(yaw), gps[:, 3:]], 1)

    def set_normalization(self, gps):
        """Sets the feature mean/std from training GPS samples (N, 7)."""
        f = self.features(np.asarray(gps, dtype=np.float64))
        self.feature_mean.copy_(torch.as_tensor(f.mean(0)))
        self.feature_std.copy_(torch.as_tensor(np.maximum(f.std(0), 1e-3)))

    def forward(self, gps):
        x = (self.features(gps.float()) - self.feature_mean) / self.feature_std
        return self.heads(self.body(x))


class CameraNet(nn.Module):
    """Dropout-VGG16: 13 conv3x3 in blocks (2, 2, 3, 3, 3), max-pool after each block, one FC
    layer, heads. ``forward(image (N, H, W, 3) uint8)`` → (mean, s), each (N, 2).

    ``width`` multiplies the VGG16 channel widths 64-128-256-512-512; ``fc`` is the FC width
    (4096 in the paper profile).
    """

    def __init__(self, width=1.0, fc=4096, image_shape=IMAGE_SHAPE):
        super().__init__()
        height, img_width, channels = image_shape
        self.register_buffer("pixel_mean", torch.full((1, channels, 1, 1), 127.5))
        self.register_buffer("pixel_std", torch.full((1, channels, 1, 1), 64.0))
        layers, c_in = [], channels
        for repeats, base in zip(VGG16_BLOCKS, VGG16_WIDTHS):
            c_out = max(1, round(base * width))
            for _ in range(repeats):
                layers += [ConcreteDropout(nn.Conv2d(c_in, c_out, 3, padding=1)), nn.ReLU()]
                c_in = c_out
            layers.append(nn.MaxPool2d(2))
        self.features = nn.Sequential(*layers)
        pooled = 2 ** len(VGG16_BLOCKS)
        flat = c_in * (height // pooled) * (img_width // pooled)
        self.classifier = nn.Sequential(nn.Flatten(), *_fc_stack([flat, fc]))
        self.heads = _Heads(fc)

    def set_normalization(self, images):
        """Sets the per-channel pixel mean/std from training images (N, H, W, 3) uint8."""
        x = np.asarray(images, dtype=np.float64).reshape(-1, images.shape[-1])
        self.pixel_mean.copy_(torch.as_tensor(x.mean(0)).view_as(self.pixel_mean))
        self.pixel_std.copy_(torch.as_tensor(np.maximum(x.std(0), 1.0)).view_as(self.pixel_std))

    def forward(self, image):
        # NHWC uint8 → NCHW float; the permuted view is already channels_last in memory.
        x = (image.permute(0, 3, 1, 2).float() - self.pixel_mean) / self.pixel_std
        return self.heads(self.classifier(self.features(x)))


def conv_linear_flops(model, input_shape):
    """Multiply-add FLOPs (2 per MAC) of the conv and linear layers for one input of
    ``input_shape`` (without the batch dimension), counted analytically."""
    flops = []

    def hook(module, inputs, output):
        if isinstance(module, nn.Conv2d):
            k = module.in_channels // module.groups * module.kernel_size[0] * module.kernel_size[1]
            flops.append(2 * k * output[0].numel())
        else:
            flops.append(2 * module.in_features * module.out_features)

    handles = [m.register_forward_hook(hook) for m in model.modules()
               if isinstance(m, (nn.Conv2d, nn.Linear))]
    dtype = torch.uint8 if isinstance(model, CameraNet) else torch.float32
    with torch.inference_mode():
        model(torch.zeros((1, *input_shape), dtype=dtype))
    for h in handles:
        h.remove()
    return sum(flops)
