"""Figures a person wants to look at: the track with the driven path."""

import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ebnn_drake.systems.min_variance_selector import drivers
from ebnn_drake.track import lap_numbers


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
    for index, name in drivers(names):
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


def plot_roc(path, panels):
    """ROC curves, one panel per (title, {score: {"fpr", "tpr"}}), a curve per score."""
    cols = min(3, len(panels))
    rows = -(-len(panels) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4 * rows), dpi=110, squeeze=False)
    for ax, (title, curves) in zip(axes.flat, panels):
        for (score, curve), style in zip(curves.items(), ("-", "--", ":", "-.", (0, (1, 3)))):
            ax.plot(curve["fpr"], curve["tpr"], linestyle=style, label=score)
        ax.plot([0, 1], [0, 1], color="0.7", lw=0.8)
        ax.set_xlabel("false positive rate")
        ax.set_ylabel("true positive rate")
        ax.set_title("\n".join(textwrap.wrap(title, 48)), fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    _save(fig, path)


def plot_table_i(path, ours, paper, names, title):
    """Grouped bars of usage per lap block with CI error bars (ours: {block: {learner:
    {"mean", "low", "high"}}}) and the paper's values as black diamonds (paper: {block: %s})."""
    blocks = list(ours)
    fig, ax = plt.subplots(figsize=(9, 4), dpi=120)
    width = 0.8 / len(names)
    for i, learner in enumerate(names):
        x = np.arange(len(blocks)) + (i - (len(names) - 1) / 2) * width
        cells = [ours[b][learner] for b in blocks]
        mean = np.array([c["mean"] if c["mean"] is not None else np.nan for c in cells])
        low = np.array([c["low"] if c["low"] is not None else np.nan for c in cells])
        high = np.array([c["high"] if c["high"] is not None else np.nan for c in cells])
        ax.bar(x, mean, width, color=LEARNER_COLORS.get(learner, "b"), label=learner,
               yerr=[mean - low, high - mean], capsize=3, ecolor="0.2")
        reference = [paper[b][i] if b in paper else np.nan for b in blocks]
        ax.plot(x, reference, "kD", ms=4, label="paper" if i == 0 else None)
    ax.set_xticks(np.arange(len(blocks)), blocks)
    ax.set_ylabel("usage (% of ticks)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, ncol=4)
    ax.set_title(title, fontsize=10)
    _save(fig, path)


def plot_trajectory_blocks(path, track, arrays, blocks, names, title):
    """Small multiples: one panel per lap block [(first, last, faulted)], the path in those
    laps coloured by the learner driving."""
    xy, selected = arrays["state"][:-1, :2], arrays["selected"][:-1, 0]
    lap = lap_numbers(arrays["frenet"][:-1, 0], track.lap_length)
    cols = min(4, len(blocks))
    rows = -(-len(blocks) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(max(4.5 * cols, 6), 3 * rows + 0.4), dpi=110,
                             squeeze=False)
    for ax, (first, last, faulted) in zip(axes.flat, blocks):
        draw_track(ax, track)
        in_block = (lap >= first) & (lap <= last)
        for index, name in drivers(names):
            mask = in_block & (selected == index)
            if mask.any():
                ax.scatter(xy[mask, 0], xy[mask, 1], s=2, color=LEARNER_COLORS.get(name, "b"),
                           label=f"{name} {100 * mask.sum() / max(in_block.sum(), 1):.0f}%")
        laps = f"lap {first}" if first == last else f"laps {first}-{last}"
        ax.set_title(f"{laps}: " + ("+".join(sorted(faulted)) + " faulted" if faulted
                                    else "clean"), fontsize=9)
        ax.legend(fontsize=6, loc="center", markerscale=3, frameon=False)
        ax.set_xlabel("")
        ax.set_ylabel("")
    for ax in list(axes.flat)[len(blocks):]:
        ax.axis("off")
    fig.suptitle(title, fontsize=10)
    _save(fig, path)
