"""`bt-pour report`: plan, verify (with the clearance profile) and write an HTML or Markdown report."""

from __future__ import annotations

import argparse
from pathlib import Path

from bt_pour.motion.safe_pose import SAFE_Q
from bt_pour.motion.tasks import canonical_steps
from bt_pour.planner import MotionPlanner
from bt_pour.robot.model import default_robot
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import Verifier, VerifierSettings
from bt_pour.viz.report import write_report


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("report", help="write a plan report (stage table, timings, clearance and joint plots)")
    p.add_argument("--scene", required=True)
    p.add_argument("--source", action="append", required=True)
    p.add_argument("--target", required=True)
    p.add_argument("--no-pour", action="store_true")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="runs/report.html", help=".html or .md")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Plan and write the report; exit 1 if the plan failed (the report says why)."""
    robot = default_robot()
    scene = PlanningScene.load(args.scene)
    planner = MotionPlanner(robot)
    outcome = planner.plan_sequence(
        canonical_steps(scene, args.source, args.target, pour=not args.no_pour), scene, SAFE_Q, seed=args.seed
    )
    traj = outcome.verified.trajectory if outcome.ok else None
    clearance = None
    if traj is not None:
        rep = Verifier(robot, planner.limits, VerifierSettings(clearance=True)).check(traj, scene)
        clearance = (rep.clearance_t, rep.clearance_m)
    doc = outcome.as_dict()
    if clearance:
        doc.setdefault("verification", {})["min_clearance_m"] = round(min(clearance[1]), 4)
    title = f"{scene.description.name}: {' + '.join(args.source)} -> {args.target}"
    out = write_report(Path(args.out), title, doc, traj, clearance, planner.limits.velocity)
    print(f"report: {out}")
    return 0 if outcome.ok else 1
