"""Configuration dataclasses, loadable from YAML with ``pydrake.common.yaml``.

Every field has the default used by the paper reproduction; a YAML file only needs the keys it
changes. Unknown keys are an error (``yaml_load_typed`` with ``allow_yaml_with_no_schema=False``).
"""

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import yaml

# One tick of every controller, policy, selector and sampled sensor (20 Hz).
TICK_S = 0.05

# The three sensors, and the three learners: each learner is named after the sensor it reads.
LEARNERS = ("gps", "left", "right")

# Where the learners' MC inference runs in the loop (training is always torch). ONNX Runtime
# was measured faster (docs/design.md §9), but stays opt-in until the closed-loop campaign
# check (issue #10: crashes and usage within the torch runs' intervals) has been run.
INFERENCE_RUNTIMES = ("torch", "onnx")
DEFAULT_INFERENCE = "onnx"


# What yaml_load_typed raises: unknown or mistyped keys (RuntimeError), or bad YAML syntax.
YAML_ERRORS = (RuntimeError, ValueError, TypeError, yaml.YAMLError)


class ConfigError(ValueError):
    """A configuration value or file is invalid; the message names the key."""


@dataclass
class TrackConfig:
    """A closed oval: two straights joined by two semicircles (counter-clockwise laps)."""

    straight_length_m: float = 15.0
    radius_m: float = 6.0
    width_m: float = 3.0


@dataclass
class VehicleConfig:
    """1/5-scale rally car (AutoRally-like), dynamic bicycle with Pacejka tyres."""

    mass_kg: float = 21.5
    yaw_inertia_kgm2: float = 1.2
    lf_m: float = 0.34
    lr_m: float = 0.23
    cg_height_m: float = 0.12
    wheel_radius_m: float = 0.095
    length_m: float = 1.0
    width_m: float = 0.6
    steer_rad_per_unit: float = 0.25
    drive_torque_nm_per_unit: float = 7.8
    brake_force_n_per_unit: float = 120.0
    rolling_resistance: float = 0.02
    drag_n_per_mps2: float = 0.5
    pacejka_b: float = 2.95
    pacejka_c: float = 0.83
    pacejka_d: float = 0.96
    pacejka_e: float = -0.33
    roll_per_lateral_accel: float = 0.0046
    roll_time_constant_s: float = 0.1
    # Below this speed the slip angles use a blended forward speed (no division by ~0).
    low_speed_mps: float = 0.7


GRIP_ACTIONS = ("stop", "brake")  # MonitorConfig.departure_grip_action.


