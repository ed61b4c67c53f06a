"""Two evaluation runs world by world: what a change of code or options gained and lost, and what stayed identical.

    .venv/bin/python bench/compare_runs.py NEW/trials.jsonl OLD/trials.jsonl.gz [--out FILE.md] [--identical]

Per condition, planner profile and disturbance present in NEW: successes in NEW and in OLD over the same worlds (the
same task and seed is the same world), the worlds gained and lost, the exact McNemar p of the pair, NEW's failure
causes against OLD's, and the trials that touched something the plan did not (and above 50 N). With
`--identical`, how many records of the same trial agree in outcome, failure and tool calls (a change that should
move no trial). Reads `.jsonl` or `.jsonl.gz`; internal errors count as failures, as the report counts them out.
"""

from __future__ import annotations

import argparse
import gzip
import json
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from bt_pour.eval.stats import Rate, mcnemar_exact

Key = tuple[str, str, int, str, str]  # task, condition, seed, planner profile, disturbance


def load(path: str) -> dict[Key, dict[str, Any]]:
    """The records of a trial log by trial key (the last record of a key wins)."""
    opener = gzip.open if path.endswith(".gz") else open
    out: dict[Key, dict[str, Any]] = {}
    with opener(path, "rt") as fh:  # type: ignore[operator]
        for line in fh:
            if line.strip():
                r = json.loads(line)
                out[(r["task"], r["condition"], int(r["seed"]), r.get("planner_profile", "exhaustive"),
                     r.get("disturbance", "none"))] = r  # fmt: skip
    return out


def cause(r: dict[str, Any]) -> str:
    """A failed trial's cause: its failure code and the first word of its stage (object ids left out)."""
    f = r.get("failure") or {}
    stage = str(f.get("stage") or "?").split(" ")[0].rstrip(":")
    return f"{f.get('code', '?')} at {stage}"


def contact(r: dict[str, Any]) -> tuple[bool, bool]:
    """Whether a trial touched something its plan did not, and whether above 50 N."""
    contacts = (r.get("outcome") or {}).get("unplanned_contacts") or []
    peak = max((float(c.get("peak_force_n") or c.get("force_n") or 0.0) for c in contacts), default=0.0)
    return bool(contacts), peak > 50.0


def same(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Whether two records of one trial agree in outcome, failure and the tool calls made."""

    def digest(r: dict[str, Any]) -> Any:
        f = r.get("failure") or {}
        calls = [c.get("tool") if isinstance(c, dict) else c for c in r.get("tool_calls") or []]
        return r.get("success"), f.get("code"), f.get("stage"), calls, r.get("world_digest")

    return bool(digest(a) == digest(b))


def compare(new: dict[Key, dict[str, Any]], old: dict[Key, dict[str, Any]], identical: bool) -> list[str]:
    """The comparison as markdown lines."""
    groups: dict[tuple[str, str, str], list[Key]] = defaultdict(list)
    for k in new:
        groups[(k[1], k[3], k[4])].append(k)
    lines = [
        "| condition | profile | disturbance | new | old, same worlds | gained / lost | McNemar p "
        "| contact (>50 N) new / old |",
        "|---|---|---|---|---|---|---|---|",
    ]
    notes: list[str] = []
    for (cond, prof, dist), keys in sorted(groups.items()):
        both = [k for k in keys if k in old]
        kn = sum(bool(new[k].get("success")) for k in keys)
        ko = sum(bool(old[k].get("success")) for k in both)
        gained = sorted(k for k in both if new[k].get("success") and not old[k].get("success"))
        lost = sorted(k for k in both if not new[k].get("success") and old[k].get("success"))
        cn = [contact(new[k]) for k in keys]
        co = [contact(old[k]) for k in both]
        lines.append(
            f"| {cond} | {prof} | {dist} | {Rate(kn, len(keys)).text()} | "
            f"{Rate(ko, len(both)).text() if both else '-'} | {len(gained)} / {len(lost)} | "
            f"{mcnemar_exact(len(gained), len(lost)):.3f} | {sum(c for c, _ in cn)} ({sum(h for _, h in cn)}) / "
            f"{sum(c for c, _ in co)} ({sum(h for _, h in co)}) |"
        )
        causes_new = Counter(cause(new[k]) for k in keys if not new[k].get("success"))
        causes_old = Counter(cause(old[k]) for k in both if not old[k].get("success"))
        notes.append(f"\n**{cond}, {prof}, {dist}**: lost {', '.join(f'{k[0]}/{k[2]}' for k in lost) or 'none'}")
        for c in sorted(set(causes_new) | set(causes_old), key=lambda c: -causes_new[c]):
            notes.append(f"- {c}: {causes_new[c]} (old {causes_old[c]})")
        if identical and both:
            notes.append(f"- records identical to old: {sum(same(new[k], old[k]) for k in both)} of {len(both)}")
    return lines + notes


def main() -> int:
    """Compare and print (or write) the markdown."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("new")
    ap.add_argument("old")
    ap.add_argument("--out", default=None)
    ap.add_argument("--identical", action="store_true", help="count records that agree with old's")
    args = ap.parse_args()
    text = "\n".join(compare(load(args.new), load(args.old), args.identical)) + "\n"
    print(text)
    if args.out:
        Path(args.out).write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
