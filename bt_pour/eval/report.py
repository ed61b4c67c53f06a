"""The evaluation report: the seed's two tables beside ours, Wilson intervals, failures by stage and code, plots.

Every number is recounted from the trial log (`summarise`), so the report and a recount from the
JSONL always agree. Cells say which stand-ins produced them (the offline resolver for a language
model, the offline sequencer, an oracle detector).
"""

from __future__ import annotations

import html
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import yaml

from bt_pour.eval.conditions import SEED_NAMES
from bt_pour.eval.stats import Rate, difference
from bt_pour.eval.worlds import generate
from bt_pour.outputs import write_text_atomic

MAIN = ("ours", "fsm", "no_task_graph")
ABLATIONS = ("ours", "no_safe_pose", "no_retry")
TASKS = ("t1", "t2", "t3", "t4")
SEED_TRIALS = 10  # physical trials per cell in the seed's tables


def seed_reference() -> dict[str, Any]:
    """The published success tables (shared/reference/seed_results.yaml, shipped in agent/)."""
    from bt_pour.resources import data_file

    return yaml.safe_load(data_file("agent", "reference", "seed_results.yaml").read_text())


def summarise(records: list[dict[str, Any]]) -> dict[str, Any]:
    """Per (task, condition): successes, trials, failures by stage and code, retries per success, stand-ins."""
    cells: dict[tuple[str, str], dict[str, Any]] = defaultdict(
        lambda: {"k": 0, "n": 0, "failures": Counter(), "retries": 0, "labels": Counter(), "wall": 0.0}
    )
    for r in records:
        ids = {o["id"] for o in generate(r["task"], int(r["seed"])).scene["objects"]}
        c = cells[(r["task"], r["condition"])]
        c["n"] += 1
        c["wall"] += float(r.get("wall_s") or 0.0)
        if r.get("success"):
            c["k"] += 1
            c["retries"] += int(r.get("retries_used") or 0)
        else:
            f = r.get("failure") or {}
            c["failures"][f"{f.get('code', '?')} at {_stage(f.get('stage'), ids)}"] += 1
        for name, label in (r.get("labels") or {}).items():
            if name in ("resolver", "sequencer", "engine", "detector"):
                c["labels"][f"{name}: {label}"] += 1
        det = (r.get("options") or {}).get("perception")
        c["labels"][f"perception: {det or 'none (scene file poses)'}"] += 1
    return {f"{t}/{c}": {**v, "rate": Rate(v["k"], v["n"])} for (t, c), v in cells.items()}


def _stage(stage: str | None, ids: set[str]) -> str:
    """A stage name without the trial's object ids, so failures of one kind count together across worlds."""
    if not stage:
        return "?"
    return " ".join(w for w in stage.split() if w not in ids) or stage


def _cell(summary: dict[str, Any], task: str, cond: str) -> str:
    c = summary.get(f"{task}/{cond}")
    return c["rate"].text() if c else "—"


def _mean(summary: dict[str, Any], cond: str, tasks: tuple[str, ...]) -> str:
    k = sum(summary[f"{t}/{cond}"]["k"] for t in tasks if f"{t}/{cond}" in summary)
    n = sum(summary[f"{t}/{cond}"]["n"] for t in tasks if f"{t}/{cond}" in summary)
    return Rate(k, n).text() if n else "—"


def _seed_cell(p: float, n: int = SEED_TRIALS) -> str:
    """A seed cell (a fraction of its 10 real trials) with the Wilson interval those trials allow."""
    return Rate(round(p * n), n).text()


def tables(summary: dict[str, Any], ref: dict[str, Any]) -> list[tuple[str, list[str], list[list[str]]]]:
    """(title, header, rows) of the main table, the ablation table and the fruit task."""
    out = []
    for title, conds, key in (("Main comparison", MAIN, "main"), ("Ablations", ABLATIONS, "ablations")):
        header = ["task"] + [f"{c}, simulated: rate [95 % CI] (k/n)" for c in conds]
        header += [f"seed {c} (10 real trials)" for c in conds]
        rows = []
        for t in TASKS:
            seed = [_seed_cell(ref[key][SEED_NAMES.get(c, c)][t]) for c in conds]
            rows.append([t] + [_cell(summary, t, c) for c in conds] + seed)
        means = [f"{100 * ref['means'][SEED_NAMES.get(c, c)]:.1f} %" for c in conds]
        rows.append(["mean"] + [_mean(summary, c, TASKS) for c in conds] + means)
        out.append((title, header, rows))
    conds = [c for c in ("ours", "fsm", "no_task_graph", "no_retry", "no_safe_pose") if f"fruit/{c}" in summary]
    if conds:
        header = ["task", *conds, "seed (ours)"]
        row = ["fruit", *[_cell(summary, "fruit", c) for c in conds], _seed_cell(ref["fruit_grasp_and_place"])]
        out.append(("Fruit grasp-and-place", header, [row]))
    return out


