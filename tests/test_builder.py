"""The builder helpers wire each component to the right ports (read off the built diagram)."""

import numpy as np
import pytest

from ebnn_drake import builder as b
from ebnn_drake.config import LEARNERS, ConfigError, MonitorConfig
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.simulation import producer_of
from ebnn_drake.systems.min_variance_selector import SelectorConfig


def source(name, port):
    """What producer_of says of output `port` of the system `name`."""
    return f"{name!r} (output {port!r})"


def test_world_sensors_read_the_plant_and_their_own_fault(world_builder):
    builder, world = world_builder
    diagram = builder.Build()
    state = source("vehicle", "state")
    for system in (world.gps, world.lap_monitor, world.geometry):
        assert producer_of(diagram, system, "state") == state
    assert producer_of(diagram, world.faults, "lap_progress") == source("lap_monitor", "progress")
    assert producer_of(diagram, world.gps, "fault") == source("fault_schedule", "gps_fault")
    for side, camera in world.cameras.items():
        assert camera.get_name() == f"{side}_camera"
        assert producer_of(diagram, camera, "fault") == source("fault_schedule", f"{side}_fault")
    assert producer_of(diagram, world.plant, "control") == "an unconnected port"


def test_each_policy_reads_its_own_sensor_and_feeds_its_own_selector_inputs(
        world_builder, tiny_models):
    builder, world = world_builder
    plain = SelectorConfig(density_gate=False, monitors=MonitorConfig(enabled=False))
    ensemble = b.add_ensemble(
        builder, world, load_models(tiny_models, LEARNERS), plain,
        calibrated=b.calibrated_thresholds(tiny_models, plain))
    diagram = builder.Build()
    policies, selector = ensemble.policies, ensemble.selector
    assert producer_of(diagram, policies["gps"], "observation") == source("gps", "gps")
    for side in ("left", "right"):
        assert producer_of(diagram, policies[side], "observation") == source(f"{side}_camera", "image")
    for learner in LEARNERS:
        for port in ("control", "variance"):
            assert producer_of(diagram, selector, f"{learner}_{port}") == source(
                f"{learner}_policy", port)
    steering = diagram.GetSubsystemByName("fail_safe_steering")  # The stop's steering.
    for port, producer in (("control", source("selector", "control")),
                           ("selected", source("selector", "selected")),
                           ("gps_trusted", source("selector", "gps_trusted")),
                           ("gps", source("gps", "gps"))):
        assert producer_of(diagram, steering, port) == producer
    assert ensemble.control == steering.GetOutputPort("control")


def test_a_gps_learner_that_reads_the_track_gets_the_worlds_oval_after_the_fix(world_builder):
    from ebnn_drake.learning.models import build_model, model_spec
    builder, world = world_builder
    model = build_model(model_spec("gps", "tiny", track="input")).requires_grad_(False)
    policy = b.add_policy(builder, world, "gps", model)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    observation = policy.GetInputPort("observation").Eval(
        policy.GetMyContextFromRoot(context))
    fix = world.gps.GetOutputPort("gps").Eval(world.gps.GetMyContextFromRoot(context))
    track = world.config.track
    assert np.array_equal(observation, np.r_[fix, track.straight_length_m, track.radius_m,
                                             track.width_m], equal_nan=True)


@pytest.mark.parametrize("monitors, gate_gps", [(False, False), (True, False), (True, True)])
def test_the_density_gate_flags_a_learner_alone_or_with_its_monitor(
        world_builder, tiny_models, monitors, gate_gps):
    builder, world = world_builder
    config = SelectorConfig(density_gate=True, density_gate_gps=gate_gps,
                            monitors=MonitorConfig(enabled=monitors, departure_fraction=0.0))
    selector = b.add_ensemble(
        builder, world, load_models(tiny_models, LEARNERS), config,
        calibrated=b.calibrated_thresholds(tiny_models, config),
        densities=b.load_densities(tiny_models, LEARNERS)).selector
    diagram = builder.Build()
    for learner in LEARNERS:
        flag = producer_of(diagram, selector, f"{learner}_suspect")
        if monitors and learner == "gps" and not gate_gps:  # The monitor's flag alone.
            assert flag == source("gps_monitor", "suspect")
        elif monitors:  # Either flag: their sum.
            assert flag == source(f"{learner}_flags", "sum")
            adder = diagram.GetSubsystemByName(f"{learner}_flags")
            assert {producer_of(diagram, adder, f"u{i}") for i in range(2)} == {
                source(f"{learner}_monitor", "suspect"),
                source(f"{learner}_policy", "out_of_distribution")}
        else:
            assert flag == source(f"{learner}_policy", "out_of_distribution")


def test_the_density_gate_without_densities_is_a_config_error(world_builder, tiny_models):
    builder, world = world_builder
    with pytest.raises(ConfigError, match="feature density of \\['gps'\\].*calibrate"):
        b.add_ensemble(builder, world, load_models(tiny_models, LEARNERS),
                       SelectorConfig(density_gate=True, fail_safe="off"),
                       densities=b.load_densities(tiny_models, ["left", "right"]))


