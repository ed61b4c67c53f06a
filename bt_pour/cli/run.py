"""`bt-pour run` and `bt-pour trees`: argument parsing and printing over the Engine."""

from __future__ import annotations

import argparse
import contextlib
import math
import signal
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from bt_pour.cli import models, perceive, physics, viz
from bt_pour.cli.output import failed_doc, print_json


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand: its options in groups, each with its help and default."""
    from bt_pour.cli.main import HelpFormatter

    p = sub.add_parser(
        "run",
        help="resolve an instruction and run its behaviour tree",
        description="Resolve an instruction (or take --source/--target) and run its behaviour tree on a backend.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("instruction", nargs="?", help='e.g. "pour the water into the cup on the right"')
    task = p.add_argument_group("task (instead of an instruction)")
    task.add_argument("--scene", default="default", help="scene file, or a shipped scene's name")
    task.add_argument("--source", action="append", help="bind task.source directly (repeat for several)")
    task.add_argument("--target", help="bind task.target directly")
    task.add_argument("--no-pour", action="store_true", help="pick and place instead of pouring")
    task.add_argument("--tilt", type=float, help="pour tilt (deg; the pour manifest's bounds apply)")
    task.add_argument("--duration", type=float, help="hold at full tilt (s)")
    lang = p.add_argument_group("language")
    lang.add_argument("--answer", action="append", default=[], help="scripted answer to a clarifying question (repeat)")
    models.add_model_arguments(lang)
    lang.add_argument("--viewpoint", choices=["robot", "user"], default="robot", help="whose left and right")
    lang.add_argument("--max-questions", type=int, default=2, help="clarifying questions asked at most")
    eng = p.add_argument_group("task engine")
    eng.add_argument("--tree", help="a tree file instead of the canonical one")
    eng.add_argument("--engine", choices=["bt", "fsm"], default="bt", help="behaviour tree or scripted state machine")
    eng.add_argument("--fsm", help="state-machine file for --engine fsm (default: trees/fsm/<scene>.yaml)")
    eng.add_argument("--fsm-param", action="append", default=[], metavar="NAME=VALUE", help="fill ${NAME} in the FSM")
    eng.add_argument("--baseline", action="store_true", help="the scene's scripted FSM (same as --engine fsm)")
    eng.add_argument(
        "--no-task-graph",
        action="store_true",
        help="the language model makes the tool calls itself, no tree (the tree's retry and safe pose applied to "
        "its calls; needs a model resolver: --resolver claude, openai or local)",
    )
    eng.add_argument("--via-mcp", action="store_true", help="leaves call the tools through an MCP client session")
    eng.add_argument("--no-retry", action="store_true", help="a transient failure ends the run (no retry decorator)")
    eng.add_argument("--no-safe-pose", action="store_true", help="leave out the tree's safe-pose moves")
    motion = p.add_argument_group("motion")
    motion.add_argument(
        "--velocity-scaling", type=float, default=0.5, help="fraction of the URDF joint velocities, (0, 1]"
    )
    motion.add_argument("--seed", type=int, default=0, help="planning seed (and the physics and sensor noise seed)")
    motion.add_argument(
        "--inject-fault",
        action="append",
        default=[],
        metavar="STAGE=N",
        help="make a stage fail transiently N times (testing): a skill (pour), a stage's part (transfer) "
        "or a full stage name; one that names no stage of the task is refused",
    )
    back = p.add_argument_group("backend")
    back.add_argument(
        "--backend",
        choices=["kinematic", "mujoco", "xarm"],
        default="kinematic",
        help="kinematic executes the verified plan as planned (instantly unless --realtime); mujoco simulates it",
    )
    back.add_argument("--robot-ip", help="the UF850's address (with --backend xarm)")
    physics.add_backend_arguments(back)
    per = p.add_argument_group("perception")
    per.add_argument(
        "--perception",
        action="store_true",
        help="start from the camera: the scene file builds the simulated world and is the inventory of names "
        "and contents",
    )
    perceive.add_perception_arguments(per)
    out = p.add_argument_group("output")
    out.add_argument("--json", action="store_true", help="print the run's summary as JSON")
    out.add_argument("--quiet", action="store_true", help="no per-tick lines")
    out.add_argument("--audit-log", help="audit log (default: a new file in ~/.local/state/bt_pour/audit)")
    out.add_argument("--report", help="write a run report (.html or .md) of what was executed")
    out.add_argument("--trajectory-out", help="write the whole executed motion as JSON (as plan does)")
    viz.add_arguments(out)
    p.set_defaults(
        func=run, outputs=("audit_log", "report", "viz_html", "trajectory_out", "video"), report_outputs=("report",)
    )


def _faults(specs: list[str]) -> dict[str, int]:
    plan: dict[str, int] = {}
    for spec in specs:
        stage, _, n = spec.partition("=")
        if not stage or (n and not n.isdigit()):
            raise ValueError(f"--inject-fault {spec!r}: expected STAGE=N (N a whole number)")
        plan[stage] = int(n or 1)
    return plan


def _backend(args: argparse.Namespace) -> tuple[str, dict[str, Any]]:
    if args.backend == "xarm":
        if not args.robot_ip:
            raise ValueError("--backend xarm needs --robot-ip")
        return "xarm", {"ip": args.robot_ip}
    return physics.backend_options(args)


def run(args: argparse.Namespace) -> int:
    """Run; exit 0 on success, 1 with the structured failure."""
    from bt_pour.engine import Engine
    from bt_pour.failures import Failure, FailureError
    from bt_pour.run_mode import run_mode
    from bt_pour.scene.description import SceneError

    try:
        faults = _faults(args.inject_fault)
        backend, options = _backend(args)
    except ValueError as exc:
        return _report(args, failed_doc("SchemaInvalid", str(exc), field="arguments"))
    vs = args.velocity_scaling
    if not (math.isfinite(vs) and 0.0 < vs <= 1.0):
        return _report(
            args, failed_doc("OutOfRange", f"--velocity-scaling {vs:g} must be in (0, 1]", field="--velocity-scaling")
        )
    if args.perception_corrections and not args.perception:
        return _report(
            args,
            failed_doc(
                "SchemaInvalid",
                "--perception-corrections corrects what the camera sees: it needs --perception",
                field="--perception-corrections",
            ),
        )
    sources = args.source or []
    fsm = args.baseline or args.engine == "fsm"
    if not args.instruction and not (sources and args.target) and not fsm:
        return _report(args, failed_doc("Ambiguous", "give an instruction, or --source and --target", stage="resolver"))
    try:
        engine = Engine(
            args.scene,
            backend=backend,
            backend_options=options,
            resolver=args.resolver,
            model=args.model,
            model_options=models.model_options(args),
            viewpoint=args.viewpoint,
            audit_log=args.audit_log or True,
            seed=args.seed,
            faults=faults or None,
            max_questions=args.max_questions,
            velocity_scaling=vs,
            perception_corrections=args.perception_corrections,
        )
    except SceneError as exc:
        return _report(args, failed_doc("InvalidScene", exc.expected, field=f"{exc.file}: {exc.field}"))
    except FailureError as exc:
        return _report(args, {"ok": False, "failure": exc.failure.model_dump(mode="json")})
    with engine, _ctrl_c() as interrupted:
        if not args.json and not args.quiet:
            engine.subscribe(_printer)
        perception: dict[str, Any] | Failure = {}
        if args.perception:  # the run starts from what the camera sees (a new, audited scene revision)
            if args.via_mcp:
                return _report(
                    args,
                    failed_doc("SchemaInvalid", "--perception does not combine with --via-mcp", field="--perception"),
                )
            perception = engine.perceive(args.detector, args.weights, args.camera_file)
            if isinstance(perception, Failure):
                failed = {"ok": False, "failure": perception.document(), "tool_calls": []}
                return _report(args, {**failed, "audit_log": str(engine.audit_path)})
        scene_at_start = engine.scene.copy()
        viewer = viz.open_viewer(args, engine.runtime.robot, scene_at_start) if args.viz else None
        last_tree: dict[str, Any] = {}

        def on_tree(event: Any) -> None:
            if event.kind == "tree":
                last_tree.clear()
                last_tree.update(event.data)
                if viewer is not None:
                    viewer.show_tree(event.data)

        engine.subscribe(on_tree)
        try:
            task: Any
            if fsm:
                from bt_pour.bt.blackboard import TaskState

                task = TaskState()
            elif args.instruction and not (sources and args.target):
                task = args.instruction
            else:
                task = engine.task(sources, args.target, not args.no_pour)
        except FailureError as exc:
            return _report(args, {"ok": False, "failure": exc.failure.model_dump(mode="json")})
        if getattr(args, "video", None) and not args.json:
            print(
                f"rendering the run to {args.video} (overview | wrist, 25 frames per simulated second; "
                "rendering takes most of the run's time)",
                file=sys.stderr,
                flush=True,
            )
        mode = run_mode(
            "fsm" if fsm else ("no_task_graph" if args.no_task_graph else "tree"),
            tree=args.tree,
            retry=not args.no_retry,
            safe_pose=not args.no_safe_pose,
            via_mcp=args.via_mcp,
            fsm=args.fsm,
            fsm_params=dict(p.partition("=")[::2] for p in args.fsm_param),
        )
        ask = _terminal_prompt if (sys.stdin.isatty() and not args.json) else None
        result = engine.run(
            task,
            mode,
            tilt_deg=args.tilt,
            duration_s=args.duration,
            answers=list(args.answer),
            ask=ask,
            thresholds=physics.thresholds(args),
        )
        doc = result.as_dict()
        doc["backend"] = engine.backend.name
        if engine.faults is not None:
            doc["injected_faults"] = list(engine.faults.injected)
        if interrupted.is_set():
            doc["interrupted"] = True
        if perception:
            keep = ("detector", "oracle", "objects", "calibration", "inventory")
            doc["perception"] = {k: perception[k] for k in keep if k in perception}
            hint = perception_hint(perception, doc)
            if hint:
                doc["perception"]["hint"] = hint
        recorder = getattr(engine.backend, "recorder", None)
        frames = getattr(recorder, "frames", 0) if recorder is not None else 0
        engine.backend.close()  # finish what it writes (the video) before reporting
        if getattr(args, "video", None) and frames:
            doc["video"] = {"path": str(Path(args.video).resolve()), "frames": frames, "fps": 25}
        doc["_outcome_lines"] = physics.outcome_lines(doc)
        if args.report:
            doc["report"] = str(_run_report(args.report, engine, scene_at_start, doc, last_tree or None))
        if args.viz or args.viz_html:
            traj = engine.executed_trajectory()
            viz.show(args, engine.runtime.robot, scene_at_start, traj, result.failure, viewer=viewer)
        if args.trajectory_out:
            traj = engine.executed_trajectory()
            if traj is not None:
                from bt_pour.cli.output import write_trajectory

                write_trajectory(args.trajectory_out, traj, str(engine.runtime.robot.urdf_path), args.scene)
                doc["trajectory_out"] = args.trajectory_out
        code = _report(args, doc)
        return 130 if interrupted.is_set() else code


def perception_hint(perception: dict[str, Any], doc: dict[str, Any]) -> str | None:
    """What the user must add when language met a perceived scene it could not read (a camera sees no contents)."""
    failure = doc.get("failure") or {}
    if doc.get("ok") or failure.get("stage") not in ("resolver", "clarification"):
        return None
    inv = perception.get("inventory") or {}
    unknown = [o["id"] for o in perception.get("objects", []) if o.get("id") in inv.get("unmatched_perceived", [])]
    if not unknown and not inv.get("not_seen"):
        return None
    parts = ["the camera sees where objects are, their size, colour and kind, not what they hold or their names"]
    if unknown:
        parts.append(
            f"{', '.join(unknown)} matched no object of the scene file's inventory (none within "
            f"{inv.get('max_distance_mm', 60)} mm), so its contents are unknown"
        )
    if inv.get("not_seen"):
        parts.append(f"the inventory's {', '.join(inv['not_seen'])} was not seen")
    parts.append(
        "give the contents in the scene file's inventory (an object at that spot with `material:` and `fill:`), "
        "or name the objects by the camera's ids (--source ID --target ID)"
    )
    return "; ".join(parts)


def timing_line(doc: dict[str, Any]) -> str:
    """Where the time went, saying why robot motion and wall time differ (the kinematic backend does not wait)."""
    motion, wall = doc.get("motion_duration_s", 0.0) or 0.0, doc.get("wall_time_s", 0.0) or 0.0
    backend = doc.get("backend") or "kinematic"
    how = {
        "kinematic": "the kinematic backend books the verified motion without waiting for it (--realtime paces it)",
        "mujoco": "simulated by MuJoCo, faster than real time unless --realtime",
    }.get(backend, "executed at real time")
    return (
        f"{motion:.1f} s of robot motion; the command took {wall:.2f} s wall, planning "
        f"{doc.get('planning_time_s', 0.0):.2f} s of it; {how}"
    )


@contextlib.contextmanager
def _ctrl_c() -> Iterator[threading.Event]:
    """Note a Ctrl-C (the run still stops the arm and reports Cancelled), so the command exits 130 as eval does."""
    seen = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield seen
        return

    def on_int(signum: int, frame: Any) -> None:
        seen.set()
        signal.default_int_handler(signum, frame)

    previous = signal.signal(signal.SIGINT, on_int)
    try:
        yield seen
    except KeyboardInterrupt:
        seen.set()
        raise
    finally:
        signal.signal(signal.SIGINT, previous)


def _terminal_prompt(question: str, candidates: list[str]) -> str | None:
    try:
        return input(f"{question}\n> ")
    except EOFError:
        return None


def _printer(event: Any) -> None:
    if event.kind == "tick":
        print(f"[{event.data['tick']:4d}] {event.data['state']}", flush=True)
    elif event.kind == "question":
        print(f"asked: {event.data['question']} -> {event.data['answer']!r}", flush=True)


def _run_report(path: str, engine: Any, scene: Any, doc: dict[str, Any], tree: dict[str, Any] | None = None) -> Path:
    """A report of the executed motion: the stages of every call, its real velocities and the verdict of what ran."""
    from bt_pour.viz.report import write_report

    rt = engine.runtime
    traj = engine.executed_trajectory()
    stages = [s for _n, _a, res in rt.history.report_calls for s in res.get("stages", [])]
    clearance = None
    verdicts = [vt.report.as_dict() for vt in rt.history.executed]
    verdict: dict[str, Any] = {
        "ok": bool(verdicts) and all(v["ok"] for v in verdicts),
        "executed_motions": len(verdicts),
    }
    if traj is not None:
        profile = engine.clearance(traj, scene)
        clearance = (profile.t, profile.m)
        verdict.update(profile.summary())
        verdict["collision_checks"] = sum(v["collision_checks"] for v in verdicts)
        verdict["min_manipulability"] = min((v["min_manipulability"] or 1.0) for v in verdicts)
        verdict["max_tilt_outside_pour_deg"] = max(v["max_tilt_outside_pour_deg"] for v in verdicts)
        verdict["failures"] = [f for v in verdicts for f in v["failures"]]
    outcome = {
        "ok": doc.get("ok"),
        "failure": doc.get("failure"),
        "stages": stages,
        "planning_time_s": doc.get("planning_time_s", 0.0),
        "choices": [f"{n}: {c}" for n, _a, res in rt.history.report_calls for c in res.get("choices", [])],
        "trajectory": traj.summary() if traj is not None else {},
        "verification": verdict,
        "tree": tree,
    }
    title = f"run: {doc.get('tree')} on {scene.description.name}"
    return write_report(Path(path), title, outcome, traj, clearance, rt.planner.limits.velocity)


def _report(args: argparse.Namespace, doc: dict[str, Any]) -> int:
    outcome_lines = doc.pop("_outcome_lines", None) or []
    if args.json:
        print_json(doc)
    else:
        if doc.get("ok"):
            print(f"\nsuccess: tree {doc['tree']}, {len(doc['tool_calls'])} tool calls, {doc['retries_used']} retries")
            print(f"  {timing_line(doc)}")
        else:
            f = doc.get("failure") or {}
            where = f.get("stage") or f.get("field")
            print(f"\nfailed: {f.get('code')}" + (f" at {where}" if where else "") + f": {f.get('message')}")
            if doc.get("motion_duration_s"):
                print(f"  after {doc['motion_duration_s']:.1f} s of motion")
            if doc.get("holding"):
                print(f"  the arm still holds {doc['holding']}")
        for c in doc.get("tool_calls") or []:
            print(f"  {c['tool']} {c['arguments']} -> {'ok' if c['ok'] else c.get('failure')}")
        if doc.get("injected_faults"):
            counts: dict[str, int] = {}
            for stage in doc["injected_faults"]:
                counts[stage] = counts.get(stage, 0) + 1
            print(
                "  injected faults: "
                + ", ".join(f"{n} x {s}" for s, n in counts.items())
                + " (a failed candidate makes the planner try the next one; a failed call, the tree's retry)"
            )
        per = doc.get("perception") or {}
        if per.get("inventory"):
            inv = per["inventory"]
            seen = ", ".join(f"{a} -> {b}" for a, b in inv.get("matched", {}).items())
            print(
                f"  perception: {per.get('detector')} detector, {len(per.get('objects', []))} objects; names and "
                f"contents from the scene file's inventory by position ({seen or 'none matched'})"
            )
        for name, label in (doc.get("labels") or {}).items():
            print(f"  {name}: {label}")
        hint = (doc.get("perception") or {}).get("hint")
        if hint:
            print(f"  perception: {hint}")
        for line in outcome_lines:
            print(line)
        if doc.get("video"):
            v = doc["video"]
            print(f"video: {v['path']} ({v['frames']} frames, {v['frames'] / v['fps']:.1f} s)")
        if doc.get("trajectory_out"):
            print(f"trajectory: {doc['trajectory_out']}")
        if doc.get("audit_log"):
            print(f"audit log: {doc['audit_log']}")
        if doc.get("report"):
            print(f"report: {doc['report']}")
    sys.stdout.flush()
    return 0 if doc.get("ok") else 1


def add_trees_parser(sub: argparse._SubParsersAction) -> None:
    """`bt-pour trees validate FILE...` and `bt-pour trees show FILE [--dot]`."""
    p = sub.add_parser("trees", help="validate or show behaviour-tree files")
    tsub = p.add_subparsers(dest="trees_command", required=True)
    v = tsub.add_parser("validate")
    v.add_argument("files", nargs="+")
    v.set_defaults(func=run_validate)
    s = tsub.add_parser("show")
    s.add_argument("file")
    s.add_argument("--dot", action="store_true", help="Graphviz dot instead of unicode")
    s.set_defaults(func=run_show)


def _loader() -> Any:
    from bt_pour.bt.loader import TreeLoader

    return TreeLoader.for_shipped_skills()


def run_validate(args: argparse.Namespace) -> int:
    """Validate each tree or state-machine file; print every problem; exit 1 if any is bad."""
    from bt_pour.bt.loader import TreeError, read_yaml
    from bt_pour.fsm.machine import MATERIAL_CLASSES, load_machine

    bad = 0
    loader = _loader()
    for f in args.files:
        try:
            data = read_yaml(Path(f).resolve())
            if isinstance(data, dict) and data and set(data) - {"__line__"} <= set(MATERIAL_CLASSES):
                print(f"{f}: ok (material table: {', '.join(k for k in data if k in MATERIAL_CLASSES)})")
                continue
            if isinstance(data, dict) and "states" in data:
                m = load_machine(f, loader.registry)
                print(f"{f}: ok (state machine {m.name}; {len(m.states)} states; binds {', '.join(m.bind)})")
                continue
            t = loader.validate(f)
            print(f"{f}: ok ({t.name}; slots {', '.join(sorted(t.slots)) or 'none'}; {len(t.leaves)} skill leaves)")
        except TreeError as exc:
            bad += 1
            print(str(exc))
    return 1 if bad else 0


def run_show(args: argparse.Namespace) -> int:
    """Render a tree."""
    import py_trees

    from bt_pour.bt.loader import TreeError

    try:
        t = _loader().load(args.file)
    except TreeError as exc:
        print(str(exc))
        return 1
    if args.dot:
        print(py_trees.display.dot_tree(t.root).to_string())
    else:
        print(py_trees.display.unicode_tree(t.root))
    return 0
