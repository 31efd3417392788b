"""Builder helpers: each adds one component to a DiagramBuilder and wires it.

The diagram scripts in ``diagrams/`` and the CLI compose these, so the wiring of the picture in
docs/design.md §1 lives here once::

    builder = DiagramBuilder()
    world = add_world(builder, config, scenario)          # plant, sensors, faults, monitor
    expert = add_expert(builder, world)                   # or a learner / the ensemble
    connect_controller(builder, world, expert.GetOutputPort("control"))
    logs = add_logs(builder, world, {"control": expert.GetOutputPort("control")})

``add_controller`` adds and connects any controller by name (the expert, one learner or the
ensemble, the learners loaded from a models directory), as ``ebnn-drake drive`` does.
"""

from dataclasses import dataclass

import numpy as np
import torch
from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams, Role, SceneGraph
from pydrake.systems.primitives import (
    Adder,
    ConstantVectorSource,
    LogVectorOutput,
    Multiplexer,
)

from ebnn_drake.config import LEARNERS, TICK_S, ConfigError
from ebnn_drake.faults import SENSORS, load_scenario
from ebnn_drake.learning.calibration import fail_safe_thresholds
from ebnn_drake.learning.checkpoint import learner_directories, load_models
from ebnn_drake.learning.density import FeatureDensity
from ebnn_drake.learning.inference import DEFAULT_N_MC, INFERENCE_THREADS, set_threads
from ebnn_drake.learning.models import MAP_SIZE
from ebnn_drake.systems.bnn_policy import OUTPUTS, BnnPolicy
from ebnn_drake.systems.camera_sensor import CAMERA_SIDES, CameraSensor
from ebnn_drake.systems.fail_safe_steering import FailSafeSteering
from ebnn_drake.systems.fault_schedule import FaultSchedule
from ebnn_drake.systems.frame_change_monitor import FrameChangeMonitor
from ebnn_drake.systems.gps_innovation_monitor import GpsInnovationMonitor
from ebnn_drake.systems.gps_sensor import GpsSensor
from ebnn_drake.systems.image_log_sink import ImageLogSink
from ebnn_drake.systems.lap_monitor import LapMonitor
from ebnn_drake.systems.learner_cross_check import LearnerCrossCheck
from ebnn_drake.systems.min_variance_selector import MinVarianceSelector, SelectorConfig
from ebnn_drake.systems.mpc_ddp_expert import MpcDdpExpert
from ebnn_drake.systems.reading_history import ReadingHistory
from ebnn_drake.systems.track_departure_monitor import TrackDepartureMonitor
from ebnn_drake.systems.vehicle_geometry import VehicleGeometry
from ebnn_drake.systems.vehicle_plant import VehiclePlant
from ebnn_drake.track import OvalTrack, track_map

CONTROLLERS = ("expert", *LEARNERS, "ensemble")

@dataclass
class World:
    """The systems of the simulated world, for wiring controllers and loggers to."""

    config: object
    track: OvalTrack
    scenario: object
    plant: VehiclePlant
    scene_graph: SceneGraph
    geometry: VehicleGeometry
    lap_monitor: LapMonitor
    faults: FaultSchedule
    gps: GpsSensor
    cameras: dict


def add_vehicle(builder, config, track):
    """The car, starting at rest (or at ``initial_speed_mps``) at ``start_progress_m`` along
    the track (0: the start line), offset from the centre line by the config's
    ``start_lateral_offset_m`` (to the left) and ``start_heading_offset_rad``."""
    start = track.start_state(config.initial_speed_mps, config.start_progress_m,
                              config.start_lateral_offset_m, config.start_heading_offset_rad)
    plant = builder.AddNamedSystem("vehicle", VehiclePlant(config.vehicle, start))
    return plant


def add_scene(builder, state_port, config):
    """SceneGraph plus the car and track geometry, the car posed from `state_port` (None leaves
    the geometry's ``state`` input for the caller to connect or export)."""
    scene_graph = builder.AddNamedSystem("scene_graph", SceneGraph())
    geometry = VehicleGeometry.AddToBuilder(
        builder, state_port, scene_graph, config.track, config.vehicle)
    return scene_graph, geometry


