"""Rendering results for people (tables) and machines (JSON), and writing trajectory files."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bt_pour.outputs import write_text_atomic

if TYPE_CHECKING:
    from bt_pour.motion.trajectory import Trajectory


def print_json(data: Any) -> None:
    """Write JSON to stdout."""
    sys.stdout.write(json.dumps(data, indent=2, default=str) + "\n")


def stage_table(stages: list[dict[str, Any]]) -> str:
    """A fixed-width table of stage report lines."""
    rows = [("stage", "kind", "tried", "ok", "failed", "time ms", "result")]
    for s in stages:
        rows.append(
            (
                s["stage"],
                s["kind"],
                str(s["tried"]),
                str(s["succeeded"]),
                str(s["failed"]),
                f"{1000 * s['time_s']:.1f}",
                s["result"],
            )
        )
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    for s in stages:
        for msg, n in s.get("failures", {}).items():
            lines.append(f"    {s['stage']}: {n} x {msg}")
    return "\n".join(lines)


def trajectory_document(traj: Trajectory, urdf: str, scene: str | None) -> dict[str, Any]:
    """The whole executed motion as plain data (joint_names, t, q, attached, gripper, urdf, scene)."""
    import numpy as np

    from bt_pour.motion.path import GripperEvent

    attached: list[dict[str, Any]] = []
    gripper: list[dict[str, Any]] = []
    open_since: dict[str, float] = {}
    for t, ev in traj.events():
        if not isinstance(ev, GripperEvent):
            continue
        gripper.append({"t": round(t, 4), "action": ev.action, "width": round(ev.width, 4)})
        if ev.action == "close" and ev.object_id:
            open_since[ev.object_id] = t
        elif ev.action == "open" and ev.object_id and ev.object_id in open_since:
            attached.append(
                {"object": ev.object_id, "t_start": round(open_since.pop(ev.object_id), 4), "t_end": round(t, 4)}
            )
    for oid, t0 in open_since.items():
        attached.append({"object": oid, "t_start": round(t0, 4), "t_end": None})
    return {
        "joint_names": traj.joint_names,
        "t": np.round(traj.t, 4).tolist(),
        "q": np.round(traj.q, 6).tolist(),
        "attached": attached,
        "gripper": gripper,
        "segments": traj.summary()["segments"],
        "urdf": urdf,
        "scene": scene,
    }


def write_trajectory(path: str | Path, traj: Trajectory, urdf: str, scene: str | None) -> None:
    """Write the trajectory document as JSON (whole or not at all)."""
    write_text_atomic(path, json.dumps(trajectory_document(traj, urdf, scene)))


def failed_doc(code: str, message: str, stage: str | None = None, field: str | None = None) -> dict[str, Any]:
    """A failed run's document for a problem found before anything ran."""
    return {"ok": False, "failure": {"code": code, "stage": stage, "field": field, "message": message}}
