"""`bt-pour calibrate`: the camera-to-base extrinsic from views of the 5 x 7 ChArUco board; writes the camera file.

In simulation (default) the board is rendered at the fixture poses on the scene's table, seen from the
scene's true camera mount; with `--views FILE` the images and board poses come from a YAML file (a real
camera: `views: [{image: PATH, T_base_plate: 4x4}]`, the plate face up, image x along its x).
"""

from __future__ import annotations

import argparse
import sys

from bt_pour.cli.output import print_json
from bt_pour.failures import FailureError


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "calibrate", help="estimate the camera's extrinsic from ChArUco board views; write the camera file"
    )
    p.add_argument(
        "--scene",
        default=None,
        help="scene file or shipped scene's name (simulation: its table and camera mount; default: default)",
    )
    p.add_argument("--views", help="YAML of real views: {views: [{image: PATH, T_base_plate: 4x4}]}")
    p.add_argument("--camera-file", help="intrinsics to start from (default: the scene's, else the packaged D435i)")
    p.add_argument(
        "--out",
        default=None,
        help="camera file to write (default: camera.yaml in the state folder, $XDG_STATE_HOME/bt_pour, "
        "~/.local/state/bt_pour when unset; never the current folder unless asked)",
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_calibrate, outputs=("out",))


def run_calibrate(args: argparse.Namespace) -> int:
    """Calibrate; exit 0 with the camera file written, 1 with a structured failure."""
    from bt_pour.sensing import calibrate_camera

    try:
        doc = calibrate_camera(args.scene, args.views, args.camera_file, args.out, args.seed)
    except FailureError as exc:
        doc = {"ok": False, "failure": exc.failure.model_dump(mode="json")}
    if args.json:
        print_json(doc)
    elif doc["ok"]:
        for v in doc["views"]:
            print(f"  {v['name']:10} {v['corners']:3d} corners, reprojection {v['rms_px']:.3f} px")
        print(f"reprojection error: {doc['rms_px']:.3f} px (RMS over all corners)")
        if doc["error_vs_truth"]:
            e = doc["error_vs_truth"]
            print(f"extrinsic error vs the simulated mount: {e['translation_mm']:.2f} mm, {e['rotation_deg']:.3f} deg")
        print(f"wrote {doc['camera_file']}")
    else:
        f = doc["failure"]
        print(f"failed: {f['code']} at {f.get('stage') or f.get('field')}: {f['message']}")
    sys.stdout.flush()
    return 0 if doc["ok"] else 1
