"""Receding-horizon box-constrained DDP (iLQR, Gauss-Newton cost Hessians): the expert's solver.

The model is the plant's own dynamics (``vehicle_step``, RK4 sub-steps) discretised at one tick
(``TICK_S``). Stage cost of state x_t and control u_t, t = 0..T-1, plus a terminal cost
``terminal_scale`` times the state part at x_T:

    lateral * e^2 + speed * (V_x - V_target)^2 + yaw_rate * r^2 + edge * max(|e| - e_0, 0)^2
    + control * (steer^2 + throttle^2)

where e is the lateral error to the centre line (``stadium_offset``) and e_0 = half width − edge
margin. Each iteration: exact Jacobians of every step of the horizon (the RK4 sub-steps
differentiated in forward mode), a backward pass with an exact 2-D box QP per step
(Levenberg-Marquardt regularisation on Q_uu), and a line search whose candidates are all rolled
out in one batched call. Each solve warm-starts from the previous plan shifted by one tick,
rolled out under its feedback gains from the new state.
"""

from collections import namedtuple

import numba
import numpy as np

from ebnn_drake.config import TICK_S, Config
from ebnn_drake.dynamics import (
    NUM_CONTROLS,
    NUM_STATES,
    step_jacobian_row,
    step_row,
    vehicle_params,
)
from ebnn_drake.track import OvalTrack, stadium_offset

_stadium_offset = numba.njit(cache=True)(stadium_offset)

CostParams = namedtuple("CostParams", [
    "lateral", "speed", "target_speed", "control", "yaw_rate", "edge", "edge_start", "terminal",
    "half_length", "radius"])

# A solution: states (T+1, 7), controls (T, 2) and feedback gains (T, 2, 7).
Plan = namedtuple("Plan", ["states", "controls", "gains"])

_MU_MIN, _MU_FACTOR, _MU_MAX = 1e-4, 10.0, 1e6


@numba.njit(cache=True)
def _lateral_error(px, py, c):
    """Lateral error e (positive left/inside) and its gradient (de/dp_x, de/dp_y)."""
    dx, dy = _stadium_offset(px, py, c.half_length)
    d = max(np.sqrt(dx * dx + dy * dy), 1e-9)
    return c.radius - d, -dx / d, -dy / d


@numba.njit(cache=True)
def _state_cost(x, c):
    e = _lateral_error(x[0], x[1], c)[0]
    over = max(abs(e) - c.edge_start, 0.0)
    dv = x[4] - c.target_speed
    return c.lateral * e * e + c.speed * dv * dv + c.yaw_rate * x[6] * x[6] + c.edge * over * over


@numba.njit(cache=True)
def _cost_derivatives(X, c):
    """Gradients (T+1, 7) and Gauss-Newton Hessians (T+1, 7, 7) of the state costs."""
    n_t = X.shape[0]
    lx = np.zeros((n_t, NUM_STATES))
    lxx = np.zeros((n_t, NUM_STATES, NUM_STATES))
    for t in range(n_t):
        scale = c.terminal if t == n_t - 1 else 1.0
        e, gx, gy = _lateral_error(X[t, 0], X[t, 1], c)
        over = max(abs(e) - c.edge_start, 0.0)
        slope = 2.0 * scale * (c.lateral * e + c.edge * over * np.sign(e))
        curvature = 2.0 * scale * (c.lateral + (c.edge if over > 0.0 else 0.0))
        lx[t, 0], lx[t, 1] = slope * gx, slope * gy
        lxx[t, 0, 0], lxx[t, 1, 1] = curvature * gx * gx, curvature * gy * gy
        lxx[t, 0, 1] = lxx[t, 1, 0] = curvature * gx * gy
        lx[t, 4] = 2.0 * scale * c.speed * (X[t, 4] - c.target_speed)
        lxx[t, 4, 4] = 2.0 * scale * c.speed
        lx[t, 6] = 2.0 * scale * c.yaw_rate * X[t, 6]
        lxx[t, 6, 6] = 2.0 * scale * c.yaw_rate
    return lx, lxx


