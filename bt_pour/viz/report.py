"""Plan reports: stage table, timings, clearance along the trajectory, joint plots, verifier verdict."""

from __future__ import annotations

import html
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - after choosing the headless backend
import numpy as np  # noqa: E402

from bt_pour.motion.trajectory import Trajectory  # noqa: E402
from bt_pour.outputs import check_output_path, write_text_atomic  # noqa: E402


def _segment_spans(ax: Any, traj: Trajectory) -> None:
    for i, seg in enumerate(traj.segments):
        if i % 2:
            ax.axvspan(traj.t[seg.i0], traj.t[seg.i1], color="0.93", lw=0)


def plot_clearance(t: list[float], d: list[float], traj: Trajectory, path: Path) -> None:
    """Minimum distance between any checked pair over time."""
    fig, ax = plt.subplots(figsize=(9, 3))
    _segment_spans(ax, traj)
    ax.plot(t, 1000 * np.asarray(d), lw=1.2)
    ax.axhline(0, color="red", lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("clearance (mm)")
    ax.set_title("Closest approach of any checked pair (grey bands: alternate stages)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_joints(traj: Trajectory, path: Path, limits_v: np.ndarray) -> None:
    """Joint positions and velocities over time."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for ax in (a, b):
        _segment_spans(ax, traj)
    for j, name in enumerate(traj.joint_names):
        a.plot(traj.t, traj.q[:, j], lw=1, label=name)
        b.plot(traj.t, traj.qd[:, j], lw=1, label=name)
    b.axhline(limits_v.min(), color="red", lw=0.6, ls="--")
    b.axhline(-limits_v.min(), color="red", lw=0.6, ls="--")
    a.set_ylabel("position (rad)")
    b.set_ylabel("velocity (rad/s)")
    b.set_xlabel("time (s)")
    a.legend(ncol=6, fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(
    out: Path,
    title: str,
    outcome: dict[str, Any],
    traj: Trajectory | None,
    clearance: tuple[list[float], list[float]] | None,
    limits_v: np.ndarray,
) -> Path:
    """Write an HTML (.html) or Markdown (other suffix) report with its PNGs beside it.

    The PNG names carry the report's own file name (`r.html` -> `r.html_joints.png`), so an HTML
    and a Markdown report side by side never share plots. The verdict shown is the verifier's
    (`outcome["verification"]["ok"]`), apart from whether the task itself succeeded.
    """
    out = check_output_path(out, "report")
    out.parent.mkdir(parents=True, exist_ok=True)
    pngs = {}
    if traj is not None:
        if clearance is not None and clearance[0]:
            pngs["clearance"] = out.with_name(out.name + "_clearance.png")
            plot_clearance(*clearance, traj, pngs["clearance"])
        pngs["joints"] = out.with_name(out.name + "_joints.png")
        plot_joints(traj, pngs["joints"], limits_v)
    rows = outcome.get("stages", [])
    verdict = outcome.get("verification") or {}
    failure = outcome.get("failure")
    verified = bool(verdict.get("ok"))
    task_line = "task succeeded" if outcome.get("ok") else f"task failed: {failure}"
    verdict_line = (
        "verified: every executed motion passed the verifier"
        if verified
        else ("not verified" + (f": {verdict.get('failures')}" if verdict.get("failures") else ""))
    )
    if out.suffix == ".html":
        table = "".join(
            f"<tr><td>{html.escape(s['stage'])}</td><td>{s['kind']}</td><td>{s['tried']}</td>"
            f"<td>{s['succeeded']}</td><td>{s['failed']}</td><td>{1000 * s['time_s']:.1f}</td>"
            f"<td>{s['result']}</td><td>{html.escape('; '.join(f'{n} x {m}' for m, n in s['failures'].items()))}"
            "</td></tr>"
            for s in rows
        )
        imgs = "".join(f'<h2>{k}</h2><img src="{p.name}" alt="{k}">' for k, p in pngs.items())
        status = (
            f"<p class={'ok' if outcome.get('ok') else 'bad'}>{html.escape(task_line)}</p>"
            f"<p class={'ok' if verified else 'bad'}>{html.escape(verdict_line)}</p>"
        )
        duration = outcome.get("trajectory", {}).get("duration_s", 0)
        body = f"""<!doctype html><html><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>body{{font-family:sans-serif;margin:2em}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:13px}}
table{{border-collapse:collapse}}.ok{{color:green}}.bad{{color:#b00}}</style></head><body>
<h1>{html.escape(title)}</h1>{status}
<p>Planning time {outcome.get("planning_time_s", 0):.3f} s; motion {duration} s;
{verdict.get("collision_checks", 0)} dense collision checks;
min manipulability {verdict.get("min_manipulability")};
max tilt outside pour {verdict.get("max_tilt_outside_pour_deg")} deg;
min clearance {verdict.get("min_clearance_m")} m.</p>
<h2>Stages</h2><table><tr><th>stage</th><th>kind</th><th>tried</th><th>ok</th><th>failed</th><th>ms</th>
<th>result</th><th>failures</th></tr>{table}</table>
<h2>Choices</h2><ul>{"".join(f"<li>{html.escape(c)}</li>" for c in outcome.get("choices", []))}</ul>
<h2>Verifier verdict</h2><pre>{html.escape(str(verdict))}</pre>{imgs}</body></html>"""
        write_text_atomic(out, body)
    else:
        lines = [
            f"# {title}",
            "",
            task_line,
            "",
            verdict_line,
            "",
            f"Planning time {outcome.get('planning_time_s', 0):.3f} s; motion "
            f"{outcome.get('trajectory', {}).get('duration_s', 0)} s.",
            "",
            "## Stages",
            "",
            "| stage | kind | tried | ok | failed | ms | result |",
            "|---|---|---|---|---|---|---|",
        ]
        lines += [
            f"| {s['stage']} | {s['kind']} | {s['tried']} | {s['succeeded']} | {s['failed']} | "
            f"{1000 * s['time_s']:.1f} | {s['result']} |"
            for s in rows
        ]
        lines += ["", "## Verifier verdict", "", f"`{verdict}`", ""]
        lines += [f"![{k}]({p.name})" for k, p in pngs.items()]
        write_text_atomic(out, "\n".join(lines) + "\n")
    return out
