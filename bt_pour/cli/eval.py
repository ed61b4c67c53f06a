"""`bt-pour eval`: the seed's success tables in simulation, with intervals, resumable, locally or on Ray."""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path
from typing import Any

TASKS = ("t1", "t2", "t3", "t4", "fruit")
CONDITIONS = ("ours", "fsm", "no_task_graph", "no_retry", "no_safe_pose")


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("eval", help="run randomised trials per task and condition; write the success tables")
    p.add_argument("--tasks", default=",".join(TASKS), help=f"comma-separated, of {', '.join(TASKS)}")
    p.add_argument("--conditions", default=",".join(CONDITIONS), help=f"comma-separated, of {', '.join(CONDITIONS)}")
    p.add_argument("--trials", type=int, default=20, help="trials per task and condition (seeds 0..N-1)")
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--quick", action="store_true", help="4 trials a cell, t1 and t4 only: what a newcomer runs first")
    p.add_argument("--workers", type=int, default=1, help="local worker processes")
    p.add_argument(
        "--ray",
        nargs="?",
        const="local",
        default=None,
        metavar="ADDRESS",
        help="run the trials as Ray tasks (no address: start a local Ray cluster)",
    )
    p.add_argument("--out", default="eval-out", help="output folder (trials.jsonl, report.md/.html, success.png)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out, skipping recorded trials")
    p.add_argument("--backend", choices=["mujoco", "kinematic"], default="mujoco")
    p.add_argument("--material-model", choices=["reduced", "particles"], default="reduced")
    p.add_argument("--perception", choices=["color", "oracle", "yolo", "none"], default="color")
    p.add_argument("--resolver", choices=["offline", "claude"], default="offline")
    p.add_argument("--min-transfer", type=float, default=0.8, help="mass fraction that must reach the target")
    p.add_argument("--max-source-tilt", type=float, default=10.0, help="deg")
    p.add_argument("--max-source-offset", type=float, default=0.03, help="m")
    p.add_argument("--no-safety", action="store_true", help="skip the safety probes")
    p.add_argument("--report-only", action="store_true", help="recount --out/trials.jsonl and write the report")
    p.set_defaults(func=run, outputs=())


def run(args: argparse.Namespace) -> int:
    """Plan the trials, run what is not recorded yet, write the report; exit 1 on bad arguments."""
    from bt_pour.cli.output import print_json
    from bt_pour.eval.conditions import parse_list

    try:
        tasks = ["t1", "t4"] if args.quick else parse_list(args.tasks, TASKS, "tasks")
        conditions = parse_list(args.conditions, CONDITIONS, "conditions")
        trials = 4 if args.quick else args.trials
        if trials < 1 or args.workers < 1:
            raise ValueError("--trials and --workers must be at least 1")
    except ValueError as exc:
        print_json({"ok": False, "failure": {"code": "SchemaInvalid", "stage": "arguments", "message": str(exc)}})
        return 1
    from bt_pour.eval import report
    from bt_pour.eval.harness import STOP_REQUESTED, RunInterrupted, TrialOptions, plan_keys, run_plan
    from bt_pour.eval.store import TrialLog, read_trials

    out = Path(args.out)
    log_path = out / "trials.jsonl"
    if args.report_only:
        paths = report.write(out, read_trials(log_path))
        print(f"report: {paths['md']} ({len(read_trials(log_path))} trials)")
        return 0
    if log_path.exists() and not args.resume:
        print(f"{log_path} exists: add --resume to continue that run, or choose another --out", file=sys.stderr)
        return 1
    options = TrialOptions(
        backend=args.backend,
        material_model=args.material_model,
        perception=None if args.perception == "none" else args.perception,
        resolver=args.resolver,
        min_fraction=args.min_transfer,
        max_source_tilt_deg=args.max_source_tilt,
        max_source_offset_m=args.max_source_offset,
    )
    keys = plan_keys(tasks, conditions, trials, args.first_seed)
    log = TrialLog(log_path)
    progress = Progress(len(keys), len(log.done() & set(keys)))
    t0 = time.perf_counter()
    # Ctrl-C and a kill stop the whole run, not only the trial they land in (Ray keeps its own handlers).
    stops = () if args.ray is not None else (signal.SIGINT, signal.SIGTERM)
    STOP_REQUESTED.clear()
    previous = {sig: signal.signal(sig, _interrupt) for sig in stops}
    try:
        run_plan(keys, log, options, workers=args.workers, ray_address=args.ray, on_record=progress.update)
    except (RunInterrupted, KeyboardInterrupt):
        print("\ninterrupted: every finished trial is in the log; --resume continues", file=sys.stderr)
        return 130
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        STOP_REQUESTED.clear()  # a later run in this process starts afresh
        log.close()
    records = [r for r in read_trials(log_path) if (r["task"], r["condition"], r["seed"]) in set(keys)]
    safety = None if args.no_safety else _safety(tasks, conditions, options, out)
    paths = report.write(out, records, safety)
    minutes = (time.perf_counter() - t0) / 60
    print(f"\n{len(records)} trials in {minutes:.1f} min; report: {paths['md']} and {paths['html']}")
    return 0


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
        cell = f"{rec['task']}/{rec['condition']}"
        k, n = self.cells.setdefault(cell, [0, 0])
        self.cells[cell] = [k + bool(rec.get("success")), n + 1]
        k, n = self.cells[cell]
        bar = "#" * int(30 * self.done / self.total)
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
