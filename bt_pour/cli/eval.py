"""`bt-pour eval`: the seed's success tables in simulation, with intervals, resumable, locally or on Ray."""

from __future__ import annotations

import argparse
import importlib.util
import json
import signal
import sys
import time
from pathlib import Path
from typing import Any

from bt_pour.cli import models, physics

TASKS = ("t1", "t2", "t3", "t4", "fruit")
CONDITIONS = ("ours", "fsm", "no_task_graph", "flat_sequence", "no_retry", "no_safe_pose")
PROFILES = ("exhaustive", "single_attempt")
FACTOR_CONDITIONS = ("ours", "no_retry", "no_safe_pose", "fsm")  # the per-factor study's default conditions
MAX_TRIALS = 10_000  # per cell: beyond this a run is a typo, not a study
# The optional parts a run needs, by what it was asked to do: (module, extra).
NEEDS = {"mujoco": ("mujoco", "physics"), "perception": ("cv2", "perception"), "ray": ("ray", "eval")}


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "eval",
        help="run randomised trials per task and condition; write the success tables",
        description="Runs trials (default: every task x every condition x 20 seeds x both planner profiles, on one "
        "worker: hours; --quick is a few minutes) and writes trials.jsonl, report.md/.html and plots into --out.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    what = p.add_argument_group("what to run")
    what.add_argument("--tasks", default=",".join(TASKS), help=f"comma-separated, of {', '.join(TASKS)}")
    what.add_argument("--conditions", default=",".join(CONDITIONS), help=f"comma-separated, of {', '.join(CONDITIONS)}")
    what.add_argument("--trials", type=int, default=20, help="trials per task and condition (seeds first..first+N-1)")
    what.add_argument("--first-seed", type=int, default=0, help="the first seed")
    what.add_argument(
        "--planner-profile",
        default="both",
        choices=[*PROFILES, "both"],
        help="where recovery lives inside a planning call: exhaustive (ours), single_attempt (a default MoveIt "
        "stack's), or both (every cell twice)",
    )
    what.add_argument("--quick", action="store_true", help="4 trials a cell, t1 and t4, one planner: a first run")
    what.add_argument(
        "--disturbance",
        default="none",
        help="the world's disturbance: a profile (none, realistic, harsh) or one factor alone (bt_pour/eval/"
        "disturbances.yaml: every range with its source)",
    )
    what.add_argument(
        "--factors",
        default=None,
        metavar="all|NAME,...",
        help="the per-factor study: none and each factor alone (default conditions: ours, no_retry, no_safe_pose, fsm)",
    )
    world = p.add_argument_group("the world and the models")
    world.add_argument("--backend", choices=["mujoco", "kinematic"], default="mujoco", help="what simulates the world")
    world.add_argument("--material-model", choices=["reduced", "particles"], default="reduced", help="with mujoco")
    world.add_argument("--perception", choices=["color", "oracle", "yolo", "none"], default="color", help="detector")
    world.add_argument(
        "--perception-corrections",
        action="store_true",
        help="every look takes out the biases perception measures of itself: the depth tared against the table, the "
        "detector's edge loss, reshaped proxies cleared of their neighbours, the robot's own image and body told "
        "from things (off by default until every shipped "
        "study is regenerated with it)",
    )
    models.add_model_arguments(world)
    world.add_argument(
        "--sequencer",
        default=None,
        help="the language model that makes its own calls in no_task_graph (claude); without one that condition "
        "is reported as not run",
    )
    world.add_argument("--sequencer-model", default=None, help="the sequencer's model name")
    world.add_argument(
        "--replay-llm",
        metavar="DIR",
        default=None,
        help="re-run the trials of an earlier run's --out with its language models' recorded answers (offline, no "
        "key; a prompt that came out differently is refused)",
    )
    rules = p.add_argument_group("success rules (the seed's definition)")
    physics.add_threshold_arguments(rules)
    run_ = p.add_argument_group("running")
    run_.add_argument("--workers", type=int, default=1, help="local worker processes")
    run_.add_argument(
        "--ray",
        nargs="?",
        const="local",
        default=None,
        metavar="ADDRESS",
        help="run the trials as Ray tasks (no address: a local cluster in a private network namespace, loopback only)",
    )
    run_.add_argument("--out", default="eval-out", help="output folder (trials.jsonl, report.md/.html, plots)")
    run_.add_argument("--resume", action="store_true", help="continue the run in --out, skipping recorded trials")
    run_.add_argument("--no-safety", action="store_true", help="skip the safety probes")
    run_.add_argument("--report-only", action="store_true", help="recount --out/trials.jsonl and write the report")
    run_.add_argument(
        "--mixed-commits", action="store_true", help="report (or resume) records made by different code together"
    )
    p.set_defaults(func=run, outputs=())


def _fail(message: str, code: str = "SchemaInvalid", stage: str = "arguments") -> int:
    from bt_pour.cli.output import print_json

    print_json({"ok": False, "failure": {"code": code, "stage": stage, "message": message}})
    return 1


