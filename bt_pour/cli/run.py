"""`bt-pour run`: resolve the task, tick its behaviour tree on the bound backend, summarise."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import py_trees

from bt_pour.bt.blackboard import TaskBlackboard, TaskState
from bt_pour.bt.executor import InProcessExecutor, McpExecutor
from bt_pour.bt.loader import BuildOptions, TreeError, TreeLoader
from bt_pour.bt.runner import run_tree
from bt_pour.cli import perceive, viz
from bt_pour.cli.output import print_json
from bt_pour.cli.resolve import make_resolver
from bt_pour.failures import FailureError
from bt_pour.motion.context import FaultInjector
from bt_pour.protocol.audit import AuditLog
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.scene.description import SceneError
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.clarification import ModelClarifier, OfflineClarifier, ReadOnlySession
from bt_pour.semantic.claude import ResolverFailure
from bt_pour.semantic.decisions import TaskDecision, Unsupported
from bt_pour.semantic.offline import OfflineResolver
from bt_pour.semantic.sequencer import run_sequence

ROOT = Path(__file__).resolve().parents[2]


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("run", help="resolve an instruction and run its behaviour tree")
    p.add_argument("instruction", nargs="?", help='e.g. "pour the water into the cup on the right"')
    p.add_argument("--scene", default=str(ROOT / "scenes" / "default.yaml"))
    p.add_argument("--source", action="append", help="bind task.source directly (repeat for several)")
    p.add_argument("--target", help="bind task.target directly")
    p.add_argument("--no-pour", action="store_true", help="pick and place instead of pouring")
    p.add_argument("--tilt", type=float, help="pour tilt (deg)")
    p.add_argument("--duration", type=float, help="hold at full tilt (s)")
    p.add_argument("--tree", help="a tree file instead of the canonical one")
    p.add_argument("--baseline", action="store_true", help="the scripted FSM baseline of the scene")
    p.add_argument(
        "--no-task-graph",
        action="store_true",
        help="the semantic side sequences the tool calls itself (offline sequencer), no tree",
    )
    p.add_argument("--via-mcp", action="store_true", help="leaves call the tools through an MCP client session")
    p.add_argument("--no-retry", action="store_true")
    p.add_argument("--no-safe-pose", action="store_true")
    p.add_argument("--answer", action="append", default=[], help="scripted answer to a clarifying question")
    p.add_argument("--resolver", choices=["offline", "claude"], default="offline")
    p.add_argument("--model", default=None, help="Claude model id (default: Claude Sonnet 4)")
    p.add_argument("--viewpoint", choices=["robot", "user"], default="robot", help="whose left and right")
    p.add_argument("--max-questions", type=int, default=2)
    p.add_argument("--backend", choices=["kinematic", "xarm"], default="kinematic")
    p.add_argument("--robot-ip", help="the UF850's address (with --backend xarm)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--inject-fault",
        action="append",
        default=[],
        metavar="STAGE=N",
        help="make stages whose name contains STAGE fail transiently N times (testing)",
    )
    p.add_argument("--audit-log", help="audit log (default runs/run-<time>.jsonl)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--quiet", action="store_true", help="no per-tick lines")
    viz.add_arguments(p)
    p.add_argument("--report", help="write a run report (.html or .md) of what was executed")
    p.add_argument(
        "--perception",
        action="store_true",
        help="start from the camera: the scene file only builds the simulated world",
    )
    perceive.add_perception_arguments(p)
    p.set_defaults(func=run)


def _faults(specs: list[str]) -> FaultInjector | None:
    plan = {}
    for spec in specs:
        stage, _, n = spec.partition("=")
        plan[stage] = int(n or 1)
    return FaultInjector(plan) if plan else None


def choose_tree(task: TaskState, scene_name: str, args: argparse.Namespace) -> Path:
    """The canonical tree for a task (or the one asked for)."""
    if args.tree:
        return Path(args.tree)
    if args.baseline:
        return ROOT / "trees" / "baselines" / f"{scene_name}.yaml"
    if not task.pour:
        return ROOT / "trees" / "pick_place.yaml"
    return ROOT / "trees" / ("multi_pour.yaml" if len(task.sources) > 1 else "pour.yaml")


def run(args: argparse.Namespace) -> int:
    """Run; exit 0 on success, 1 with the structured failure."""
    try:
        scene = PlanningScene.load(args.scene)
    except SceneError as exc:
        return _report(
            args, {"ok": False, "failure": {"code": "SchemaInvalid", "field": exc.field, "message": str(exc)}}
        )
    log_path = Path(args.audit_log or f"runs/run-{time.strftime('%Y%m%d-%H%M%S')}.jsonl")
    backend = None
    if args.backend == "xarm":
        from bt_pour.backends.xarm import XArmBackend

        if not args.robot_ip:
            return _report(
                args,
                {
                    "ok": False,
                    "failure": {
                        "code": "SchemaInvalid",
                        "field": "--robot-ip",
                        "message": "--backend xarm needs --robot-ip",
                    },
                },
            )
        backend = XArmBackend(args.robot_ip)
        try:
            backend.connect()
        except FailureError as exc:
            return _report(args, {"ok": False, "failure": exc.failure.model_dump(mode="json"), "tool_calls": []})
    runtime = ToolRuntime(scene, backend, audit=AuditLog(log_path), faults=_faults(args.inject_fault), seed=args.seed)
    perception: dict[str, Any] = {}
    if args.perception:
        if args.via_mcp:
            return _report(
                args,
                {
                    "ok": False,
                    "failure": {
                        "code": "SchemaInvalid",
                        "field": "--perception",
                        "message": "--perception does not combine with --via-mcp",
                    },
                },
            )
        failed, perception = perceive.ground_runtime(args, runtime, scene)
        if failed:
            return _report(args, {**failed, "tool_calls": [], "audit_log": str(log_path)})
    scene_at_start = runtime.scene.copy()
    executor = InProcessExecutor(runtime, session="bt-run")
    sources = args.source or []
    if args.instruction and not (sources and args.target):
        decision = _resolve(args, runtime, log_path)
        if not isinstance(decision, TaskDecision):
            return _report(args, decision)
        task = decision.task
    elif sources and args.target:
        task = TaskState(source=sources[0], target=args.target, pour=not args.no_pour, sources=sources)
    elif args.baseline:
        task = TaskState()
    else:
        return _report(
            args,
            {
                "ok": False,
                "failure": {
                    "code": "Ambiguous",
                    "stage": "resolver",
                    "message": "give an instruction, or --source and --target",
                },
            },
        )
    task = task.model_copy(
        update={k: v for k, v in (("tilt_deg", args.tilt), ("duration_s", args.duration)) if v is not None}
    )
    board = TaskBlackboard(executor.known_ids)
    board.clear()
    try:
        board.write_state(task)
    except FailureError as exc:
        return _report(args, {"ok": False, "failure": exc.failure.model_dump(mode="json")})
    if args.no_task_graph:
        doc = run_sequence(task, executor, retry=not args.no_retry, safe_pose=not args.no_safe_pose)
        return _report(
            args, {**doc, "task": task.model_dump(), "tree": "none (no task graph)", "audit_log": str(log_path)}
        )
    leaf_executor = executor
    if args.via_mcp:
        leaf_executor = McpExecutor(
            ["--scene", str(Path(args.scene).resolve()), "--audit-log", str(log_path)], cwd=str(ROOT)
        )
    options = BuildOptions(retry=not args.no_retry, safe_pose=not args.no_safe_pose)
    try:
        try:
            tree = TreeLoader(runtime.registry, leaf_executor, options).load(
                choose_tree(task, scene.description.name, args)
            )
        except TreeError as exc:
            return _report(
                args, {"ok": False, "failure": {"code": "SchemaInvalid", "stage": "tree loader", "message": str(exc)}}
            )
        printer = None if (args.json or args.quiet) else (lambda k, line: print(f"[{k:4d}] {line}"))
        summary = run_tree(tree, leaf_executor, on_tick=printer)
        doc = {
            **summary.as_dict(),
            "task": task.model_dump(),
            "tree": tree.name,
            "audit_log": str(log_path),
            "via": "mcp" if args.via_mcp else "in-process",
        }
        if perception:
            doc["perception"] = {k: perception[k] for k in ("detector", "oracle", "objects", "calibration")}
        if args.viz or args.viz_html:
            viz.show(args, runtime.robot, scene_at_start, runtime.executed_trajectory(), summary.failure)
        if args.report:
            doc["report"] = str(_run_report(args.report, runtime, scene_at_start, doc))
        if args.via_mcp:
            doc["tool_calls"] = [{"tool": n, "arguments": a, "ok": r.get("ok")} for n, a, r in leaf_executor.calls]
        return _report(args, doc)
    finally:
        if args.via_mcp:
            leaf_executor.close()


def _run_report(path: str, runtime: ToolRuntime, scene: PlanningScene, doc: dict[str, Any]) -> Path:
    """A report of the executed motion: every call's stages, the joint plots and the verdict of each part."""
    from bt_pour.verify.verifier import Verifier, VerifierSettings
    from bt_pour.viz.report import write_report

    traj = runtime.executed_trajectory()
    stages = [s for _n, _a, res in getattr(runtime, "_report_calls", []) for s in res.get("stages", [])]
    clearance = None
    if traj is not None:
        rep = Verifier(runtime.robot, runtime.planner.limits, VerifierSettings(clearance=True)).check(traj, scene)
        clearance = (rep.clearance_t, rep.clearance_m)
        verdict = rep.as_dict()
    else:
        verdict = {}
    outcome = {
        "ok": doc.get("ok"),
        "failure": doc.get("failure"),
        "stages": stages,
        "planning_time_s": doc.get("planning_time_s", 0.0),
        "choices": [],
        "trajectory": traj.summary() if traj is not None else {},
        "verification": verdict,
    }
    title = f"run: {doc.get('tree')} on {scene.description.name}"
    return write_report(Path(path), title, outcome, traj, clearance, runtime.planner.limits.velocity)