def add_gps(builder, plant, track, config, name="gps", noise=True):
    gps = builder.AddNamedSystem(name, GpsSensor(track, config.gps, config.seed, noise=noise))
    builder.Connect(plant.GetOutputPort("state"), gps.GetInputPort("state"))
    return gps


def add_cameras(builder, scene_graph, geometry, config, supersample=1):
    """Left and right cameras on the car (dict side -> CameraSensor)."""
    return {side: CameraSensor.AddToBuilder(
        builder, scene_graph, geometry.car_frame_id(), side, config.cameras, config.seed,
        supersample) for side in CAMERA_SIDES}


def add_lap_monitor(builder, plant, track):
    monitor = builder.AddNamedSystem("lap_monitor", LapMonitor(track))
    builder.Connect(plant.GetOutputPort("state"), monitor.GetInputPort("state"))
    return monitor


def add_fault_schedule(builder, scenario, lap_monitor, sensors):
    """Drives each sensor's ``fault`` port (sensors: dict name -> system) from the scenario."""
    faults = builder.AddNamedSystem("fault_schedule", FaultSchedule(scenario))
    builder.Connect(lap_monitor.GetOutputPort("progress"), faults.GetInputPort("lap_progress"))
    for name, sensor in sensors.items():
        builder.Connect(faults.GetOutputPort(f"{name}_fault"), sensor.GetInputPort("fault"))
    return faults


def add_world(builder, config, scenario="clean"):
    """Everything but the controller: plant, geometry, GPS, cameras, faults, lap monitor."""
    track = OvalTrack(config.track)
    scenario = load_scenario(scenario) if isinstance(scenario, str) else scenario
    plant = add_vehicle(builder, config, track)
    scene_graph, geometry = add_scene(builder, plant.GetOutputPort("state"), config)
    gps = add_gps(builder, plant, track, config)
    cameras = add_cameras(builder, scene_graph, geometry, config)
    lap_monitor = add_lap_monitor(builder, plant, track)
    faults = add_fault_schedule(builder, scenario, lap_monitor, {"gps": gps, **cameras})
    return World(config, track, scenario, plant, scene_graph, geometry, lap_monitor, faults,
                 gps, cameras)


def add_expert(builder, world):
    """The MPC-DDP expert, reading the clean state (docs/design.md §2)."""
    expert = builder.AddNamedSystem("expert", MpcDdpExpert(world.config))
    builder.Connect(world.plant.GetOutputPort("state"), expert.GetInputPort("state"))
    return expert


def connect_controller(builder, world, control_port):
    builder.Connect(control_port, world.plant.GetInputPort("control"))


def add_meshcat(builder, world, meshcat):
    """A MeshcatVisualizer of the illustration geometry, publishing at 20 Hz."""
    params = MeshcatVisualizerParams(publish_period=TICK_S, role=Role.kIllustration)
    return MeshcatVisualizer.AddToBuilder(builder, world.scene_graph, meshcat, params)


@dataclass
class Logs:
    """The 20 Hz logs of a run: VectorLogSinks by name, the names that log a controller's
    held output (see simulation.tick_logs), and the ImageLogSink of the cameras."""

    vectors: dict
    controls: tuple
    images: ImageLogSink


def add_logs(builder, world, controls, keep_images=False, on_images=None):
    """20 Hz logs of the state, GPS, faults (scheduled, present, deviation), progress and
    `controls` (dict name -> held output port of a controller; usually {"control": the port
    driving the plant}), plus the ImageLogSink that keeps both cameras rendering every tick."""
    ports = {
        "state": world.plant.GetOutputPort("state"),
        "gps": world.gps.GetOutputPort("gps"),
        **controls,
        "progress": world.lap_monitor.GetOutputPort("progress"),
        "frenet": world.lap_monitor.GetOutputPort("frenet"),
        **{f"{name}_{output}": sensor.GetOutputPort(output)
           for name, sensor in {"gps": world.gps, **world.cameras}.items()
           for output in ("fault_present", "fault_deviation")},
        **{f"{sensor}_fault": world.faults.GetOutputPort(f"{sensor}_fault")
           for sensor in SENSORS},
    }
    vectors = {name: LogVectorOutput(port, builder, TICK_S) for name, port in ports.items()}
    images = builder.AddNamedSystem(
        "image_log", ImageLogSink(list(world.cameras), keep=keep_images, on_tick=on_images))
    for side, camera in world.cameras.items():
        builder.Connect(camera.GetOutputPort("image"), images.GetInputPort(side))
    return Logs(vectors, tuple(controls), images)


