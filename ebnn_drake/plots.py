"""Figures a person wants to look at: the track with the driven path."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def draw_track(ax, track):
    s = np.linspace(0.0, track.lap_length, 721)
    for lateral, style in ((track.half_width, "k-"), (-track.half_width, "k-"), (0.0, "k:")):
        xy = track.point(s, lateral)
        ax.plot(xy[:, 0], xy[:, 1], style, lw=1.0 if lateral else 0.6, alpha=0.7)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def plot_trajectory(path, track, xy, speed, title, crash=None):
    """Saves the path over the track, coloured by speed, with the crash point if any."""
    fig, ax = plt.subplots(figsize=(9, 5.5), dpi=120)
    draw_track(ax, track)
    points = ax.scatter(xy[:, 0], xy[:, 1], c=speed, s=2, cmap="viridis")
    fig.colorbar(points, ax=ax, label="speed V_x (m/s)", shrink=0.8)
    ax.plot(*track.point(0.0), "k>", ms=8, label="start")
    if crash is not None:
        ax.plot(crash[0], crash[1], "rX", ms=12, label="crash")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(title)
    _save(fig, path)


# The paper's Fig. 6 colours.
LEARNER_COLORS = {"gps": "tab:green", "left": "tab:orange", "right": "tab:red",
                  "fail_safe": "k"}


def plot_trajectory_by_learner(path, track, xy, selected, names, title, crash=None):
    """Saves the path coloured by the learner that was driving (index into names, -1 = stop)."""
    fig, ax = plt.subplots(figsize=(9, 5.5), dpi=120)
    draw_track(ax, track)
    for index, name in [*enumerate(names), (-1, "fail_safe")]:
        mask = selected == index
        if mask.any():
            ax.scatter(xy[mask, 0], xy[mask, 1], s=3, color=LEARNER_COLORS.get(name, "b"),
                       label=f"{name} ({100 * mask.mean():.1f}%)")
    if crash is not None:
        ax.scatter([crash[0]], [crash[1]], s=12, marker="X", color="k", label="crash")
    ax.legend(loc="upper right", fontsize=8, markerscale=3)
    ax.set_title(title)
    _save(fig, path)


def plot_variances(path, time, variances, faults, title):
    """Each learner's steering variance over time (log scale), its fault ticks shaded.

    variances: {learner: (ticks,)}; faults: {learner: (ticks,) bool, fault present}."""
    fig, ax = plt.subplots(figsize=(10, 4), dpi=120)
    for name, variance in variances.items():
        color = LEARNER_COLORS.get(name, "b")
        ax.semilogy(time, variance, color=color, lw=0.8, label=f"{name} variance")
        present = faults.get(name)
        if present is not None and present.any():
            ax.fill_between(time, 0, 1, where=present, color=color, alpha=0.12,
                            transform=ax.get_xaxis_transform(), label=f"{name} fault")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("predictive variance of steer")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.set_title(title)
    _save(fig, path)


def plot_usage(path, ours, paper, block_names, names):
    """Grouped bars of learner usage per lap block: ours (solid) beside the paper's (hatched).

    ours: {block name: {learner: %}}; paper: {block key: (% per learner)}; block_names maps
    the keys of ``paper`` to the names in ``ours``."""
    blocks = [(key, name) for key, name in block_names.items() if name in ours]
    fig, ax = plt.subplots(figsize=(9, 4), dpi=120)
    width = 0.8 / (2 * len(names))
    for i, learner in enumerate(names):
        x = np.arange(len(blocks)) + (2 * i - len(names) + 0.5) * width
        color = LEARNER_COLORS.get(learner, "b")
        ax.bar(x, [ours[name][learner] for _, name in blocks], width, color=color,
               label=f"{learner} (ours)")
        ax.bar(x + width, [paper[key][i] for key, _ in blocks], width, color=color, alpha=0.35,
               hatch="//", label=f"{learner} (paper)")
    ax.set_xticks(np.arange(len(blocks)), [name for _, name in blocks])
    ax.set_ylabel("usage (% of ticks)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, ncol=3)
    ax.set_title("Table I: which learner drives, per lap block")
    _save(fig, path)


def rgba_of(name):
    """(r, g, b) in [0, 1] of a learner's plot colour (blue for anything else)."""
    return matplotlib.colors.to_rgb(LEARNER_COLORS.get(name, "tab:blue"))