@numba.njit(cache=True)
def _jacobians(X, U, p, dt, substeps):
    """A (T, 7, 7), B (T, 7, 2): the exact derivatives of each step of the horizon
    (dynamics.step_jacobian_row), where the model is smooth; at the [-1, 1] clamp the slope
    inside the box."""
    n_t, nx = U.shape[0], NUM_STATES
    A = np.empty((n_t, nx, nx))
    B = np.empty((n_t, nx, NUM_CONTROLS))
    out = np.empty(nx)
    jac = np.empty((nx, nx + NUM_CONTROLS))
    for t in range(n_t):
        step_jacobian_row(X[t], U[t], p, dt / substeps, substeps, out, jac)
        A[t] = jac[:, :nx]
        B[t] = jac[:, nx:]
    return A, B


# Small dense products written out: numba's np.dot needs scipy's BLAS, and loops are faster
# at these sizes anyway.
@numba.njit(cache=True)
def _tmm(a, b):
    """a' b for 2-D a (r, p) and b (r, q)."""
    out = np.zeros((a.shape[1], b.shape[1]))
    for r in range(a.shape[0]):
        for i in range(a.shape[1]):
            for j in range(b.shape[1]):
                out[i, j] += a[r, i] * b[r, j]
    return out


@numba.njit(cache=True)
def _tmv(a, v):
    """a' v for 2-D a (r, p) and v (r,)."""
    out = np.zeros(a.shape[1])
    for r in range(a.shape[0]):
        for i in range(a.shape[1]):
            out[i] += a[r, i] * v[r]
    return out


@numba.njit(cache=True)
def _box_qp(H, g, lo, hi):
    """argmin 0.5 k'Hk + g'k on the box [lo, hi] for a 2x2 positive definite H (exact).

    Returns k and which components are free (strictly inside their bounds).
    """
    det = H[0, 0] * H[1, 1] - H[0, 1] * H[1, 0]
    k = np.array([(-H[1, 1] * g[0] + H[0, 1] * g[1]) / det,
                  (H[1, 0] * g[0] - H[0, 0] * g[1]) / det])
    free = np.array([True, True])
    if lo[0] <= k[0] <= hi[0] and lo[1] <= k[1] <= hi[1]:
        return k, free
    # Otherwise the minimum lies on an edge: fix one component at a bound, minimise the other.
    best = np.inf
    cand = np.empty(2)
    for i in range(2):
        j = 1 - i
        for bound in (lo[i], hi[i]):
            cand[i] = bound
            cand[j] = min(max(-(g[j] + H[j, i] * bound) / H[j, j], lo[j]), hi[j])
            value = (0.5 * (H[0, 0] * cand[0] ** 2 + 2.0 * H[0, 1] * cand[0] * cand[1]
                            + H[1, 1] * cand[1] ** 2) + g[0] * cand[0] + g[1] * cand[1])
            if value < best:
                best = value
                k[:] = cand
                free[i], free[j] = False, lo[j] < cand[j] < hi[j]
    return k, free


