"""Wall-clock timing helpers shared by the benchmarks (no Drake: the learning benchmark runs
where only torch is installed)."""

import time

import torch


def timings_ms(fn, repeats, warmup=3):
    """Wall-clock ms of ``repeats`` calls of ``fn`` after ``warmup`` untimed ones."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(1e3 * (time.perf_counter() - start))
    return times


def matmul_gflops(n=1024, repeats=20, device="cpu"):
    """This machine's float32 matmul GFLOP/s (best of ``repeats``), torch's current threads,
    on ``device`` (synchronised on a GPU)."""
    a, b = torch.randn(n, n, device=device), torch.randn(n, n, device=device)
    best = min(timings_ms(synchronized(lambda: a @ b, device), repeats))
    return 2 * n ** 3 / (best * 1e-3) / 1e9


def synchronized(fn, device):
    """``fn`` followed by a wait for the device to finish (what a GPU timing needs)."""
    if torch.device(device).type != "cuda":
        return fn

    def call():
        fn()
        torch.cuda.synchronize(device)
    return call
