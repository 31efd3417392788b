"""Render assets for an oval track: textured OBJ meshes for the asphalt and the grass, and a list
of tall coloured markers that make camera images differ along the lap.

``track_assets(track_config)`` writes (once, atomically) into a cache directory keyed by the
track dimensions and returns the paths:

- ``track.obj``: the asphalt strip, lying at ``TRACK_Z``, with UVs mapping a texture tile of dark
  gray asphalt, white edge lines and a dashed white centre line. Each tile covers an equal whole
  fraction of the lap (about ``TILE_LENGTH_M``), so the dashes close up at the start line for
  any track length and no texture repeat mode is needed.
- ``ground.obj``: a grass plane at z = 0 around the track, a grid of quads each carrying the
  whole (seamless) grass tile.

Both have ``vn`` normals and a ``.mtl`` whose ``map_Kd`` names a PNG, as RenderEngineVtk and
Meshcat need. The markers are primitives (``Marker``), registered by ``VehicleGeometry``.
"""

import dataclasses
import os
import shutil
import tempfile
from pathlib import Path

import cv2
import numpy as np

from ebnn_drake.config import TrackConfig
from ebnn_drake.track import OvalTrack

ASSET_VERSION = 1              # Bump when the generated files change.
TRACK_Z = 0.005                # Asphalt above the grass (no z-fighting).
TILE_LENGTH_M = 8.0            # Track texture tile length (4 dash periods).
DASHES_PER_TILE = 4
SEGMENTS_PER_TILE = 32         # Quads per tile along the track (≈ 0.25 m each).
PX_PER_M = 32                  # Track texture resolution.
EDGE_LINE_M = 0.1
CENTRE_LINE_M = 0.08
GROUND_MARGIN_M = 40.0
GROUND_TILE_M = 4.0
GRASS_TILE_PX = 128


@dataclasses.dataclass(frozen=True)
class TrackAssets:
    directory: Path
    track_obj: Path
    ground_obj: Path


@dataclasses.dataclass(frozen=True)
class Marker:
    """A tall marker standing on the ground: a box (size = side) or a cylinder (size = radius)."""

    shape: str          # "box" or "cylinder"
    x: float
    y: float
    yaw: float
    size: float
    height: float
    rgba: tuple


MARKER_COLOURS = [
    (0.9, 0.1, 0.1, 1.0), (1.0, 0.55, 0.0, 1.0), (1.0, 0.9, 0.1, 1.0), (0.1, 0.3, 0.9, 1.0),
    (0.8, 0.1, 0.8, 1.0), (0.1, 0.8, 0.9, 1.0), (0.95, 0.95, 0.95, 1.0), (0.45, 0.2, 0.7, 1.0),
]


def cache_root():
    """``$EBNN_DRAKE_CACHE`` or ``$XDG_CACHE_HOME/ebnn_drake`` (default ``~/.cache/ebnn_drake``)."""
    if "EBNN_DRAKE_CACHE" in os.environ:
        return Path(os.environ["EBNN_DRAKE_CACHE"])
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "ebnn_drake"


def track_assets(track_config=None, root=None):
    """Returns the TrackAssets of this track, writing them first if they are not cached."""
    c = track_config or TrackConfig()
    key = f"track_v{ASSET_VERSION}_{c.straight_length_m:g}_{c.radius_m:g}_{c.width_m:g}"
    directory = Path(root or cache_root()) / key
    assets = TrackAssets(directory, directory / "track.obj", directory / "ground.obj")
    if not directory.is_dir():
        directory.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=key + ".", dir=directory.parent))
        try:
            _write_assets(OvalTrack(c), staging)
            os.rename(staging, directory)   # Atomic; fails if another process won the race.
        except OSError:
            if not directory.is_dir():
                raise
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    return assets


def _write_assets(track, directory):
    _write_obj(directory, "track", *_track_strip(track), _track_texture(track.width))
    _write_obj(directory, "ground", *_ground_grid(track), _grass_texture())


def _track_strip(track):
    """Vertices, UVs and quads (vertex index, uv index) of the asphalt strip."""
    tiles = max(1, round(track.lap_length / TILE_LENGTH_M))
    n = tiles * SEGMENTS_PER_TILE
    s = np.arange(n) * track.lap_length / n
    right, left = track.point(s, -track.half_width), track.point(s, track.half_width)
    xyz = np.concatenate([right, left])                   # Vertex i: right edge, n + i: left.
    xyz = np.column_stack([xyz, np.full(2 * n, TRACK_Z)])
    v = np.arange(SEGMENTS_PER_TILE + 1) / SEGMENTS_PER_TILE
    uv = np.concatenate([np.column_stack([np.zeros_like(v), v]),   # uv k: right edge,
                         np.column_stack([np.ones_like(v), v])])   # K + k: left edge.
    K = SEGMENTS_PER_TILE + 1
    quads = []
    for i in range(n):
        j, k = (i + 1) % n, i % SEGMENTS_PER_TILE
        quads.append([(i, k), (j, k + 1), (n + j, K + k + 1), (n + i, K + k)])
    return xyz, uv, quads


