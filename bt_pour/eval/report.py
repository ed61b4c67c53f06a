"""The evaluation report: the seed's tables beside ours, Wilson intervals, paired comparisons, recovery, causes, plots.

Every number is recounted from the trial log (`summarise`), so the report and a recount from the JSONL
always agree. Trials are grouped by planner profile and disturbance; within a group a cell is a (task,
condition). A trial that ended in an internal error (the simulation broke, not the robot) is excluded from
its cell's rate and listed. Cells say which stand-ins produced them (the offline resolver for a language
model, an oracle detector); a condition that needs a language model and had none is reported as not run.
Retries and rescues are counted over all trials, and conditions are also compared world by world (the same
seed is the same world in every condition): how many worlds one mechanism saved that the other lost.
"""

from __future__ import annotations

import html
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import yaml

from bt_pour.eval.conditions import CONDITIONS, SEED_NAMES
from bt_pour.eval.stats import Rate, difference, mcnemar_exact
from bt_pour.eval.worlds import generate
from bt_pour.outputs import write_text_atomic

MAIN = ("ours", "fsm", "no_task_graph")
ABLATIONS = ("ours", "no_safe_pose", "no_retry")
TASKS = ("t1", "t2", "t3", "t4")
SEED_TRIALS = 10  # physical trials per cell in the seed's tables
RECOVERY_KEYS = ("rrt_retries", "range_fallbacks", "clearance_fallbacks", "winding_alternatives", "stage_failures")


class MixedRecords(ValueError):
    """The records come from different code (commits) and mixing them was not asked for."""


def seed_reference() -> dict[str, Any]:
    """The published success tables (shared/reference/seed_results.yaml, shipped in agent/)."""
    from bt_pour.resources import data_file

    return yaml.safe_load(data_file("agent", "reference", "seed_results.yaml").read_text())


def excluded(record: dict[str, Any]) -> bool:
    """Whether a trial is left out of the rates: an internal error says nothing about the robot."""
    return (record.get("failure") or {}).get("code") == "InternalError"


def recovery_moves(record: dict[str, Any]) -> tuple[int, int]:
    """(retries, retries through the safe pose) in a record's calls: a transiently failed call made again,
    directly or after a go_to_safe_pose (the tree's and the recovering executor's pattern)."""
    calls = record.get("tool_calls") or []
    retries = safe = 0
    for i, c in enumerate(calls):
        if c.get("ok") or c.get("failure") not in _TRANSIENT:
            continue
        nxt = calls[i + 1] if i + 1 < len(calls) else None
        if nxt is not None and nxt["tool"] == c["tool"]:
            retries += 1
        elif nxt is not None and nxt["tool"] == "go_to_safe_pose" and i + 2 < len(calls):
            if calls[i + 2]["tool"] == c["tool"]:
                retries += 1
                safe += 1
    return retries, safe


_TRANSIENT = {"PlanningFailed", "TargetUnreachable", "VerificationFailed", "GraspFailed"}


def group_of(record: dict[str, Any]) -> tuple[str, str]:
    """The (planner profile, disturbance) a record belongs to."""
    return str(record.get("planner_profile", "exhaustive")), str(record.get("disturbance", "none"))


