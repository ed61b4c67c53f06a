"""UF850 benchmarks: collision checks/s, IK time, RRTConnect queries in T4, full T1/T4 plan-and-verify.

Run: .venv/bin/python bench/bench_core.py [--seeds 20] [--out bench/results_core.md]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
from ompl import util as ou

from bt_pour.engine import Engine
from bt_pour.motion.connect import JointSpacePlanner
from bt_pour.motion.context import PlanContext
from bt_pour.motion.safe_pose import SAFE_Q
from bt_pour.planner import MotionPlanner
from bt_pour.robot.ik import IKSolver
from bt_pour.robot.model import default_robot
from bt_pour.scene.collision import CollisionWorld
from bt_pour.scene.planning_scene import PlanningScene

ROOT = Path(__file__).resolve().parents[1]


def pct(values: list[float], p: float) -> float:
    return float(np.percentile(values, p))


def machine() -> str:
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def bench_collisions(robot, scene) -> dict:
    world = CollisionWorld(robot, scene)
    rng = np.random.default_rng(0)
    qs = [rng.uniform(robot.lower, robot.upper) for _ in range(5000)]
    t0 = time.perf_counter()
    hits = sum(world.in_collision(q) for q in qs)
    broad = len(qs) / (time.perf_counter() - t0)
    t0 = time.perf_counter()
    for q in qs:
        pin.computeCollisions(robot.model, world.data, world.geom_model, world.geom_data, q, True)
    pairwise = len(qs) / (time.perf_counter() - t0)
    return {
        "broadphase_per_s": broad,
        "pairwise_per_s": pairwise,
        "colliding_fraction": hits / len(qs),
        "pairs": len(world.geom_model.collisionPairs),
    }


def bench_ik(robot) -> dict:
    ik = IKSolver(robot)
    rng = np.random.default_rng(1)
    targets = [robot.tcp_pose(rng.uniform(robot.lower, robot.upper)) for _ in range(300)]
    times, counts = [], []
    for tgt in targets:
        t0 = time.perf_counter()
        res = ik.solve(tgt, np.zeros(6))
        times.append(time.perf_counter() - t0)
        counts.append(len(res.solutions))
    return {
        "median_ms": 1000 * statistics.median(times),
        "p90_ms": 1000 * pct(times, 90),
        "mean_solutions": float(np.mean(counts)),
    }


def bench_rrt(robot, scene, n: int = 20) -> dict:
    ctx = PlanContext(robot)
    valid = ctx.validity(scene)
    rng = np.random.default_rng(2)
    planner = JointSpacePlanner(valid, robot.lower, robot.upper)
    problems = []
    while len(problems) < n:
        a, b = rng.uniform(robot.lower, robot.upper), rng.uniform(robot.lower, robot.upper)
        if valid(a) and valid(b) and not planner.motion_valid(a, b):
            problems.append((a, b))
    times, ok = [], 0
    for a, b in problems:
        res = planner.plan(a, b, timeout=2.0, try_straight=False)
        times.append(res.time_s)
        ok += res.path is not None
    return {"median_ms": 1000 * statistics.median(times), "p90_ms": 1000 * pct(times, 90), "success": ok / n, "n": n}


def canonical_steps(scene: PlanningScene, sources: list[str], target: str) -> list:
    """The canonical pour's (template, arguments) steps, read off its tree."""
    e = Engine(scene.copy(), audit_log=False, feasibility_check=False)
    return e.template_steps(e.task(sources, target), safe_pose=False)


def bench_task(robot, name: str, sources: list[str], target: str, seeds: int) -> dict:
    planner = MotionPlanner(robot)
    times, ok = [], 0
    for seed in range(seeds):
        scene = PlanningScene.load(ROOT / "scenes" / f"{name}.yaml")
        steps = canonical_steps(scene, sources, target)
        t0 = time.perf_counter()
        out = planner.plan_sequence(steps, scene, SAFE_Q, seed=seed)
        times.append(time.perf_counter() - t0)
        ok += out.ok
    return {"median_s": statistics.median(times), "p90_s": pct(times, 90), "success": ok / seeds, "n": seeds}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results_core.md"))
    args = ap.parse_args()
    ou.RNG.setSeed(7)
    robot = default_robot()
    t4 = PlanningScene.load(ROOT / "scenes" / "t4.yaml")
    col = bench_collisions(robot, t4)
    ik = bench_ik(robot)
    rrt = bench_rrt(robot, t4)
    t1 = bench_task(robot, "t1", ["cup_A"], "cup_B", args.seeds)
    t4r = bench_task(robot, "t4", ["cup_A"], "cup_B", args.seeds)
    lines = [
        f"Machine: {machine()}",
        "",
        "| benchmark | result |",
        "|---|---|",
        f"| collision checks, T4 scene ({col['pairs']} pairs), broad phase | {col['broadphase_per_s']:,.0f} /s |",
        f"| collision checks, T4 scene, pair by pair | {col['pairwise_per_s']:,.0f} /s |",
        f"| IK, all solutions of a random reachable pose | median {ik['median_ms']:.2f} ms, p90 {ik['p90_ms']:.2f} ms, "
        f"{ik['mean_solutions']:.1f} solutions |",
        f"| RRTConnect + simplify, {rrt['n']} seeded T4 queries (straight line blocked) | "
        f"median {rrt['median_ms']:.0f} ms, "
        f"p90 {rrt['p90_ms']:.0f} ms, success {100 * rrt['success']:.0f} % |",
        f"| T1 plan-and-verify, {t1['n']} seeds | median {t1['median_s']:.3f} s, p90 {t1['p90_s']:.3f} s, "
        f"success {100 * t1['success']:.0f} % |",
        f"| T4 plan-and-verify, {t4r['n']} seeds | median {t4r['median_s']:.3f} s, p90 {t4r['p90_s']:.3f} s, "
        f"success {100 * t4r['success']:.0f} % |",
    ]
    text = "\n".join(lines) + "\n"
    Path(args.out).write_text(text)
    print(text)


if __name__ == "__main__":
    main()
