"""Figures a person wants to look at: the track with the driven path."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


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
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