def summarise(records: list[dict[str, Any]]) -> dict[tuple[str, str], dict[str, dict[str, Any]]]:
    """Per group and cell (`task/condition`): counted trials, successes, failures, rules, recovery, stand-ins."""
    groups: dict[tuple[str, str], dict[str, dict[str, Any]]] = defaultdict(dict)
    ids_of: dict[tuple[str, int], set[str]] = {}
    for r in records:
        cells = groups[group_of(r)]
        key = f"{r['task']}/{r['condition']}"
        c = cells.setdefault(key, _empty_cell())
        c["wall"] += float(r.get("wall_s") or 0.0)
        c["cpu"] += float(r.get("cpu_s") or 0.0)
        if excluded(r):
            c["excluded"].append((int(r["seed"]), (r.get("failure") or {}).get("message", "")))
            continue
        c["n"] += 1
        c["outcomes"][int(r["seed"])] = bool(r.get("success"))
        retries, safe = recovery_moves(r)
        c["retries"] += int(r.get("retries_used") or retries)
        c["retried_trials"] += bool(retries or r.get("retries_used"))
        c["safe_pose_retries"] += safe
        c["reobserved"] += sum(1 for o in r.get("reobserved") or [] if o.get("by"))
        for k in RECOVERY_KEYS:
            c["planner"][k] += int((r.get("planner_recovery") or {}).get(k, 0))
        c["planner_trials"] += bool(any((r.get("planner_recovery") or {}).get(k) for k in RECOVERY_KEYS))
        if r.get("success"):
            c["k"] += 1
            c["rescued_by_retry"] += bool(retries or r.get("retries_used"))
            c["rescued_through_safe_pose"] += bool(safe)
            c["rescued_by_a_look_again"] += bool(looked_again(r))
        else:
            ids = ids_of.setdefault((r["task"], int(r["seed"])), _world_ids(r))
            f = r.get("failure") or {}
            c["failures"][f"{f.get('code', '?')} at {_stage(f.get('stage'), ids)}"] += 1
            for rule in r.get("failed_rules") or []:
                c["rules"][rule] += 1
        for name, label in (r.get("labels") or {}).items():
            if name in ("resolver", "sequencer", "engine", "detector"):
                c["labels"][f"{name}: {label}"] += 1
                if name == "sequencer" and label.startswith("not run"):
                    c["not_run"] = label
        det = (r.get("options") or {}).get("perception")
        if det and (r.get("options") or {}).get("perception_corrections"):
            det += (
                " with corrections (depth tared against the table, edge loss, reshaped proxies cleared, the robot's"
                " own image and body told from things)"
            )
        c["labels"][f"perception: {det or 'none (scene file poses)'}"] += 1
    for cells in groups.values():
        for c in cells.values():
            c["rate"] = Rate(c["k"], c["n"])
    return dict(groups)


def looked_again(record: dict[str, Any]) -> bool:
    """Whether a refusal of the camera's scene was lifted by a look again before anything was planned."""
    return any(o.get("tool") == "resolve" and o.get("resolved") for o in record.get("reobserved") or [])


def _empty_cell() -> dict[str, Any]:
    return {
        "k": 0,
        "n": 0,
        "failures": Counter(),
        "rules": Counter(),
        "retries": 0,
        "retried_trials": 0,
        "safe_pose_retries": 0,
        "rescued_by_retry": 0,
        "rescued_through_safe_pose": 0,
        "rescued_by_a_look_again": 0,
        "reobserved": 0,
        "planner": Counter(),
        "planner_trials": 0,
        "labels": Counter(),
        "outcomes": {},
        "excluded": [],
        "not_run": None,
        "wall": 0.0,
        "cpu": 0.0,
    }


def _world_ids(record: dict[str, Any]) -> set[str]:
    try:
        return {o["id"] for o in generate(record["task"], int(record["seed"])).scene["objects"]}
    except ValueError:
        return set()


def _stage(stage: str | None, ids: set[str]) -> str:
    """A stage name without the trial's object ids, so failures of one kind count together across worlds."""
    if not stage:
        return "?"
    return " ".join(w for w in stage.split() if w not in ids) or stage


def _cell(cells: dict[str, Any], task: str, cond: str) -> str:
    c = cells.get(f"{task}/{cond}")
    if c is None:
        return "—"
    if c["not_run"] and c["k"] == 0:
        return "not run (needs a language model)"
    return c["rate"].text()


def _pooled(cells: dict[str, Any], cond: str, tasks: tuple[str, ...]) -> Rate:
    got = [cells[f"{t}/{cond}"] for t in tasks if f"{t}/{cond}" in cells and not cells[f"{t}/{cond}"]["not_run"]]
    return Rate(sum(c["k"] for c in got), sum(c["n"] for c in got))


def _ran(cells: dict[str, Any], cond: str) -> bool:
    return any(k.endswith("/" + cond) and not c["not_run"] for k, c in cells.items())


def _seed_cell(p: float, n: int = SEED_TRIALS) -> str:
    """A seed cell (a fraction of its 10 real trials) with the Wilson interval those trials allow."""
    return Rate(round(p * n), n).text()


def _seed_mean(ref: dict[str, Any], table: str, cond: str, tasks: list[str]) -> str:
    """The seed's mean over the same tasks as ours (the seed's own 4-task mean only when all four ran)."""
    vals = [ref[table][SEED_NAMES.get(cond, cond)][t] for t in tasks]
    return f"{100 * sum(vals) / len(vals):.1f} %" if vals else "—"


