"""Timed trajectories: uniformly sampled joint positions, velocities and accelerations with segments."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from bt_pour.motion.path import GripperEvent, PourEvent


@dataclass
class TimedSegment:
    """One stage's share of a trajectory: samples i0..i1 (inclusive; i1 is the next segment's i0)."""

    stage: str
    kind: str
    i0: int
    i1: int
    tilt_allowed: bool = False
    event: GripperEvent | PourEvent | None = None


@dataclass
class Trajectory:
    """A timed joint trajectory: t (s), q (rad), qd (rad/s), qdd (rad/s^2), one row per sample."""

    joint_names: list[str]
    dt: float
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    segments: list[TimedSegment] = field(default_factory=list)

    @property
    def duration(self) -> float:
        """Total time (s)."""
        return float(self.t[-1]) if len(self.t) else 0.0

    def digest(self) -> str:
        """SHA-256 of the samples and events: what the audit log and the verifier's signature refer to."""
        h = hashlib.sha256()
        h.update(np.ascontiguousarray(self.t).tobytes())
        h.update(np.ascontiguousarray(np.round(self.q, 9)).tobytes())
        for s in self.segments:
            h.update(f"{s.stage}|{s.kind}|{s.i0}|{s.i1}|{s.tilt_allowed}|{_event_key(s.event)}".encode())
        return h.hexdigest()

    def events(self) -> list[tuple[float, GripperEvent | PourEvent]]:
        """Events with the time they happen."""
        return [(float(self.t[s.i1]), s.event) for s in self.segments if s.event is not None]

    def summary(self) -> dict[str, Any]:
        """Compact description for reports."""
        return {
            "duration_s": round(self.duration, 3),
            "samples": int(len(self.t)),
            "segments": [
                {
                    "stage": s.stage,
                    "kind": s.kind,
                    "t_start": round(float(self.t[s.i0]), 3),
                    "t_end": round(float(self.t[s.i1]), 3),
                }
                for s in self.segments
            ],
        }


def join(parts: list[Trajectory]) -> Trajectory:
    """Consecutive trajectories as one continuous trajectory (real velocities, joined segments, times running on).

    Each part starts where the one before it ended (a backend checks that before it runs it), so the first sample
    of every later part is the last of the one before and is dropped.
    """
    first = parts[0]
    t, q, qd, qdd = [first.t], [first.q], [first.qd], [first.qdd]
    segs = list(first.segments)
    offset, t_end = len(first.t) - 1, float(first.t[-1])
    for tr in parts[1:]:
        t.append(tr.t[1:] + t_end)
        q.append(tr.q[1:])
        qd.append(tr.qd[1:])
        qdd.append(tr.qdd[1:])
        segs += [
            TimedSegment(s.stage, s.kind, s.i0 + offset, s.i1 + offset, s.tilt_allowed, s.event) for s in tr.segments
        ]
        offset += len(tr.t) - 1
        t_end += float(tr.t[-1])
    return Trajectory(first.joint_names, first.dt, np.concatenate(t), np.vstack(q), np.vstack(qd), np.vstack(qdd), segs)


def _event_key(ev: GripperEvent | PourEvent | None) -> str:
    if ev is None:
        return "-"
    if isinstance(ev, PourEvent):
        return f"pour:{ev.source}:{ev.target}:{ev.fraction}"
    pose = ev.object_pose.translation.round(6).tolist() if ev.object_pose is not None else None
    return json.dumps([ev.action, round(ev.width, 6), ev.object_id, pose, ev.inside])
