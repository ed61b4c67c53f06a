"""Geometric results of stages: joint paths, gripper events and the states they lead to."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import pinocchio as pin

from bt_pour.scene.planning_scene import PlanningScene


@dataclass
class GripperEvent:
    """Open or close the gripper at the end of a piece; closing attaches, opening detaches."""

    action: Literal["close", "open"]
    width: float
    object_id: str | None = None
    tcp_to_object: pin.SE3 | None = None  # for close: where the object sits in the hand
    object_pose: pin.SE3 | None = None  # for open: where the object is left
    inside: str | None = None  # for open: the container it was put into

    def apply(self, scene: PlanningScene) -> None:
        """Apply the event to a scene (planning copy or the live scene)."""
        if self.action == "close":
            if self.object_id is not None:
                scene.attach(self.object_id, self.tcp_to_object, self.width)
            else:
                scene.set_gripper(self.width)
        else:
            if scene.held is not None:
                scene.detach(self.object_pose, inside=self.inside, opening=self.width)
            else:
                scene.set_gripper(self.width)


@dataclass
class PourEvent:
    """Material moves from the held source to the target once the pour hold ends."""

    source: str
    target: str
    fraction: float = 1.0

    def apply(self, scene: PlanningScene) -> None:
        """Book the transfer in a scene."""
        scene.transfer(self.source, self.target, self.fraction)


@dataclass
class PathPiece:
    """A joint-space path produced by one stage.

    `dense` pieces are smooth curves sampled finely (Cartesian moves, constrained connections, tilts)
    and are timed along their length; sparse pieces are polylines (RRT) timed vertex to vertex.
    """

    stage: str
    kind: Literal["connect", "cartesian", "pour", "hold", "gripper"]
    waypoints: np.ndarray  # (n, nq)
    dense: bool = True
    tilt_allowed: bool = False
    hold_s: float = 0.0  # for hold / gripper pieces: how long to stay
    event: GripperEvent | PourEvent | None = None
    rate_limits: list[tuple[np.ndarray, float, str]] = field(default_factory=list)  # (profile, max rate, name)
    scene: PlanningScene | None = None  # the scene this piece moves in

    @property
    def start(self) -> np.ndarray:
        """First configuration."""
        return self.waypoints[0]

    @property
    def end(self) -> np.ndarray:
        """Last configuration."""
        return self.waypoints[-1]

    def reversed(self, stage: str | None = None) -> PathPiece:
        """The same path run backwards (rate profiles follow)."""
        return PathPiece(
            stage=stage or self.stage,
            kind=self.kind,
            waypoints=self.waypoints[::-1].copy(),
            dense=self.dense,
            tilt_allowed=self.tilt_allowed,
            hold_s=self.hold_s,
            rate_limits=[(p[::-1].copy(), r, n) for p, r, n in self.rate_limits],
            scene=self.scene,
        )

    @property
    def length(self) -> float:
        """Joint-space length (rad)."""
        if len(self.waypoints) < 2:
            return 0.0
        return float(np.sum(np.linalg.norm(np.diff(self.waypoints, axis=0), axis=1)))


@dataclass
class PlanState:
    """An interface state between stages: a configuration and the scene (held object, gripper) there."""

    q: np.ndarray
    scene: PlanningScene


@dataclass
class Solution:
    """A stage's (or container's) answer: pieces from its start state to its end state, and a cost."""

    pieces: list[PathPiece]
    end: PlanState
    cost: float = 0.0
    labels: list[str] = field(default_factory=list)  # which candidate each generator chose

    def then(self, other: Solution) -> Solution:
        """Concatenate two solutions."""
        return Solution(self.pieces + other.pieces, other.end, self.cost + other.cost, self.labels + other.labels)