def run(args: argparse.Namespace) -> int:
    """Plan the trials, run what is not recorded yet, write the report; exit 1 on bad arguments."""
    from bt_pour.eval.conditions import parse_list
    from bt_pour.outputs import OutputPathError, check_output_path

    try:
        tasks = ["t1", "t4"] if args.quick else parse_list(args.tasks, TASKS, "tasks")
        if args.factors is not None and args.conditions == ",".join(CONDITIONS):
            args.conditions = ",".join(FACTOR_CONDITIONS)
        conditions = parse_list(args.conditions, CONDITIONS, "conditions")
        disturbances = _disturbances(args)
        trials = 4 if args.quick else args.trials
        if not 1 <= trials <= MAX_TRIALS or args.workers < 1 or args.workers > 256:
            raise ValueError(f"--trials must be 1..{MAX_TRIALS} and --workers 1..256")
        if args.first_seed < 0 or args.first_seed > 2**31:
            raise ValueError("--first-seed must be a non-negative integer")
        out = Path(args.out)
        check_output_path(out / "trials.jsonl", "--out")
        if args.replay_llm is not None and not (Path(args.replay_llm) / "trials.jsonl").is_file():
            raise ValueError(f"--replay-llm {args.replay_llm}: no trials.jsonl there (give an earlier run's --out)")
    except (ValueError, OutputPathError) as exc:
        return _fail(str(exc))
    missing = _missing_extras(args)
    if missing:
        return _fail(missing, "PreconditionFailed", "bt-pour eval")
    from bt_pour.eval import report
    from bt_pour.eval.store import read_trials

    log_path = out / "trials.jsonl"
    if args.report_only:
        records = read_trials(log_path)
        try:
            paths = report.write(out, records, _saved_safety(out), mixed_ok=args.mixed_commits)
        except report.MixedRecords as exc:
            return _fail(str(exc), "PreconditionFailed", "report")
        print(f"report: {paths['md']} ({len(records)} trials)")
        return 0
    if log_path.exists() and not args.resume:
        print(f"{log_path} exists: add --resume to continue that run, or choose another --out", file=sys.stderr)
        return 1
    if args.planner_profile == "both":
        profiles = ["exhaustive"] if args.quick else list(PROFILES)  # a first run: one profile, a few minutes
    else:
        profiles = [args.planner_profile]
    return _run_trials(args, out, tasks, conditions, trials, profiles, disturbances)


def _disturbances(args: argparse.Namespace) -> list[str]:
    """The disturbances a run covers: one (--disturbance), or none and each factor alone (--factors)."""
    from bt_pour.eval.disturbances import names

    profiles, factors = names()
    if args.factors is None:
        if args.disturbance not in profiles and args.disturbance not in factors:
            raise ValueError(
                f"--disturbance: unknown {args.disturbance!r} (profiles: {', '.join(profiles)}; "
                f"factors: {', '.join(factors)})"
            )
        chosen = [args.disturbance]
    else:
        from bt_pour.eval.conditions import parse_list

        chosen = ["none", *(factors if args.factors == "all" else parse_list(args.factors, factors, "factors"))]
    if any(d != "none" for d in chosen) and args.backend != "mujoco":
        raise ValueError("disturbances change the simulated world and sensor: they need --backend mujoco")
    return chosen