@dataclass
class MonitorConfig:
    """The sensor-stream monitors beside the ensemble (GpsInnovationMonitor,
    FrameChangeMonitor): each flags its sensor's reading as suspect when it does not follow
    from the previous one as a healthy stream does; the selector then passes that learner
    over. On by default (an ablated component, docs/design.md §6; measured with the density
    gate in docs/results/fault_matrix_gate). The thresholds were set
    from the clean dataset (docs/design.md §6 has the measurement); the GPS window was added
    after the first look saw a drift (a development fault) leave the track. The GPS limits
    hold for the default GpsConfig's noise; with a noisier one the GpsInnovationMonitor
    multiplies them by its noise over the default's (gps_innovation_monitor.noise_scales)."""

    enabled: bool = True
    # A fix this far (m) from where any fix of the last gps_window_s seconds predicts it by
    # dead reckoning; clean fixes (27 291 ticks, every lag up to 2 s): median of the largest
    # lag's distance 19 mm, largest 39 mm.
    gps_max_innovation_m: float = 0.06
    gps_window_s: float = 2.0
    # The same window's fixes against each other (gps_innovation_monitor.window_shifts_m): the
    # mean of the newest fixes' offsets shifted from that of the older ones by more than
    # this (m, in units of one fix's offset). Clean fixes (30 613 ticks of the ovals100
    # dataset, 395 201 of logged drives without a GPS fault): at most 35.0 mm. 0: not checked
    # (the rule before docs/results/gps_window_shift).
    gps_max_shift_m: float = 0.045
    # The newest fix alone against the mean of the others (the n = 1 split of that shift):
    # a bias on some fixes only (an intermittent drift) shifts it alone. Clean fixes (443 270
    # ticks of 457 logged drives without a GPS fault): at most 23.4 mm (99.99th percentile
    # 22.0); the limit is that maximum with the shift limit's room (45 / 35). 0: not checked
    # (the rule before docs/results/gps_newest_shift).
    gps_max_newest_shift_m: float = 0.03
    # The same window's fixes against a bias growing linearly over the newest n of them, n up
    # to gps_ramp_fixes (gps_innovation_monitor.window_ramps_m): a slow drift's evidence
    # summed as it grows. Each ramp is divided by the spread the dead reckoning's random walk
    # adds to it, gps_ramp_walk times a fix's noise per fix: the value that makes the
    # statistic's clean 99.9th percentile the flattest over n (0.104 on 137 512 full windows of
    # the 156 fix streams logged without a GPS fault). Over their 142 348 ticks with 10 fixes
    # or more: at most 23.0 mm (99.99th percentile 22.7); the limit is that maximum with the
    # shift limit's room (45 / 35). 0: not checked (the rule before docs/results/gps_ramp).
    gps_max_ramp_m: float = 0.03
    gps_ramp_fixes: int = 10
    gps_ramp_walk: float = 0.1
    # A suspect stream is passed again when this many fixes in a row return to the state
    # carried from the last passed fix through the applied controls (the vehicle model):
    # within the limit plus gps_reckoning_growth_mps per second since that fix. Clean fixes
    # (384 starts on 30 episodes, the model from one noisy fix): largest distance 31 mm after
    # a tick, 60 mm after 2 s, 101 mm after 5 s, 185 mm after 10 s. 0: the window alone (the
    # rule before docs/results/fault_matrix_gps_return measured this). Each fix of the run
    # multiplies the chance that faulty fixes form one by the chance that a faulty fix agrees
    # with the one before (a few per cent for noise near the limits); each costs a suspect
    # tick at the end of every fault. 3 since docs/results/gps_reacquire (2 before).
    gps_reacquire_ticks: int = 3
    gps_reckoning_growth_mps: float = 0.02
    # A return is also judged against the passed fixes still in the window, by the limits
    # above: an intermittent drift whose last passed fix was still inside them carried its
    # own bias, and later biased fixes "returned" to it. False: the carried state alone (the
    # rule before docs/results/gps_return_window).
    gps_return_checks_window: bool = True
    # The first fix of a returning run is also nearer the carried state than the fix it broke
    # off from: a slow drift present on most ticks formed runs that broke off from the clean
    # fixes between and, its bias still inside the carried state's growing allowance, were
    # passed as returns, anchoring the carried state on the drift (docs/results/gps_ramp;
    # the default since its held-out unseen10). False: not checked (the rule before).
    gps_return_nearer: bool = True
    # Its yaw and the fix's (the same starts): at most 5 mrad apart after a tick, 11 mrad
    # within 10 s.
    gps_max_yaw_innovation_rad: float = 0.03
    # Every fix's yaw against the carried state's by that limit (within gps_velocity_max_s of
    # the last passed fix), not only a returning one's: a noisy fix whose position passed by
    # chance carried its yaw error into the carried state, and the estimate that the
    # departure monitor and the stop steer by ran off the car at speed x yaw error
    # (docs/results/fault_matrix_unseen2). False: the return's yaw alone is checked (the
    # rule before).
    gps_check_fix_yaw: bool = True
    # A fix whose (V_x, V_y) is this far (m/s) from the carried state's, within
    # gps_velocity_max_s of the last passed fix. Clean fixes (109 069 ticks of 123
    # fault-matrix drives without a GPS fault, the model from each fix through the logged
    # controls): at most 53 mm/s at every lag of 1 to 40 ticks (99.9th percentile 38-55), and
    # at most 41 mm/s at lags of 5, 10 and 20 s. 0: not checked (the rule before
    # docs/results/fault_matrix_gps_velocity measured this).
    gps_max_velocity_innovation_mps: float = 0.1
    gps_velocity_max_s: float = 2.0
    # A fix equal to the one a tick before in every number (where the GpsConfig has noise):
    # none of the 723 k clean ticks of the fault-matrix drives repeated its fix, every stale
    # one did. False: not checked (the rule before docs/results/fault_matrix_gps_repeat).
    gps_flag_repeated_fix: bool = True
    # A frame that changed by less than this mean (gray levels) from the previous one;
    # clean consecutive frames while moving above 1 m/s: at least 3.7.
    frame_min_change_levels: float = 0.5
    # Below this speed (the GPS monitor's estimate) a frame that does not change is not
    # flagged: a standing car's frames do not (0 to 0.7 gray levels) and show it truly. 0: the
    # frames of a standing car are flagged too (the rule before).
    frame_min_speed_mps: float = 0.5
    # A frame flagged as stale stays flagged below that speed until the camera shows a changed
    # frame: a slowing car does not make a stale stream live again (a frozen camera whose car
    # crept below the speed drove it on its stale frame, docs/results/fault_matrix_unseen).
    # False: a slow car's frames are never flagged (the rule before).
    frame_stale_until_change: bool = True
    # Below frame_min_speed_mps, a frame is judged once the car has moved this far (m, at the
    # estimated speed) since the last frame that changed, against that frame: a stale frame
    # of a car creeping away from a stop is flagged too (docs/results/frame_travel). 0.025 m
    # is one tick at frame_min_speed_mps, over which a live camera's frame changes by at least
    # about 1.8 gray levels (3.7 over 5 cm, above). Default since the full fault matrix and
    # the paper schedule with it (206 of 208 and 15 of 15 the same drive, nothing lost). 0:
    # below that speed a frame is not judged (the rule before).
    frame_min_travel_m: float = 0.025
    # The distance above counts only estimated speeds of at least this (m/s; times the
    # GpsConfig's velocity noise over the default's, like the GPS monitor's limits). A standing
    # car's estimated speed is its fixes' velocity noise (0.01 m/s an axis: median 0.012, at
    # most 0.041 over 29 708 standing ticks of logged drives with a GPS fault-free), which
    # added 2.5 cm in about 2 s and flagged the live frames of a car standing longer as stale
    # until it moved (docs/results/frame_standing). 5 x that noise; 0: every speed counts (the
    # rule before).
    frame_travel_min_speed_mps: float = 0.05
    # A frame equal to the one a tick before in every pixel while the car moves (its estimated
    # speed at least frame_travel_min_speed_mps) is suspect at once, before the car has moved
    # frame_min_travel_m: a moving camera's rendered frame always changes somewhat (the
    # training launches' first tick from rest, 0.2-0.5 cm: at least 0.73 gray levels, mean),
    # a frozen one repeats itself exactly. The camera-side twin of gps_flag_repeated_fix.
    # Default since its screen, the full fault matrix, the paper schedule and
    # fault_matrix_unseen7 (held out for it) with it (docs/results/frame_repeat). False: a
    # repeat waits for the distance (the rule before).
    frame_flag_repeats: bool = True
    # TrackDepartureMonitor (a monitor of the car, not of a sensor): the fail-safe stop is
    # engaged and steers the car along the track (SelectorConfig.departure_counts_as_distrust:
    # whether it also counts against the learners' trust), while the GPS monitor's
    # estimate of the car, carried departure_horizon_s ahead at its lateral velocity, lies
    # more than departure_fraction of the half width off the centre line. Measured on the logs
    # before it was wired: in 720 ensemble drives on the default oval, the prediction from
    # the passed fixes stayed below 0.39 m in every drive that kept to the track but one
    # (0.69 m, with density_gate_gps false); on ovals the learners never saw it passed 0.6 m
    # at least 1 s before every departure. On by default since docs/results/departure_monitor and
    # docs/results/other_tracks measured it (docs/design.md §6). 0: no departure monitor.
    departure_fraction: float = 0.4
    departure_horizon_s: float = 0.5
    # Beyond that band only a car moving further out (at 0.1 m/s or more) is departing: one
    # standing there, or moving along the line or back to it, is not, so that a fail-safe
    # stop beyond the band does not hold the car there for good (a stop 0.63 m off a 2.8 m track's line stood for
    # the rest of its drive, docs/results/fault_matrix_unseen). False: the rule before.
    departure_needs_outward: bool = True
    # ... and while the car is too fast for a turn ahead: braking from here with the stop's
    # throttle it would reach a point within its stopping distance faster than this fraction
    # of the tyres' peak lateral acceleration (pacejka_d g) allows there (6.7 m/s in the
    # default oval's turns). Fixed before measuring; on the GPS monitor's estimate replayed
    # through the 1 245 logged ensemble drives on the default oval it flags none, on the 36
    # on unseen ovals only the drive the lateral check missed, 0.35 s before that check did
    # (docs/results/departure_grip). 0: not checked.
    departure_grip_fraction: float = 0.8
    # What a car too fast for a turn ahead gets: "stop", the fail-safe stop (FailSafeSteering
    # steers it), until it is slow enough; "brake", the stop's throttle while the selected
    # learner steers on (the selector's ``too_fast`` input): a speed limit, not a distrust of
    # the learners. "brake" by default since docs/results/grip_brake: on the 4.5 m turns of
    # fault_matrix_unseen3 the six drives it changes spend 0.5-1.2 % of their ticks in the
    # fail-safe instead of 1.4-3.9 %, 0.34-0.61 m off the line instead of 0.63-0.68; every
    # other drive of that set, of the fault matrix and of the paper schedule is the same.
    departure_grip_action: str = "brake"