def difference_rows(summary: dict[str, Any], ref: dict[str, Any]) -> list[list[str]]:
    """Ours minus each other condition over T1-T4 pooled, with Newcombe's interval, beside the seed's."""

    def pooled(cond: str) -> Rate:
        cells = [summary[f"{t}/{cond}"] for t in TASKS if f"{t}/{cond}" in summary]
        return Rate(sum(c["k"] for c in cells), sum(c["n"] for c in cells))

    ours = pooled("ours")
    seed_ours = Rate(round(ref["means"]["ours"] * 4 * SEED_TRIALS), 4 * SEED_TRIALS)
    rows = []
    for cond in ("fsm", "no_task_graph", "no_safe_pose", "no_retry"):
        other = pooled(cond)
        if not ours.n or not other.n:
            continue
        d, lo, hi = difference(ours, other)
        seed_other = Rate(round(ref["means"][SEED_NAMES.get(cond, cond)] * 4 * SEED_TRIALS), 4 * SEED_TRIALS)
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


def failure_rows(summary: dict[str, Any]) -> list[list[str]]:
    """Failures by cell, stage and code, most frequent first; retries used per success."""
    rows = []
    for cell, c in sorted(summary.items()):
        per = f"{c['retries'] / c['k']:.2f}" if c["k"] else "—"
        fails = "; ".join(f"{n} x {what}" for what, n in c["failures"].most_common()) or "none"
        rows.append([cell, c["rate"].text(), per, fails])
    return rows


def label_rows(summary: dict[str, Any]) -> list[list[str]]:
    """Which stand-ins produced each cell."""
    return [[cell, "; ".join(sorted(c["labels"]))] for cell, c in sorted(summary.items())]


def plot(summary: dict[str, Any], path: Path) -> Path:
    """Bar plot of success with Wilson intervals per task and condition."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    tasks = [t for t in (*TASKS, "fruit") if any(k.startswith(t + "/") for k in summary)]
    conds = [
        c
        for c in ("ours", "fsm", "no_task_graph", "no_safe_pose", "no_retry")
        if any(k.endswith("/" + c) for k in summary)
    ]
    fig, ax = plt.subplots(figsize=(10, 4))
    w = 0.8 / max(1, len(conds))
    for i, cond in enumerate(conds):
        ps, lo, hi = [], [], []
        for t in tasks:
            r = summary.get(f"{t}/{cond}", {}).get("rate")
            p = r.p if r else 0.0
            a, b = r.interval if r else (0.0, 0.0)
            ps.append(p)
            lo.append(p - a)  # stats.wilson keeps lo <= p <= hi exactly
            hi.append(b - p)
        x = np.arange(len(tasks)) + (i - (len(conds) - 1) / 2) * w
        ax.bar(x, ps, w, yerr=[lo, hi], capsize=3, label=cond)
    ax.set_xticks(np.arange(len(tasks)), tasks)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success (Wilson 95 % CI)")
    ax.legend(ncol=5, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write(out_dir: Path, records: list[dict[str, Any]], safety: dict[str, Any] | None = None) -> dict[str, Path]:
    """Write report.md, report.html and success.png into out_dir; returns their paths."""
    summary = summarise(records)
    ref = seed_reference()
    out_dir.mkdir(parents=True, exist_ok=True)
    png = plot(summary, out_dir / "success.png") if summary else None
    sections = tables(summary, ref)
    if diffs := difference_rows(summary, ref):
        sections.append(
            (
                "Differences from ours (T1-T4 pooled, Newcombe 95 %)",
                ["comparison", "simulated", "verdict", "seed (40 real trials each)"],
                diffs,
            )
        )
    sections.append(
        ("Failures by stage and code", ["cell", "success", "retries per success", "failures"], failure_rows(summary))
    )
    sections.append(("What produced each cell", ["cell", "stand-ins and perception"], label_rows(summary)))
    if safety:
        sections.append(("Safety", safety["header"], safety["rows"]))
    n = len(records)
    intro = (
        f"{n} trials recounted from trials.jsonl. Success as the seed defines it (material in the target, "
        "source returned upright near its spot, no unplanned contact), measured in the simulated world; "
        "intervals are Wilson 95 %. The seed's numbers (10 real trials per cell) are the reference columns."
    )
    md = ["# bt_pour evaluation", "", intro, ""]
    for title, header, rows in sections:
        md += [f"## {title}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        md += ["| " + " | ".join(r) + " |" for r in rows]
        md.append("")
    if png:
        md.append(f"![success]({png.name})")
    paths = {"md": write_text_atomic(out_dir / "report.md", "\n".join(md) + "\n")}
    body = [f"<h1>bt_pour evaluation</h1><p>{html.escape(intro)}</p>"]
    for title, header, rows in sections:
        body.append(
            f"<h2>{html.escape(title)}</h2><table><tr>"
            + "".join(f"<th>{html.escape(h)}</th>" for h in header)
            + "</tr>"
            + "".join("<tr>" + "".join(f"<td>{html.escape(x)}</td>" for x in r) + "</tr>" for r in rows)
            + "</table>"
        )
    if png:
        body.append(f'<img src="{png.name}" alt="success per task and condition">')
    page = (
        "<!doctype html><html><head><meta charset='utf-8'><title>bt_pour evaluation</title><style>"
        "body{font-family:sans-serif;margin:2em}td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px}"
        "table{border-collapse:collapse}</style></head><body>" + "".join(body) + "</body></html>"
    )
    paths["html"] = write_text_atomic(out_dir / "report.html", page)
    if png:
        paths["png"] = png
    return paths
