"""Re-run an audit log's calls on the kinematic backend and report every call whose outcome differs."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bt_pour.backends.kinematic import KinematicBackend
from bt_pour.protocol.audit import read_log
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.scene.planning_scene import PlanningScene


def replay(log: str | Path, scene: str | Path) -> list[dict[str, Any]]:
    """One row per recorded call: the recorded result, the replayed one, and whether they differ."""
    runtime = ToolRuntime(PlanningScene.load(scene), KinematicBackend())
    rows = []
    for i, rec in enumerate(read_log(log)):
        if rec.get("tool") == "stop":
            continue
        res = runtime.call(rec.get("tool"), rec.get("arguments"), session="replay")
        now = "ok" if res["ok"] else res["failure"]["code"]
        rows.append(
            {
                "index": i,
                "tool": rec.get("tool"),
                "arguments": rec.get("arguments"),
                "recorded": rec.get("result"),
                "replayed": now,
                "differs": now != rec.get("result"),
            }
        )
    return rows


def table(records: list[dict[str, Any]]) -> str:
    """The audit log as a fixed-width table."""
    rows = [("#", "time", "session", "tool", "arguments", "result", "duration s")]
    for i, r in enumerate(records):
        args = (
            ",".join(f"{k}={v}" for k, v in (r.get("arguments") or {}).items())
            if isinstance(r.get("arguments"), dict)
            else str(r.get("arguments"))
        )
        rows.append(
            (
                str(i),
                str(r.get("time", ""))[11:19],
                str(r.get("session", "")),
                str(r.get("tool")),
                args[:40],
                str(r.get("result")),
                f"{r.get('duration_s', 0):.3f}",
            )
        )
    widths = [max(len(row[c]) for row in rows) for c in range(len(rows[0]))]
    lines = ["  ".join(v.ljust(w) for v, w in zip(row, widths, strict=True)) for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