def _ground_grid(track):
    """A grid of quads around the track, each with the full grass tile mapped onto it."""
    half_x = track.half_length + track.radius + GROUND_MARGIN_M
    half_y = track.radius + GROUND_MARGIN_M
    nx, ny = int(np.ceil(2 * half_x / GROUND_TILE_M)), int(np.ceil(2 * half_y / GROUND_TILE_M))
    gx, gy = np.meshgrid(np.linspace(-half_x, half_x, nx + 1), np.linspace(-half_y, half_y, ny + 1))
    xyz = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    uv = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    quads = []
    for r in range(ny):
        for c in range(nx):
            a = r * (nx + 1) + c
            quads.append([(a, 0), (a + 1, 1), (a + nx + 2, 2), (a + nx + 1, 3)])
    return xyz, uv, quads


def _write_obj(directory, name, xyz, uv, quads, texture):
    """Writes name.obj / name.mtl / name.png; quads are counter-clockwise seen from above."""
    cv2.imwrite(str(directory / f"{name}.png"), texture)
    (directory / f"{name}.mtl").write_text(
        f"newmtl {name}\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nNs 1\nd 1\nillum 1\nmap_Kd {name}.png\n")
    lines = [f"mtllib {name}.mtl", f"o {name}"]
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in xyz]
    lines += [f"vt {u:.6f} {v:.6f}" for u, v in uv]
    lines += ["vn 0 0 1", f"usemtl {name}"]
    lines += ["f " + " ".join(f"{a + 1}/{t + 1}/1" for a, t in q) for q in quads]
    (directory / f"{name}.obj").write_text("\n".join(lines) + "\n")


def _track_texture(width_m):
    """BGR tile: u (columns) runs right edge → left edge, v (rows, bottom = 0) along the track."""
    rng = np.random.default_rng(1)
    w, h = max(16, round(width_m * PX_PER_M)), round(TILE_LENGTH_M * PX_PER_M)
    image = np.clip(rng.normal(70, 9, (h, w)), 0, 255)            # Asphalt speckle.
    edge, centre = round(EDGE_LINE_M * PX_PER_M), max(1, round(CENTRE_LINE_M * PX_PER_M))
    inset = max(1, edge // 2)
    image[:, inset:inset + edge] = image[:, w - inset - edge:w - inset] = 235
    dash = np.arange(h) * DASHES_PER_TILE // h % 2 == 0           # Half of each period.
    image[np.ix_(dash, np.arange(w // 2 - centre // 2, w // 2 - centre // 2 + centre))] = 235
    return np.repeat(image.astype(np.uint8)[:, :, None], 3, axis=2)


def _grass_texture():
    """A seamless green tile: per-pixel noise plus wrapped low-frequency blotches."""
    rng = np.random.default_rng(2)
    n = GRASS_TILE_PX
    blotch = rng.normal(0, 1, (n, n))
    pad = n // 4
    blotch = cv2.GaussianBlur(np.pad(blotch, pad, mode="wrap"), (0, 0), 6)[pad:-pad, pad:-pad]
    shade = 1.0 + 0.15 * blotch / blotch.std() + rng.normal(0, 0.08, (n, n))
    base = np.array([40, 135, 55])                                # BGR green.
    return np.clip(base * shade[:, :, None], 0, 255).astype(np.uint8)


def track_markers(track_config=None, seed=7):
    """Tall coloured markers at irregular places beside the track (deterministic per track)."""
    track = OvalTrack(track_config)
    rng = np.random.default_rng(seed)
    count = max(6, round(track.lap_length / 6.0))
    spacing = track.lap_length / count
    inner_room = track.radius - track.half_width - 0.6        # Keep inside markers off the track.
    markers = []
    for i in range(count):
        s = (i + rng.uniform(0.1, 0.9)) * spacing
        inside = rng.random() < 0.3 and inner_room > 0.8
        gap = rng.uniform(0.6, min(inner_room, 2.0)) if inside else rng.uniform(0.8, 5.0)
        x, y = track.point(s, (track.half_width + gap) * (1 if inside else -1))
        box = rng.random() < 0.5
        markers.append(Marker(
            shape="box" if box else "cylinder", x=float(x), y=float(y),
            yaw=float(rng.uniform(0, np.pi)), size=float(rng.uniform(0.3, 0.6) if box else
                                                         rng.uniform(0.12, 0.25)),
            height=float(rng.uniform(0.8, 2.2)), rgba=MARKER_COLOURS[i % len(MARKER_COLOURS)]))
    return markers
