"""Timing benchmarks of the world and the expert; ``ebnn-drake bench`` prints them as JSON.

Timings are wall-clock on whatever machine runs them (named in the output): compare ratios,
not absolute numbers, across machines.
"""

import os
import platform
import tempfile
from functools import partial

import numpy as np

from ebnn_drake.camera_scene import build_camera_scene, measure_render_ms, render
from ebnn_drake.config import LEARNERS, TICK_S
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.learning.timing import matmul_gflops, timings_ms
from ebnn_drake.run import drive
from ebnn_drake.track import OvalTrack


def machine():
    return (f"{platform.node()} ({platform.processor() or platform.machine()}, "
            f"{os.cpu_count()} cpus, load {os.getloadavg()[0]:.2f})")


def _percentiles(name, values):
    values = np.asarray(values, dtype=float)
    return {f"{name}_p50": float(np.percentile(values, 50)),
            f"{name}_p99": float(np.percentile(values, 99)), f"{name}_n": int(values.size)}


# Issue #10's goals: (figure, "<=" or ">=", target). Each benchmark reports how its figures
# stand against them ("goals"); a goal not met says by what factor it falls short.
GOALS = {
    "ddp_solve_ms_p50": ("<=", 1.0), "ddp_solve_ms_p99": ("<=", 3.0),
    "expert_realtime_factor": (">=", 10.0),
    "ensemble_tick_ms_p50": ("<=", 6.0), "fraction_of_matmul": (">=", 0.2),
    "ensemble_realtime_factor": (">=", 5.0),
}


def goals(result):
    """{figure: {target, measured, met, shortfall}} for the GOALS figures in ``result``;
    shortfall is how many times too slow (or too low) a figure that misses its goal is."""
    out = {}
    for name, (sense, target) in GOALS.items():
        if name in result:
            value = result[name]
            met = value <= target if sense == "<=" else value >= target
            out[name] = {"target": f"{sense} {target:g}", "measured": value, "met": bool(met),
                         "shortfall": 1.0 if met else (value / target if sense == "<=" else
                                                       target / value)}
    return out


def run_benchmark(config, quick=False):
    """DDP solve times and realtime factor from an expert drive with both cameras rendering
    every tick, plus per-frame render times; ``realtime_factor_bound`` is what the tick's
    rendering and DDP solve alone would allow (50 ms over two renders plus a solve, p50)."""
    laps = 1 if quick else 3
    with tempfile.TemporaryDirectory() as out:
        summary, solve_ms = drive(config, "expert", laps, out_dir=out, progress=False,
                                  replay=False, return_solve_times=True)
    render_ms = measure_render_ms(50 if quick else 300, config)
    result = {
        "machine": machine(),
        **_percentiles("ddp_solve_ms", solve_ms),
        **_percentiles("render_ms", render_ms),
        "expert_realtime_factor": summary["realtime_factor"],
        "expert_realtime_factor_bound": 1e3 * TICK_S / (2 * np.percentile(render_ms, 50)
                                                        + np.percentile(solve_ms, 50)),
        "expert_laps": laps,
        "expert_mean_speed_mps": summary["mean_speed_mps"],
        "expert_rms_lateral_error_m": summary["rms_lateral_error_m"],
        "ddp_breakdown": ddp_breakdown(config, 50 if quick else 400),
    }
    return {**result, "goals": goals(result)}


def ddp_breakdown(config, solves):
    """Where a warm DDP solve's time goes, the measured limit under its goal: ``solves`` warm
    solves along a lap at speed (each from the previous plan's next state), then one
    iteration's kernels timed alone on the last plan, and the model evaluations a solve
    makes: vehicle steps (RK4, ``substeps`` each) and step Jacobians, at this machine's time
    per evaluation."""
    from ebnn_drake import ddp
    from ebnn_drake.dynamics import vehicle_step

    solver = ddp.DdpSolver(config)
    x = solver.track.start_state(config.target_speed_mps)
    solver.solve(x)  # The cold start.
    solve_ms, iterations = [], []
    for _ in range(solves):
        x = solver.plan.states[1]
        solve_ms += timings_ms(partial(solver.solve, x), 1, warmup=0)
        iterations.append(solver.iterations)
    (X, U, _), c = solver.plan, solver.cost_params
    model = solver._params, TICK_S, solver.substeps
    A, B = ddp._jacobians(X, U, *model)
    lx, lxx = ddp._cost_derivatives(X, c)
    _, k, K = ddp._backward_pass(A, B, lx, lxx, U, c.control, 0.0)
    kernels = {
        "jacobians": lambda: ddp._jacobians(X, U, *model),
        "cost_derivatives": lambda: ddp._cost_derivatives(X, c),
        "backward_pass": lambda: ddp._backward_pass(A, B, lx, lxx, U, c.control, 0.0),
        "line_search_rollouts": lambda: ddp._rollout(x, X, U, k, K, solver.alphas, *model, c),
    }
    iteration_ms = {n: float(np.median(timings_ms(f, 200))) for n, f in kernels.items()}
    rows = np.repeat(X[:-1], 100, axis=0)
    step_us = 1e3 * float(np.median(timings_ms(
        lambda: vehicle_step(rows, np.repeat(U, 100, axis=0), *model), 50))) / len(rows)
    horizon = solver.horizon
    jacobian_us = 1e3 * iteration_ms["jacobians"] / horizon  # One per step of the horizon.
    # Per iteration: a step Jacobian at every step of the horizon and a rollout per
    # line-search step size; per solve one more rollout (the warm start's).
    steps_per_solve = horizon * (1 + float(np.mean(iterations)) * len(solver.alphas))
    jacobians_per_solve = horizon * float(np.mean(iterations))
    return {"solves": solves, "solve_ms_p50": float(np.percentile(solve_ms, 50)),
            "iterations_mean": float(np.mean(iterations)), "iteration_ms": iteration_ms,
            "vehicle_step_us": step_us, "step_jacobian_us": jacobian_us,
            "vehicle_steps_per_iteration": horizon * len(solver.alphas),
            "step_jacobians_per_iteration": horizon,
            "vehicle_steps_per_solve": steps_per_solve,
            "model_ms_per_solve": 1e-3 * (step_us * steps_per_solve
                                          + jacobian_us * jacobians_per_solve)}


