"""The live planning scene: object poses, what the gripper holds, and a revision that changes on every edit."""

from __future__ import annotations

import copy
import itertools
import math
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.robot.spec import default_spec
from bt_pour.scene.description import SceneDescription, SceneObject, load_scene_file

_revisions = itertools.count(1)


@dataclass(frozen=True)
class SceneRevision:
    """Identity of one state of one scene: trajectories planned on it are valid only on it."""

    scene_uid: str
    number: int

    def __str__(self) -> str:
        return f"{self.scene_uid}:{self.number}"


@dataclass
class ObjectState:
    """An object and its pose (frame at the centre of its base, z up)."""

    spec: SceneObject
    pose: pin.SE3
    inside: str | None = None  # id of the container it was placed into

    @property
    def top_z(self) -> float:
        """Height of the object's top (its opening, for a container)."""
        return float(self.pose.translation[2] + self.spec.proxy_height)


@dataclass
class Attachment:
    """An object held by the gripper: its pose relative to the TCP and the finger gap holding it."""

    object_id: str
    tcp_to_object: pin.SE3
    opening: float
    picked_from: pin.SE3 | None = None  # where it stood when grasped (the "original spot")


def object_pose(x: float, y: float, z: float, yaw: float) -> pin.SE3:
    """Pose of an upright object with its base centre at (x, y, z)."""
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), np.array([x, y, z], dtype=float))


