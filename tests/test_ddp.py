"""DdpSolver: cost decrease, box limits, steering and throttle signs, warm start."""

from pathlib import Path

import numpy as np
import pytest

from ebnn_drake.config import Config, TrackConfig
from ebnn_drake.ddp import DdpSolver
from ebnn_drake.dynamics import (
    step_jacobian_row,
    step_row,
    vehicle_derivatives,
    vehicle_params,
    vehicle_step,
)

# A long straight, so the horizon (~9 m at 5 m/s) never sees a turn and left/right mirror.
LONG_STRAIGHT = Config(track=TrackConfig(straight_length_m=40.0, radius_m=6.0, width_m=3.0))


def start(solver, speed=5.0, lateral=0.0, yaw=0.0):
    x0 = solver.track.start_state(speed)
    x0[1] += lateral  # On the bottom straight, left (positive lateral error) is +y.
    x0[2] = yaw
    return x0


@pytest.fixture
def solver():
    return DdpSolver(LONG_STRAIGHT)


def test_cost_decreases_from_initial_guess(solver):
    x0 = start(solver, lateral=0.8)
    solver.solve(x0)
    assert solver.cost < 0.5 * solver.initial_cost
    zero_guess = solver.trajectory_cost(x0, np.zeros_like(solver.plan.controls))
    assert solver.initial_cost == pytest.approx(zero_guess)
    # The plan's states are the rollout of its controls, and its cost is theirs.
    assert solver.trajectory_cost(x0, solver.plan.controls) == pytest.approx(solver.cost)


@pytest.mark.parametrize("speed, lateral, yaw", [(0.0, 0.0, 0.0), (5.0, 1.3, 0.5), (9.0, -1.3, -0.6)])
def test_controls_stay_in_box(solver, speed, lateral, yaw):
    x0 = start(solver, speed, lateral, yaw)
    for _ in range(3):
        u0 = solver.solve(x0)
        assert np.all(np.abs(u0) <= 1.0)
        assert np.all(np.abs(solver.plan.controls) <= 1.0)
        assert np.all(np.isfinite(solver.plan.states))


def test_steers_back_to_centre_line_symmetrically(solver):
    steer_left = solver.solve(start(solver, lateral=0.5))[0]
    solver.reset()
    steer_right = solver.solve(start(solver, lateral=-0.5))[0]
    assert steer_left < -0.05  # Offset left -> steer right.
    assert steer_right > 0.05
    assert steer_left == pytest.approx(-steer_right, rel=0.05)


def test_throttle_sign_follows_speed_error(solver):
    assert solver.solve(start(solver, speed=2.0))[1] > 0.2
    solver.reset()
    assert solver.solve(start(solver, speed=8.0))[1] < 0.0


def test_warm_start_and_reset(solver):
    x0 = start(solver, lateral=0.3)
    solver.solve(x0)
    plan = solver.plan
    assert plan.states.shape == (solver.horizon + 1, 7)
    assert plan.controls.shape == (solver.horizon, 2)
    assert plan.gains.shape == (solver.horizon, 2, 7)
    # Re-solving from the plan's predicted next state starts near its optimum.
    solver.solve(plan.states[1])
    assert solver.initial_cost < 1.05 * solver.cost + 1e-6
    v = solver.plan_to_vector()
    copy = DdpSolver(LONG_STRAIGHT)
    copy.plan_from_vector(v)
    for a, b in zip(copy.plan, solver.plan):
        np.testing.assert_array_equal(a, b)
    solver.reset()
    assert solver.plan is None
    assert not solver.plan_to_vector().any()


def test_expert_numbers_unchanged_by_speed_work():
    """The dynamics bit for bit, and the DDP solves, against a record made before the scalar
    (row-by-row) kernels replaced the batched array form: speed work must not move the
    expert's path. The record's solves used forward-difference Jacobians; the exact ones
    move the controls by the differences' error only (< 1e-6). A deliberate change of the
    model or the solver regenerates the record."""
    golden = np.load(Path(__file__).parent / "data" / "dynamics_golden.npz")
    rng = np.random.default_rng(0)
    x = rng.normal(size=(500, 7))
    x[:, 4] = rng.uniform(-1, 7, 500)
    u = rng.uniform(-1.3, 1.3, (500, 2))
    p = vehicle_params()
    np.testing.assert_array_equal(vehicle_derivatives(x, u, p)[:50], golden["derivatives"])
    np.testing.assert_array_equal(vehicle_step(x, u, p, 0.05, 2)[:50], golden["steps"])
    solver = DdpSolver()
    controls = []
    for k in range(40):
        state = solver.track.start_state(4.0, 0.3 * k)
        state[0] += 0.05 * np.sin(k)
        controls.append(solver.solve(state))
    np.testing.assert_allclose(np.array(controls), golden["ddp_controls"], rtol=0, atol=1e-6)


def test_step_jacobians_are_the_derivatives_of_the_step():
    """The exact Jacobians of a vehicle step (the DDP's A and B) against central differences
    of step_row, and the step they return is step_row's, bit for bit."""
    rng = np.random.default_rng(1)
    p = vehicle_params()
    work, nominal, out, jac = np.empty((5, 7)), np.empty(7), np.empty(7), np.empty((7, 9))
    for _ in range(50):
        x = np.r_[rng.uniform(-5, 5, 3), rng.uniform(-0.05, 0.05), rng.uniform(0.5, 9),
                  rng.uniform(-1, 1), rng.uniform(-2, 2)]
        u = rng.uniform(-1, 1, 2)
        step_jacobian_row(x, u, p, 0.025, 2, out, jac)
        step_row(x, u, p, 0.025, 2, nominal, work)
        np.testing.assert_array_equal(out, nominal)
        numeric = np.empty((7, 9))
        for j in range(9):
            z = np.zeros(9)
            z[j] = 1e-6
            plus, minus = np.empty(7), np.empty(7)
            step_row(x + z[:7], u + z[7:], p, 0.025, 2, plus, work)
            step_row(x - z[:7], u - z[7:], p, 0.025, 2, minus, work)
            numeric[:, j] = (plus - minus) / 2e-6
        np.testing.assert_allclose(jac, numeric, rtol=0, atol=1e-7 * (1 + np.abs(numeric).max()))