def conv_kernel_gflops(model, n_mc=10, repeats=30):
    """The measured limit under a camera net's tick: GFLOP/s of each distinct c -> c 3x3
    convolution of ``model`` at its resolution (batch n_mc), alone in ONNX Runtime and in
    torch (channels_last), one thread; and the share of an ORT MC pass of ``model`` spent in
    its Conv nodes (ORT's own profiler)."""
    import io
    import json
    import warnings

    import onnxruntime as ort
    import torch

    from ebnn_drake.learning.onnx_inference import OnnxMcPredictor, export_onnx, observation_example

    image = observation_example(model)
    shapes = set()
    hooks = [m.register_forward_hook(lambda m, i, o: shapes.add(tuple(i[0].shape[1:])))
             for m in model.modules() if isinstance(m, torch.nn.Conv2d)
             and m.in_channels == m.out_channels]
    with torch.inference_mode():
        model(image)
    for h in hooks:
        h.remove()
    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    kernels, previous = {}, torch.get_num_threads()
    torch.set_num_threads(1)
    for c, height, width in sorted(shapes, key=lambda shape: -shape[1]):
        conv, x = torch.nn.Conv2d(c, c, 3, padding=1), torch.randn(n_mc, c, height, width)
        buffer = io.BytesIO()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # The TorchScript exporter's deprecation notice.
            torch.onnx.export(conv, (x,), buffer, dynamo=False)
        session = ort.InferenceSession(buffer.getvalue(), options,
                                       providers=["CPUExecutionProvider"])
        feed = {session.get_inputs()[0].name: x.numpy()}
        x_last = x.contiguous(memory_format=torch.channels_last)
        with torch.inference_mode():
            ms = {"onnx": np.median(timings_ms(partial(session.run, None, feed), repeats)),
                  "torch": np.median(timings_ms(partial(conv, x_last), repeats))}
        flops = 2 * 9 * c * c * height * width * n_mc
        kernels[f"{c}ch {height}x{width}"] = {k: flops / (v * 1e-3) / 1e9 for k, v in ms.items()}
    torch.set_num_threads(previous)
    options.enable_profiling = True
    options.profile_file_prefix = os.path.join(tempfile.gettempdir(), "ebnn_drake_ort")
    predictor = OnnxMcPredictor([model], n_mc, n_threads=1)
    predictor.session = ort.InferenceSession(export_onnx([model], n_mc), options,
                                             providers=["CPUExecutionProvider"])
    for _ in range(repeats):
        predictor.outputs([image[0].numpy()])
    profile = predictor.session.end_profiling()
    with open(profile) as f:
        nodes = [e for e in json.load(f) if e.get("cat") == "Node"]
    os.remove(profile)
    conv = sum(e["dur"] for e in nodes if e["args"].get("op_name") == "Conv")
    return {"conv_gflops_by_shape": kernels,
            "camera_conv_share_of_onnx_pass": conv / sum(e["dur"] for e in nodes)}


