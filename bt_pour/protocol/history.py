"""What a runtime's bound backend ran and what its motion calls planned, in order and bounded: for viewers, reports
and the Engine's measure of a run (its motion time, the hand's and the world's feedback)."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Any

from bt_pour.motion.trajectory import Trajectory, join
from bt_pour.verify.verifier import VerifiedTrajectory

HISTORY = 256  # executed motions, stage reports and feedback kept (each deque drops its oldest beyond this)
ReportCall = tuple[str, dict[str, Any], dict[str, Any]]  # a motion call's tool, arguments and {stages, choices}


@dataclass
class History:
    """A runtime's bounded histories and the seconds of motion its backend executed in all."""

    executed: deque[VerifiedTrajectory] = field(default_factory=lambda: deque(maxlen=HISTORY))
    report_calls: deque[ReportCall] = field(default_factory=lambda: deque(maxlen=HISTORY))
    feedback: deque[dict[str, Any]] = field(default_factory=lambda: deque(maxlen=HISTORY))  # each execution's
    motion_duration_s: float = 0.0

    def trajectory(self) -> Trajectory | None:
        """Everything executed so far as one continuous trajectory (motion.trajectory.join), or None."""
        return join([vt.trajectory for vt in self.executed]) if self.executed else None
