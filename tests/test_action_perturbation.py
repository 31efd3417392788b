"""ActionPerturbation: slowly varying, seeded noise on the executed action, clipped."""

import numpy as np
import pytest

from ebnn_drake.config import TICK_S
from ebnn_drake.systems.action_perturbation import ActionPerturbation


def perturbed(control, ticks, **kwargs):
    """The output over `ticks` 20 Hz ticks for a constant `control`, (ticks, 2)."""
    system = ActionPerturbation(**kwargs)
    context = system.CreateDefaultContext()
    system.GetInputPort("control").FixValue(context, np.asarray(control, dtype=float))
    out = []
    for k in range(ticks):
        context.SetTime(k * TICK_S)
        context.get_mutable_discrete_state().SetFrom(
            system.EvalUniquePeriodicDiscreteUpdate(context))
        out.append(system.GetOutputPort("perturbed").Eval(context).copy())
    return np.array(out)


def test_zero_std_passes_the_control_through():
    np.testing.assert_array_equal(perturbed([0.3, -0.7], 20), np.tile([0.3, -0.7], (20, 1)))


def test_noise_is_an_ou_process_of_the_configured_std_on_steer_only():
    noise = perturbed([0.0, 0.2], 4000, std=(0.15, 0.0), correlation_s=0.5, seed=1)[200:]
    steer = noise[:, 0]
    assert np.std(steer) == pytest.approx(0.15, rel=0.2)
    lag1 = np.corrcoef(steer[1:], steer[:-1])[0, 1]
    assert lag1 == pytest.approx(np.exp(-TICK_S / 0.5), abs=0.03)  # Slowly varying.
    np.testing.assert_array_equal(noise[:, 1], 0.2)  # No throttle noise asked for.


def test_output_is_clipped_to_the_control_box():
    out = perturbed([0.95, -0.95], 400, std=(0.5, 0.5), seed=2)
    assert np.all(np.abs(out) <= 1.0)
    assert np.any(out[:, 0] == 1.0) and np.any(out[:, 1] == -1.0)


def test_seeded():
    a, b = (perturbed([0.0, 0.0], 50, std=(0.2, 0.1), seed=s) for s in (3, 3))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, perturbed([0.0, 0.0], 50, std=(0.2, 0.1), seed=4))
