"""GpsSensor: the measured 7-vector state, with injectable faults."""

import numpy as np
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S, GpsConfig
from ebnn_drake.dynamics import NUM_STATES
from ebnn_drake.fault_effects import gps_noise, off_track_position
from ebnn_drake.faults import FAULT_PORT_SIZE, STREAMS, GpsFault, fault_present, tick_rng


def fault_deviation(reading, truth, gps_config):
    """How far a GPS ``reading`` is from the ``truth`` (7-vectors) in units of the healthy
    sensor's noise (``gps_config``'s): max(|position error| / position_noise_m, |yaw error| /
    yaw_noise_rad), inf for a non-finite reading."""
    error = np.asarray(reading[:3], dtype=float) - truth[:3]
    error[2] = np.angle(np.exp(1j * error[2])) if np.isfinite(error[2]) else np.nan
    c = gps_config
    scaled = [np.hypot(*error[:2]) / c.position_noise_m, abs(error[2]) / c.yaw_noise_rad]
    return max(scaled) if np.all(np.isfinite(scaled)) else np.inf


class GpsSensor(LeafSystem):
    """Measures the state [p_x, p_y, yaw, roll, V_x, V_y, yaw_rate] with seeded Gaussian noise.

    .. pydrake_system::

        name: GpsSensor
        input_ports:
        - state
        - fault
        output_ports:
        - gps
        - fault_present
        - fault_deviation

    ``fault`` is [code, probability] (codes in ebnn_drake.faults.GpsFault); on each 20 Hz tick
    the fault is present with that probability:

    - JUMP: the position is replaced by a uniform sample off the track (beyond either edge by
      ``jump_min_offset_m``..``jump_max_offset_m``, anywhere along the lap);
    - FREEZE: the output holds the last fix taken while no freeze was present (a freeze
      from the first tick holds the first fix);
    - DROPOUT: the output is NaN (the consumer must cope);
    - DRIFT: the position is offset by ``drift_rate_mps`` times the time since the window's
      onset (the first tick the fault input had this code), in a direction drawn per onset;
    - NOISE: white noise of std ``noise_position_std_m`` / ``noise_yaw_std_rad`` is added to
      the position and yaw.

    All draws depend only on (seed, tick), so a port evaluated twice in a tick agrees with
    itself and runs are reproducible. ``gps`` is direct feedthrough of ``state`` (sampled by
    the consumers at their 20 Hz ticks); ``fault_present`` is 1.0 on faulted ticks.

    ``fault_deviation`` says how far a faulted reading is from the truth, in units of the
    healthy sensor's own noise: max(|position error| / ``position_noise_m``, |yaw error| /
    ``yaw_noise_rad``), inf for a non-finite reading, 0 on ticks without a fault. It tells
    when a fault materially changes the reading (a fresh freeze or drift does not yet;
    docs/design.md §7).
    """

    def __init__(self, track, gps_config=None, seed=0, noise=True):
        super().__init__()
        self._track = track
        config = gps_config or GpsConfig()
        self._config = config
        self._seed = seed
        velocity = config.velocity_noise_mps
        self._noise_std = np.array([
            config.position_noise_m, config.position_noise_m, config.yaw_noise_rad, 0.0,
            velocity, velocity, config.yaw_rate_noise_radps]) * float(noise)
        self._state_port = self.DeclareVectorInputPort("state", NUM_STATES)
        self._fault_port = self.DeclareVectorInputPort("fault", FAULT_PORT_SIZE)
        # The last fix for FREEZE (NaN before the first), then the onset time of a DRIFT
        # window (NaN outside one).
        self._held = self.DeclareDiscreteState(np.full(NUM_STATES + 1, np.nan))
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._hold_fix)
        self.DeclareVectorOutputPort("gps", NUM_STATES, self._calc_gps)
        self.DeclareVectorOutputPort("fault_present", 1, self._calc_fault_present)
        self.DeclareVectorOutputPort("fault_deviation", 1, self._calc_fault_deviation)

    def _measure(self, context):
        """(code, present, measurement) of this tick."""
        rng = tick_rng(self._seed, STREAMS["gps"], context.get_time())
        x = self._state_port.Eval(context)
        noisy = x + self._noise_std * rng.standard_normal(NUM_STATES)
        fault = self._fault_port.Eval(context) if self._fault_port.HasValue(context) else (0, 0)
        code, present = fault_present(fault, rng)
        jump = rng.random(3)  # Always drawn, so the noise sequence does not depend on faults.
        if present and code == GpsFault.JUMP:
            noisy[:2] = off_track_position(self._track, self._config, jump)
        elif present and code == GpsFault.DROPOUT:
            noisy[:] = np.nan
        elif present and code == GpsFault.DRIFT:
            noisy[:2] += self._drift(context)
        elif present and code == GpsFault.NOISE:
            noisy = gps_noise(noisy, self._config, rng.standard_normal(3))
        return code, present, noisy

    def _drift(self, context):
        """The (x, y) drift bias now: zero at the window's onset, growing linearly."""
        now = context.get_time()
        onset = context.get_discrete_state(self._held).GetAtIndex(NUM_STATES)
        onset = now if np.isnan(onset) else onset  # NaN: this is the window's first tick.
        angle = 2 * np.pi * tick_rng(self._seed, STREAMS["gps_drift"], onset).random()
        return self._config.drift_rate_mps * (now - onset) * np.array(
            [np.cos(angle), np.sin(angle)])

    def _reading(self, context):
        """(code, present, the reading output this tick)."""
        code, present, measurement = self._measure(context)
        held = context.get_discrete_state(self._held).get_value()[:NUM_STATES]
        if present and code == GpsFault.FREEZE and np.all(np.isfinite(held)):
            measurement = held
        return code, present, measurement

    def _calc_gps(self, context, output):
        output.SetFromVector(self._reading(context)[2])

    def _calc_fault_present(self, context, output):
        output.SetAtIndex(0, float(self._measure(context)[1]))

    def _calc_fault_deviation(self, context, output):
        _, present, reading = self._reading(context)
        output.SetAtIndex(0, fault_deviation(reading, self._state_port.Eval(context),
                                             self._config) if present else 0.0)

    def _hold_fix(self, context, discrete_state):
        code, present, measurement = self._measure(context)
        held = discrete_state.get_mutable_value(self._held)
        if not (present and code == GpsFault.FREEZE) or not np.all(np.isfinite(held[:NUM_STATES])):
            held[:NUM_STATES] = measurement
        if code != GpsFault.DRIFT:
            held[NUM_STATES] = np.nan
        elif np.isnan(held[NUM_STATES]):
            held[NUM_STATES] = context.get_time()