def tables(cells: dict[str, Any], ref: dict[str, Any]) -> list[tuple[str, list[str], list[list[str]]]]:
    """(title, header, rows) of the main table, the ablation table, the no-tree table and the fruit task."""
    out = []
    tasks = [t for t in TASKS if any(k.startswith(t + "/") for k in cells)]
    for title, conds, key in (("Main comparison", MAIN, "main"), ("Ablations", ABLATIONS, "ablations")):
        conds = tuple(c for c in conds if any(k.endswith("/" + c) for k in cells))
        if not conds or not tasks:
            continue
        header = ["task"] + [f"{c}, simulated: rate [95 % CI] (k/n)" for c in conds]
        header += [f"seed {c} (10 real trials)" for c in conds]
        rows = [
            [t, *[_cell(cells, t, c) for c in conds], *[_seed_cell(ref[key][SEED_NAMES.get(c, c)][t]) for c in conds]]
            for t in tasks
        ]
        means = [_pooled(cells, c, tuple(tasks)).text() if _ran(cells, c) else _cell(cells, tasks[0], c) for c in conds]
        rows.append([f"pooled ({', '.join(tasks)})", *means, *[_seed_mean(ref, key, c, tasks) for c in conds]])
        out.append((title, header, rows))
    if any(k.endswith("/flat_sequence") for k in cells) and tasks:
        header = ["task", "ours", "flat_sequence (the tree's calls without the tree; not an LLM: no seed row)"]
        rows = [[t, _cell(cells, t, "ours"), _cell(cells, t, "flat_sequence")] for t in tasks]
        out.append(("Without the tree", header, rows))
    conds = [c for c in CONDITIONS if f"fruit/{c}" in cells]
    if conds:
        header = ["task", *conds, "seed (ours)"]
        row = ["fruit", *[_cell(cells, "fruit", c) for c in conds], _seed_cell(ref["fruit_grasp_and_place"])]
        out.append(("Fruit grasp-and-place", header, [row]))
    return out


def difference_rows(cells: dict[str, Any], ref: dict[str, Any]) -> list[list[str]]:
    """Ours minus each other condition over the tasks that ran (pooled), Newcombe's interval, beside the seed's."""
    tasks = tuple(t for t in TASKS if f"{t}/ours" in cells)
    ours = _pooled(cells, "ours", tasks)
    seed_ours = Rate(round(sum(ref["main"]["ours"][t] for t in tasks) * SEED_TRIALS), len(tasks) * SEED_TRIALS)
    rows = []
    for cond in ("fsm", "no_task_graph", "no_safe_pose", "no_retry"):
        if not _ran(cells, cond) or not ours.n:
            continue
        other = _pooled(cells, cond, tasks)
        d, lo, hi = difference(ours, other)
        table = "main" if cond in MAIN else "ablations"
        seed_other = Rate(
            round(sum(ref[table][SEED_NAMES.get(cond, cond)][t] for t in tasks) * SEED_TRIALS),
            len(tasks) * SEED_TRIALS,
        )
        sd, slo, shi = difference(seed_ours, seed_other)
        verdict = "ours better" if lo > 0 else "ours worse" if hi < 0 else "not separated"
        rows.append(
            [
                f"ours - {cond}",
                f"{100 * d:+.1f} pts [{100 * lo:+.1f}, {100 * hi:+.1f}] ({ours.k}/{ours.n} vs {other.k}/{other.n})",
                verdict,
                f"{100 * sd:+.1f} pts [{100 * slo:+.1f}, {100 * shi:+.1f}]",
            ]
        )
    return rows


def paired_rows(cells: dict[str, Any]) -> list[list[str]]:
    """World by world (the same task and seed in both): worlds only ours solved, only the other did, exact McNemar."""
    rows = []
    for cond in ("fsm", "no_task_graph", "flat_sequence", "no_safe_pose", "no_retry"):
        only_ours = only_other = both = n = 0
        for key, c in cells.items():
            task, cnd = key.split("/")
            if cnd != "ours" or f"{task}/{cond}" not in cells or cells[f"{task}/{cond}"]["not_run"]:
                continue
            other = cells[f"{task}/{cond}"]["outcomes"]
            for seed, ok in c["outcomes"].items():
                if seed in other:
                    n += 1
                    only_ours += ok and not other[seed]
                    only_other += other[seed] and not ok
                    both += ok and other[seed]
        if n:
            p = mcnemar_exact(only_ours, only_other)
            rows.append([f"ours vs {cond}", str(n), str(both), str(only_ours), str(only_other), f"{p:.3g}"])
    return rows