@pytest.mark.parametrize("controller, driver, logged", [
    ("expert", source("expert", "control"), {"control"}),
    ("left", source("left_policy", "control"),
     {"control", "left_control", "left_variance", "left_epistemic", "left_aleatoric",
      "left_density"}),
    ("ensemble", source("fail_safe_steering", "control"),
     {"control", "selected", "departing", "too_fast", "gps_estimate"} | {
         f"{n}_{o}" for n in LEARNERS for o in
                                ("control", "variance", "epistemic", "aleatoric", "density",
                                 "trusted", "suspect")}),
])
def test_add_controller_drives_the_plant_and_names_what_to_log(
        world_builder, tiny_models, controller, driver, logged):
    builder, world = world_builder
    ports, _ = b.add_controller(builder, world, controller, tiny_models)
    logs = b.add_logs(builder, world, ports)
    diagram = builder.Build()
    assert producer_of(diagram, world.plant, "control") == driver
    assert set(ports) == logged
    assert logs.controls == tuple(ports)
    assert set(logs.vectors) == logged | {
        "state", "gps", "progress", "frenet", "gps_fault_present", "left_fault_present",
        "right_fault_present", "gps_fault", "left_fault", "right_fault", "gps_fault_deviation",
        "left_fault_deviation", "right_fault_deviation"}
    for side, camera in world.cameras.items():  # The image sink keeps both cameras rendering.
        assert producer_of(diagram, logs.images, side) == source(camera.get_name(), "image")


def test_add_controller_errors(world_builder):
    builder, world = world_builder
    with pytest.raises(ConfigError, match="unknown controller 'autopilot'"):
        b.add_controller(builder, world, "autopilot")
    with pytest.raises(ConfigError, match="no models directory"):
        b.add_controller(builder, world, "gps")


@pytest.mark.parametrize("counts_as_distrust, grip_action", [
    (False, "stop"), (True, "stop"), (False, "brake")])
def test_the_departure_monitor_reads_the_gps_estimate_and_stops_the_car(
        world_builder, tiny_models, counts_as_distrust, grip_action):
    """By the selector's departing input; the rule before: in every learner's flags. With
    the grip action "brake" its too_fast flag is the selector's too_fast input."""
    builder, world = world_builder
    config = SelectorConfig(density_gate=False, departure_counts_as_distrust=counts_as_distrust,
                            monitors=MonitorConfig(enabled=True, departure_fraction=0.4,
                                                   departure_grip_action=grip_action))
    ensemble = b.add_ensemble(builder, world, load_models(tiny_models, LEARNERS), config,
                              calibrated=b.calibrated_thresholds(tiny_models, config))
    diagram = builder.Build()
    assert producer_of(diagram, ensemble.departure, "estimate") == source("gps_monitor",
                                                                          "estimate")
    departing = source("departure_monitor", "departing")
    assert producer_of(diagram, ensemble.selector, "departing") == (
        "an unconnected port" if counts_as_distrust else departing)
    assert producer_of(diagram, ensemble.selector, "too_fast") == (
        source("departure_monitor", "too_fast") if grip_action == "brake"
        else "an unconnected port")
    for learner in LEARNERS:
        flags = producer_of(diagram, ensemble.selector, f"{learner}_suspect")
        if not counts_as_distrust:
            assert flags == source(f"{learner}_monitor", "suspect")
            continue
        assert flags == source(f"{learner}_flags", "sum")
        adder = diagram.GetSubsystemByName(f"{learner}_flags")
        assert {producer_of(diagram, adder, f"u{i}") for i in range(2)} == {
            source(f"{learner}_monitor", "suspect"), departing}


def test_with_the_monitors_the_stop_steers_by_the_gps_monitors_estimate(world_builder,
                                                                      tiny_models):
    """(Without them it dead-reckons from the trusted fix:
    test_each_policy_reads_its_own_sensor_and_feeds_its_own_selector_inputs.)"""
    builder, world = world_builder
    models = load_models(tiny_models, LEARNERS)
    config = SelectorConfig(density_gate=False, monitors=MonitorConfig(enabled=True))
    ensemble = b.add_ensemble(builder, world, models, config,
                              calibrated=b.calibrated_thresholds(tiny_models, config))
    diagram = builder.Build()
    steering = diagram.GetSubsystemByName("fail_safe_steering")
    assert producer_of(diagram, steering, "estimate") == source("gps_monitor", "estimate")
    assert ensemble.control.get_system() is steering


@pytest.mark.parametrize("monitors", [True, False])
def test_the_cross_check_sits_between_the_flags_and_the_selector(world_builder, tiny_models,
                                                                 monitors):
    builder, world = world_builder
    config = SelectorConfig(density_gate=False, cross_check_sigmas=3.0,
                            monitors=MonitorConfig(enabled=monitors, departure_fraction=0))
    ensemble = b.add_ensemble(builder, world, load_models(tiny_models, LEARNERS), config,
                              calibrated=b.calibrated_thresholds(tiny_models, config))
    diagram = builder.Build()
    check = ensemble.cross_check
    for learner in LEARNERS:
        assert producer_of(diagram, ensemble.selector, f"{learner}_suspect") == source(
            "cross_check", f"{learner}_suspect")
        assert producer_of(diagram, check, f"{learner}_variance") == source(
            f"{learner}_policy", "variance")
        flags = source(f"{learner}_monitor", "suspect") if monitors else "an unconnected port"
        assert producer_of(diagram, check, f"{learner}_suspect") == flags
    np.testing.assert_array_equal(check._thresholds, ensemble.selector.fail_safe_thresholds)


@pytest.mark.parametrize("density_variance", [True, False])
def test_each_policy_adds_its_density_variance_as_the_config_says(small, tiny_models,
                                                                 density_variance):
    import dataclasses

    from pydrake.systems.framework import DiagramBuilder
    builder = DiagramBuilder()
    world = b.add_world(builder, dataclasses.replace(small, density_variance=density_variance))
    plain = SelectorConfig(density_gate=False, monitors=MonitorConfig(enabled=False))
    policies = b.add_ensemble(builder, world, load_models(tiny_models, LEARNERS), plain,
                              calibrated=b.calibrated_thresholds(tiny_models, plain),
                              densities=b.load_densities(tiny_models, LEARNERS)).policies
    assert {p.density_variance for p in policies.values()} == {density_variance}
