"""`bt-pour report`: plan, verify (with the clearance profile) and write an HTML or Markdown report."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("report", help="write a plan report (stage table, timings, clearance and joint plots)")
    p.add_argument("--scene", required=True, help="scene file, or a shipped scene's name")
    p.add_argument("--source", action="append", required=True)
    p.add_argument("--target", required=True)
    p.add_argument("--no-pour", action="store_true")
    p.add_argument("--no-safe-pose", action="store_true", help="leave out the tree's safe-pose moves")
    p.add_argument("--velocity-scaling", type=float, default=0.5)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="report.html", help=".html or .md (default: report.html here)")
    p.set_defaults(func=run, outputs=("out",), report_outputs=("out",))


def run(args: argparse.Namespace) -> int:
    """Plan and write the report; exit 1 if the plan failed (the report says why)."""
    from bt_pour.cli.plan import _failed, build_task

    built = build_task(args)
    if isinstance(built, dict):
        args.json = False
        return _failed(args, built)
    engine, task = built
    from bt_pour.viz.report import write_report

    outcome = engine.plan(task, safe_pose=not args.no_safe_pose)
    planner = engine.runtime.planner
    traj = outcome.verified.trajectory if outcome.ok else None
    clearance = None
    doc = outcome.as_dict()
    if traj is not None:
        profile = engine.clearance(traj)
        clearance = (profile.t, profile.m)
        if profile.m:
            doc.setdefault("verification", {}).update(profile.summary())
    title = f"{engine.scene.description.name}: {' + '.join(args.source)} -> {args.target}"
    out = write_report(Path(args.out), title, doc, traj, clearance, planner.limits.velocity)
    print(f"report: {out}")
    return 0 if outcome.ok else 1
