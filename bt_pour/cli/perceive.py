"""`bt-pour perceive`: what the robot believes from its camera, and how far that is from the simulated truth.

`bt-pour run --perception` starts a run from the camera through `Engine.perceive` (the harness's path too):
poses, sizes, classes and colours from the camera, names and contents from the scene file's inventory by position.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from bt_pour.cli.output import print_json


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("perceive", help="detect and lift the scene's objects from the (simulated) RGB-D camera")
    p.add_argument(
        "--scene", required=True, help="scene file or shipped scene's name: builds the simulated world the camera sees"
    )
    add_perception_arguments(p)
    p.add_argument("--seed", type=int, default=0, help="sensor noise seed")
    p.add_argument("--json", action="store_true")
    p.add_argument("--image-out", help="PNG: detections on the colour image beside the colourised depth")
    p.set_defaults(func=run_perceive, outputs=("image_out",))


def add_perception_arguments(p: argparse.ArgumentParser) -> None:
    """--detector, --weights, --camera-file, --perception-corrections (shared with `run --perception`)."""
    p.add_argument(
        "--detector",
        choices=["color", "yolo", "oracle"],
        default="color",
        help="color (OpenCV), yolo (your weights) or oracle (the simulator's masks: a stand-in)",
    )
    p.add_argument("--weights", help="YOLO weights (with --detector yolo)")
    p.add_argument("--camera-file", help="camera file (default: the scene's, else the packaged D435i)")
    p.add_argument(
        "--perception-corrections",
        action="store_true",
        help="take out the biases perception measures of itself: the depth's error tared against the table each "
        "look (trusting the scene's table height and the extrinsic), the detector's stated edge loss of a "
        "width, and in a run a reshaped proxy cleared of its neighbours (docs/perception.md)",
    )


def run_perceive(args: argparse.Namespace) -> int:
    """Perceive and report; exit 0 when every step succeeded, 1 with the structured failure."""
    from bt_pour.sensing import perceive_scene_file

    doc = perceive_scene_file(
        args.scene,
        args.detector,
        args.weights,
        args.camera_file,
        seed=args.seed,
        image_out=args.image_out,
        corrections=args.perception_corrections,
    )
    if args.json:
        print_json(doc)
    elif not doc["ok"]:
        f = doc["failure"]
        where = f.get("stage") or f.get("field")
        print(f"failed: {f['code']}" + (f" at {where}" if where else "") + f": {f['message']}")
    else:
        _print(doc)
    return 0 if doc["ok"] else 1


def _print(doc: dict[str, Any]) -> None:
    print(f"detector: {doc['detector']}")
    cal = doc.get("calibration") or {}
    if cal:
        line = f"extrinsics: {cal.get('method', 'camera file')}, reprojection {cal.get('rms_px', '?')} px"
        if "error_vs_truth" in cal:
            e = cal["error_vs_truth"]
            line += f"; vs truth {e['translation_mm']} mm, {e['rotation_deg']} deg (simulation)"
        print(line)
    err = {r["perceived"]: r for r in doc["errors_vs_ground_truth"]["matched"]}
    print(f"{'id':16} {'class':9} {'colour':7} {'x':>7} {'y':>7} {'r/size':>16} {'h':>6}  error vs truth")
    for o in doc["objects"]:
        dims = f"r {o['radius']:.3f}" if "radius" in o else "x".join(f"{v:.3f}" for v in o["size"][:2])
        e = err.get(o["id"])
        what = "no match in the world"
        if e:
            what = f"{e['truth']}: {e['position_error_mm']:.1f} mm"
            if e.get("orientation_error_deg") is not None:
                what += f", yaw {e['orientation_error_deg']:.1f} deg"
            if not e["class_ok"]:
                what += f" (true class {e['true_class']})"
        print(
            f"{o['id']:16} {o['class']:9} {str(o['color']):7} {o['position'][0]:7.3f} {o['position'][1]:7.3f} "
            f"{dims:>16} {o['height']:6.3f}  {what}"
        )
    ev = doc["errors_vs_ground_truth"]
    if ev["missed"]:
        print(f"missed: {', '.join(ev['missed'])}")
    for s in doc.get("skipped", []):
        print(f"set aside: {s['label']} at {s['box']} ({s['reason']})")
    if tare := doc.get("tare"):
        _print_tare(tare)
        lost = [o["edge_loss_mm"] for o in doc["objects"] if o.get("edge_loss_mm")]
        if lost:
            span = f"{min(lost)}-{max(lost)} mm"
            print(f"edge loss: {len(lost)} cylinder(s) widened by the detector's stated loss ({span})")
    t = doc["timing_cpu_s"]
    print(f"cpu: detect {t['detect'] * 1000:.1f} ms, lift {t['lift'] * 1000:.1f} ms, scene {t['scene'] * 1000:.2f} ms")
    if doc.get("image"):
        print(f"image: {doc['image']}")
    sys.stdout.flush()


def _print_tare(tare: dict[str, Any]) -> None:
    """The tare's line: what the table said of the depth, and what was done with it."""
    if not tare.get("applied"):
        print(f"tare: not applied ({tare.get('why')})")
        return
    said = (
        f"tare: over {tare['table_pixels']} table pixels the depth erred {tare['error_pct_p50']:.2f} % (median; p95 "
        f"{tare['error_pct_p95']:.2f} %, uniform part {tare['offset_pct']:+.2f} %)"
    )
    if tare["rounds"] == 1 and tare.get("negligible"):
        print(f"{said}; divided out, negligible: the detector was not asked again")
    else:
        print(f"{said}; divided out, the detector asked again on the tared depth ({tare['rounds']} tares in all)")
    if tare.get("warning"):
        print(f"  warning: {tare['warning']}")
