"""Benchmark of the learners (JSON on stdout):
``python benchmarks/learning.py [--quick] [--device cuda]``.

Per profile: training samples/s per learner (a few batches of random data), MC-dropout
inference latency (n_MC = 10, one observation) per learner and for all three per tick, and
the achieved GFLOP/s of the camera networks, next to this machine's float32 matmul GFLOP/s
measured in the same run, on the CPU or ``--device`` (GPU timings synchronised). Compare
ratios, not absolute numbers, across machines. Imports no Drake: it runs where only torch
is installed. ``goals`` has issue #10's: the paper profile's tick at >= 80% of the matmul
rate, and on a GPU all three paper-profile learners in <= 5 ms per tick.
"""

import copy
import json
import os
import platform
import sys

import numpy as np
import torch
from torch import nn
from torch.func import functional_call, stack_module_state, vmap

from ebnn_drake.learning.inference import mc_predict, moments, set_threads, torch_device
from ebnn_drake.learning.models import (
    IMAGE_SHAPE,
    LEARNERS,
    PROFILES,
    build_model,
    conv_linear_flops,
    model_spec,
)
from ebnn_drake.learning.timing import matmul_gflops, synchronized, timings_ms
from ebnn_drake.learning.train import train_step

N_MC = 10


def summary(times):
    return {"p50_ms": float(np.percentile(times, 50)), "p99_ms": float(np.percentile(times, 99)),
            "n": len(times)}


def vmapped_pair(left, right):
    """The rejected alternative to two mc_predict calls: both camera networks in one vmapped
    call (stacked parameters, independent masks); returns predict(left_image, right_image)."""
    params, buffers = stack_module_state([left, right])
    base = copy.deepcopy(left).to("meta")
    forward = vmap(lambda p, b, x: functional_call(base, (p, b), (x,)), randomness="different")

    def predict(left_image, right_image):
        x = torch.stack([left_image, right_image])[:, None].expand(2, N_MC, *left_image.shape)
        with torch.inference_mode():
            return moments(*forward(params, buffers, x))

    return predict


def random_input(learner, batch, rng, device="cpu"):
    if learner == "gps":
        x = torch.from_numpy(rng.normal(size=(batch, 7)).astype(np.float32))
    else:
        x = torch.from_numpy(rng.integers(0, 256, (batch, *IMAGE_SHAPE), dtype=np.uint8))
    return x.to(device)


def training_samples_per_s(model, learner, batch, batches, rng, device):
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-4)
    x, y = random_input(learner, batch, rng, device), torch.zeros(batch, 2, device=device)
    step = synchronized(lambda: train_step(model, optimizer, x, y, 27_500), device)
    return batch / (np.median(timings_ms(step, batches, warmup=1)) * 1e-3)


def time_by_op(model, x, flops, repeats=3):
    """Where an MC pass's time goes on the CPU (torch's profiler, self time per op): the
    shares of the convolutions, the linear layers and the rest (dropout masks, ReLU,
    pooling, copies), and the convolutions' own GFLOP/s (``flops``: theirs per pass)."""
    from torch.profiler import ProfilerActivity, profile

    mc_predict(model, x, N_MC)
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        for _ in range(repeats):
            mc_predict(model, x, N_MC)
    us = {e.key: e.self_cpu_time_total for e in prof.key_averages()}
    total = sum(us.values())
    conv = sum(t for k, t in us.items() if "convolution" in k)
    linear = sum(t for k, t in us.items() if k in ("aten::addmm", "aten::mm", "aten::bmm"))
    return {"conv_share": conv / total, "linear_share": linear / total,
            "other_share": 1.0 - (conv + linear) / total,
            "conv_gflops": flops / (conv / repeats * 1e-6) / 1e9 if conv else None}


