"""Physical execution on the harness's randomised worlds, with perception off: success and why trials fail.

Run: nice -n 10 .venv/bin/python bench/bench_trials_physics.py [--tasks t1,t2,t3,t4,fruit]
     [--conditions ours,fsm] [--seeds 8] [--material reduced|particles] [--workers 1]
     [--jsonl bench/trials_physics.jsonl] [--out bench/results_trials_physics.md] [--label NAME]

Every trial is `bt_pour.eval.harness.run_trial(task, condition, seed, TrialOptions(perception=None,
material_model=...))`: the planner works on the scene file's true poses, so what fails here fails in
the physical execution (grasp, carry, pour, place) or in planning, never in perception. Success is the
harness's own definition (`trial_outcome`). Per trial the bench also records what the physics backend
measured on the way (the largest slip of a held object relative to the fingers, each egg's peak contact
force), by wrapping `MujocoBackend.execute`; that is bench instrumentation only, it changes nothing.

The report (Markdown) has success per family and condition, the failure breakdown (code and stage),
the carry slip and the eggs' peak forces. Records go to a JSONL file as each trial ends, so a run can be
resumed (`--jsonl` with the same file) and several labelled runs (before/after) compared in one report.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections import Counter, defaultdict
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from bench_physics import machine  # the same machine line as the physics bench (bench/ is on sys.path)

ROOT = Path(__file__).resolve().parents[1]


def one_trial(task: str, condition: str, seed: int, material: str) -> dict[str, Any]:
    """One harness trial, plus what the physics backend measured while carrying and pouring."""
    from bt_pour.backends.mujoco.backend import MujocoBackend
    from bt_pour.eval.harness import TrialOptions, run_trial

    seen: dict[str, Any] = {"slip_m": {}, "slip_deg": {}, "egg_peak_n": {}}
    execute = MujocoBackend.execute

    def observed(self: MujocoBackend, vt: Any, scene: Any, progress: Any, cancel: Any) -> Any:
        res = execute(self, vt, scene, progress, cancel)
        fb = res.feedback
        if fb is not None:
            for g in fb.grasps:
                for key in ("slip_m", "slip_deg"):
                    v = g.evidence.get(key)
                    if v is not None:
                        seen[key][g.object_id] = max(seen[key].get(g.object_id, 0.0), float(v))
            for d in fb.drops:
                for key in ("slip_deg",):
                    v = d.evidence.get(key)
                    if v is not None:
                        seen[key][d.object_id] = max(seen[key].get(d.object_id, 0.0), float(v))
        if self.material is not None:
            for src, bodies in self.material.pieces.items():
                if bodies:
                    seen["egg_peak_n"][src] = [round(f, 1) for f in self.material.peak_forces(src)]
        return res

    MujocoBackend.execute = observed
    try:
        rec = run_trial(task, condition, seed, TrialOptions(perception=None, material_model=material))
    finally:
        MujocoBackend.execute = execute
    rec["physics_seen"] = seen
    return rec


def run(args: argparse.Namespace) -> list[dict[str, Any]]:
    """Run (or resume) every (task, condition, seed) of the arguments; records appended to the JSONL."""
    path = Path(args.jsonl)
    done: dict[tuple[str, str, int, str], dict[str, Any]] = {}
    if path.exists():
        for line in path.read_text().splitlines():
            if line.strip():
                r = json.loads(line)
                done[(r["task"], r["condition"], r["seed"], r.get("label", ""))] = r
    seeds = (
        [int(x) for x in args.seed_list.split(",")]
        if args.seed_list
        else range(args.first_seed, args.first_seed + args.seeds)
    )
    keys = [(t, c, s) for s in seeds for t in args.tasks.split(",") for c in args.conditions.split(",")]
    todo = [k for k in keys if (*k, args.label) not in done]
    out = [done[(*k, args.label)] for k in keys if (*k, args.label) in done]
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a") as fh:

        def keep(rec: dict[str, Any]) -> None:
            rec["label"] = args.label
            fh.write(json.dumps(rec, default=str) + "\n")
            fh.flush()
            out.append(rec)
            f = rec.get("failure") or {}
            print(
                f"{rec['task']:5s} {rec['condition']:4s} seed {rec['seed']:2d}: "
                f"{'ok  ' if rec['success'] else 'FAIL'} {f.get('code', '')} {str(f.get('stage', ''))[:60]} "
                f"({rec['wall_s']:.0f} s)",
                flush=True,
            )

        if args.workers <= 1:
            for t, c, s in todo:
                keep(one_trial(t, c, s, args.material))
        else:
            with ProcessPoolExecutor(max_workers=args.workers, mp_context=get_context("spawn")) as pool:
                futures = {pool.submit(one_trial, t, c, s, args.material) for t, c, s in todo}
                while futures:
                    finished, futures = wait(futures, return_when=FIRST_COMPLETED)
                    for f in finished:
                        keep(f.result())
    return out


def failure_key(rec: dict[str, Any]) -> str:
    """A trial's failure as `code @ stage` (the stage without object names, so families group)."""
    f = rec.get("failure") or {}
    stage = str(f.get("stage", ""))
    msg = str(f.get("message", ""))
    if f.get("code") == "OutcomeFailed":
        return f"OutcomeFailed: {msg[:70]}"
    return f"{f.get('code', '?')} @ {stage[:70]}"