def observation_port(world, learner):
    """The sensor output a learner reads: GPS vector or a camera image."""
    return world.gps.GetOutputPort("gps") if learner == "gps" else \
        world.cameras[learner].GetOutputPort("image")


def add_policy(builder, world, learner, model, n_mc=DEFAULT_N_MC, density=None):
    """A BnnPolicy named after its learner, reading its sensor (through a ReadingHistory
    named ``<learner>_history`` for a learner with temporal context; a GPS learner that reads
    the track gets the world's oval after the fix, from a ConstantVectorSource
    ``<learner>_track_map``), its MC inference in the
    config's runtime (``inference``; the ONNX noise seeded by the config's seed and the
    learner), with its FeatureDensity ``density`` if given (and, with the config's
    ``density_variance``, its out-of-distribution variance)."""
    seed = [world.config.seed, LEARNERS.index(learner)]
    policy = builder.AddNamedSystem(
        f"{learner}_policy", BnnPolicy(model, n_mc, world.config.inference, seed, density,
                                       world.config.density_variance))
    observation = observation_port(world, learner)
    if model.track_input:
        source = builder.AddNamedSystem(f"{learner}_track_map", ConstantVectorSource(
            track_map(world.config.track)))
        with_map = builder.AddNamedSystem(f"{learner}_with_map", Multiplexer([
            observation.size(), MAP_SIZE]))
        builder.Connect(observation, with_map.get_input_port(0))
        builder.Connect(source.get_output_port(), with_map.get_input_port(1))
        observation = with_map.get_output_port(0)
    if model.readings > 1:
        history = builder.AddNamedSystem(f"{learner}_history", ReadingHistory(
            model.reading_shape, model.readings, np.float64 if learner == "gps" else np.uint8))
        builder.Connect(observation, history.GetInputPort("reading"))
        observation = history.GetOutputPort("history")
    builder.Connect(observation, policy.GetInputPort("observation"))
    return policy


@dataclass
class Ensemble:
    """The systems add_ensemble added, and the port whose control drives the car."""

    policies: dict
    selector: MinVarianceSelector
    monitors: dict  # Empty without monitors.
    departure: object  # The TrackDepartureMonitor, or None.
    cross_check: object  # The LearnerCrossCheck, or None.
    control: object  # The selector's control, or FailSafeSteering's (stop_steering "track").


