"""Concrete Dropout (Gal, Hron & Kendall 2017) around a weight layer.

The dropout probability of each layer is learned through a continuous relaxation of the
Bernoulli mask. The mask is applied to the layer's *input* and stays on at inference, so a
forward pass is one Monte Carlo sample of the network (MC dropout).
"""

import math

import torch
from torch import nn

EPS = 1e-7
ELEMENTWISE_TEMPERATURE = 0.1
SPATIAL_TEMPERATURE = 2.0 / 3.0


class ConcreteDropout(nn.Module):
    """Applies a relaxed-Bernoulli dropout mask to the input of ``layer``, then ``layer``.

    ``nn.Linear``: one mask value per input feature per sample (temperature 0.1).
    ``nn.Conv2d``: spatial dropout, one mask value per input channel per sample (temperature
    2/3). Every sample in the batch draws its own mask, so the copies of an input repeated
    n_MC times in one batch are independent MC samples.

    ``min_p`` > 0 constrains p = min_p + (1 - min_p) * sigmoid(p_logit) (0: plain Concrete
    Dropout). With tens of thousands of near-deterministic expert labels the learned p of
    the hidden layers keeps falling towards 0 (the dropout regulariser scales with 1/N), and
    with it the epistemic variance on inputs unlike the training data.

    ``fixed_p`` (a number in [0, 1)) makes it plain MC dropout instead: p is that constant (a
    buffer, not a parameter; ``init_p`` and ``min_p`` are unused), the mask is a hard
    Bernoulli one and the regulariser has no entropy term. ``fixed_p=0`` is the identity: no
    mask is drawn.
    """

    def __init__(self, layer, init_p=0.1, temperature=None, min_p=0.0, fixed_p=None):
        super().__init__()
        if not isinstance(layer, (nn.Linear, nn.Conv2d)):
            raise TypeError(f"ConcreteDropout wraps nn.Linear or nn.Conv2d, got {type(layer)}")
        self.layer = layer
        self.spatial = isinstance(layer, nn.Conv2d)
        self.input_features = layer.in_channels if self.spatial else layer.in_features
        self.temperature = temperature or (
            SPATIAL_TEMPERATURE if self.spatial else ELEMENTWISE_TEMPERATURE)
        self.learned = fixed_p is None
        if self.learned:
            if not 0.0 <= min_p < init_p < 1.0:
                raise ValueError(f"need 0 <= min_p < init_p < 1, got {min_p}, {init_p}")
            self.min_p = float(min_p)
            q = (init_p - min_p) / (1.0 - min_p)
            self.p_logit = nn.Parameter(torch.tensor(math.log(q) - math.log(1.0 - q)))
        else:
            if not 0.0 <= fixed_p < 1.0:
                raise ValueError(f"need 0 <= fixed_p < 1, got {fixed_p}")
            self.register_buffer("fixed_p", torch.tensor(float(fixed_p)))
            self.identity = fixed_p == 0
        # True: forward's ``u`` is already multiplier(u) (the ONNX export computes the masks
        # of every layer outside the graph, in one vectorised pass).
        self.takes_multiplier = False

    @property
    def p(self):
        """The current dropout probability (a 0-d tensor)."""
        if not self.learned:
            return self.fixed_p
        return self.min_p + (1.0 - self.min_p) * torch.sigmoid(self.p_logit)

    @property
    def draws(self):
        """Whether this layer draws a mask (a fixed p of 0 does not)."""
        return self.learned or not self.identity

    def noise_shape(self, batch):
        """The shape of the uniform noise ``u`` for a batch of ``batch`` inputs."""
        return (batch, self.input_features, *((1, 1) if self.spatial else ()))

    def forward(self, x, u=None):
        if not self.draws:
            return self.layer(x)
        if u is None:
            u = torch.rand(self.noise_shape(x.shape[0]), dtype=x.dtype, device=x.device)
        return self.layer(x * self.mask(u))

    def mask(self, u):
        """What multiplies the input: ``multiplier(u)``, or ``u`` with takes_multiplier."""
        return u if self.takes_multiplier else self.multiplier(u)

    def multiplier(self, u):
        """The mask, scaled by 1 / (1 - p), that multiplies the input, for uniform noise
        ``u`` of ``noise_shape``."""
        p = self.p
        if self.learned:
            drop = torch.sigmoid((torch.log(p + EPS) - torch.log(1.0 - p + EPS) + torch.log(u + EPS)
                                  - torch.log(1.0 - u + EPS)) / self.temperature)
        else:
            drop = (u < p).to(u.dtype)
        return (1.0 - drop) / (1.0 - p)

    def regularizer(self, weight_reg, dropout_reg):
        """``weight_reg * sum(theta^2) / (1 - p) + dropout_reg * K * (p log p + (1-p) log(1-p))``
        over this layer's weights and bias (K = input features or channels); the second term
        only for a learned p."""
        p = self.p
        squares = sum(param.pow(2).sum() for param in self.layer.parameters())
        weight = weight_reg * squares / (1.0 - p)
        if not self.learned:
            return weight
        neg_entropy = p * torch.log(p + EPS) + (1.0 - p) * torch.log(1.0 - p + EPS)
        return weight + dropout_reg * self.input_features * neg_entropy


def concrete_layers(model):
    """The ConcreteDropout modules of ``model``, in definition order."""
    return [m for m in model.modules() if isinstance(m, ConcreteDropout)]


def drawing_layers(model):
    """The ConcreteDropout modules of ``model`` that draw a mask, in definition order: the
    order in which a net's ``forward(x, noise)`` takes their noise."""
    return [m for m in concrete_layers(model) if m.draws]


def noise_shapes(model, batch):
    """The shapes of the noise tensors that ``model.forward(x, noise)`` takes for ``batch``
    inputs, one per drawing layer."""
    return [m.noise_shape(batch) for m in drawing_layers(model)]


def run_layers(layers, x, noise=None):
    """``layers`` applied in turn, each drawing ConcreteDropout with the next tensor of the
    iterator ``noise`` (None: each draws its own noise)."""
    for layer in layers:
        given = noise is not None and isinstance(layer, ConcreteDropout) and layer.draws
        x = layer(x, next(noise)) if given else layer(x)
    return x


def dropout_probabilities(model):
    """The (learned or fixed) p of every ConcreteDropout layer of ``model`` (a list of floats)."""
    return [m.p.item() for m in concrete_layers(model)]