@dataclass
class GpsConfig:
    """GPS noise (std per state component, seeded) and the severity of each GPS fault.

    The paper's "GPS" is a fused GPS/INS state estimate, so the default noise is small: the
    expert's feedback gains turn larger noise into steering the GPS net cannot learn
    (docs/design.md §8).
    """

    position_noise_m: float = 0.005
    yaw_noise_rad: float = 0.001
    velocity_noise_mps: float = 0.01
    yaw_rate_noise_radps: float = 0.005
    # JUMP: lands uniformly this far beyond the track edge (metres, min..max).
    jump_min_offset_m: float = 1.0
    jump_max_offset_m: float = 6.0
    # DRIFT: the position bias grows at this rate (m/s) from the window's onset.
    drift_rate_mps: float = 0.2
    # NOISE: std of the white noise added to the position (m) and the yaw (rad).
    noise_position_std_m: float = 1.0
    noise_yaw_std_rad: float = 0.3


@dataclass
class CameraConfig:
    """Two forward cameras on the car, rendered by RenderEngineVtk, and their faults."""

    width_px: int = 128
    height_px: int = 64
    fov_y_deg: float = 60.0
    lateral_offset_m: float = 0.15
    height_m: float = 0.4
    forward_offset_m: float = 0.2
    pitch_down_deg: float = 20.0
    # Each camera turned away from the centre line (left camera to the left), so the left one
    # sees more of the left (inner) edge and the right one more of the right edge.
    yaw_outward_deg: float = 10.0
    bar_period_px: int = 8
    bar_thickness_px: int = 3
    bar_gray: int = 128
    # BLUR: side of the box-blur kernel (pixels).
    blur_kernel_px: int = 9
    # OVEREXPOSURE: pixel values are multiplied by this gain and clipped at 255.
    overexposure_gain: float = 3.0
    # NOISE: std of the additive Gaussian pixel noise (in 0-255 levels).
    noise_std: float = 40.0
    # The sensor's own read noise on every frame, fault or none (std, gray levels; drawn per
    # tick). 0: the rendered frame as it is (a standing car's frames repeat exactly).
    sensor_noise_std: float = 0.0


