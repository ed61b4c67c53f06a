"""A read-only view of a scene file for consumers that need facts, not geometry (the resolver's command line).

It has what `scene_facts` and the resolvers read of a PlanningScene (objects with their spec and
position, what is held, the revision, the table) without building collision poses, so
`bt-pour resolve` starts without the kinematics stack.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np

from bt_pour.scene.description import SceneDescription, SceneObject

_views = itertools.count(1)


@dataclass(frozen=True)
class Position:
    """A position with the `translation` attribute of a pose."""

    translation: np.ndarray


@dataclass
class ObjectView:
    """One object of the view: its spec and where it stands."""

    spec: SceneObject
    pose: Position
    inside: str | None = None


@dataclass
class SceneView:
    """A scene file's objects as facts: nothing held, revision fixed."""

    description: SceneDescription
    objects: dict[str, ObjectView]
    held: None = None
    uid: str = field(default_factory=lambda: f"view{next(_views)}")
    revision_number: int = 0

    @classmethod
    def from_description(cls, desc: SceneDescription) -> SceneView:
        """The view of a validated description (objects on the table top unless a z is given)."""
        objs = {}
        for o in desc.objects:
            z = o.base_z(desc.table.height)
            objs[o.id] = ObjectView(o, Position(np.array([o.position[0], o.position[1], z], dtype=float)))
        return cls(desc, objs)

    @property
    def revision(self) -> str:
        """The view's fixed revision (a view never changes)."""
        return f"{self.uid}:{self.revision_number}"

    @property
    def table_height(self) -> float:
        """z of the table top."""
        return self.description.table.height
