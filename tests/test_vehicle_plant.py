import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from ebnn_drake.dynamics import vehicle_derivatives, vehicle_params, vehicle_step
from ebnn_drake.systems.vehicle_plant import NonFiniteControlError, VehiclePlant


def derivatives(x, u):
    plant = VehiclePlant()
    context = plant.CreateDefaultContext()
    plant.set_initial_state(context, x)
    plant.get_input_port().FixValue(context, u)
    return plant.EvalTimeDerivatives(context).CopyToVector()


def simulate(x0, u, seconds):
    builder = DiagramBuilder()
    plant = builder.AddSystem(VehiclePlant(initial_state=x0))
    source = builder.AddSystem(ConstantVectorSource(u))
    builder.Connect(source.get_output_port(), plant.get_input_port())
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(seconds)
    return plant.get_output_port().Eval(plant.GetMyContextFromRoot(simulator.get_context()))


def test_plant_matches_shared_dynamics():
    x, u = np.array([1.0, 2.0, 0.3, 0.01, 4.0, 0.2, 0.5]), np.array([0.3, 0.4])
    expected = vehicle_derivatives.py_func(x[None], u[None], vehicle_params())[0]
    np.testing.assert_allclose(derivatives(x, u), expected, rtol=1e-12)


def test_coasting_slows_down_and_stops():
    x = simulate([0, 0, 0, 0, 5.0, 0, 0], [0.0, 0.0], 30.0)
    assert abs(x[4]) < 0.05  # Rolling resistance and drag bring the car to rest.
    assert 5.0 < x[0] < 60.0 and abs(x[1]) < 1e-6  # Straight ahead, no lateral drift.


def test_full_throttle_settles_at_a_top_speed():
    v10, v20 = simulate([0] * 7, [0.0, 1.0], 10.0)[4], simulate([0] * 7, [0.0, 1.0], 20.0)[4]
    assert 8.0 < v20 < 20.0 and abs(v20 - v10) < 0.05 * v20


def test_low_speed_cornering_radius_is_kinematic():
    # At 2 m/s the lateral acceleration is small, so the path radius ~ wheelbase / tan(delta).
    x = simulate([0, 0, 0, 0, 2.0, 0, 0], [0.5, 0.1], 20.0)
    wheelbase, delta = 0.34 + 0.23, 0.25 * 0.5
    assert x[4] / x[6] == pytest.approx(wheelbase / np.tan(delta), rel=0.05)


def test_a_stopped_car_with_its_wheels_turned_stays_where_it_is():
    """The fail-safe stop brakes holding the steering: once stopped, the car must not creep
    or turn (a wheel that does not roll has no steered slip angle)."""
    x = simulate(np.zeros(7), np.array([0.6, -0.5]), 8.0)
    np.testing.assert_allclose(x, np.zeros(7), atol=1e-9)
    pose = lambda seconds: simulate(np.array([0, 0, 0, 0, 5.0, 0, 0]), np.array([0.4, -0.5]),
                                    seconds)[:3]
    np.testing.assert_allclose(pose(4.0), pose(8.0), atol=1e-5)  # Braked to a stop: it stays.


def test_steering_is_mirror_symmetric():
    x0 = np.array([0, 0, 0, 0, 5.0, 0, 0])
    left, right = derivatives(x0, [0.4, 0.2]), derivatives(x0, [-0.4, 0.2])
    mirror = np.array([1, -1, -1, -1, 1, -1, -1])
    np.testing.assert_allclose(right, mirror * left, atol=1e-12)
    assert left[6] > 0  # Positive steer turns left.


def test_roll_lags_toward_quasi_static_value():
    x = simulate([0, 0, 0, 0, 4.0, 0, 0], [0.6, 0.25], 5.0)
    lateral_accel = x[4] * x[6]
    assert x[3] == pytest.approx(0.0046 * lateral_accel, rel=0.15)


def test_vehicle_step_matches_simulator_over_a_tick():
    x0, u = np.array([0, 0, 0, 0, 4.0, 0.1, 0.2]), np.array([0.3, 0.3])
    stepped = vehicle_step(x0[None], u[None], vehicle_params(), 0.05, 4)[0]
    np.testing.assert_allclose(stepped, simulate(x0, u, 0.05), atol=1e-5)


def test_non_finite_control_raises():
    with pytest.raises(NonFiniteControlError, match="non-finite control"):
        derivatives(np.zeros(7), [np.nan, 0.0])