def recovery_rows(cells: dict[str, Any]) -> list[list[str]]:
    """Per cell, over all its trials: retries, trials rescued by a retry (and through the safe pose) or by a look
    again before a refusal, fresh looks, and the recovery spent inside the planner."""
    rows = []
    for key, c in sorted(cells.items()):
        if c["not_run"] and not c["n"]:
            continue
        inside = ", ".join(f"{k} {v}" for k, v in c["planner"].items() if v) or "none"
        rows.append(
            [
                key,
                str(c["n"]),
                f"{c['retries']} in {c['retried_trials']} trials",
                f"{c['rescued_by_retry']} ({c['rescued_through_safe_pose']} through the safe pose)",
                str(c["rescued_by_a_look_again"]),
                str(c["reobserved"]),
                f"{c['planner_trials']} trials: {inside}",
            ]
        )
    return rows


def cause_rows(cells: dict[str, Any]) -> list[list[str]]:
    """Per condition (tasks pooled): why trials failed, by code and stage, and the outcome rules they broke."""
    by_cond: dict[str, dict[str, Counter]] = defaultdict(lambda: {"f": Counter(), "r": Counter()})
    for key, c in cells.items():
        cond = key.split("/")[1]
        by_cond[cond]["f"].update(c["failures"])
        by_cond[cond]["r"].update(c["rules"])
    rows = []
    for cond in [c for c in CONDITIONS if c in by_cond]:
        f, r = by_cond[cond]["f"], by_cond[cond]["r"]
        rows.append(
            [
                cond,
                "; ".join(f"{n} x {what}" for what, n in f.most_common()) or "none",
                ", ".join(f"{rule} {n}" for rule, n in r.most_common()) or "none",
            ]
        )
    return rows


def failure_rows(cells: dict[str, Any]) -> list[list[str]]:
    """Failures by cell, stage and code, most frequent first."""
    rows = []
    for key, c in sorted(cells.items()):
        fails = "; ".join(f"{n} x {what}" for what, n in c["failures"].most_common()) or "none"
        rows.append([key, c["rate"].text() if c["n"] else "—", fails])
    return rows


def excluded_rows(cells: dict[str, Any]) -> list[list[str]]:
    """Every trial left out of the rates, and why."""
    return [[key, str(seed), why[:160]] for key, c in sorted(cells.items()) for seed, why in c["excluded"]]


def label_rows(cells: dict[str, Any]) -> list[list[str]]:
    """Which stand-ins produced each cell."""
    return [[key, "; ".join(sorted(c["labels"]))] for key, c in sorted(cells.items())]


def provenance(records: list[dict[str, Any]]) -> list[list[str]]:
    """Which code and configuration made the records (commit or version, config hashes, library versions)."""
    by_code: dict[str, dict[str, Any]] = {}
    for r in records:
        st = r.get("stamp") or {}
        code = st.get("code", "unstamped (made before records were stamped)")
        d = by_code.setdefault(code, {"n": 0, "configs": set(), "versions": st.get("versions") or {}})
        d["n"] += 1
        if st.get("config_sha256"):
            d["configs"].add(st["config_sha256"])
    return [
        [
            code,
            str(d["n"]),
            ", ".join(sorted(d["configs"])) or "—",
            ", ".join(f"{k} {v}" for k, v in sorted(d["versions"].items())) or "—",
        ]
        for code, d in by_code.items()
    ]


def check_provenance(records: list[dict[str, Any]], mixed_ok: bool = False) -> None:
    """Refuse records of different code unless asked (MixedRecords names the codes)."""
    codes = Counter((r.get("stamp") or {}).get("code", "unstamped") for r in records)
    if len(codes) > 1 and not mixed_ok:
        raise MixedRecords(
            "the records come from different code: "
            + ", ".join(f"{c} ({n} trials)" for c, n in codes.most_common())
            + "; re-run them at one commit, or pass --mixed-commits to report them together"
        )


def _disturbance_order(names: set[str]) -> list[str]:
    from bt_pour.eval.disturbances import names as declared

    profiles, factors = declared()
    known = [n for n in [*profiles, *factors] if n in names]
    return known + sorted(names - set(known))