@dataclass
class PlanningScene:
    """Mutable scene the planner, the verifier and the backends share; every edit bumps the revision."""

    description: SceneDescription
    objects: dict[str, ObjectState]
    source: str | None = None
    held: Attachment | None = None
    gripper_opening: float = field(default_factory=lambda: default_spec().gripper.max_opening)  # open at the start
    uid: str = field(default_factory=lambda: uuid.uuid4().hex[:12])
    revision_number: int = field(default_factory=lambda: next(_revisions))

    @classmethod
    def from_description(cls, desc: SceneDescription, source: str | None = None) -> PlanningScene:
        """Build the live scene from a validated description."""
        objs = {}
        for o in desc.objects:
            z = o.base_z(desc.table.height)
            objs[o.id] = ObjectState(o, object_pose(o.position[0], o.position[1], z, o.yaw))
        return cls(description=desc, objects=objs, source=source)

    @classmethod
    def load(cls, path: str | Path) -> PlanningScene:
        """Load a scene file."""
        return cls.from_description(load_scene_file(path), str(path))

    @property
    def revision(self) -> SceneRevision:
        """The current revision."""
        return SceneRevision(self.uid, self.revision_number)

    @property
    def table_height(self) -> float:
        """z of the table top."""
        return self.description.table.height

    def _bump(self) -> None:
        self.revision_number = next(_revisions)

    def copy(self) -> PlanningScene:
        """An independent copy with the same identity and revision (for planning ahead)."""
        return copy.deepcopy(self)

    def get(self, object_id: str) -> ObjectState:
        """The object with this id (KeyError if absent)."""
        return self.objects[object_id]

    def world_objects(self) -> list[ObjectState]:
        """Objects standing in the world (everything but the held one)."""
        held = self.held.object_id if self.held else None
        return [o for oid, o in self.objects.items() if oid != held]

    def move_object(self, object_id: str, pose: pin.SE3, inside: str | None = None) -> None:
        """Set an object's pose."""
        st = self.objects[object_id]
        st.pose = pose.copy()
        st.inside = inside
        self._bump()

    def attach(self, object_id: str, tcp_to_object: pin.SE3, opening: float) -> None:
        """Attach an object to the gripper (it now moves with the TCP)."""
        if self.held is not None:
            raise ValueError(f"already holding {self.held.object_id}")
        self.held = Attachment(object_id, tcp_to_object.copy(), opening, self.objects[object_id].pose.copy())
        self.gripper_opening = opening
        self._bump()

    def detach(self, world_pose: pin.SE3, inside: str | None = None, opening: float | None = None) -> str:
        """Release the held object at a world pose; returns its id."""
        if self.held is None:
            raise ValueError("not holding anything")
        oid = self.held.object_id
        self.held = None
        st = self.objects[oid]
        st.pose, st.inside = world_pose.copy(), inside
        if opening is not None:
            self.gripper_opening = opening
        self._bump()
        return oid

    def set_gripper(self, opening: float) -> None:
        """Set the finger gap with nothing held."""
        self.gripper_opening = opening
        self._bump()

    def set_spec(self, object_id: str, spec: SceneObject) -> None:
        """Replace an object's proxy with a measured one (a held cup's width from the finger gap)."""
        self.objects[object_id].spec = spec
        self._bump()

    def set_grasp(self, tcp_to_object: pin.SE3) -> None:
        """The held object's pose in the hand, as the hand measured it (a slip): plans of the old grasp are stale."""
        if self.held is None:
            raise ValueError("not holding anything")
        self.held.tcp_to_object = tcp_to_object.copy()
        self._bump()

    def transfer(self, source: str, target: str, fraction: float = 1.0) -> None:
        """Book material moved from one container to another by a pour."""
        src, dst = self.objects[source].spec, self.objects[target].spec
        moved = src.fill * fraction
        new_src = src.model_copy(update={"fill": src.fill - moved})
        new_dst = dst.model_copy(update={"fill": min(1.0, dst.fill + moved), "material": dst.material or src.material})
        if new_dst.material in (None, "none"):
            new_dst = new_dst.model_copy(update={"material": src.material})
        self.objects[source].spec = new_src
        self.objects[target].spec = new_dst
        self._bump()

    def set_fill(self, object_id: str, fill: float) -> None:
        """Book how full a container is now (e.g. what a measured pour left in its source)."""
        st = self.objects[object_id]
        st.spec = st.spec.model_copy(update={"fill": float(min(1.0, max(0.0, fill)))})
        self._bump()

    def state_key(self) -> tuple:
        """What the scene holds, without its identity: every object's proxy, pose (0.1 mm, 1e-4), contents and
        container, the held object and its grasp, the finger gap. Two scenes with the same key plan alike."""

        def pose(p: pin.SE3) -> tuple:
            return (*np.round(p.translation, 4).tolist(), *np.round(p.rotation, 4).ravel().tolist())

        held_id = self.held.object_id if self.held is not None else None
        objects = tuple(
            (
                oid,
                st.spec.radius,
                st.spec.height,
                st.spec.size,
                round(st.spec.fill, 3),
                st.spec.material,
                None if oid == held_id else pose(st.pose),
                st.inside,
            )  # fmt: skip
            for oid, st in sorted(self.objects.items())
        )
        held = (self.held.object_id, pose(self.held.tcp_to_object)) if self.held is not None else None
        return objects, held, round(self.gripper_opening, 4)

    def apply_observation(self, seen: SceneDescription, min_move: float = 0.0) -> dict[str, Any]:
        """A fresh look at the world: every object it saw takes its new pose and proxy, objects new to the scene are
        added, and what it did not see is kept (it may be hidden). The held object and what the scene knows of
        contents (fills change as the robot pours; a camera cannot see them) stay as they are. With `min_move`,
        an object seen within that distance of where the belief has it keeps its belief (a look's own noise is
        no news), and a look with no news changes nothing (the revision stays). Returns what changed.
        """
        seen_ids = {o.id for o in seen.objects}
        if min_move > 0:
            seen = self._news(seen, min_move)
            if not seen.objects:
                return {"moved_mm": {}, "radius_change_mm": {}, "added": [], "not_seen": [], "no_news": True}
        held = self.held.object_id if self.held else None
        moved: dict[str, float] = {}
        resized: dict[str, float] = {}
        added: list[str] = []
        for o in seen.objects:
            if o.id == held:
                continue
            pose = object_pose(o.position[0], o.position[1], o.base_z(self.table_height), o.yaw)
            old = self.objects.get(o.id)
            if old is None:
                self.objects[o.id] = ObjectState(o, pose)
                added.append(o.id)
                continue
            spec = o.model_copy(update={"material": old.spec.material, "fill": old.spec.fill})
            d = float(np.linalg.norm(pose.translation - old.pose.translation))
            if d > 1e-4:
                moved[o.id] = round(1000 * d, 1)
            if old.spec.is_cylinder and spec.is_cylinder and abs(float(spec.radius) - float(old.spec.radius)) > 1e-4:
                resized[o.id] = round(1000 * (float(spec.radius) - float(old.spec.radius)), 1)
            old.spec, old.pose, old.inside = spec, pose, old.inside
        unseen = [oid for oid in self.objects if oid not in seen_ids and oid != held]
        self.description = self.description.model_copy(update={"objects": [st.spec for st in self.objects.values()]})
        self._bump()
        return {"moved_mm": moved, "radius_change_mm": resized, "added": added, "not_seen": unseen}

    def _news(self, seen: SceneDescription, min_move: float) -> SceneDescription:
        """The objects of a look that are new, or stand more than `min_move` from where the belief has them."""
        held = self.held.object_id if self.held else None
        news = []
        for o in seen.objects:
            old = self.objects.get(o.id)
            if o.id == held:
                continue
            if old is None or math.dist(o.position[:2], old.pose.translation[:2]) > min_move:
                news.append(o)
        return seen.model_copy(update={"objects": news})

    def held_object_pose(self, tcp: pin.SE3) -> pin.SE3 | None:
        """World pose of the held object for a TCP pose."""
        return tcp * self.held.tcp_to_object if self.held else None
