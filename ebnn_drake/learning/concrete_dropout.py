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
    """

    def __init__(self, layer, init_p=0.1, temperature=None):
        super().__init__()
        if not isinstance(layer, (nn.Linear, nn.Conv2d)):
            raise TypeError(f"ConcreteDropout wraps nn.Linear or nn.Conv2d, got {type(layer)}")
        self.layer = layer
        self.spatial = isinstance(layer, nn.Conv2d)
        self.input_features = layer.in_channels if self.spatial else layer.in_features
        self.temperature = temperature or (
            SPATIAL_TEMPERATURE if self.spatial else ELEMENTWISE_TEMPERATURE)
        self.p_logit = nn.Parameter(torch.tensor(math.log(init_p) - math.log(1.0 - init_p)))

    @property
    def p(self):
        """The current dropout probability (a 0-d tensor)."""
        return torch.sigmoid(self.p_logit)

    def forward(self, x):
        p = self.p
        shape = (x.shape[0], x.shape[1], 1, 1) if self.spatial else x.shape
        u = torch.rand(shape, dtype=x.dtype, device=x.device)
        drop = torch.sigmoid((torch.log(p + EPS) - torch.log(1.0 - p + EPS)
                              + torch.log(u + EPS) - torch.log(1.0 - u + EPS)) / self.temperature)
        return self.layer(x * ((1.0 - drop) / (1.0 - p)))

    def regularizer(self, weight_reg, dropout_reg):
        """``weight_reg * sum(theta^2) / (1 - p) + dropout_reg * K * (p log p + (1-p) log(1-p))``
        over this layer's weights and bias (K = input features or channels)."""
        p = self.p
        squares = sum(param.pow(2).sum() for param in self.layer.parameters())
        neg_entropy = p * torch.log(p + EPS) + (1.0 - p) * torch.log(1.0 - p + EPS)
        return weight_reg * squares / (1.0 - p) + dropout_reg * self.input_features * neg_entropy


def concrete_layers(model):
    """The ConcreteDropout modules of ``model``, in definition order."""
    return [m for m in model.modules() if isinstance(m, ConcreteDropout)]


def dropout_probabilities(model):
    """The learned p of every ConcreteDropout layer of ``model`` (a list of floats)."""
    return [float(m.p) for m in concrete_layers(model)]