@dataclass
class ExpertConfig:
    """Receding-horizon box-constrained DDP (iLQR with Gauss-Newton cost Hessians)."""

    horizon_steps: int = 36
    substeps: int = 2
    max_iterations: int = 4
    # The first solve after a reset starts from zero controls and may iterate longer.
    cold_start_iterations: int = 20
    # Stop iterating when an iteration lowers the cost by less than this fraction.
    tolerance: float = 1e-3
    # Line-search step sizes 1, 1/2, 1/4, ... (this many), all rolled out in one batch.
    line_search_steps: int = 6
    lateral_weight: float = 4.0
    speed_weight: float = 1.0
    control_weight: float = 0.5
    yaw_rate_weight: float = 0.02
    edge_margin_m: float = 0.5
    edge_weight: float = 200.0
    terminal_scale: float = 2.0


@dataclass
class Config:
    """Everything a run needs; load with :func:`load_config`."""

    track: TrackConfig = field(default_factory=TrackConfig)
    target_speed_mps: float = 5.0
    initial_speed_mps: float = 0.0
    # Arc length (m) along the centre line of the start pose; 0 is the start line. Laps and
    # lap-indexed fault windows count from the start pose.
    start_progress_m: float = 0.0
    # The start pose's offset from the centre line there: lateral (m, positive to the left)
    # and heading (rad, positive counter-clockwise). Collection draws them per episode with
    # `collect --start-offset` (standing starts off the line, as after a fail-safe stop).
    start_lateral_offset_m: float = 0.0
    start_heading_offset_rad: float = 0.0
    seed: int = 0
    vehicle: VehicleConfig = field(default_factory=VehicleConfig)
    gps: GpsConfig = field(default_factory=GpsConfig)
    cameras: CameraConfig = field(default_factory=CameraConfig)
    expert: ExpertConfig = field(default_factory=ExpertConfig)
    # The learners' in-the-loop MC inference: "torch" or "onnx" (ONNX Runtime).
    inference: str = DEFAULT_INFERENCE
    # Whether a learner with a feature density adds its out-of-distribution variance to its
    # epistemic variance (learning/density.py, BnnPolicy; docs/design.md §10).
    density_variance: bool = True

    def validate(self):
        """Raises ConfigError naming the first invalid key."""
        positive = {
            "track.straight_length_m": self.track.straight_length_m,
            "track.radius_m": self.track.radius_m,
            "track.width_m": self.track.width_m,
            "target_speed_mps": self.target_speed_mps,
            "vehicle.mass_kg": self.vehicle.mass_kg,
            "vehicle.yaw_inertia_kgm2": self.vehicle.yaw_inertia_kgm2,
            "cameras.width_px": self.cameras.width_px,
            "cameras.height_px": self.cameras.height_px,
            "cameras.blur_kernel_px": self.cameras.blur_kernel_px,
            "expert.horizon_steps": self.expert.horizon_steps,
            "expert.substeps": self.expert.substeps,
            "expert.max_iterations": self.expert.max_iterations,
        }
        for key, value in positive.items():
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ConfigError(f"{key} must be a positive number, got {value!r}")
        if self.track.width_m >= 2 * self.track.radius_m:
            raise ConfigError(
                f"track.width_m ({self.track.width_m}) must be less than twice track.radius_m "
                f"({self.track.radius_m})")
        if self.inference not in INFERENCE_RUNTIMES:
            raise ConfigError(f"inference must be one of {INFERENCE_RUNTIMES}, got "
                              f"{self.inference!r}")
        if self.initial_speed_mps < 0:
            raise ConfigError(f"initial_speed_mps must be >= 0, got {self.initial_speed_mps}")
        if not abs(self.start_lateral_offset_m) < 0.5 * self.track.width_m:
            raise ConfigError(f"start_lateral_offset_m ({self.start_lateral_offset_m}) must put "
                              f"the car on the track: |offset| < half the width "
                              f"({0.5 * self.track.width_m})")
        return self


def load_config(path=None, **overrides):
    """Returns a validated Config from a YAML file (or the defaults when path is None).

    ``overrides`` replace top-level fields after loading (e.g. ``seed=3``).
    """
    config = Config()
    if path is not None:
        path = Path(path)
        if not path.is_file():
            raise ConfigError(f"config file not found: {path}")
        from pydrake.common.yaml import yaml_load_typed  # Here: learning/ runs without Drake.
        try:
            config = yaml_load_typed(schema=Config, filename=str(path))
        except YAML_ERRORS as e:
            message = " ".join(str(e).split())
            raise ConfigError(f"invalid config {path}: {message}") from None
    config = dataclasses.replace(config, **overrides)
    return config.validate()