def add_ensemble(builder, world, models, selector_config=None, n_mc=DEFAULT_N_MC,
                 calibrated=None, densities=None):
    """One BnnPolicy per learner in `models` (dict learner -> model, with its FeatureDensity
    from `densities` where given) feeding a MinVarianceSelector (with the learners'
    `calibrated` fail-safe thresholds, dict learner -> variance), if the selector config
    enables them a monitor per sensor (and with ``departure_fraction`` a TrackDepartureMonitor
    on the GPS monitor's estimate, stopping the car: the selector's ``departing`` input, or
    with ``departure_counts_as_distrust`` every learner's flags; its ``too_fast`` the
    selector's with ``departure_grip_action`` "brake"), with ``cross_check_sigmas`` a
    LearnerCrossCheck between those flags and the selector, and with ``stop_steering`` "track"
    (and a GPS learner) a FailSafeSteering after the selector, on the GPS monitor's estimate
    where there is one; returns the Ensemble. With the config's density
    gate every learner needs a density (the GPS learner's gates it only with
    ``density_gate_gps`` or without the GPS monitor; its density is still output)."""
    config = selector_config or SelectorConfig()
    densities = densities or {}
    if config.density_gate and set(models) - set(densities):
        raise ConfigError(f"the density gate needs the feature density of "
                          f"{sorted(set(models) - set(densities))}: run `ebnn-drake calibrate`")
    policies = {learner: add_policy(builder, world, learner, model, n_mc,
                                    densities.get(learner))
                for learner, model in models.items()}
    selector = builder.AddNamedSystem(
        "selector", MinVarianceSelector(list(policies), config, calibrated))
    for learner, policy in policies.items():
        for name in ("control", "variance"):
            builder.Connect(policy.GetOutputPort(name),
                            selector.GetInputPort(f"{learner}_{name}"))
    monitors = add_monitors(builder, world, list(policies), config.monitors) \
        if config.monitors.enabled else {}
    departure = None
    if "gps" in monitors and config.monitors.departure_fraction > 0:
        departure = builder.AddNamedSystem("departure_monitor", TrackDepartureMonitor(
            world.track, config.monitors, world.config.vehicle, config.stop_throttle))
        builder.Connect(monitors["gps"].GetOutputPort("estimate"),
                        departure.GetInputPort("estimate"))
    cross_check = builder.AddNamedSystem("cross_check", LearnerCrossCheck(
        list(policies), config, selector.fail_safe_thresholds)) \
        if config.cross_check_sigmas > 0 else None
    for learner, policy in policies.items():
        gated = config.density_gate and (
            learner != "gps" or config.density_gate_gps or learner not in monitors)
        flags = ([monitors[learner].GetOutputPort("suspect")] if monitors else []) + (
            [policy.GetOutputPort("out_of_distribution")] if gated else []) + (
            [departure.GetOutputPort("departing")]
            if departure and config.departure_counts_as_distrust else [])
        if len(flags) > 1:  # Either flag makes the learner suspect: their sum is above 0.5.
            adder = builder.AddNamedSystem(f"{learner}_flags", Adder(len(flags), 1))
            for i, flag in enumerate(flags):
                builder.Connect(flag, adder.get_input_port(i))
            flags = [adder.get_output_port()]
        if flags:
            builder.Connect(flags[0], (cross_check or selector).GetInputPort(f"{learner}_suspect"))
        if cross_check:
            for name in ("control", "variance"):
                builder.Connect(policy.GetOutputPort(name),
                                cross_check.GetInputPort(f"{learner}_{name}"))
            builder.Connect(cross_check.GetOutputPort(f"{learner}_suspect"),
                            selector.GetInputPort(f"{learner}_suspect"))
    if departure and not config.departure_counts_as_distrust:
        builder.Connect(departure.GetOutputPort("departing"), selector.GetInputPort("departing"))
    if departure and config.monitors.departure_grip_action == "brake":
        builder.Connect(departure.GetOutputPort("too_fast"), selector.GetInputPort("too_fast"))
    control = selector.GetOutputPort("control")
    from_estimate = "gps" in monitors
    if config.stop_steering == "track" and "gps" in policies:
        steering = builder.AddNamedSystem("fail_safe_steering", FailSafeSteering(
            world.track, world.config.vehicle, from_estimate))
        for name in ("control", "selected"):
            builder.Connect(selector.GetOutputPort(name), steering.GetInputPort(name))
        if from_estimate:
            builder.Connect(monitors["gps"].GetOutputPort("estimate"),
                            steering.GetInputPort("estimate"))
        else:
            builder.Connect(selector.GetOutputPort("gps_trusted"),
                            steering.GetInputPort("gps_trusted"))
            builder.Connect(observation_port(world, "gps"), steering.GetInputPort("gps"))
        control = steering.GetOutputPort("control")
    if "gps" in monitors:  # It carries the last fix it passed through the applied control.
        builder.Connect(control, monitors["gps"].GetInputPort("control"))
    return Ensemble(policies, selector, monitors, departure, cross_check, control)


def add_monitors(builder, world, learners, monitor_config):
    """A GpsInnovationMonitor or FrameChangeMonitor on each learner's sensor (dict learner ->
    monitor), named ``<learner>_monitor``; the caller connects the GPS monitor's ``control``
    (the control applied to the car)."""
    monitors = {}
    for learner in learners:
        system = (GpsInnovationMonitor(monitor_config, world.config.vehicle, world.config.gps)
                  if learner == "gps" else FrameChangeMonitor(monitor_config, world.config.cameras,
                                                              world.config.gps))
        monitors[learner] = builder.AddNamedSystem(f"{learner}_monitor", system)
        builder.Connect(observation_port(world, learner), system.get_input_port(0))
    if "gps" in monitors:  # The car's speed as the GPS monitor estimates it.
        for learner in set(monitors) - {"gps"}:
            builder.Connect(monitors["gps"].GetOutputPort("speed"),
                            monitors[learner].GetInputPort("speed"))
    return monitors