def report(records: list[dict[str, Any]], args: argparse.Namespace, wall_s: float) -> str:
    """The Markdown report: success, failures, slip and egg forces per label, family and condition."""
    labels = list(dict.fromkeys(r.get("label", "") for r in records))
    lines = [
        "# Physical execution on the harness's worlds (perception off)",
        "",
        f"Machine: {machine()}. Material model: {args.material}. Perception: none (planning on the scene "
        "file's true poses). Success: the harness's `trial_outcome` (material >= 0.8 in the target, every "
        "egg unbroken, source upright within 10 deg and 3 cm of its spot, no unplanned arm contact).",
        f"Generated by `bench/bench_trials_physics.py` in {wall_s:.0f} s wall this run.",
        "",
    ]
    for label in labels:
        recs = [r for r in records if r.get("label", "") == label]
        lines += [
            f"## {label or 'run'}",
            "",
            "| family | condition | success | failures (code @ stage) |",
            "|---|---|---|---|",
        ]
        cells: dict[tuple[str, str], list[dict[str, Any]]] = defaultdict(list)
        for r in recs:
            cells[(r["task"], r["condition"])].append(r)
        for (task, cond), rs in sorted(cells.items()):
            ok = sum(1 for r in rs if r["success"])
            fails = Counter(failure_key(r) for r in rs if not r["success"])
            why = "; ".join(f"{n}x {k}" for k, n in fails.most_common()) or "-"
            lines.append(f"| {task} | {cond} | {ok}/{len(rs)} | {why} |")
        slips = [max(r["physics_seen"]["slip_m"].values(), default=0.0) for r in recs if "physics_seen" in r]
        degs = [max(r["physics_seen"]["slip_deg"].values(), default=0.0) for r in recs if "physics_seen" in r]
        # The eggs that were poured (T3 egg worlds), not those standing by in another world's mug.
        eggs = [
            f
            for r in recs
            if r.get("tags", {}).get("material") == "eggs"
            for src, fs in r.get("physics_seen", {}).get("egg_peak_n", {}).items()
            if any(src == s for s, _ in r.get("pours", [("mug_eggs", "")]))
            for f in fs
        ]
        lines.append("")
        if slips:
            lines.append(
                f"Largest slip of a held object relative to the fingers, per trial: median "
                f"{1000 * statistics.median(slips):.1f} mm, max {1000 * max(slips):.1f} mm; rotation median "
                f"{statistics.median(degs):.2f} deg, max {max(degs):.1f} deg; trials over 5 mm: "
                f"{sum(1 for s in slips if s > 0.005)}/{len(slips)}."
            )
        if eggs:
            lines.append(
                f"Poured eggs' peak contact force ({len(eggs)} eggs, T3 egg worlds): median "
                f"{statistics.median(eggs):.1f} N, max {max(eggs):.1f} N; over the 45 N break threshold: "
                f"{sum(1 for f in eggs if f > 45.0)}."
            )
        walls = [r["wall_s"] for r in recs]
        lines += ["", f"Trial wall time: median {statistics.median(walls):.0f} s, max {max(walls):.0f} s.", ""]
    return "\n".join(lines) + "\n"


def main() -> None:
    """Parse the arguments, run, write the report."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", default="t1,t2,t3,t4,fruit")
    p.add_argument("--conditions", default="ours,fsm")
    p.add_argument("--seeds", type=int, default=8)
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--seed-list", default="", help="comma-separated seeds instead of --seeds/--first-seed")
    p.add_argument("--material", default="reduced", choices=["reduced", "particles"])
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--label", default="", help="name of this run in the report (e.g. before / after)")
    p.add_argument("--jsonl", default=str(ROOT / "bench" / "trials_physics.jsonl"))
    p.add_argument("--out", default=str(ROOT / "bench" / "results_trials_physics.md"))
    p.add_argument("--report-only", action="store_true", help="rewrite the report from the JSONL, run nothing")
    args = p.parse_args()
    t0 = time.perf_counter()
    if args.report_only:
        records = [json.loads(x) for x in Path(args.jsonl).read_text().splitlines() if x.strip()]
    else:
        run(args)
        records = [json.loads(x) for x in Path(args.jsonl).read_text().splitlines() if x.strip()]
    Path(args.out).write_text(report(records, args, time.perf_counter() - t0))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