def _run_trials(
    args: argparse.Namespace,
    out: Path,
    tasks: list[str],
    conditions: list[str],
    trials: int,
    profiles: list[str],
    disturbances: list[str],
) -> int:
    from bt_pour.eval import report
    from bt_pour.eval.harness import STOP_REQUESTED, RunInterrupted, TrialOptions, plan_keys, run_plan
    from bt_pour.eval.private_ray import ClusterFailed
    from bt_pour.eval.store import TrialLog, read_trials, validate_for_resume

    base = TrialOptions(
        backend=args.backend,
        material_model=args.material_model,
        perception=None if args.perception == "none" else args.perception,
        resolver=args.resolver,
        model=args.model,
        model_options={k: v for k, v in models.model_options(args).items() if v is not None},
        **physics.threshold_overrides(args),
        sequencer=args.sequencer,
        sequencer_model=args.sequencer_model,
        replay_llm=None if args.replay_llm is None else str(Path(args.replay_llm).resolve()),
        perception_corrections=args.perception_corrections,
    )
    runs = [TrialOptions(**{**base.__dict__, "planner_profile": p, "disturbance": d}) for d in disturbances
            for p in profiles]  # fmt: skip
    keys = plan_keys(tasks, conditions, trials, args.first_seed)
    log_path = out / "trials.jsonl"
    problem = validate_for_resume(log_path, runs, allow_mixed=args.mixed_commits) if log_path.exists() else None
    if problem:
        return _fail(f"--resume {log_path}: {problem}", "PreconditionFailed", "resume")
    log = TrialLog(log_path)
    done = {k for k in log.done()}
    already = sum((*k, *o.variant()) in done for o in runs for k in keys)
    total = len(keys) * len(runs)
    where = f"Ray ({args.ray})" if args.ray else f"{args.workers} worker process{'es' if args.workers > 1 else ''}"
    print(
        f"{total} trials: {len(tasks)} tasks x {len(conditions)} conditions x {trials} seeds x {len(profiles)} planner "
        f"profile(s) x {len(disturbances)} disturbance(s), on {where}"
        + ("" if args.ray or args.workers > 1 else "; --workers N runs N at once")
        + ("; --quick runs 40" if total > 100 and not args.quick else ""),
        flush=True,
    )
    progress = Progress(total, already)
    t0 = time.perf_counter()
    # Ctrl-C and a kill stop the whole run, not only the trial they land in (a remote Ray driver keeps Ray's
    # handlers; a local cluster runs in its own process, which the run ends).
    stops = () if args.ray not in (None, "local") else (signal.SIGINT, signal.SIGTERM)
    STOP_REQUESTED.clear()
    previous = {sig: signal.signal(sig, _interrupt) for sig in stops}
    try:
        for options in runs:
            run_plan(keys, log, options, workers=args.workers, ray_address=args.ray, on_record=progress.update)
    except (RunInterrupted, KeyboardInterrupt):
        print("\ninterrupted: every finished trial is in the log; --resume continues", file=sys.stderr)
        return 130
    except ClusterFailed as exc:
        return _fail(f"{exc}; every finished trial is in the log, --resume continues", "ExecutionFailed", "ray")
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        STOP_REQUESTED.clear()  # a later run in this process starts afresh
        log.close()
    wanted = {(*k, *o.variant()) for o in runs for k in keys}
    from bt_pour.eval.store import key_of

    records = [r for r in read_trials(log_path) if key_of(r) in wanted]
    safety = None if args.no_safety else _safety(tasks, conditions, base, out)
    try:
        paths = report.write(out, records, safety, mixed_ok=args.mixed_commits)
    except report.MixedRecords as exc:
        return _fail(str(exc), "PreconditionFailed", "report")
    minutes = (time.perf_counter() - t0) / 60
    print(f"\n{len(records)} trials in {minutes:.1f} min; report: {paths['md']} and {paths['html']}")
    return 0


def _missing_extras(args: argparse.Namespace) -> str | None:
    """Why the run cannot start here (an optional part it needs is not installed), before any trial is logged."""
    needed = []
    if args.backend == "mujoco":
        needed.append(NEEDS["mujoco"])
    if args.perception != "none" and not args.report_only:
        needed.append(NEEDS["perception"])
    if args.ray is not None:
        needed.append(NEEDS["ray"])
    for module, extra in needed:
        if importlib.util.find_spec(module) is None:
            return f"this run needs bt_pour's optional part [{extra}] ({module} is not installed): " + (
                f"pip install 'bt_pour[{extra}]'"
            )
    if args.ray == "local" and not args.report_only:
        from bt_pour.eval.private_ray import isolation_problem, refusal

        problem = isolation_problem()
        if problem is not None:
            return refusal(problem)
    return None


def _saved_safety(out: Path) -> dict[str, Any] | None:
    """The safety probes a run wrote beside its log (a recount keeps them in the report)."""
    path = out / "safety.json"
    if not path.is_file():
        return None
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) and "header" in doc and "rows" in doc else None


def _safety(tasks: list[str], conditions: list[str], options: Any, out: Path) -> dict[str, Any] | None:
    from bt_pour.eval.safety import probe_all

    return probe_all(tasks, conditions, options, out / "safety.json")


class Progress:
    """A line per finished trial with the cell's success so far, and a bar."""

    def __init__(self, total: int, already: int) -> None:
        self.total, self.done = total, already
        self.cells: dict[str, list[int]] = {}
        if already:
            print(f"resuming: {already} of {total} trials already recorded", flush=True)

    def update(self, rec: dict[str, Any]) -> None:
        """Print one trial's result."""
        self.done += 1
        cell = f"{rec['task']}/{rec['condition']} ({rec.get('planner_profile', 'exhaustive')})"
        k, n = self.cells.setdefault(cell, [0, 0])
        self.cells[cell] = [k + bool(rec.get("success")), n + 1]
        k, n = self.cells[cell]
        bar = "#" * int(30 * self.done / max(1, self.total))
        f = rec.get("failure") or {}
        what = "success" if rec.get("success") else f"{f.get('code')} at {f.get('stage')}"
        print(
            f"[{bar:<30}] {self.done}/{self.total} {cell} seed {rec['seed']}: {what} "
            f"(cell {k}/{n}, {rec.get('wall_s', 0):.1f} s)",
            flush=True,
        )


def _interrupt(signum: int, frame: object) -> None:
    """SIGINT/SIGTERM handler: stop the run (the log is closed, running trials are dropped, workers end)."""
    from bt_pour.eval.harness import RunInterrupted, request_stop

    request_stop()
    raise RunInterrupted