def factor_rows(groups: dict[tuple[str, str], Any], profile: str) -> tuple[list[str], list[list[str]]]:
    """Per disturbance: each condition's success over T1-T4 with its interval, and the change against none."""
    dists = _disturbance_order({d for p, d in groups if p == profile})
    conds = [c for c in CONDITIONS if any(_ran(groups[(profile, d)], c) for d in dists)]
    header = ["disturbance", *[f"{c}: rate [95 % CI] (k/n)" for c in conds], *[f"{c} vs none" for c in conds]]
    base = groups.get((profile, "none"))
    rows = []
    for d in dists:
        cells = groups[(profile, d)]
        rates = [_pooled(cells, c, TASKS) for c in conds]
        deltas = []
        for c, r in zip(conds, rates, strict=True):
            b = _pooled(base, c, TASKS) if base is not None else None
            if b is None or not b.n or not r.n or d == "none":
                deltas.append("—")
                continue
            delta, lo, hi = difference(r, b)
            deltas.append(f"{100 * delta:+.1f} pts [{100 * lo:+.1f}, {100 * hi:+.1f}]")
        rows.append([d, *[r.text() if r.n else "—" for r in rates], *deltas])
    return header, rows


def factor_cause_rows(groups: dict[tuple[str, str], Any], profile: str) -> list[list[str]]:
    """Per disturbance and condition: what the failed trials failed on."""
    rows = []
    for d in _disturbance_order({d for p, d in groups if p == profile}):
        for row in cause_rows(groups[(profile, d)]):
            if row[1] != "none":
                rows.append([d, row[0], row[1]])
    return rows


