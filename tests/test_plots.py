"""The figures: each is written, and shows what its caption says (read off the figure)."""

import matplotlib.colors
import numpy as np
import pytest
from conftest import SMALL_TRACK

from ebnn_drake import plots
from ebnn_drake.track import OvalTrack

TRACK = OvalTrack(SMALL_TRACK)
XY = TRACK.point(np.linspace(0, TRACK.lap_length, 8, endpoint=False))


@pytest.fixture
def figures(monkeypatch):
    """The figures the plots save, kept open for inspection (and still written)."""
    kept = []

    def save(fig, path):
        fig.savefig(path)
        kept.append(fig)
    monkeypatch.setattr(plots, "_save", save)
    return kept


def rgba(collection):
    return tuple(collection.get_facecolor()[0])


def test_trajectory_by_learner_colours_and_shares(figures, tmp_path):
    selected = np.array([0, 0, 0, 0, 2, 2, -1, 0])
    plots.plot_trajectory_by_learner(tmp_path / "t.png", TRACK, XY, selected,
                                     ["gps", "left", "right"], "title", crash=[1.0, 2.0])
    ax = figures[0].axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["gps (62.5%)", "right (25.0%)", "fail_safe (12.5%)", "crash"]
    points = {c.get_label().split()[0]: c for c in ax.collections}
    assert rgba(points["gps"]) == matplotlib.colors.to_rgba("tab:green")
    assert rgba(points["right"]) == matplotlib.colors.to_rgba("tab:red")
    np.testing.assert_allclose(points["right"].get_offsets(), XY[4:6])
    assert (tmp_path / "t.png").stat().st_size > 0


def test_variances_shade_each_learners_fault_ticks(figures, tmp_path):
    time = np.arange(8) * 0.05
    faults = {"gps": np.arange(8) >= 4, "left": np.zeros(8, bool)}
    plots.plot_variances(tmp_path / "v.png", time, {"gps": np.full(8, 1e-3),
                                                   "left": np.full(8, 1e-2)}, faults, "t")
    labels = [t.get_text() for t in figures[0].axes[0].get_legend().get_texts()]
    assert labels == ["gps variance", "gps fault", "left variance"]


def test_usage_bars_are_ours_beside_the_papers(figures, tmp_path):
    ours = {"clean": {"gps": 70.0, "left": 20.0}, "GPS noise": {"gps": 10.0, "left": 60.0}}
    paper = {(): (73.4, 13.9), ("gps",): (22.7, 42.7), ("left",): (72.5, 10.0)}
    names = {(): "clean", ("gps",): "GPS noise", ("left",): "left-camera noise"}
    plots.plot_usage(tmp_path / "u.png", ours, paper, names, ["gps", "left"])
    bars = {c.get_label(): [p.get_height() for p in c] for c in figures[0].axes[0].containers}
    assert bars == {"gps (ours)": [70.0, 10.0], "gps (paper)": [73.4, 22.7],
                    "left (ours)": [20.0, 60.0], "left (paper)": [13.9, 42.7]}


def test_table_i_error_bars_span_the_interval(figures, tmp_path):
    cell = {"mean": 50.0, "low": 40.0, "high": 65.0}
    plots.plot_table_i(tmp_path / "i.png", {"clean": {"gps": cell}}, {"clean": (73.4,)},
                       ["gps"], "t")
    from matplotlib.container import BarContainer, ErrorbarContainer
    containers = figures[0].axes[0].containers
    bars = next(c for c in containers if isinstance(c, BarContainer))
    errors = next(c for c in containers if isinstance(c, ErrorbarContainer))
    assert bars.patches[0].get_height() == 50.0
    assert errors.lines[2][0].get_segments()[0][:, 1].tolist() == [40.0, 65.0]


def test_trajectory_blocks_one_panel_per_block(figures, tmp_path):
    arrays = {"state": np.column_stack([np.vstack([XY, XY]), np.zeros((16, 5))]),
              "selected": np.array([0] * 8 + [1] * 8)[:, None],
              "frenet": np.column_stack([np.tile(np.linspace(0, TRACK.lap_length, 8,
                                                             endpoint=False), 2),
                                         np.zeros((16, 2))])}
    plots.plot_trajectory_blocks(tmp_path / "b.png", TRACK, arrays,
                                 [(1, 1, frozenset()), (2, 2, frozenset({"gps"}))],
                                 ["gps", "left"], "t")
    titles = [ax.get_title() for ax in figures[0].axes]
    assert titles == ["lap 1: clean", "lap 2: gps faulted"]
    legends = [[t.get_text() for t in ax.get_legend().get_texts()] for ax in figures[0].axes]
    assert legends == [["gps 100%"], ["left 100%"]]  # The last tick, undecided, left out.


def test_other_figures_are_written(tmp_path):
    plots.plot_trajectory(tmp_path / "p.png", TRACK, XY, np.arange(8.0), "t", crash=[0, 0])
    curve = {"fpr": [0, 0.5, 1], "tpr": [0, 0.9, 1]}
    plots.plot_roc(tmp_path / "r.png", [("gps", {score: curve for score in (
        "variance", "epistemic", "aleatoric", "density", "monitor")})])  # Every style.
    assert all((tmp_path / n).stat().st_size > 0 for n in ("p.png", "r.png"))
    assert plots.rgba_of("left") == matplotlib.colors.to_rgb("tab:orange")
    assert plots.rgba_of("expert") == matplotlib.colors.to_rgb("tab:blue")
