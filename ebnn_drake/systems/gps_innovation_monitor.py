"""GpsInnovationMonitor: flags a GPS fix that does not follow from the recent ones."""

import functools

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.config import TICK_S, GpsConfig, MonitorConfig
from ebnn_drake.dynamics import NUM_CONTROLS, NUM_STATES, vehicle_params, vehicle_step
from ebnn_drake.systems.fail_safe_steering import SUBSTEPS  # The same dead reckoning.

# A history row: the fix, two dead-reckoned chains of it (each the displacement (x, y)
# accumulated up to it and the world velocity (x, y) it was reckoned with: the fixes' own
# velocities, and the car's for a suspect fix, see _agrees_with_passed), the length of the
# run of returned fixes it ends (see _run), whether its position places the car (1.0; 0.0 for
# a stale repeat of the fix before, see _update) and whether it was passed (1.0; 0.0: suspect).
OWN, MODEL = NUM_STATES, NUM_STATES + 4
ROW = NUM_STATES + 11
_RUN, _PLACING, _PASSED = ROW - 3, ROW - 2, ROW - 1


def world_velocity(fix):
    """The (x, y) velocity of a fix from its body-frame velocity and yaw."""
    _, _, yaw, _, vx, vy = fix[:6]
    return np.array([vx * np.cos(yaw) - vy * np.sin(yaw), vx * np.sin(yaw) + vy * np.cos(yaw)])


def chain_entry(fix, history, chain=OWN, velocity=None):
    """``fix``'s entry in a dead-reckoned ``chain`` of ``history`` (the column of its
    displacement): the displacement accumulated up to it, by the trapezoid rule from the last
    finite row, and the world velocity it was reckoned with (``velocity``; default the
    fix's own)."""
    velocity = world_velocity(fix) if velocity is None else velocity
    finite = np.isfinite(history[:, 0])
    if not finite.any():
        return np.r_[0.0, 0.0, velocity]
    last = history[finite][-1]
    return np.r_[last[chain:chain + 2] + 0.5 * TICK_S * (last[chain + 2:chain + 4] + velocity),
                 velocity]


def innovations_m(fix, history, placing=None, chain=OWN):
    """(the distances (m) of ``fix``'s position from where each finite row of ``history``
    (oldest first, the last a tick ago; with ``placing``, a mask, those rows only) predicts it
    by dead reckoning along ``chain``, its chain entry: chain_entry). Between consecutive
    fixes the displacement is the trapezoid rule on their velocities, so the prediction error
    does not grow with the lag (docs/design.md §6)."""
    entry = chain_entry(fix, history, chain)
    kept = history[np.isfinite(history[:, 0]) if placing is None else placing]
    predicted = kept[:, :2] + (entry[:2] - kept[:, chain:chain + 2])
    return np.hypot(*(fix[:2] - predicted).T), entry


def window_shifts_m(offsets):
    """The shifts (m) of the mean of the newest of ``offsets`` (m, 2; each a fix's position
    less its dead-reckoned displacement, oldest first) from that of the older ones, in units
    of one fix's offset, for the newest n = 1 .. m - 1 (at least one value, 0.0 where m < 2):
    |mean newest - mean older| * sqrt(n (m - n) / m), the likelihood-ratio test of a step in
    the mean of Gaussian noise. On a clean stream the offsets are the fixes' noise about one
    constant; a growing bias (a drift) shifts the newest ones together, which the largest
    shift sees about twice as early as any single fix shows it, and a bias on some fixes only
    (an intermittent drift) shifts the newest fix alone, n = 1, whose clean spread is the
    smallest (docs/design.md §6)."""
    m = len(offsets)
    if m < 2:
        return np.zeros(1)
    newest = np.cumsum(offsets[::-1], axis=0)[:-1]  # Sums of the newest 1 .. m - 1.
    n = np.arange(1, m)[:, None]
    gap = newest / n - (newest[-1] + offsets[0] - newest) / (m - n)
    return np.hypot(*gap.T) * np.sqrt(n[:, 0] * (m - n[:, 0]) / m)