def plot_factors(groups: dict[tuple[str, str], Any], profile: str, path: Path) -> Path:
    """Success per disturbance and condition (T1-T4 pooled) with Wilson intervals: the per-factor bar chart."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    dists = _disturbance_order({d for p, d in groups if p == profile})
    conds = [c for c in CONDITIONS if any(_ran(groups[(profile, d)], c) for d in dists)]
    fig, ax = plt.subplots(figsize=(max(8, 1.4 * len(dists)), 4))
    w = 0.8 / max(1, len(conds))
    for i, cond in enumerate(conds):
        rates = [_pooled(groups[(profile, d)], cond, TASKS) for d in dists]
        ps = [r.p for r in rates]
        lo = [r.p - r.interval[0] if r.n else 0 for r in rates]
        hi = [r.interval[1] - r.p if r.n else 0 for r in rates]
        x = np.arange(len(dists)) + (i - (len(conds) - 1) / 2) * w
        ax.bar(x, ps, w, yerr=[lo, hi], capsize=3, label=cond)
    ax.set_xticks(np.arange(len(dists)), dists, rotation=20)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success, T1-T4 pooled (Wilson 95 % CI)")
    ax.set_title(f"success per disturbance (planner {profile})")
    ax.legend(ncol=len(conds), fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot(cells: dict[str, Any], path: Path) -> Path:
    """Bar plot of success with Wilson intervals per task and condition (one group)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    tasks = [t for t in (*TASKS, "fruit") if any(k.startswith(t + "/") for k in cells)]
    conds = [c for c in CONDITIONS if _ran(cells, c)]
    fig, ax = plt.subplots(figsize=(10, 4))
    w = 0.8 / max(1, len(conds))
    for i, cond in enumerate(conds):
        ps, lo, hi = [], [], []
        for t in tasks:
            r = cells.get(f"{t}/{cond}", {}).get("rate")
            p = r.p if r and r.n else 0.0
            a, b = r.interval if r and r.n else (0.0, 0.0)
            ps.append(p)
            lo.append(p - a)  # stats.wilson keeps lo <= p <= hi exactly
            hi.append(b - p)
        x = np.arange(len(tasks)) + (i - (len(conds) - 1) / 2) * w
        ax.bar(x, ps, w, yerr=[lo, hi], capsize=3, label=cond)
    ax.set_xticks(np.arange(len(tasks)), tasks)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success (Wilson 95 % CI)")
    ax.legend(ncol=6, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def sections(
    records: list[dict[str, Any]], safety: dict[str, Any] | None = None
) -> tuple[list[tuple[str, list[str], list[list[str]]]], dict[tuple[str, str], Any]]:
    """Every section of the report, per group (profile, disturbance), then provenance and safety."""
    ref = seed_reference()
    groups = summarise(records)
    out: list[tuple[str, list[str], list[list[str]]]] = []
    for (profile, disturbance), cells in sorted(groups.items()):
        tag = f" — planner {profile}, disturbance {disturbance}"
        out += [(title + tag, header, rows) for title, header, rows in tables(cells, ref)]
        if diffs := difference_rows(cells, ref):
            out.append(
                (
                    "Differences from ours (tasks pooled, Newcombe 95 %)" + tag,
                    ["comparison", "simulated", "verdict", "seed (10 real trials a task)"],
                    diffs,
                )
            )
        if paired := paired_rows(cells):
            header = ["pair", "worlds", "both solved", "only ours", "only the other", "exact McNemar p"]
            out.append(("World by world" + tag, header, paired))
        header = [
            "cell",
            "trials",
            "retries",
            "rescued by a retry",
            "rescued by a look again",
            "fresh looks",
            "recovery inside the planner",
        ]
        out.append(("Recovery, over all trials" + tag, header, recovery_rows(cells)))
        causes = cause_rows(cells)
        out.append(("Failure causes per condition" + tag, ["condition", "failures", "outcome rules"], causes))
        out.append(("Failures by cell" + tag, ["cell", "success", "failures"], failure_rows(cells)))
        if ex := excluded_rows(cells):
            out.append(("Excluded from the rates (internal errors)" + tag, ["cell", "seed", "what broke"], ex))
        out.append(("What produced each cell" + tag, ["cell", "stand-ins and perception"], label_rows(cells)))
    for profile in sorted({p for p, _ in groups}):
        if len([d for p, d in groups if p == profile]) > 1:
            header, rows = factor_rows(groups, profile)
            out.append((f"Disturbances — planner {profile} (T1-T4 pooled; change against none)", header, rows))
            out.append((f"Failure causes per disturbance — planner {profile}", ["disturbance", "condition", "failures"],
                        factor_cause_rows(groups, profile)))  # fmt: skip
    out.append(("Provenance", ["code", "trials", "configurations", "libraries"], provenance(records)))
    if safety:
        out.append(("Safety", safety["header"], safety["rows"]))
    return out, groups


def write(
    out_dir: Path, records: list[dict[str, Any]], safety: dict[str, Any] | None = None, mixed_ok: bool = False
) -> dict[str, Path]:
    """Write report.md, report.html and a success plot per group into out_dir; returns their paths."""
    check_provenance(records, mixed_ok)
    secs, groups = sections(records, safety)
    out_dir.mkdir(parents=True, exist_ok=True)
    pngs = []
    for (profile, disturbance), cells in sorted(groups.items()):
        plain = (profile, disturbance) == ("exhaustive", "none")
        name = "success.png" if plain else f"success_{profile}_{disturbance}.png"
        pngs.append(plot(cells, out_dir / name))
    n, ex = len(records), sum(excluded(r) for r in records)
    intro = (
        f"{n} trials recounted from trials.jsonl ({ex} excluded as internal errors). A trial succeeds only if the "
        "run itself ended without failure and the measured world holds (material in the target, in the spoken "
        "order where there is one, source returned upright near its spot, no unplanned contact); intervals are "
        "Wilson 95 %. The seed's numbers (10 real trials per cell) are the reference columns; conditions are also "
        "compared world by world (the same seed is the same world in every condition)."
    )
    md = ["# bt_pour evaluation", "", intro, ""]
    for title, header, rows in secs:
        md += [f"## {title}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        md += ["| " + " | ".join(r) + " |" for r in rows]
        md.append("")
    for profile in sorted({p for p, _ in groups}):
        if len([d for p, d in groups if p == profile]) > 1:
            pngs.append(plot_factors(groups, profile, out_dir / f"factors_{profile}.png"))
    md += [f"![success]({p.name})" for p in pngs]
    paths: dict[str, Path] = {"md": write_text_atomic(out_dir / "report.md", "\n".join(md) + "\n")}
    body = [f"<h1>bt_pour evaluation</h1><p>{html.escape(intro)}</p>"]
    for title, header, rows in secs:
        body.append(
            f"<h2>{html.escape(title)}</h2><table><tr>"
            + "".join(f"<th>{html.escape(h)}</th>" for h in header)
            + "</tr>"
            + "".join("<tr>" + "".join(f"<td>{html.escape(x)}</td>" for x in r) + "</tr>" for r in rows)
            + "</table>"
        )
    body += [f'<img src="{p.name}" alt="success per task and condition">' for p in pngs]
    page = (
        "<!doctype html><html><head><meta charset='utf-8'><title>bt_pour evaluation</title><style>"
        "body{font-family:sans-serif;margin:2em}td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px}"
        "table{border-collapse:collapse}</style></head><body>" + "".join(body) + "</body></html>"
    )
    paths["html"] = write_text_atomic(out_dir / "report.html", page)
    if pngs:
        paths["png"] = pngs[0]
    return paths
