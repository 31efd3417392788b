"""Vehicle dynamics: the one source of truth for the plant, the expert's model and the tests.

State ``x = [p_x, p_y, yaw, roll, V_x, V_y, yaw_rate]`` (world position, heading, roll,
body-frame velocities, yaw rate); input ``u = [steer, throttle]`` in [-1, 1]. Positive steer
turns left. Dynamic bicycle, Pacejka lateral tyre forces on static axle loads, rear-wheel drive,
brake, rolling resistance and drag, and a first-order lag of roll toward its quasi-static value.

The functions take batches, ``x`` of shape (N, 7) and ``u`` of shape (N, 2), and work row by
row in scalar arithmetic: compiled by numba (the default, as the expert rolls out thousands of
steps per tick), and as plain Python (``.py_func``) for tests.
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
def _clip(v):
    """v clipped to [-1, 1] (NaN stays NaN)."""
    return np.minimum(np.maximum(v, -1.0), 1.0)


@numba.njit(cache=True)
def _forces(x, u, p):
    """The steer angle, the quantities the tyre forces come from, and the forces, of ONE
    state x (7,) under controls u (2,): (delta, throttle, root, vx_blend, moving, alpha_f,
    alpha_r, f_fy, f_ry, f_rx)."""
    vx, vy, r = x[4], x[5], x[6]
    steer, throttle = _clip(u[0]), _clip(u[1])
    delta = p.steer_gain * steer
    # Low-speed blend: a smooth max(|V_x|, v0/2) keeps slip angles finite as V_x -> 0
    # (within 3% of V_x above 3 v0).
    root = np.sqrt(vx * vx + p.low_speed * p.low_speed)
    vx_blend = 0.5 * (np.abs(vx) + root)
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
    return delta, throttle, root, vx_blend, moving, alpha_f, alpha_r, f_fy, f_ry, f_rx


@numba.njit(cache=True)
def _rates(x, p, delta, f_fy, f_ry, f_rx, out):
    """Writes into out (7,) the time derivative of ONE state x (7,) with these forces."""
    yaw, roll, vx, vy, r = x[2], x[3], x[4], x[5], x[6]
    f_fx = 0.0 * vx  # Rear-wheel drive: no front longitudinal force.
    cos_d, sin_d = np.cos(delta), np.sin(delta)
    lateral_force = f_fx * sin_d + f_fy * cos_d + f_ry
    out[0] = vx * np.cos(yaw) - vy * np.sin(yaw)
    out[1] = vx * np.sin(yaw) + vy * np.cos(yaw)
    out[2] = r
    out[3] = (p.roll_gain * lateral_force / p.mass - roll) / p.roll_tau
    out[4] = (f_fx * cos_d - f_fy * sin_d + f_rx) / p.mass + vy * r
    out[5] = lateral_force / p.mass - vx * r
    out[6] = ((f_fy * cos_d + f_fx * sin_d) * p.lf - f_ry * p.lr) / p.inertia


@numba.njit(cache=True)
def _derivative(x, u, p, out):
    """Writes the time derivative of ONE state x (7,) under controls u (2,) into out (7,).

    Scalar arithmetic, row by row: the batched array form allocated a temporary per operation
    and step, which cost more than the arithmetic at the expert's batch sizes (6 to 360 rows).
    """
    delta, _, _, _, _, _, _, f_fy, f_ry, f_rx = _forces(x, u, p)
    _rates(x, p, delta, f_fy, f_ry, f_rx, out)


@numba.njit(cache=True)
def vehicle_derivatives(x, u, p):
    """Time derivatives (N, 7) of states x (N, 7) under controls u (N, 2)."""
    out = np.empty_like(x)
    for i in range(x.shape[0]):
        _derivative(x[i], u[i], p, out[i])
    return out


@numba.njit(cache=True)
def step_row(x, u, p, h, substeps, out, work):
    """Writes into out (7,) the state ONE state x (7,) reaches after ``substeps`` RK4 steps of h
    seconds under controls u (2,); ``work`` is (5, 7) scratch. out may be x itself."""
    k1, k2, k3, k4, y = work[0], work[1], work[2], work[3], work[4]
    n = x.shape[0]
    for j in range(n):
        out[j] = x[j]
    for _ in range(substeps):
        _derivative(out, u, p, k1)
        for j in range(n):
            y[j] = out[j] + 0.5 * h * k1[j]
        _derivative(y, u, p, k2)
        for j in range(n):
            y[j] = out[j] + 0.5 * h * k2[j]
        _derivative(y, u, p, k3)
        for j in range(n):
            y[j] = out[j] + h * k3[j]
        _derivative(y, u, p, k4)
        for j in range(n):
            out[j] = out[j] + (h / 6.0) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@numba.njit(cache=True)
def vehicle_step(x, u, p, dt, substeps):
    """States (N, 7) after dt seconds of constant controls u, by `substeps` RK4 steps."""
    out = np.empty_like(x)
    work = np.empty((5, x.shape[1]))
    for i in range(x.shape[0]):
        step_row(x[i], u[i], p, dt / substeps, substeps, out[i], work)
    return out


@numba.njit(cache=True)
def _pacejka_slope(alpha, b, c, d, e):
    """d pacejka / d alpha."""
    ba = b * alpha
    phi = ba - e * (ba - np.arctan(ba))
    dphi = b * (1.0 - e * (1.0 - 1.0 / (1.0 + ba * ba)))
    return d * np.cos(c * np.arctan(phi)) * c / (1.0 + phi * phi) * dphi


@numba.njit(cache=True)
def _derivative_jacobian(x, u, p, out, jac):
    """_derivative's time derivative into out (7,), bit for bit, and its Jacobian with
    respect to [x, u] into jac (7, 9). Where the model has a kink (the [-1, 1] clamp, the
    throttle's sign) the slope is the one on the side forward differences into the box see."""
    (delta, throttle, root, vx_blend, moving, alpha_f, alpha_r, f_fy, f_ry,
     f_rx) = _forces(x, u, p)
    _rates(x, p, delta, f_fy, f_ry, f_rx, out)
    yaw, vx, vy, r = x[2], x[4], x[5], x[6]
    cos_d, sin_d = np.cos(delta), np.sin(delta)
    # Partial derivatives of the intermediate quantities with respect to (vx, vy, r, steer
    # command, throttle command): index 0..4 of the arrays below.
    d_blend_vx = 0.5 * (np.sign(vx) + vx / root)
    d_moving_vx = (1.0 - moving * moving) / 0.2
    d_delta_u0 = p.steer_gain if abs(u[0]) <= 1.0 else 0.0
    d_throttle = 1.0 if abs(u[1]) <= 1.0 else 0.0
    a_f, a_r = vy + p.lf * r, vy - p.lr * r
    n_f, n_r = a_f * a_f + vx_blend * vx_blend, a_r * a_r + vx_blend * vx_blend
    d_af = np.zeros(5)
    d_af[0] = delta * np.sign(moving) * d_moving_vx + a_f / n_f * d_blend_vx
    d_af[1] = -vx_blend / n_f
    d_af[2] = -vx_blend * p.lf / n_f
    d_af[3] = d_delta_u0 * np.abs(moving)
    d_ar = np.zeros(5)
    d_ar[0] = a_r / n_r * d_blend_vx
    d_ar[1] = -vx_blend / n_r
    d_ar[2] = vx_blend * p.lr / n_r
    slope_f = p.fz_front * _pacejka_slope(alpha_f, p.b, p.c, p.d, p.e)
    slope_r = p.fz_rear * _pacejka_slope(alpha_r, p.b, p.c, p.d, p.e)
    d_frx = np.zeros(5)
    d_frx[0] = ((p.brake_force * np.minimum(throttle, 0.0) - p.rolling_force) * d_moving_vx
                - 2.0 * p.drag * np.abs(vx))
    d_frx[4] = d_throttle * (p.drive_force if throttle >= 0.0 else p.brake_force * moving)
    for j in range(NUM_STATES + NUM_CONTROLS):
        for i in range(NUM_STATES):
            jac[i, j] = 0.0
    c_yaw, s_yaw = np.cos(yaw), np.sin(yaw)
    jac[0, 2], jac[1, 2] = -out[1], out[0]
    jac[0, 4], jac[0, 5] = c_yaw, -s_yaw
    jac[1, 4], jac[1, 5] = s_yaw, c_yaw
    jac[2, 6] = 1.0
    jac[3, 3] = -1.0 / p.roll_tau
    columns = (4, 5, 6, 7, 8)  # vx, vy, r, steer, throttle in [x, u].
    for k in range(5):
        d_delta = d_delta_u0 if k == 3 else 0.0
        d_ffy, d_fry = slope_f * d_af[k], slope_r * d_ar[k]
        d_lateral = d_ffy * cos_d - f_fy * sin_d * d_delta + d_fry
        col = columns[k]
        jac[3, col] = p.roll_gain * d_lateral / (p.mass * p.roll_tau)
        jac[4, col] = (-d_ffy * sin_d - f_fy * cos_d * d_delta + d_frx[k]) / p.mass
        jac[5, col] = d_lateral / p.mass
        jac[6, col] = (p.lf * (d_ffy * cos_d - f_fy * sin_d * d_delta) - p.lr * d_fry) / p.inertia
    jac[4, 5] += r
    jac[4, 6] += vy
    jac[5, 4] -= r
    jac[5, 6] -= vx


@numba.njit(cache=True)
def step_jacobian_row(x, u, p, h, substeps, out, jac):
    """step_row's state into out (7,) and its Jacobian with respect to [x, u] into jac (7, 9):
    the RK4 steps differentiated exactly (forward mode, the tangents beside the states)."""
    nx, nz = NUM_STATES, NUM_STATES + NUM_CONTROLS
    k = np.empty((4, nx))
    dk = np.empty((4, nx, nz))
    y = np.empty(nx)
    dy = np.empty((nx, nz))
    f_jac = np.empty((nx, nz))
    for i in range(nx):
        out[i] = x[i]
        for j in range(nz):
            jac[i, j] = 1.0 if i == j else 0.0
    for _ in range(substeps):
        for stage in range(4):
            if stage == 0:
                for i in range(nx):
                    y[i] = out[i]
                    for j in range(nz):
                        dy[i, j] = jac[i, j]
            else:
                w = h if stage == 3 else 0.5 * h
                for i in range(nx):
                    y[i] = out[i] + w * k[stage - 1, i]
                    for j in range(nz):
                        dy[i, j] = jac[i, j] + w * dk[stage - 1, i, j]
            _derivative_jacobian(y, u, p, k[stage], f_jac)
            # d k / d[x, u] = df/dx dy/d[x, u] + df/du (u enters directly).
            for i in range(nx):
                for j in range(nz):
                    s = f_jac[i, j] if j >= nx else 0.0
                    for m in range(nx):
                        s += f_jac[i, m] * dy[m, j]
                    dk[stage, i, j] = s
        for i in range(nx):
            out[i] = out[i] + (h / 6.0) * (k[0, i] + 2.0 * k[1, i] + 2.0 * k[2, i] + k[3, i])
            for j in range(nz):
                jac[i, j] = jac[i, j] + (h / 6.0) * (
                    dk[0, i, j] + 2.0 * dk[1, i, j] + 2.0 * dk[2, i, j] + dk[3, i, j])
