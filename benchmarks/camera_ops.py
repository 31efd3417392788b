"""Where a camera learner's ONNX Runtime pass spends its time, by operator type (JSON on
stdout): ``python benchmarks/camera_ops.py [MODELS_DIR]`` (default: the shipped learners).

ORT's own profiler over 100 MC passes (n_MC = 10, features on, as in the loop) of the left
camera net, in the session BnnPolicy uses; the median time of each node, summed per operator
type. ``Reorder*`` are the layout changes into and out of ORT's blocked (NCHWc) convolution
layout, which the dropout masks' ``Mul`` nodes (in plain NCHW) force around every layer.
``pass_ms_by_graph_optimization``: the pass timed with ORT's default optimisations (which
include that layout) and with "extended" ones (without it), in alternating rounds.
"""

import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ebnn_drake.bench import machine
from ebnn_drake.config import LEARNERS
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.learning.onnx_inference import OnnxMcPredictor, export_onnx, session
from ebnn_drake.weights import shipped_models

if __name__ == "__main__":
    models_dir = Path(sys.argv[1]) if len(sys.argv) > 1 else shipped_models()
    net = load_models(models_dir, LEARNERS)["left"]
    predictor = OnnxMcPredictor([net], features=True)  # Its masks, noise and input names.
    graph = export_onnx([net], features=True)
    with tempfile.TemporaryDirectory() as tmp:
        profiled = session(graph, profile=Path(tmp) / "ort")
        image = np.random.default_rng(0).integers(0, 256, (1, 64, 128, 3), dtype=np.uint8)
        for _ in range(100):
            feeds = [image] + predictor.masks(predictor.rng.random(
                sum(predictor.masks.sizes), dtype=np.float32))
            profiled.run(None, dict(zip(predictor.names, feeds)))
        events = json.loads(Path(profiled.end_profiling()).read_text())
    per_node = {}
    for e in events:
        if e.get("cat") == "Node" and e["name"].endswith("_kernel_time"):
            per_node.setdefault((e["args"]["op_name"], e["name"]), []).append(e["dur"])
    by_op = {}
    for (op, _), durations in per_node.items():
        by_op[op] = by_op.get(op, 0.0) + float(np.median(durations)) / 1e3
    total = sum(by_op.values())
    sessions = {level: session(graph, optimization=level)
                for level in ("all", "extended")}
    times = {name: [] for name in sessions}
    for _ in range(6):
        for name, s in sessions.items():
            for _ in range(30):
                start = time.perf_counter()
                s.run(None, dict(zip(predictor.names, feeds)))
                times[name].append(1e3 * (time.perf_counter() - start))
    print(json.dumps({"machine": machine(), "pass_ms": round(total, 3),
                      "pass_ms_by_graph_optimization": {
                          k: round(float(np.median(v)), 3) for k, v in times.items()},
                      "ms_by_op": {k: round(v, 3) for k, v in
                                   sorted(by_op.items(), key=lambda kv: -kv[1])},
                      "share_by_op": {k: round(v / total, 3) for k, v in
                                      sorted(by_op.items(), key=lambda kv: -kv[1])}}, indent=1))
