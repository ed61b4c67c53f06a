"""Harness throughput: trials per minute with 1 and 2 local workers and on a local Ray cluster (same trials).

Physics (MuJoCo, reduced-order material) with the colour detector, as `bt-pour eval` runs by default.
Writes bench/results_eval.md. Wall time is what this measures (throughput), on a machine whose other load
is reported with the numbers; run it with nothing else running.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from benchlib import machine_line, write_results  # bench/ is on sys.path

from bt_pour.eval.harness import TrialOptions, plan_keys, run_plan
from bt_pour.eval.store import TrialLog, read_trials

ROOT = Path(__file__).resolve().parents[1]


def one(keys: list, workers: int, ray: bool) -> tuple[float, int, int]:
    """Wall seconds, trials run, successes."""
    with tempfile.TemporaryDirectory() as d:
        log = TrialLog(Path(d) / "t.jsonl")
        t0 = time.perf_counter()
        run_plan(keys, log, TrialOptions(), workers=workers, ray_address="local" if ray else None)
        wall = time.perf_counter() - t0
        recs = read_trials(Path(d) / "t.jsonl")
    if ray:
        import ray as ray_mod

        ray_mod.shutdown()
    return wall, len(recs), sum(bool(r["success"]) for r in recs)


def main() -> None:
    """Time the same plan of trials three ways."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=2, help="seeds per task and condition")
    args = ap.parse_args()
    keys = plan_keys(["t1", "t2", "t3", "t4", "fruit"], ["ours", "fsm"], args.trials)
    rows = []
    for name, workers, ray in (
        ("1 worker", 1, False),
        ("2 workers", 2, False),
        ("Ray, local cluster, 2 CPUs", 2, True),
    ):
        wall, n, k = one(keys, workers, ray)
        rows.append((name, n, wall, 60 * n / wall, k))
        print(f"{name}: {n} trials in {wall:.0f} s = {60 * n / wall:.1f} trials/min ({k} successes)", flush=True)
    lines = [
        machine_line(f"; load average at the end {os.getloadavg()[0]:.1f}"),
        "",
        f"{len(keys)} trials (t1-t4 and fruit x ours and fsm x {args.trials} seeds), MuJoCo reduced-order material,"
        " colour detector.",
        "",
        "| runner | trials | wall | trials / min | successes |",
        "|---|---|---|---|---|",
        *[f"| {n} | {t} | {w:.0f} s | {r:.1f} | {k} |" for n, t, w, r, k in rows],
    ]
    write_results(ROOT / "bench" / "results_eval.md", lines)


if __name__ == "__main__":
    main()
