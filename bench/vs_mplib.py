"""bt_pour's joint-space planner against mplib (OMPL + FCL in C++) on the same Franka Panda problems.

Both run RRTConnect with path simplification (no time parametrisation) on identical seeded
start/goal pairs among primitive obstacles; every returned path is re-checked densely (0.5 deg)
with pinocchio + coal. Run: bench/setup_mplib.sh && bench/.venv-mplib/bin/python bench/vs_mplib.py
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from bt_pour.motion.standalone import Box, Sphere, StandalonePlanner

ROOT = Path(__file__).resolve().parents[1]
OBSTACLES = [
    Box((0.6, 0.0, -0.02), (0.6, 1.2, 0.04)),  # table in front of the base
    Box((0.5, 0.0, 0.35), (0.3, 0.02, 0.7)),  # a wall in front of the robot
    Box((0.4, 0.35, 0.5), (0.3, 0.25, 0.02)),  # a shelf board
    Sphere((0.35, -0.35, 0.35), 0.12),
    Box((-0.3, 0.4, 0.3), (0.1, 0.1, 0.6)),
]
ARM = [f"panda_joint{i}" for i in range(1, 8)]


def panda_files() -> tuple[Path, Path]:
    base = Path(sys.prefix) / "lib"
    urdf = next(
        base.glob(
            "python3*/site-packages/cmeel.prefix/share/example-robot-data/robots/panda_description/"
            "urdf/panda_collision.urdf"
        )
    )
    return urdf, urdf.parents[1] / "srdf" / "panda.srdf"


def problems(ours: StandalonePlanner, n: int, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        a, b = rng.uniform(ours.lower, ours.upper), rng.uniform(ours.lower, ours.upper)
        if ours.is_valid(a) and ours.is_valid(b) and not ours.check_path(np.array([a, b]), np.radians(2.0)):
            out.append((a, b))
    return out


def make_mplib(urdf: Path, srdf: Path, fingers: np.ndarray):
    import mplib
    from mplib.collision_detection import fcl
    from mplib.pymp import Pose

    planner = mplib.Planner(urdf=str(urdf), srdf=str(srdf), move_group="panda_hand")
    for i, ob in enumerate(OBSTACLES):
        shape = fcl.Box(list(ob.size)) if isinstance(ob, Box) else fcl.Sphere(ob.radius)
        planner.planning_world.add_object(f"ob{i}", fcl.CollisionObject(shape, Pose(p=list(ob.center))))
    return planner


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--problems", type=int, default=30)
    ap.add_argument("--timeout", type=float, default=2.0)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results_mplib.md"))
    args = ap.parse_args()
    urdf, srdf = panda_files()
    fingers = np.array([0.02, 0.02])
    full = np.concatenate([np.zeros(7), fingers])
    ours = StandalonePlanner(urdf, srdf, OBSTACLES, active_joints=ARM, fixed_q=full)
    probs = problems(ours, args.problems, seed=0)
    mp = make_mplib(urdf, srdf, fingers)
    # OMPL's default motion resolution, which mplib keeps: 1 % of the space's extent.
    extent = float(np.linalg.norm(ours.upper - ours.lower))
    coarse = StandalonePlanner(urdf, srdf, OBSTACLES, active_joints=ARM, fixed_q=full, resolution=0.01 * extent)
    coarse_name = f"bt_pour at {np.degrees(0.01 * extent):.1f} deg resolution (OMPL's default, as mplib)"
    rows = {"bt_pour": [], coarse_name: [], "mplib (range 0.1, its default)": [], "mplib (range 1.0, as ours)": []}
    for a, b in probs:
        res = ours.plan(a, b, args.timeout)
        rows["bt_pour"].append((res.time_s, res.path))
        res = coarse.plan(a, b, args.timeout)
        rows[coarse_name].append((res.time_s, res.path))
        for key, rng in (("mplib (range 0.1, its default)", 0.1), ("mplib (range 1.0, as ours)", 1.0)):
            mp.robot.set_qpos(np.concatenate([a, fingers]), True)
            t0 = time.perf_counter()
            status, path = mp.planner.plan(a, [b], time=args.timeout, range=rng, simplify=True)
            dt = time.perf_counter() - t0
            rows[key].append((dt, np.asarray(path) if status == "Exact solution" else None))
    from bt_pour.motion.connect import interpolate

    def mplib_valid(path: np.ndarray) -> bool:
        for q in interpolate(path, np.radians(0.5)):
            full_q = np.concatenate([q, fingers])
            if mp.check_for_self_collision(full_q) or mp.check_for_env_collision(full_q):
                return False
        return True

    lines = [
        f"{len(probs)} seeded Panda problems (7 arm joints, {len(OBSTACLES)} primitive obstacles, straight "
        f"line blocked), timeout {args.timeout} s each, paths re-checked at 0.5 deg with pinocchio + coal.",
        "",
        "| planner | success | valid, dense re-check (pinocchio + coal) | valid, dense re-check (mplib's FCL) "
        "| median time | p90 time |",
        "|---|---|---|---|---|---|",
    ]
    med = {}
    for name, results in rows.items():
        times = [t for t, _ in results]
        ok = [p for _, p in results if p is not None]
        valid = sum(
            ours.check_path(p) and np.allclose(p[0], a) and np.allclose(p[-1], b)
            for (_, p), (a, b) in zip(results, probs, strict=True)
            if p is not None
        )
        valid_fcl = sum(mplib_valid(p) for p in ok)
        med[name] = statistics.median(times)
        lines.append(
            f"| {name} | {len(ok)}/{len(probs)} | {valid}/{len(ok)} | {valid_fcl}/{len(ok)} | "
            f"{1000 * med[name]:.1f} ms | "
            f"{1000 * float(np.percentile(times, 90)):.1f} ms |"
        )
    lines.append("")
    for name in list(rows)[2:]:
        lines.append(
            f"Median time ratio bt_pour / {name}: {med['bt_pour'] / med[name]:.2f}; at the same coarse "
            f"resolution: {med[coarse_name] / med[name]:.2f}"
        )
    text = "\n".join(lines) + "\n"
    Path(args.out).write_text(text)
    print(text)


if __name__ == "__main__":
    main()