def _resolve(args: argparse.Namespace, runtime: ToolRuntime, log_path: Path) -> TaskDecision | dict[str, Any]:
    """The dual track: a clear instruction binds the slots at once; an ambiguous one runs the clarification
    subtree (read-only tools, questions answered by --answer or a terminal prompt); if it stays ambiguous
    the task halts and nothing moves."""
    audit = runtime.audit
    record = (lambda rec: audit.append({"session": "resolver", **rec})) if audit is not None else None
    resolver = make_resolver(args, record)
    if hasattr(resolver, "read_only_tools"):
        resolver.read_only_tools = ReadOnlySession(runtime, session="claude").call
    decision = resolver.resolve(args.instruction, runtime.scene)
    if isinstance(decision, ResolverFailure):
        return {
            "ok": False,
            "tool_calls": [],
            "audit_log": str(log_path),
            "failure": {"code": decision.code, "stage": f"resolver ({args.resolver})", "message": decision.message},
        }
    if audit is not None:
        audit.append(
            {
                "session": "resolver",
                "tool": "resolve",
                "arguments": {"instruction": args.instruction},
                "result": decision.as_dict()["kind"],
                "decision": decision.as_dict(),
            }
        )
    if isinstance(decision, TaskDecision):
        return decision
    if isinstance(decision, Unsupported):
        return {
            "ok": False,
            "tool_calls": [],
            "audit_log": str(log_path),
            "resolution": decision.as_dict(),
            "failure": {
                "code": "PreconditionFailed",
                "stage": "resolver",
                "message": f"unsupported: {decision.reason}",
            },
        }
    answers = list(args.answer)

    def ask(question: str, candidates: list[str]) -> str | None:
        if answers:
            return answers.pop(0)
        if sys.stdin.isatty() and not args.json:
            return input(f"{question}\n> ")
        return None

    session = ReadOnlySession(runtime)
    if isinstance(resolver, OfflineResolver):
        clarifier = OfflineClarifier(resolver, session, lambda: runtime.scene, decision, ask)
    else:
        clarifier = ModelClarifier(resolver, session, lambda: runtime.scene, decision, ask, args.instruction)
    board = TaskBlackboard(lambda: set(runtime.scene.objects))
    board.clear()
    tree = TreeLoader(runtime.registry, None, clarifier=clarifier, board=board).load(ROOT / "trees" / "clarify.yaml")
    summary = run_tree(tree, InProcessExecutor(runtime, session="clarify"))
    if audit is not None:
        audit.append(
            {
                "session": "resolver",
                "tool": "clarify",
                "arguments": {"questions": clarifier.transcript},
                "result": "ok" if summary.ok else (summary.failure or {}).get("code", "Ambiguous"),
            }
        )
    if summary.ok:
        return TaskDecision(board.read())
    return {
        "ok": False,
        "tool_calls": [],
        "audit_log": str(log_path),
        "questions": clarifier.transcript,
        "failure": summary.failure or {"code": "Ambiguous", "stage": "clarification", "message": "unresolved"},
    }