def run_ensemble_benchmark(config, models_dir, quick=False, n_mc=10):
    """The ensemble's tick: latency of the three BnnPolicy updates (each with its feature
    density where the learner has one, as in the loop) plus the selection, on rendered camera
    frames and GPS along the lap, in each inference runtime (torch and ONNX Runtime, in
    alternating rounds of 10 ticks in this one process: the ratio is what carries across
    machines and loads), and per learner; its FLOPs (the nominal count of n_MC repeated passes)
    against this machine's matmul GFLOP/s; and the closed-loop realtime factor of an ensemble
    drive (cameras rendering) in the config's runtime, whose tick figures are also the
    top-level ``ensemble_tick_ms_*``, with the bound that rendering two frames and the tick
    alone would allow."""
    from ebnn_drake.builder import gps_observation, load_densities
    from ebnn_drake.config import INFERENCE_RUNTIMES
    from ebnn_drake.learning.inference import INFERENCE_THREADS, set_threads, threads
    from ebnn_drake.learning.models import conv_linear_flops
    from ebnn_drake.systems.bnn_policy import BnnPolicy
    from ebnn_drake.systems.min_variance_selector import SelectorConfig, initial_memory, select

    set_threads(INFERENCE_THREADS)
    models = load_models(models_dir, LEARNERS)
    densities = load_densities(models_dir, LEARNERS)
    policies = {runtime: {n: BnnPolicy(m, n_mc, runtime, density=densities.get(n))
                          for n, m in models.items()} for runtime in INFERENCE_RUNTIMES}
    track, diagram = OvalTrack(config.track), build_camera_scene(config)
    context = diagram.CreateDefaultContext()
    observations = []
    for s in np.linspace(0.0, track.lap_length, 20, endpoint=False):
        state = track.start_state(config.target_speed_mps, s)
        observations.append({"gps": gps_observation(models["gps"], state, config.track), **{
            k: v.copy() for k, v in render(diagram, context, state).items()}})
    selector, memory, tick = SelectorConfig(fail_safe="off"), initial_memory(3), [0]
    thresholds = selector.thresholds(LEARNERS)

    def one_tick(runtime):
        obs = observations[tick[0] % len(observations)]
        tick[0] += 1
        out = [policies[runtime][n].predict(obs[n]) for n in LEARNERS]
        select(np.array([o["control"] for o in out]), np.array([o["variance"] for o in out]), memory,
               selector, thresholds)

    def one_learner(runtime, name):
        tick[0] += 1
        policies[runtime][name].predict(observations[tick[0] % len(observations)][name])

    latency = {runtime: [] for runtime in INFERENCE_RUNTIMES}
    per_learner = {runtime: {n: [] for n in LEARNERS} for runtime in INFERENCE_RUNTIMES}
    for _ in range(3 if quick else 30):
        for runtime in INFERENCE_RUNTIMES:
            latency[runtime] += timings_ms(lambda r=runtime: one_tick(r), 10, warmup=1)
            for n in LEARNERS:
                per_learner[runtime][n] += timings_ms(lambda r=runtime, n=n: one_learner(r, n),
                                                      3, warmup=0)
    flops = sum(conv_linear_flops(models[n], np.shape(observations[0][n])) * n_mc
                for n in LEARNERS)
    peak = matmul_gflops()
    runtimes = {}
    for runtime, times in latency.items():
        achieved = flops / (np.percentile(times, 50) * 1e-3) / 1e9
        runtimes[runtime] = {**_percentiles("tick_ms", times), "achieved_gflops": achieved,
                             "fraction_of_matmul": achieved / peak,
                             "learner_ms_p50": {n: float(np.percentile(t, 50))
                                                for n, t in per_learner[runtime].items()}}
    used = runtimes[config.inference]
    render_ms = float(np.percentile(measure_render_ms(30 if quick else 100, config), 50))
    with tempfile.TemporaryDirectory() as out:
        summary = drive(config, "ensemble", 1 if quick else 2, out_dir=out, models_dir=models_dir,
                        progress=False, replay=False)
    result = {
        "machine": machine(), "n_mc": n_mc, "inference": config.inference,
        "threads": threads(INFERENCE_THREADS),  # Intra-op, torch's and ONNX Runtime's.
        "densities": sorted(densities),
        "ensemble_tick_ms_p50": used["tick_ms_p50"], "ensemble_tick_ms_p99": used["tick_ms_p99"],
        "gflop_per_tick": flops / 1e9, "achieved_gflops": used["achieved_gflops"],
        "matmul_1024_gflops": peak, "fraction_of_matmul": used["fraction_of_matmul"],
        "runtimes": runtimes,
        "torch_over_onnx_tick_p50": runtimes["torch"]["tick_ms_p50"]
        / runtimes["onnx"]["tick_ms_p50"],
        "render_ms_p50": render_ms,
        "camera_kernels": conv_kernel_gflops(models["left"], n_mc, 10 if quick else 30),
        "ensemble_realtime_factor": summary["realtime_factor"],
        "ensemble_realtime_factor_bound": 1e3 * TICK_S / (2 * render_ms + used["tick_ms_p50"]),
        "ensemble_laps": summary["laps_completed"], "ensemble_crashed": summary["crashed"],
    }
    return {**result, "goals": goals(result)}
