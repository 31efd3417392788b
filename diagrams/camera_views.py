"""Writes left/right camera images at a few car poses, clean and with each camera fault.

    python diagrams/camera_views.py --out DIR [--config FILE.yaml] [--scale 4]

Files: ``<pose>_<side>_<fault>.png`` (64x128, the policies' input) and ``contact_sheet.png``
(rows: poses x faults; columns: left, right; enlarged ``--scale`` times, labelled).
"""

import argparse
from pathlib import Path

import cv2
import numpy as np
from pydrake.systems.analysis import Simulator

from ebnn_drake.camera_scene import SIDES, build_camera_scene, pose, render
from ebnn_drake.config import load_config
from ebnn_drake.faults import CameraFault
from ebnn_drake.track import OvalTrack

# FROZEN is left out: a single render shows the live frame.
FAULTS = {"clean": [0.0, 0.0], **{f.name.lower(): [float(f), 1.0] for f in CameraFault
                                  if f not in (CameraFault.NONE, CameraFault.FROZEN)}}


def poses(track):
    """Named states: start of the straight, mid-turn, shifted toward each edge, after the turn."""
    def state(s, lateral=0.0, heading=0.0):
        x, y = track.point(s, lateral)
        return [x, y, float(track.tangent_angle(s)) + heading, 0.0, 0.0, 0.0, 0.0]
    h, r = track.half_length, track.radius
    return {
        "start": state(0.0),
        "straight_end": state(h - 2.0),
        "turn": state(h + 0.5 * np.pi * r),
        "turn_outer": state(h + 0.5 * np.pi * r, -0.6 * track.half_width),
        "left_offset": state(0.3 * h, 0.7 * track.half_width, -0.15),
        "top_straight": state(h + np.pi * r + 0.5 * h),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--config", type=Path)
    parser.add_argument("--scale", type=int, default=4, help="contact sheet enlargement")
    args = parser.parse_args()
    config = load_config(args.config)
    args.out.mkdir(parents=True, exist_ok=True)
    diagram = build_camera_scene(config)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    rows = []
    for pose_name, state in poses(OvalTrack(config.track)).items():
        for fault_name, fault in FAULTS.items():
            # A still pose: the inputs fixed, the Simulator initialised (no time passes).
            pose(diagram, context, state, {side: fault for side in SIDES})
            simulator.Initialize()
            images = render(diagram, context)
            for side, image in images.items():
                cv2.imwrite(str(args.out / f"{pose_name}_{side}_{fault_name}.png"),
                            cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
            rows.append((f"{pose_name} {fault_name}", [images[side] for side in SIDES]))
    sheet = contact_sheet(rows, args.scale)
    cv2.imwrite(str(args.out / "contact_sheet.png"), cv2.cvtColor(sheet, cv2.COLOR_RGB2BGR))
    print(f"wrote {2 * len(rows)} images and contact_sheet.png to {args.out}")


def contact_sheet(rows, scale, label_px=110, gap=4):
    """One row per (label, [left, right]) pair, images enlarged ``scale`` times."""
    strips = []
    for label, images in rows:
        big = [cv2.resize(im, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
               for im in images]
        height = big[0].shape[0]
        tag = np.full((height, label_px, 3), 255, np.uint8)
        for i, word in enumerate(label.split()):
            cv2.putText(tag, word, (4, 20 + 18 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1)
        spacer = np.full((height, gap, 3), 255, np.uint8)
        strips.append(np.hstack([tag, big[0], spacer, big[1]]))
        strips.append(np.full((gap, strips[-1].shape[1], 3), 255, np.uint8))
    return np.vstack(strips[:-1])


if __name__ == "__main__":
    main()