@functools.cache
def _ramps(m, fixes, walk):
    """(min(fixes, m - 1), m): for n = 1 .. fixes a ramp rising by one per fix over the
    newest n of m offsets, less its mean, of unit norm, and divided by the spread that a
    random walk ``walk`` times a fix's noise per fix adds to it (see window_ramps_m)."""
    n = np.arange(1, min(fixes, m - 1) + 1)[:, None]
    ramp = np.maximum(0.0, np.arange(1, m + 1) - (m - n))
    ramp -= ramp.mean(axis=1, keepdims=True)
    ramp /= np.linalg.norm(ramp, axis=1, keepdims=True)
    tails = np.cumsum(ramp[:, ::-1], axis=1)[:, ::-1][:, 1:]  # A walk step's weight.
    return ramp / np.sqrt(1.0 + walk ** 2 * (tails ** 2).sum(axis=1, keepdims=True))


def window_ramps_m(offsets, fixes, walk):
    """As window_shifts_m, for a bias growing linearly over the newest n = 1 .. ``fixes`` of
    ``offsets`` (a drift from its onset) instead of a step: the projection of the offsets on
    that ramp, less its mean, of unit norm (the likelihood-ratio test of a ramp in the mean
    of Gaussian noise), so that each fix is weighed by the bias it would carry and a slow
    drift's evidence is summed as it grows. The offsets are not white: each dead-reckoned
    step adds its velocity's error, a random walk whose steps are ``walk`` times a fix's
    noise, and each ramp is divided by the spread that walk adds to it (1 + walk^2 * the sum
    of its squared tail sums, under the square root), so that every n has the clean spread
    of one fix's offset (docs/design.md §6). At least one value (0.0 where m < 2)."""
    if len(offsets) < 2 or fixes < 1:
        return np.zeros(1)
    return np.hypot(*(_ramps(len(offsets), fixes, walk) @ offsets).T)


def noise_scales(gps_config):
    """How many times the default GpsConfig's noise ``gps_config`` has in position, yaw and
    velocity, at least 1 each: what the monitor's limits, measured on the default noise,
    are multiplied by. (A quieter GPS keeps them: they also hold the model's error.)"""
    default = GpsConfig()
    return tuple(max(1.0, getattr(gps_config, name) / getattr(default, name))
                 for name in ("position_noise_m", "yaw_noise_rad", "velocity_noise_mps"))