@numba.njit(cache=True)
def _backward_pass(A, B, lx, lxx, U, control_weight, mu):
    """Feed-forward k (T, 2) and feedback K (T, 2, 7); ok is False if Q_uu is not PD."""
    n_t = U.shape[0]
    k = np.zeros((n_t, NUM_CONTROLS))
    K = np.zeros((n_t, NUM_CONTROLS, NUM_STATES))
    Vx, Vxx = lx[n_t].copy(), lxx[n_t].copy()
    for t in range(n_t - 1, -1, -1):
        At, Bt = A[t], B[t]
        VA, VB = _tmm(Vxx, At), _tmm(Vxx, Bt)  # Vxx is symmetric.
        Qx = lx[t] + _tmv(At, Vx)
        Qu = 2.0 * control_weight * U[t] + _tmv(Bt, Vx)
        Qxx = lxx[t] + _tmm(At, VA)
        Quu = _tmm(Bt, VB) + 2.0 * control_weight * np.eye(NUM_CONTROLS)
        Qux = _tmm(Bt, VA)
        H = Quu + mu * np.eye(NUM_CONTROLS)
        det = H[0, 0] * H[1, 1] - H[0, 1] * H[1, 0]
        if H[0, 0] <= 0.0 or det <= 0.0:
            return False, k, K
        kt, free = _box_qp(H, Qu, -1.0 - U[t], 1.0 - U[t])
        # Feedback only on the free controls; rows of clamped controls stay zero.
        Kt = K[t]
        if free[0] and free[1]:
            Kt[0] = -(H[1, 1] * Qux[0] - H[0, 1] * Qux[1]) / det
            Kt[1] = -(H[0, 0] * Qux[1] - H[1, 0] * Qux[0]) / det
        else:
            for i in range(NUM_CONTROLS):
                if free[i]:
                    Kt[i] = -Qux[i] / H[i, i]
        k[t] = kt
        QuuK = _tmm(Quu, Kt)  # Quu is symmetric.
        Vx = Qx + _tmv(Kt, _tmv(Quu, kt)) + _tmv(Kt, Qu) + _tmv(Qux, kt)
        Vxx = Qxx + _tmm(Kt, QuuK) + _tmm(Kt, Qux) + _tmm(Qux, Kt)
        Vxx = 0.5 * (Vxx + Vxx.T)
    return True, k, K


@numba.njit(cache=True)
def _rollout(x0, X, U, k, K, alphas, p, dt, substeps, c):
    """Rolls out u_t = clip(U_t + alpha k_t + K_t (x_t - X_t)) for every alpha, each in place
    in the output arrays (no temporaries: at one row per step they cost more than the maths).

    Returns costs (n,), states (n, T+1, 7) and controls (n, T, 2).
    """
    n_c, n_t = alphas.shape[0], U.shape[0]
    xs = np.empty((n_c, n_t + 1, NUM_STATES))
    us = np.empty((n_c, n_t, NUM_CONTROLS))
    costs = np.zeros(n_c)
    work = np.empty((5, NUM_STATES))
    h = dt / substeps
    for i in range(n_c):
        xs[i, 0] = x0
        for t in range(n_t):
            x, u = xs[i, t], us[i, t]
            for j in range(NUM_CONTROLS):
                v = U[t, j] + alphas[i] * k[t, j]
                for m in range(NUM_STATES):
                    v += K[t, j, m] * (x[m] - X[t, m])
                u[j] = min(max(v, -1.0), 1.0)
            costs[i] += _state_cost(x, c) + c.control * (u[0] ** 2 + u[1] ** 2)
            step_row(x, u, p, h, substeps, xs[i, t + 1], work)
        costs[i] += c.terminal * _state_cost(xs[i, n_t], c)
    return costs, xs, us


@numba.njit(cache=True)
def _ddp(x0, X, U, K, p, dt, substeps, c, alphas, max_iterations, tolerance):
    """Initial rollout of (X, U, K) from x0, then up to max_iterations DDP iterations.

    Returns (states, controls, gains, initial cost, final cost, iterations).
    """
    costs, xs, us = _rollout(x0, X, U, np.zeros_like(U), K, np.zeros(1), p, dt, substeps, c)
    X, U, cost = xs[0], us[0], costs[0]
    initial_cost = cost
    A, B = _jacobians(X, U, p, dt, substeps)
    lx, lxx = _cost_derivatives(X, c)
    mu, iterations = 0.0, 0
    while iterations < max_iterations:
        iterations += 1
        ok, k, K_new = _backward_pass(A, B, lx, lxx, U, c.control, mu)
        if ok:
            costs, xs, us = _rollout(x0, X, U, k, K_new, alphas, p, dt, substeps, c)
            best = np.argmin(costs)
            ok = costs[best] < cost
        if ok:
            improvement = cost - costs[best]
            X, U, K, cost = xs[best], us[best], K_new, costs[best]
            mu = mu / _MU_FACTOR if mu > _MU_MIN else 0.0
            if improvement < tolerance * cost or iterations == max_iterations:
                break
            A, B = _jacobians(X, U, p, dt, substeps)
            lx, lxx = _cost_derivatives(X, c)
        else:
            mu = max(mu * _MU_FACTOR, _MU_MIN)
            if mu > _MU_MAX:
                break
    return X, U, K, initial_cost, cost, iterations


