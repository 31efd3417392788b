"""`ebnn-drake bench --quick` as a smoke test: it runs and prints its JSON (no timing limits)."""

import json
import math

import pytest

from ebnn_drake.bench import GOALS
from ebnn_drake.cli import main


@pytest.mark.parametrize("flags, keys", [
    ([], ("ddp_solve_ms_p50", "render_ms_p50", "expert_realtime_factor")),
    (["--ensemble"], ("ensemble_tick_ms_p50", "ensemble_realtime_factor")),
])
def test_quick_bench_prints_its_figures(capsys, flags, keys):
    assert main(["bench", "--quick", *flags]) == 0
    result = json.loads(capsys.readouterr().out)
    for key in keys:
        assert math.isfinite(result[key]) and result[key] > 0, key
        if key in GOALS:  # Each goal of issue #10: met, or by how much it falls short.
            goal = result["goals"][key]
            assert goal["measured"] == result[key] and goal["shortfall"] >= 1.0
            assert goal["met"] == (goal["shortfall"] == 1.0)
    if not flags:  # Where the solve's time goes: its model evaluations, counted and timed.
        ddp = result["ddp_breakdown"]
        assert ddp["vehicle_steps_per_iteration"] == 36 * 6  # A rollout per step size.
        assert ddp["step_jacobians_per_iteration"] == 36
        assert 1.0 <= ddp["iterations_mean"] <= 4.0
        assert set(ddp["iteration_ms"]) == {"jacobians", "cost_derivatives", "backward_pass",
                                            "line_search_rollouts"}
        assert 0 < ddp["model_ms_per_solve"] and 0 < ddp["solve_ms_p50"]
    if "--ensemble" in flags:  # Both runtimes, measured in the same run.
        assert result["inference"] == "onnx"  # The default runtime drives the loop.
        for runtime in ("torch", "onnx"):
            figures = result["runtimes"][runtime]
            assert 0 < figures["tick_ms_p50"] <= figures["tick_ms_p99"]
            assert 0 < figures["fraction_of_matmul"]
            assert set(figures["learner_ms_p50"]) == {"gps", "left", "right"}
        assert result["densities"] == ["gps", "left", "right"]  # Timed as in the loop.
