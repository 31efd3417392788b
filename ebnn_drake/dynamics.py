"""Vehicle dynamics: the one source of truth for the plant, the expert's model and the tests.

State ``x = [p_x, p_y, yaw, roll, V_x, V_y, yaw_rate]`` (world position, heading, roll,
body-frame velocities, yaw rate); input ``u = [steer, throttle]`` in [-1, 1]. Positive steer
turns left. Dynamic bicycle, Pacejka lateral tyre forces on static axle loads, rear-wheel drive,
brake, rolling resistance and drag, and a first-order lag of roll toward its quasi-static value.

The functions take batches, ``x`` of shape (N, 7) and ``u`` of shape (N, 2), and use numpy
array operations only, so they run as plain numpy (``.py_func``) and compiled by numba (the
default, as the expert rolls out thousands of steps per tick).
"""

from collections import namedtuple

import numba
import numpy as np

from ebnn_drake.config import VehicleConfig

GRAVITY = 9.81
NUM_STATES, NUM_CONTROLS = 7, 2

VehicleParams = namedtuple("VehicleParams", [
    "mass", "inertia", "lf", "lr", "drive_force", "brake_force", "rolling_force", "drag",
    "steer_gain", "b", "c", "d", "e", "fz_front", "fz_rear", "roll_gain", "roll_tau",
    "low_speed"])


def vehicle_params(config=None):
    """Flattens a VehicleConfig into the numeric tuple the compiled dynamics take."""
    c = config or VehicleConfig()
    wheelbase = c.lf_m + c.lr_m
    weight = c.mass_kg * GRAVITY
    return VehicleParams(
        mass=c.mass_kg, inertia=c.yaw_inertia_kgm2, lf=c.lf_m, lr=c.lr_m,
        drive_force=c.drive_torque_nm_per_unit / c.wheel_radius_m,
        brake_force=c.brake_force_n_per_unit, rolling_force=c.rolling_resistance * weight,
        drag=c.drag_n_per_mps2, steer_gain=c.steer_rad_per_unit,
        b=c.pacejka_b, c=c.pacejka_c, d=c.pacejka_d, e=c.pacejka_e,
        fz_front=weight * c.lr_m / wheelbase, fz_rear=weight * c.lf_m / wheelbase,
        roll_gain=c.roll_per_lateral_accel, roll_tau=c.roll_time_constant_s,
        low_speed=c.low_speed_mps)


@numba.njit(cache=True)
def pacejka(alpha, b, c, d, e):
    """Magic-formula lateral force per unit normal load at slip angle alpha (rad)."""
    ba = b * alpha
    return d * np.sin(c * np.arctan(ba - e * (ba - np.arctan(ba))))


@numba.njit(cache=True)
def vehicle_derivatives(x, u, p):
    """Time derivatives (N, 7) of states x (N, 7) under controls u (N, 2)."""
    yaw, roll, vx, vy, r = x[:, 2], x[:, 3], x[:, 4], x[:, 5], x[:, 6]
    steer = np.minimum(np.maximum(u[:, 0], -1.0), 1.0)
    throttle = np.minimum(np.maximum(u[:, 1], -1.0), 1.0)
    delta = p.steer_gain * steer
    # Low-speed blend: a smooth max(|V_x|, v0/2) keeps slip angles finite as V_x -> 0
    # (within 3% of V_x above 3 v0).
    vx_blend = 0.5 * (np.abs(vx) + np.sqrt(vx * vx + p.low_speed * p.low_speed))
    moving = np.tanh(vx / 0.2)
    # A wheel that does not roll is not steered into a slip angle: without the |moving|
    # factor a car at a standstill with the wheels turned creeps sideways and yaws (the
    # fail-safe stop holds its steering), at ~ (v0/2) tan(delta). Above 0.5 m/s it is > 0.98.
    alpha_f = delta * np.abs(moving) - np.arctan2(vy + p.lf * r, vx_blend)
    alpha_r = -np.arctan2(vy - p.lr * r, vx_blend)
    f_fy = p.fz_front * pacejka(alpha_f, p.b, p.c, p.d, p.e)
    f_ry = p.fz_rear * pacejka(alpha_r, p.b, p.c, p.d, p.e)
    f_rx = (p.drive_force * np.maximum(throttle, 0.0)
            + p.brake_force * np.minimum(throttle, 0.0) * moving
            - p.rolling_force * moving - p.drag * vx * np.abs(vx))
    f_fx = 0.0 * vx  # Rear-wheel drive: no front longitudinal force.
    cos_d, sin_d = np.cos(delta), np.sin(delta)
    lateral_force = f_fx * sin_d + f_fy * cos_d + f_ry
    out = np.empty_like(x)
    out[:, 0] = vx * np.cos(yaw) - vy * np.sin(yaw)
    out[:, 1] = vx * np.sin(yaw) + vy * np.cos(yaw)
    out[:, 2] = r
    out[:, 3] = (p.roll_gain * lateral_force / p.mass - roll) / p.roll_tau
    out[:, 4] = (f_fx * cos_d - f_fy * sin_d + f_rx) / p.mass + vy * r
    out[:, 5] = lateral_force / p.mass - vx * r
    out[:, 6] = ((f_fy * cos_d + f_fx * sin_d) * p.lf - f_ry * p.lr) / p.inertia
    return out


@numba.njit(cache=True)
def vehicle_step(x, u, p, dt, substeps):
    """States (N, 7) after dt seconds of constant controls u, by `substeps` RK4 steps."""
    h = dt / substeps
    for _ in range(substeps):
        k1 = vehicle_derivatives(x, u, p)
        k2 = vehicle_derivatives(x + 0.5 * h * k1, u, p)
        k3 = vehicle_derivatives(x + 0.5 * h * k2, u, p)
        k4 = vehicle_derivatives(x + h * k3, u, p)
        x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return x
