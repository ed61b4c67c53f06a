"""What a disturbed world costs: CPU per trial without and with a disturbance, and per look of the camera.

    nice .venv/bin/python bench/bench_disturbance.py --seeds 5 --out bench/results_disturbance.md

Each trial is `bt_pour.eval.harness.run_trial(task, "ours", seed, TrialOptions(disturbance=...))` on the MuJoCo
backend with the reduced-order material and the colour detector, in this process, one after the other; CPU is the
trial's own `process_time` (the machine is shared: wall time is not reported as a speed). The ratio is of medians
over the same tasks and seeds.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bt_pour.eval.harness import TrialOptions, run_trial, stamp  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--tasks", default="t1,t2,t3,t4")
    ap.add_argument("--disturbances", default="none,realistic,harsh")
    ap.add_argument("--out", default=None)
    ap.add_argument(
        "--from-records",
        nargs="*",
        metavar="TRIALS.jsonl",
        help="take the trials from evaluation logs instead of running them (ours, exhaustive, these tasks and seeds)",
    )
    args = ap.parse_args()
    tasks, dists = args.tasks.split(","), args.disturbances.split(",")
    cpu: dict[str, list[float]] = {d: [] for d in dists}
    ok: dict[str, int] = {d: 0 for d in dists}
    looks: dict[str, list[int]] = {d: [] for d in dists}

    codes: set[str] = set()

    def take(rec: dict) -> None:
        codes.add(str((rec.get("stamp") or {}).get("code", stamp(TrialOptions())["code"])))
        d = rec.get("disturbance", "none")
        cpu[d].append(float(rec["cpu_s"]))
        ok[d] += bool(rec["success"])
        looks[d].append(len(rec.get("reobserved") or []))

    source = "run here, one trial after another in one process"
    if args.from_records:
        from bt_pour.eval.store import read_trials

        for path in args.from_records:
            for rec in read_trials(path):
                if (rec["condition"] == "ours" and rec.get("planner_profile", "exhaustive") == "exhaustive"
                        and rec["task"] in tasks and rec["seed"] < args.seeds
                        and rec.get("disturbance", "none") in dists):  # fmt: skip
                    take(rec)
        source = "read from the evaluation logs " + ", ".join(args.from_records) + " (trials on 2 pool workers)"
    else:
        for seed in range(args.seeds):
            for task in tasks:
                for d in dists:
                    rec = run_trial(task, "ours", seed, TrialOptions(disturbance=d))
                    take(rec)
                    print(f"{task} seed {seed} {d}: {rec['cpu_s']:.2f} s CPU, success {rec['success']}", flush=True)
    dists = [d for d in dists if cpu[d]]
    base = statistics.median(cpu[dists[0]])
    lines = [
        "# What a disturbed world costs",
        "",
        f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python "
        f"{platform.python_version()}; {time.strftime('%Y-%m-%d')}; trials made by code {', '.join(sorted(codes))}.",
        f"Tasks {', '.join(tasks)}, seeds 0-{args.seeds - 1}, condition ours, planner exhaustive, MuJoCo reduced-order "
        f"material, colour detector; CPU seconds per trial (the trial's own process time), {source}.",
        "",
        "| disturbance | trials | success | CPU median (s) | CPU p90 (s) | looks per trial (median) "
        f"| ratio to {dists[0]} |",
        "|---|---|---|---|---|---|---|",
    ]
    for d in dists:
        xs = sorted(cpu[d])
        p90 = xs[min(len(xs) - 1, int(0.9 * len(xs)))]
        med = statistics.median(xs)
        lines.append(
            f"| {d} | {len(xs)} | {ok[d]}/{len(xs)} | {med:.2f} | {p90:.2f} | {statistics.median(looks[d]):.0f} | "
            f"{med / base:.2f} |"
        )
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
