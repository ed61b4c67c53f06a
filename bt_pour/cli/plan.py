"""`bt-pour plan`: plan and verify the canonical sequence on a scene, print the stage report."""

from __future__ import annotations

import argparse

from ompl import util as ou

from bt_pour.cli import viz
from bt_pour.cli.output import print_json, stage_table, write_trajectory
from bt_pour.failures import Failure, FailureCode, FailureError
from bt_pour.motion.safe_pose import SAFE_Q
from bt_pour.motion.tasks import canonical_steps
from bt_pour.motion.timing import TimingLimits
from bt_pour.planner import MotionPlanner
from bt_pour.robot.model import default_robot
from bt_pour.scene.description import SceneError
from bt_pour.scene.planning_scene import PlanningScene


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("plan", help="plan and verify pick -> move_to_pour -> pour -> place (no motion)")
    p.add_argument("--scene", required=True, help="scene file (scenes/*.yaml)")
    p.add_argument("--source", action="append", required=True, help="object to pick (repeat for several)")
    p.add_argument("--target", required=True, help="container to pour into (or to place into with --no-pour)")
    p.add_argument("--no-pour", action="store_true", help="pick -> place into the target instead of pouring")
    p.add_argument("--tilt", type=float, default=100.0, help="pour tilt (deg)")
    p.add_argument("--duration", type=float, default=2.0, help="hold at full tilt (s)")
    p.add_argument("--velocity-scaling", type=float, default=0.5, help="fraction of the URDF joint velocities")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true", help="machine-readable result")
    p.add_argument("--trajectory-out", help="write the whole motion as JSON")
    viz.add_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Plan; exit 0 on a verified plan, 1 with the structured failure otherwise."""
    ou.RNG.setSeed(max(1, args.seed + 1))
    robot = default_robot()
    try:
        scene = PlanningScene.load(args.scene)
        steps = canonical_steps(
            scene, args.source, args.target, pour=not args.no_pour, tilt_deg=args.tilt, duration_s=args.duration
        )
    except FailureError as exc:
        return _failed(args, exc.failure.model_dump(mode="json"), [])
    except SceneError as exc:
        failure = Failure(code=FailureCode.SchemaInvalid, field=f"{exc.file}: {exc.field}", message=exc.expected)
        return _failed(args, failure.model_dump(mode="json"), [])
    limits = TimingLimits.for_robot(robot.velocity_limit, velocity_scaling=args.velocity_scaling)
    planner = MotionPlanner(robot, limits=limits)
    outcome = planner.plan_sequence(steps, scene, SAFE_Q, seed=args.seed)
    doc = outcome.as_dict()
    doc["steps"] = [{"tool": t, "arguments": a} for t, a in steps]
    if outcome.ok and args.trajectory_out:
        write_trajectory(args.trajectory_out, outcome.verified.trajectory, str(robot.urdf_path), args.scene)
    viz.show(
        args,
        robot,
        scene,
        outcome.verified.trajectory if outcome.ok else None,
        None if outcome.ok else outcome.failure.model_dump(mode="json"),
        SAFE_Q,
    )
    if args.json:
        print_json(doc)
    else:
        print(stage_table(outcome.stages))
        if outcome.ok:
            tr = outcome.verified.trajectory
            print(
                f"\nok: planned and verified in {outcome.planning_time_s:.3f} s; motion {tr.duration:.2f} s, "
                f"{outcome.verified.report.collision_checks} dense collision checks"
            )
            for c in outcome.choices:
                print(f"  chose {c}")
        else:
            print(f"\nfailed: {outcome.failure}")
    return 0 if outcome.ok else 1


def _failed(args: argparse.Namespace, failure: dict, stages: list) -> int:
    if args.json:
        print_json({"ok": False, "failure": failure, "stages": stages, "planning_time_s": 0.0})
    else:
        where = failure.get("stage") or failure.get("field")
        print(f"failed: {failure['code']}" + (f" at {where}" if where else "") + f": {failure['message']}")
    return 1
