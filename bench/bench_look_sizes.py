"""How far a later look's size of an object strays from the belief's: the measurement behind LOOK_SIZE_NEWS_M.

    nice -n 10 .venv/bin/python bench/bench_look_sizes.py [--tasks t1,t2,t3,t4] [--seeds 6] [--looks 3]
        [--disturbance realistic] [--no-write]

Each trial world (`bt_pour.eval.worlds.generate(task, seed, disturbance)`, the harness's own sensor: its degraded
recalibration and its light, depth-error and jitter conditions) is perceived once as a trial starts, then looked at
`--looks` more times with the arm at its safe pose and nothing moved (each look its own sensor noise), as a retry's
or a look-before-grasp's look is taken. For every cylinder a look names, it reports the look's radius minus the
belief's (the first look's) and minus the truth: a rigid object does not change size, so look-to-look differences
are the camera's own noise, and the few far outside them are segments fused with a neighbour or cut by one.
Writes bench/results_look_sizes.md.
"""

from __future__ import annotations

import argparse
import datetime
import platform
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def looks(task: str, seed: int, disturbance: str, n: int) -> list[dict[str, Any]]:
    """Every cylinder's radius in `n` later looks at one trial world, beside its belief and its truth."""
    from bt_pour.engine import Engine
    from bt_pour.eval import harness
    from bt_pour.eval.worlds import generate
    from bt_pour.failures import Failure
    from bt_pour.scene.description import parse_scene

    trial = generate(task, seed, disturbance)
    options = {"material_model": "reduced", "world": harness._true_world(trial), "physics": trial.physics}
    engine = Engine(parse_scene(trial.scene, f"{task} {seed}"), backend="mujoco", backend_options=options,
                    audit_log=False, seed=seed)  # fmt: skip
    rows: list[dict[str, Any]] = []
    try:
        camera, conditions = harness._sensor(trial)
        if isinstance(engine.perceive("color", camera=camera, conditions=conditions), Failure):
            return rows
        truth = {o["id"]: o.get("radius") for o in (trial.world or trial.scene)["objects"]}
        belief = {oid: st.spec.radius for oid, st in engine.scene.objects.items()}
        for k in range(n):
            seen = engine._look()
            if isinstance(seen, Failure):
                continue
            desc, report = seen
            for o in desc.objects:
                if o.radius is not None and truth.get(o.id) is not None and belief.get(o.id) is not None:
                    rows.append({"id": o.id, "look": k + 1, "r": o.radius, "belief": belief[o.id],
                                 "truth": truth[o.id]})  # fmt: skip
            for oid, d_mm in report.get("not_itself_mm", {}).items():  # seen, not taken: its size was not the object's
                if truth.get(oid) is not None and belief.get(oid) is not None:
                    r = belief[oid] + d_mm / 1000
                    rows.append({"id": oid, "look": k + 1, "r": r, "belief": belief[oid], "truth": truth[oid]})
    finally:
        engine.close()
    return rows


def main() -> None:
    """Measure and write the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tasks", default="t1,t2,t3,t4")
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--looks", type=int, default=3)
    ap.add_argument("--disturbance", default="realistic")
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    rows = [r for t in args.tasks.split(",") for s in range(args.seeds) for r in looks(t, s, args.disturbance,
                                                                                       args.looks)]  # fmt: skip
    pct = [1, 5, 50, 95, 99]
    lines = [
        "# A later look's size against the belief's",
        "",
        f"Machine: {platform.machine()}, Python {platform.python_version()}; {datetime.date.today()}; "
        f"tasks {args.tasks}, seeds 0-{args.seeds - 1}, disturbance `{args.disturbance}`, {args.looks} later looks "
        "a world (`bench/bench_look_sizes.py`).",
        "",
        f"| radius difference (mm), {len(rows)} looks of a cylinder | p{' / p'.join(map(str, pct))} | max abs |",
        "|---|---|---|",
    ]
    for name, a, b in (("later look - belief", "r", "belief"), ("later look - truth", "r", "truth"),
                       ("belief (first look) - truth", "belief", "truth")):  # fmt: skip
        d = np.array([1000 * (r[a] - r[b]) for r in rows])
        lines.append(f"| {name} | {' / '.join(f'{v:.1f}' for v in np.percentile(d, pct))} | {np.abs(d).max():.1f} |")
    d = np.array([1000 * abs(r["r"] - r["belief"]) for r in rows])
    lines += ["", "Looks whose radius strays from the belief's by more than: " + ", ".join(
        f"{t} mm: {int((d > t).sum())}" for t in (5, 10, 15, 20)) + "."]  # fmt: skip
    text = "\n".join(lines) + "\n"
    print(text)
    if not args.no_write:
        (ROOT / "bench" / "results_look_sizes.md").write_text(text)


if __name__ == "__main__":
    main()