def _report(args: argparse.Namespace, doc: dict[str, Any]) -> int:
    if args.json:
        print_json(doc)
    else:
        if doc.get("ok"):
            print(
                f"\nsuccess: {doc['tree']} in {doc['wall_time_s']:.2f} s ({len(doc['tool_calls'])} tool calls, "
                f"{doc['retries_used']} retries, planning {doc['planning_time_s']:.2f} s, "
                f"execution {doc['execution_time_s']:.2f} s)"
            )
        else:
            f = doc.get("failure") or {}
            where = f.get("stage") or f.get("field")
            print(f"\nfailed: {f.get('code')}" + (f" at {where}" if where else "") + f": {f.get('message')}")
        if doc.get("tool_calls"):
            for c in doc["tool_calls"]:
                print(f"  {c['tool']} {c['arguments']} -> {'ok' if c['ok'] else c.get('failure')}")
        if doc.get("audit_log"):
            print(f"audit log: {doc['audit_log']}")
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


def _loader() -> TreeLoader:
    from bt_pour.protocol.manifest import load_manifests

    return TreeLoader(load_manifests(), executor=None)


def run_validate(args: argparse.Namespace) -> int:
    """Validate each file; print one line each; exit 1 if any is bad."""
    bad = 0
    for f in args.files:
        try:
            t = _loader().validate(f)
            print(f"{f}: ok ({t.name}; slots {', '.join(sorted(t.slots)) or 'none'}; {len(t.leaves)} skill leaves)")
        except TreeError as exc:
            bad += 1
            print(str(exc))
    return 1 if bad else 0


def run_show(args: argparse.Namespace) -> int:
    """Render a tree."""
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
