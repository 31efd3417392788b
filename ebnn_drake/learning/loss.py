"""Heteroscedastic imitation loss plus the Concrete Dropout regulariser.

Per sample, with per-output log-variance s_j (the paper's eq. 6 applied per output):

    nll = 0.5 * sum_j [exp(-s_j) (u*_j - u_j)^2 + s_j]

averaged over the batch. This is the Gaussian negative log-likelihood (less 0.5 log 2 pi per
output), i.e. half of the "2 x NLL" form that Gal's Concrete Dropout code minimises with
w_r = l^2 / N and d_r = 2 / N. Halving the whole objective keeps the same optimum, so with
our form the regulariser is scaled by 0.5 too:

    w_r = l^2 / (2 N),   d_r = 1 / N,

with N the number of training samples (not batches) and the precision tau = 1 because the
noise variance is learned per sample. The regulariser is then an estimate of KL / N per sample,
matching the per-sample mean NLL.
"""

from dataclasses import dataclass

import torch

from ebnn_drake.learning.concrete_dropout import concrete_layers
from ebnn_drake.learning.models import members_of

DEFAULT_LENGTH_SCALE = 1e-4  # Prior length scale l (the value in Gal's examples).


@dataclass
class LossTerms:
    total: torch.Tensor
    nll: torch.Tensor
    regularizer: torch.Tensor


def heteroscedastic_nll(mean, log_var, target):
    """0.5 * sum_j [exp(-s_j)(u*_j - u_j)^2 + s_j], averaged over the batch."""
    per_sample = 0.5 * (torch.exp(-log_var) * (target - mean) ** 2 + log_var).sum(-1)
    return per_sample.mean()


def regularization_scales(dataset_size, length_scale=DEFAULT_LENGTH_SCALE):
    """(w_r, d_r) for the 0.5-NLL loss form (see the module docstring)."""
    return length_scale ** 2 / (2.0 * dataset_size), 1.0 / dataset_size


def dropout_regularizer(model, dataset_size, length_scale=DEFAULT_LENGTH_SCALE):
    """Sum of the Concrete Dropout regularisers of every layer of ``model``."""
    weight_reg, dropout_reg = regularization_scales(dataset_size, length_scale)
    return sum(m.regularizer(weight_reg, dropout_reg) for m in concrete_layers(model))


def imitation_loss(model, mean, log_var, target, dataset_size,
                   length_scale=DEFAULT_LENGTH_SCALE):
    """The training objective: heteroscedastic NLL + dropout regulariser (LossTerms)."""
    nll = heteroscedastic_nll(mean, log_var, target)
    reg = dropout_regularizer(model, dataset_size, length_scale)
    return LossTerms(nll + reg, nll, reg)


def training_loss(model, x, target, dataset_size, length_scale=DEFAULT_LENGTH_SCALE):
    """imitation_loss of ``model`` on a batch ``x``; for a DeepEnsemble, every member sees the
    whole batch and each term is the mean over the members of their own."""
    terms = [imitation_loss(net, *net(x), target, dataset_size, length_scale)
             for net in members_of(model)]
    return LossTerms(*(torch.stack(values).mean() for values in
                       zip(*((t.total, t.nll, t.regularizer) for t in terms))))
