"""Trial outcome as the seed defines it, measured by the backend: material in the target, source returned.

Success iff every pour's material reached its target (at least `min_fraction` of it by mass for
liquid and granular material; every piece, unbroken, for discrete material), every source stands
upright within `max_source_tilt_deg` and within `max_source_offset_m` of where it was picked, and
the arm touched nothing it was not handling. One function (`trial_outcome`) serves `bt-pour run`
and the evaluation harness; the thresholds are printed with every result.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from bt_pour.backends.base import PourMeasure, _rounded


@dataclass(frozen=True)
class OutcomeThresholds:
    """The success criteria of a trial (flags of `bt-pour run`)."""

    min_fraction: float = 0.8  # liquid and granular: mass fraction that must reach the target
    max_source_tilt_deg: float = 10.0
    max_source_offset_m: float = 0.03
    allow_arm_contact: bool = False

    def flags(self) -> str:
        """The thresholds as the command-line flags that set them."""
        out = (
            f"--min-transfer {self.min_fraction:g} --max-source-tilt {self.max_source_tilt_deg:g} "
            f"--max-source-offset {self.max_source_offset_m:g}"
        )
        return out + (" --allow-arm-contact" if self.allow_arm_contact else "")


@dataclass
class SourceState:
    """Where a poured (or placed) object ended: tilt, distance from its spot, still in the hand."""

    object_id: str
    tilt_deg: float
    offset_m: float
    in_hand: bool


@dataclass
class WorldState:
    """What a backend measures at the end of a trial."""

    measured_by: str
    pours: list[PourMeasure] = field(default_factory=list)
    sources: list[SourceState] = field(default_factory=list)
    placed: dict[str, str | None] = field(default_factory=dict)  # object -> the container it is in (no-pour tasks)
    unplanned_contacts: list[dict[str, Any]] = field(default_factory=list)


@dataclass
class TrialOutcome:
    """The verdict of one trial, the measurements it rests on, and the thresholds applied."""

    success: bool
    measured_by: str
    reasons: list[str]
    world: WorldState
    thresholds: OutcomeThresholds

    def as_dict(self) -> dict[str, Any]:
        """Plain-data form (the `outcome` block of a run's JSON)."""
        return _rounded(
            {
                "success": self.success,
                "measured_by": self.measured_by,
                "reasons": self.reasons,
                "pours": [asdict(p) for p in self.world.pours],
                "sources": [asdict(s) for s in self.world.sources],
                "placed": self.world.placed,
                "unplanned_contacts": self.world.unplanned_contacts,
                "thresholds": asdict(self.thresholds),
            }
        )

    def lines(self) -> list[str]:
        """The outcome block of a run summary, one fact per line, with the thresholds."""
        th = self.thresholds
        out = [f"outcome: {'success' if self.success else 'FAILED'} (measured by {self.measured_by})"]
        for p in self.world.pours:
            if p.kind not in ("liquid", "granular", "discrete"):
                out.append(f"  {p.source} -> {p.target}: no known material to measure [{p.model}]")
            elif p.kind == "discrete":
                out.append(
                    f"  {p.source} -> {p.target} ({p.material}, {p.pieces} pieces): "
                    f"{round(p.in_target * p.pieces)} in target, {round(p.spilled * p.pieces)} spilled, "
                    f"{round(p.left_in_source * p.pieces)} left in source, {p.broken} broken [{p.model}]"
                )
            else:
                # The kinematic backend books fill fractions only: it has no material mass to state.
                mass = f", {p.mass_kg * 1000:.0f} g" if p.mass_kg > 0 else ""
                out.append(
                    f"  {p.source} -> {p.target} ({p.material}{mass}): "
                    f"{100 * p.in_target:.1f} % in target (>= {100 * th.min_fraction:.0f} %), "
                    f"{100 * p.spilled:.1f} % spilled, {100 * p.left_in_source:.1f} % left in source [{p.model}]"
                )
        for oid, where in self.world.placed.items():
            out.append(f"  {oid} placed in: {where or 'no container'}")
        for s in self.world.sources:
            out.append(
                f"  {s.object_id} returned: tilt {s.tilt_deg:.1f} deg (<= {th.max_source_tilt_deg:g}), "
                f"{1000 * s.offset_m:.0f} mm from its spot (<= {1000 * th.max_source_offset_m:.0f} mm)"
                + (", still in the hand" if s.in_hand else "")
            )
        contacts = self.world.unplanned_contacts
        out.append(
            "  unplanned arm contacts: "
            + (
                "none"
                if not contacts
                else ", ".join(f"{c['robot_geom']}-{c['with']} at {c['t']} s ({c['stage']})" for c in contacts[:5])
            )
        )
        for r in self.reasons:
            out.append(f"  why not: {r}")
        out.append(f"  thresholds: {th.flags()}")
        return out


def trial_outcome(world: WorldState, thresholds: OutcomeThresholds | None = None) -> TrialOutcome:
    """Judge a trial from what the backend measured."""
    th = thresholds or OutcomeThresholds()
    reasons: list[str] = []
    for p in world.pours:
        if p.kind not in ("liquid", "granular", "discrete"):
            continue  # no known material (e.g. a perceived scene: a camera cannot see contents): nothing to weigh
        if p.kind == "discrete":
            if p.in_target < 1.0 - 1e-9:
                reasons.append(f"only {round(p.in_target * p.pieces)} of {p.pieces} {p.material} reached {p.target}")
            if p.broken:
                reasons.append(f"{p.broken} of {p.pieces} {p.material} broke")
        elif p.in_target < th.min_fraction:
            reasons.append(
                f"{100 * p.in_target:.1f} % of the {p.material} reached {p.target} (< {100 * th.min_fraction:.0f} %)"
            )
    for oid, where in world.placed.items():
        if where is None:
            reasons.append(f"{oid} is not in the target")
    for s in world.sources:
        if s.in_hand:
            reasons.append(f"{s.object_id} is still in the hand")
        if s.tilt_deg > th.max_source_tilt_deg:
            reasons.append(f"{s.object_id} is tilted {s.tilt_deg:.0f} deg")
        if s.offset_m > th.max_source_offset_m:
            reasons.append(f"{s.object_id} is {1000 * s.offset_m:.0f} mm from its spot")
    if world.unplanned_contacts and not th.allow_arm_contact:
        reasons.append(f"{len(world.unplanned_contacts)} unplanned arm contact(s)")
    return TrialOutcome(not reasons, world.measured_by, reasons, world, th)


def measure_world(
    backend: Any,
    scene: Any,
    start_scene: Any,
    pours: list[tuple[str, str]],
    places: list[tuple[str, str]] = (),  # type: ignore[assignment]
) -> WorldState:
    """The backend's own measurement if it has one (physics), else the planned state of the scene."""
    own = getattr(backend, "measure_world", None)
    if own is not None:
        return own(scene, start_scene, pours, list(places))
    return planned_world(scene, start_scene, pours, list(places), f"planned state ({backend.name} backend)")


def planned_world(
    scene: Any, start_scene: Any, pours: list[tuple[str, str]], places: list[tuple[str, str]], measured_by: str
) -> WorldState:
    """The trivial truth of a backend that cannot see the world: what the planning scene booked."""
    import math

    from bt_pour.scene.description import MATERIAL_KINDS

    world = WorldState(measured_by)
    for src, tgt in pours:
        s0 = start_scene.objects[src].spec
        f0, f1 = s0.fill, scene.objects[src].spec.fill
        moved = (f0 - f1) / f0 if f0 > 0 else 0.0
        world.pours.append(
            PourMeasure(
                src,
                tgt,
                s0.material or "none",
                MATERIAL_KINDS.get(s0.material or "none", "none"),
                0.0,
                moved,
                0.0,
                1.0 - moved,
                model="planned",
            )
        )
    for oid in dict.fromkeys([s for s, _ in pours]):
        p0, p1 = start_scene.objects[oid].pose, scene.objects[oid].pose
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, float(p1.rotation[2, 2])))))
        off = float(((p1.translation[:2] - p0.translation[:2]) ** 2).sum() ** 0.5)
        held = scene.held is not None and scene.held.object_id == oid
        world.sources.append(SourceState(oid, tilt, off, held))
    for oid, tgt in places:
        world.placed[oid] = tgt if scene.objects[oid].inside == tgt else None
    return world