class DdpSolver:
    """Receding-horizon DDP for the expert; ``solve`` keeps the plan as the next warm start.

    Attributes after a solve: ``plan`` (Plan of the last solution), ``initial_cost`` (cost of
    the warm-start rollout), ``cost`` (of the returned plan) and ``iterations``.
    """

    def __init__(self, config=None, track=None):
        config = config or Config()
        self.track = track or OvalTrack(config.track)
        e = config.expert
        self.horizon = e.horizon_steps
        self.substeps = e.substeps
        self.max_iterations = e.max_iterations
        self.cold_start_iterations = max(e.cold_start_iterations, e.max_iterations)
        self.tolerance = e.tolerance
        self.alphas = 0.5 ** np.arange(e.line_search_steps, dtype=float)
        self._params = vehicle_params(config.vehicle)
        self.cost_params = CostParams(
            lateral=e.lateral_weight, speed=e.speed_weight, target_speed=config.target_speed_mps,
            control=e.control_weight, yaw_rate=e.yaw_rate_weight, edge=e.edge_weight,
            edge_start=self.track.half_width - e.edge_margin_m, terminal=e.terminal_scale,
            half_length=self.track.half_length, radius=self.track.radius)
        self.reset()

    def reset(self):
        """Forgets the warm start: the next solve starts from zero controls."""
        self.plan = None
        self.initial_cost = self.cost = np.nan
        self.iterations = 0

    def solve(self, x0):
        """Optimises the plan from state x0 (7,) and returns its first control [steer, throttle]."""
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (NUM_STATES,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"DdpSolver.solve needs a finite 7-vector state, got {x0}")
        T = self.horizon
        if self.plan is None:
            X, U = np.zeros((T + 1, NUM_STATES)), np.zeros((T, NUM_CONTROLS))
            K = np.zeros((T, NUM_CONTROLS, NUM_STATES))
            iterations = self.cold_start_iterations
        else:
            X, U, K = (np.concatenate([a[1:], a[-1:]]) for a in self.plan)
            iterations = self.max_iterations
        X, U, K, self.initial_cost, self.cost, self.iterations = _ddp(
            x0, X, U, K, self._params, TICK_S, self.substeps, self.cost_params, self.alphas,
            iterations, self.tolerance)
        self.plan = Plan(X, U, K)
        return U[0].copy()

    def trajectory_cost(self, x0, controls):
        """Cost of rolling out open-loop ``controls`` (T, 2) from x0 (for tests and tuning)."""
        controls = np.asarray(controls, dtype=float)
        zeros_k = np.zeros((controls.shape[0], NUM_CONTROLS, NUM_STATES))
        costs, _, _ = _rollout(
            np.asarray(x0, dtype=float), np.zeros((controls.shape[0] + 1, NUM_STATES)), controls,
            np.zeros_like(controls), zeros_k, np.zeros(1), self._params, TICK_S, self.substeps,
            self.cost_params)
        return costs[0]

    # The plan as a flat vector (first entry 1 when valid), so a Drake context can hold it.
    def plan_vector_size(self):
        T = self.horizon
        return 1 + (T + 1) * NUM_STATES + T * NUM_CONTROLS + T * NUM_CONTROLS * NUM_STATES

    def plan_to_vector(self):
        if self.plan is None:
            return np.zeros(self.plan_vector_size())
        return np.concatenate([[1.0]] + [a.ravel() for a in self.plan])

    def plan_from_vector(self, v):
        """Sets the warm start from ``plan_to_vector`` output (all zeros = cold start)."""
        if v[0] == 0.0:
            self.plan = None
            return
        T = self.horizon
        shapes = [(T + 1, NUM_STATES), (T, NUM_CONTROLS), (T, NUM_CONTROLS, NUM_STATES)]
        sizes = np.cumsum([1] + [int(np.prod(s)) for s in shapes])
        self.plan = Plan(*(np.array(v[a:b]).reshape(s)
                           for a, b, s in zip(sizes[:-1], sizes[1:], shapes)))