def calibrated_thresholds(models_dir, selector_config):
    """The fail-safe thresholds {learner: variance} stored with the learners of ``models_dir``
    (see load_models) that ``selector_config`` ranks by; None unless it asks for them."""
    if selector_config.fail_safe != "calibrated":
        return None
    return fail_safe_thresholds(learner_directories(models_dir, LEARNERS),
                                selector_config.rank_by)


def policy_logs(policies):
    """The outputs of each BnnPolicy (dict learner -> policy) to log, as ``<learner>_<output>``
    -> port: control, variance, epistemic, aleatoric, and density where it has one."""
    return {f"{learner}_{name}": policy.GetOutputPort(name)
            for learner, policy in policies.items()
            for name in (*OUTPUTS, *(("density",) if policy.density else ()))}


def gps_observation(model, fix, track_config):
    """What a GPS net takes outside a diagram: the fix, and for a net that reads the track
    the oval's map after it (what add_policy's Multiplexer gives it in the loop)."""
    return np.concatenate([fix, track_map(track_config) if model.track_input else []])


def load_densities(models_dir, learners):
    """{learner: FeatureDensity} of the learners of ``models_dir`` that have one."""
    densities = {learner: FeatureDensity.load(directory) for learner, directory in
                 learner_directories(models_dir, learners).items()}
    return {learner: d for learner, d in densities.items() if d is not None}


def add_controller(builder, world, controller, models_dir=None, selector_config=None,
                   n_mc=DEFAULT_N_MC, inference_threads=INFERENCE_THREADS):
    """Adds the named controller (one of CONTROLLERS) and connects it to the plant; the
    learners come from ``models_dir`` (see learning.checkpoint.load_models). Returns (the held
    outputs to log, dict name -> port, with "control" the one driving the plant; the main
    system: the expert, the policy or the selector)."""
    if controller not in CONTROLLERS:
        raise ConfigError(f"unknown controller {controller!r}; choose from {CONTROLLERS}")
    if controller == "expert":
        system = add_expert(builder, world)
        logged = {"control": system.GetOutputPort("control")}
    else:
        set_threads(inference_threads)
        torch.manual_seed(world.config.seed)  # The dropout masks: a seeded run repeats.
        learners = LEARNERS if controller == "ensemble" else [controller]
        models = load_models(models_dir, learners)
        densities = load_densities(models_dir, learners)
        if controller == "ensemble":
            selector_config = selector_config or SelectorConfig()
            ensemble = add_ensemble(
                builder, world, models, selector_config, n_mc,
                calibrated_thresholds(models_dir, selector_config), densities)
            policies, system = ensemble.policies, ensemble.selector
            logged = {"control": ensemble.control, "selected": system.GetOutputPort("selected"),
                      **{f"{n}_suspect": m.GetOutputPort("suspect")
                         for n, m in ensemble.monitors.items()},
                      **({name: ensemble.departure.GetOutputPort(name)
                          for name in ("departing", "too_fast")} if ensemble.departure else {}),
                      **({"gps_estimate": ensemble.monitors["gps"].GetOutputPort("estimate")}
                         if "gps" in ensemble.monitors else {}),
                      **({f"{n}_disagreement": ensemble.cross_check.GetOutputPort(
                          f"{n}_disagreement") for n in models} if ensemble.cross_check else {}),
                      **{f"{n}_trusted": system.GetOutputPort(f"{n}_trusted") for n in models}}
        else:
            system = add_policy(builder, world, controller, models[controller], n_mc,
                                densities.get(controller))
            policies = {controller: system}
            logged = {"control": system.GetOutputPort("control")}
        logged.update(policy_logs(policies))
    connect_controller(builder, world, logged["control"])
    return logged, system