class GpsInnovationMonitor(LeafSystem):
    """A check of the GPS stream against its own motion, beside the GPS learner, that
    trusts the stream again as soon as it returns to the car's motion under the controls
    applied.

    .. pydrake_system::

        name: GpsInnovationMonitor
        input_ports:
        - gps
        - control
        output_ports:
        - suspect
        - speed
        - estimate

    At each 20 Hz tick the fix read on ``gps`` is compared with the position that each fix of
    the last ``gps_window_s`` predicts for it by dead reckoning (moved by the fixes' own
    velocities and yaws since), and its velocity with that of the carried state below;
    ``suspect`` (held, like the learners' outputs) is 1.0 when a distance exceeds
    ``gps_max_innovation_m``, the newest fixes shift from the older ones of the window by
    more than ``gps_max_shift_m`` or the newest alone by more than ``gps_max_newest_shift_m``
    (window_shifts_m), a bias growing over the newest ``gps_ramp_fixes`` parts them by more
    than ``gps_max_ramp_m`` (window_ramps_m), the velocities differ by more than
    ``gps_max_velocity_innovation_mps`` or (``gps_check_fix_yaw``) the yaws by more than
    ``gps_max_yaw_innovation_rad`` (each within ``gps_velocity_max_s`` of the last passed
    fix), the fix repeats the one before in every number (``gps_flag_repeated_fix``, where
    ``gps_config`` gives the GPS noise: a noisy sensor never repeats a fix, so a repeat is a
    stale one however slowly the car moves), or the fix is not finite, else 0.0. A stale fix
    of a moving car (it does not move) or of one speeding up or slowing down (its velocity
    does not change), a jump and large noise are suspect from their first material tick, a
    drift once its bias has grown by a shift limit within the window or its ramp has summed
    to the ramp's (on some ticks only: once one biased fix parts from the others by the newest
    fix's limit).

    By the window alone a fix after any of these stays suspect until the corrupted ones have
    left the window. So the monitor also carries the last fix it passed through the
    controls applied since (``control``: the ensemble's, after the fail-safe steering) with
    the vehicle model (dynamics.vehicle_step, the expert's model), and a stream that *returns*
    is passed again: when ``gps_reacquire_ticks`` fixes in a row agree with each other and
    with that carried state (within the limit plus ``gps_reckoning_growth_mps`` times the
    time since the passed fix, yaw within ``gps_max_yaw_innovation_rad``), the first of
    them broke off from the fix before (further than the limit from its prediction), and the
    newest agrees by the window's limits with the passed fixes still in the window
    (``gps_return_checks_window``; reckoned through the suspect fixes with the carried
    state's velocity), the window starts over from them, and the newest becomes the carried
    state. So a suspect stream that moves on smoothly (a drift) never returns (it never breaks
    off), one faulty fix that happens to lie near the car (noise) does not return alone, nor
    does a drift present on some ticks only, whose last passed fix carried some of its bias
    (the passed fixes before it disagree). A run of noisy fixes near the car and each other
    can: the carried state is then a noisy fix, and the clean fixes after the noise may stay
    suspect until the window has flushed. Each fix the run needs makes that rarer by the
    chance that a noisy fix agrees with the one before (two fixes did it in
    docs/results/fault_matrix_2026-12-22, three are the default since
    docs/results/gps_reacquire). A noisy fix that passes the window's limits by chance
    anchors the carried state the same way (python -m ebnn_drake.monitor_replay
    --noise-sweep measures both across noise levels).
    ``speed`` (m/s; NaN before the first passed fix) is the carried state's, the car's speed
    as far as the monitor can tell, which the FrameChangeMonitors use; ``estimate`` is the
    carried state itself (the last passed fix, or its dead reckoning to this tick), which the
    TrackDepartureMonitor uses, and NaN until a passed fix was checked against an earlier one:
    the first fix of a stream passes unjudged, and a stream faulty from its start (a jumped
    first fix) must not place the car. The monitor knows no
    fault type: only how clean fixes relate to each other and to the car's motion.

    The limits were measured on the default GpsConfig's noise; where ``gps_config`` is
    noisier, the position, yaw and velocity limits grow with its noise (noise_scales).
    """

    def __init__(self, config=None, vehicle_config=None, gps_config=None):
        super().__init__()
        config = config or MonitorConfig()
        gps_config = gps_config or GpsConfig()
        self._flag_repeats = config.gps_flag_repeated_fix and max(
            gps_config.position_noise_m, gps_config.yaw_noise_rad,
            gps_config.velocity_noise_mps, gps_config.yaw_rate_noise_radps) > 0.0
        position, yaw, velocity = noise_scales(gps_config)
        self._limit = config.gps_max_innovation_m * position
        self._shift_limit = config.gps_max_shift_m * position
        self._newest_shift_limit = config.gps_max_newest_shift_m * position
        self._ramp_limit = config.gps_max_ramp_m * position
        self._ramp_fixes, self._ramp_walk = config.gps_ramp_fixes, config.gps_ramp_walk
        self._growth = config.gps_reckoning_growth_mps
        self._yaw_limit = config.gps_max_yaw_innovation_rad * yaw
        self._check_fix_yaw = config.gps_check_fix_yaw
        self._speed_limit = config.gps_max_velocity_innovation_mps * velocity
        self._speed_max_s = config.gps_velocity_max_s
        self._reacquire = config.gps_reacquire_ticks
        self._return_nearer = config.gps_return_nearer
        self._return_checks_window = config.gps_return_checks_window
        self._rows = max(1, round(config.gps_window_s / TICK_S))
        self._params = vehicle_params(vehicle_config)
        self._gps = self.DeclareVectorInputPort("gps", NUM_STATES)
        self._control = self.DeclareVectorInputPort("control", NUM_CONTROLS)
        # [history (rows x ROW, oldest first; NaN: none), the state carried from the last
        # passed fix (7; NaN: none), seconds since that fix, anchored (1.0 once a passed fix
        # was checked against an earlier one), suspect].
        self._state = self.DeclareDiscreteState(
            np.r_[np.full(self._rows * ROW + NUM_STATES, np.nan), 0.0, 0.0, 0.0])
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)
        self.DeclareVectorOutputPort("suspect", BasicVector(1), self._calc_suspect,
                                     {self.discrete_state_ticket(self._state)})
        self.DeclareVectorOutputPort("speed", BasicVector(1), self._calc_speed,
                                     {self.discrete_state_ticket(self._state)})
        self.DeclareVectorOutputPort("estimate", BasicVector(NUM_STATES), self._calc_estimate,
                                     {self.discrete_state_ticket(self._state)})

    def _run(self, fix, distances, entry, history, placing, carried, elapsed):
        """The length of the run of suspect fixes ending at ``fix`` (``entry`` its OWN chain
        entry) that agree with each other and with the carried state and began where the
        stream broke off (0: no such run)."""
        if not (np.all(np.isfinite(carried)) and len(distances)
                and np.hypot(*(fix[:2] - carried[:2])) <= self._limit + self._growth * elapsed
                and not self._yaw_off(fix, carried)
                and not self._velocity_off(fix, carried, elapsed)):
            return 0.0
        if distances[-1] > self._limit:  # It broke off from the last fix placing the car.
            return 1.0 if self._came_nearer(fix, entry, history, placing, carried) else 0.0
        previous = history[-1, _RUN]
        return previous + 1.0 if previous > 0.0 else 0.0

    def _came_nearer(self, fix, entry, history, placing, carried):
        """Whether, with gps_return_nearer, ``fix`` is nearer the carried state than the fix it
        broke off from (the last one placing the car, dead-reckoned to this tick): a stream
        that comes back to the car's motion does, and a biased one that parts from a clean fix
        moves away from it (design §6)."""
        if not self._return_nearer:
            return True
        last = history[placing][-1]
        before = last[:2] + entry[:2] - last[OWN:OWN + 2]
        return bool(np.hypot(*(fix[:2] - carried[:2])) < np.hypot(*(before - carried[:2])))

    def _yaw_off(self, fix, carried):
        """Whether the fix's yaw parts from the carried state's by more than the limit."""
        return bool(np.all(np.isfinite(carried))
                    and abs(np.angle(np.exp(1j * (fix[2] - carried[2])))) > self._yaw_limit)

    def _turned(self, fix, carried, elapsed):
        """Whether, with gps_check_fix_yaw, the fix's yaw parts from the carried state's
        within gps_velocity_max_s of the last passed fix (as the velocity: a carried state
        that the first fix of a stream, passed unjudged, may have set wrong must not hold
        every later fix suspect)."""
        return (self._check_fix_yaw and elapsed <= self._speed_max_s + 1e-9
                and self._yaw_off(fix, carried))

    def _velocity_off(self, fix, carried, elapsed):
        """Whether the fix's velocity parts from the carried state's by more than the limit
        (checked within gps_velocity_max_s of the last passed fix, the lags measured on clean
        data: a longer carry is not vouched for)."""
        return bool(self._speed_limit and np.all(np.isfinite(carried))
                    and elapsed <= self._speed_max_s + 1e-9
                    and np.hypot(*(fix[4:6] - carried[4:6])) > self._speed_limit)

    @staticmethod
    def _placing(history):
        """The rows whose fix places the car: the finite ones but a stale repeat (it
        predicts no fix: the one after it is judged by its velocity alone, as after a lost
        fix)."""
        return np.isfinite(history[:, 0]) & (history[:, _PLACING] > 0.0)

    def _shifted(self, history, placing, fix, entry, chain=OWN):
        """Whether the window's fixes, ``fix`` the newest (``entry`` its chain entry), shift
        by more than the limit, or ``fix`` alone by more than its own (window_shifts_m)."""
        if not (self._shift_limit or self._newest_shift_limit or self._ramp_limit):
            return False
        kept = history[placing]
        offsets = np.vstack([kept[:, :2] - kept[:, chain:chain + 2], fix[:2] - entry[:2]])
        shifts = window_shifts_m(offsets)
        return bool((self._shift_limit and shifts.max() > self._shift_limit)
                    or (self._newest_shift_limit and shifts[0] > self._newest_shift_limit)
                    or (self._ramp_limit and window_ramps_m(offsets, self._ramp_fixes,
                                                      self._ramp_walk).max() > self._ramp_limit))

    def _agrees_with_passed(self, fix, history, placing):
        """Whether a returning ``fix`` agrees with the passed fixes still in the window, by
        the same innovation and shift limits (``gps_return_checks_window``): a stream that
        moved on between passed fixes (an intermittent drift, the last one passed still
        inside the limits) must not return to a carried state anchored on its own bias. The
        window is reckoned along the MODEL chain here, through each suspect fix with the car's
        velocity carried from the last passed fix (a suspect fix's own yaw may be corrupt)."""
        passed = placing & (history[:, _PASSED] > 0.0)
        if not (self._return_checks_window and passed.any()):
            return True
        distances, entry = innovations_m(fix, history, passed, MODEL)
        return not (np.any(distances > self._limit)
                    or self._shifted(history, passed, fix, entry, MODEL))

    def _update(self, context, discrete_state):
        fix = np.asarray(self._gps.Eval(context), dtype=float)
        value = context.get_discrete_state(self._state).get_value()
        history = value[:self._rows * ROW].reshape(self._rows, ROW).copy()
        carried, elapsed, anchored = value[self._rows * ROW:-3], value[-3], value[-2]
        if np.all(np.isfinite(carried)):  # Through the control applied over the last tick.
            control = np.asarray(self._control.Eval(context), dtype=float)
            carried = vehicle_step(carried[None], control[None], self._params, TICK_S,
                                   SUBSTEPS)[0]
            elapsed += TICK_S
        if not np.all(np.isfinite(fix)):  # Lost: suspect, and the window starts over.
            suspect, history = True, np.full_like(history, np.nan)
        elif self._flag_repeats and np.array_equal(fix, history[-1, :NUM_STATES]):
            # Stale: suspect, and as for a lost fix the window starts over (its rows were
            # dead-reckoned through it on a stale velocity), kept only to recognise the next
            # repeat: it places nothing (_placing).
            suspect, history = True, np.full_like(history, np.nan)
            history[-1] = np.r_[fix, np.zeros(ROW - NUM_STATES)]
        else:
            placing = self._placing(history)
            distances, own = innovations_m(fix, history, placing)
            suspect = (bool(np.any(distances > self._limit))
                       or self._shifted(history, placing, fix, own)
                       or self._velocity_off(fix, carried, elapsed)
                       or self._turned(fix, carried, elapsed))
            run = (self._run(fix, distances, own, history, placing, carried, elapsed)
                   if suspect and self._reacquire else 0.0)
            if run >= self._reacquire > 0 and self._agrees_with_passed(fix, history, placing):
                suspect = False
                history[:-(self._reacquire - 1) or len(history)] = np.nan
            velocity = (world_velocity(carried) if suspect and np.all(np.isfinite(carried))
                        else None)
            model = chain_entry(fix, history, MODEL, velocity)
            history = np.vstack([history[1:],
                                 np.r_[fix, own, model, run, 1.0, float(not suspect)]])
        if not suspect:
            carried, elapsed = fix, 0.0
            # Checked against an earlier fix (the first one of a stream cannot be).
            anchored = max(anchored, float(np.any(np.isfinite(distances))))
        discrete_state.set_value(self._state, np.r_[history.ravel(), carried, elapsed,
                                                    anchored, float(suspect)])

    def _calc_suspect(self, context, output):
        output.SetAtIndex(0, context.get_discrete_state(self._state).get_value()[-1])

    def _carried(self, context):
        return context.get_discrete_state(self._state).get_value()[self._rows * ROW:-3]

    def _calc_speed(self, context, output):
        carried = self._carried(context)
        output.SetAtIndex(0, np.hypot(carried[4], carried[5]))

    def _calc_estimate(self, context, output):
        anchored = context.get_discrete_state(self._state).get_value()[-2]
        output.SetFromVector(self._carried(context) if anchored else np.full(NUM_STATES, np.nan))
