"""The colour detector's edge loss: how many pixels of a cylinder's width its masks lack, on worlds no study uses.

    nice -n 10 .venv/bin/python bench/bench_silhouette.py [--seeds 100-109] [--families t1,t2,t3,t4] [--no-write]

Every undisturbed trial world of the given families and seeds (the studies use seeds 0-39: these are others) is
rendered by the simulated D435i from the default mount, the arm at its safe pose, and perceived through the trials'
own path (`perceive_scene`, colour detector, the extrinsic from the in-simulation ChArUco calibration) without
corrections. For every perceived cylinder matched to a true one (nearest, within 3 cm), the width the lifting saw
(`evidence.silhouette_radius`, twice) is compared with the true diameter, in pixels at the object's depth: the
median of that shortfall is what `ColorDetector.edge_loss_px` states. Writes bench/results_silhouette.md.
"""

from __future__ import annotations

import argparse
import datetime
import math
import os
import platform
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

from bt_pour.eval.worlds import generate  # noqa: E402
from bt_pour.perception.color_detector import EDGE_LOSS_PX  # noqa: E402
from bt_pour.perception.pipeline import PerceptionResult, calibrated_camera_for, perceive_scene  # noqa: E402
from bt_pour.scene.description import parse_scene  # noqa: E402

HERE = Path(__file__).resolve().parent


def shortfalls(families: list[str], seeds: range) -> list[dict[str, float | str]]:
    """Per matched cylinder: its family, seed, class, true radius, lifted radius and the width shortfall (px)."""
    out: list[dict[str, float | str]] = []
    camera = None
    for family in families:
        for seed in seeds:
            world = parse_scene(generate(family, seed).scene, f"{family} seed {seed}")
            if camera is None:
                camera = calibrated_camera_for(world, seed=0)
            result = perceive_scene(world, camera, "color", seed=seed)
            if not isinstance(result, PerceptionResult):
                continue
            T, fx = camera.T_base_camera, camera.intrinsics.fx
            truth = [o for o in world.objects if o.radius is not None]
            for obj in result.objects:
                if obj.radius is None or "silhouette_radius" not in obj.evidence or obj.evidence.get("cut_by_border"):
                    continue
                near = min(truth, key=lambda t: math.dist(t.position[:2], obj.position), default=None)
                if near is None or math.dist(near.position[:2], obj.position) > 0.03:
                    continue
                centre = np.array([*near.position[:2], world.table.height + near.height / 2])
                z_cam = float((centre - T.translation) @ T.rotation[:, 2])
                seen = float(obj.evidence["silhouette_radius"])
                out.append(
                    {
                        "family": family,
                        "seed": seed,
                        "class": near.object_class,
                        "true_mm": 1000 * float(near.radius),
                        "seen_mm": 1000 * seen,
                        "shortfall_px": 2 * (float(near.radius) - seen) * fx / z_cam,
                    }
                )
    return out


def main() -> int:
    """Measure the edge loss and write the report."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="100-109", help="A-B (inclusive)")
    ap.add_argument("--families", default="t1,t2,t3,t4")
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    a, b = (int(v) for v in args.seeds.split("-"))
    rows = shortfalls(args.families.split(","), range(a, b + 1))
    px = np.array([r["shortfall_px"] for r in rows])
    lines = [
        "# The colour detector's edge loss (bench/bench_silhouette.py)",
        "",
        f"{datetime.date.today()}, {platform.machine()}, Python {sys.version.split()[0]}; families {args.families}, "
        f"seeds {args.seeds} (undisturbed; the studies use seeds 0-39), the trials' perception path without "
        "corrections.",
        "",
        f"- cylinders matched: {len(rows)} (of {len({(r['family'], r['seed']) for r in rows})} worlds)",
        f"- width shortfall: median {np.median(px):.2f} px, p25 {np.percentile(px, 25):.2f}, "
        f"p75 {np.percentile(px, 75):.2f} (radius short by median "
        f"{np.median([r['true_mm'] - r['seen_mm'] for r in rows]):.2f} mm)",
        f"- `color_detector.EDGE_LOSS_PX` states {EDGE_LOSS_PX} px (at fx 615 px, the packaged D435i's 640 x 480)",
        "",
        "| class | n | shortfall median (px) | radius short median (mm) |",
        "|---|---|---|---|",
    ]
    for cls in sorted({str(r["class"]) for r in rows}):
        sub = [r for r in rows if r["class"] == cls]
        lines.append(
            f"| {cls} | {len(sub)} | {np.median([r['shortfall_px'] for r in sub]):.2f} | "
            f"{np.median([float(r['true_mm']) - float(r['seen_mm']) for r in sub]):.2f} |"
        )
    text = "\n".join(lines) + "\n"
    print(text)
    if not args.no_write:
        (HERE / "results_silhouette.md").write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