def bench_profile(profile, quick, rng, device="cpu"):
    repeats = {"paper": 8 if quick else 20}.get(profile, 30 if quick else 200)
    batch, batches = (16, 2) if profile == "paper" else (64, 5 if quick else 20)
    if torch.device(device).type == "cuda":
        batch = 256 if profile == "paper" else 1024
    models = {learner: build_model(model_spec(learner, profile)).to(device)
              for learner in LEARNERS}
    obs = {learner: random_input(learner, 1, rng, device)[0] for learner in LEARNERS}
    result = {"camera_width": PROFILES[profile]["camera_width"],
              "camera_fc": PROFILES[profile]["camera_fc"], "learners": {}}
    for learner, model in models.items():
        latency = timings_ms(lambda m=model, x=obs[learner]: mc_predict(m, x, N_MC), repeats)
        flops = conv_linear_flops(model.cpu(), obs[learner].shape) * N_MC
        model.to(device)
        result["learners"][learner] = {
            "parameters": sum(p.numel() for p in model.parameters()),
            "train_batch": batch,
            "train_samples_per_s": training_samples_per_s(model, learner, batch, batches, rng,
                                                          device),
            "mc_latency": summary(latency),
            "gflop_per_tick": flops / 1e9,
            "achieved_gflops": flops / (np.percentile(latency, 50) * 1e-3) / 1e9}
        if device == "cpu":
            conv_flops = conv_linear_flops(model, obs[learner].shape, (nn.Conv2d,)) * N_MC
            result["learners"][learner]["time_by_op"] = time_by_op(model, obs[learner],
                                                                   conv_flops)
    pair = vmapped_pair(models["left"], models["right"])

    def sequential():
        for learner in LEARNERS:
            mc_predict(models[learner], obs[learner], N_MC)

    def vmapped():
        mc_predict(models["gps"], obs["gps"], N_MC)
        pair(obs["left"], obs["right"])

    result["all_three_sequential"] = summary(timings_ms(sequential, repeats))
    result["all_three_camera_pair_vmap"] = summary(timings_ms(vmapped, repeats))
    flops = sum(r["gflop_per_tick"] for r in result["learners"].values())
    result["all_three_achieved_gflops"] = flops / (result["all_three_sequential"]["p50_ms"] * 1e-3)
    return result


def main(quick=False, device="cpu"):
    set_threads()
    device = str(torch_device(device))
    rng = np.random.default_rng(0)
    peak = matmul_gflops(4096 if device.startswith("cuda") else 1024, device=device)
    profiles = {profile: bench_profile(profile, quick, rng, device) for profile in ("cpu", "paper")}
    paper = profiles["paper"]
    goals = {"paper_fraction_of_matmul": {
        "target": ">= 0.8", "measured": paper["all_three_achieved_gflops"] / peak}}
    if device == "cpu":  # The measured limit: the camera convolutions' own rate.
        camera = paper["learners"]["left"]["time_by_op"]
        goals["paper_fraction_of_matmul"]["camera_conv_share"] = camera["conv_share"]
        goals["paper_fraction_of_matmul"]["camera_conv_fraction_of_matmul"] = (
            camera["conv_gflops"] / peak)
    if device.startswith("cuda"):
        goals["paper_tick_ms_p50"] = {"target": "<= 5",
                                      "measured": paper["all_three_sequential"]["p50_ms"]}
    for goal in goals.values():
        sense, target = goal["target"].split()
        value, target = goal["measured"], float(target)
        goal["met"] = value <= target if sense == "<=" else value >= target
        goal["shortfall"] = 1.0 if goal["met"] else max(value / target, target / value)
    return {
        "machine": f"{platform.node()} ({platform.processor() or platform.machine()}, "
                   f"{os.cpu_count()} cpus, torch {torch.__version__}, "
                   f"{torch.get_num_threads()} threads)",
        "device": device if device == "cpu" else f"{device} ({torch.cuda.get_device_name(device)})",
        "load_average_1min": os.getloadavg()[0],  # Other processes distort the timings.
        "n_mc": N_MC,
        "matmul_gflops": peak,
        "profiles": profiles,
        "goals": goals,
    }


if __name__ == "__main__":
    device = sys.argv[sys.argv.index("--device") + 1] if "--device" in sys.argv else "cpu"
    print(json.dumps(main(quick="--quick" in sys.argv, device=device), indent=2))
