"""Trial outcome as the seed defines it, measured by the backend: material in the target, source returned.

Success iff every pour's material reached its target (at least `min_fraction` of it by mass for
liquid and granular material; every piece, unbroken, for discrete material), in the spoken order
where the task states one, every source stands upright within `max_source_tilt_deg` and within
`max_source_offset_m` of where it was picked, and the arm touched nothing it was not handling.
One function (`trial_outcome`) serves the Engine (so `bt-pour run` and the evaluation harness
judge alike); every reason names the rule it broke, and the thresholds are printed with every result.
"""

from __future__ import annotations

from collections.abc import Iterable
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


@dataclass(frozen=True)
class Goals:
    """What a task must achieve in the world: pours (source, target), placements (object, container), and whether
    the pours must happen in the order given (a spoken "first the water, then the juice")."""

    pours: tuple[tuple[str, str], ...] = ()
    places: tuple[tuple[str, str], ...] = ()
    ordered: bool = False

    @classmethod
    def of_task(cls, task: Any) -> Goals:
        """The goals a typed task states: every source into the target (in order), or every object placed in it."""
        sources = list(getattr(task, "sources", None) or ([task.source] if getattr(task, "source", None) else []))
        target = getattr(task, "target", None)
        pairs = tuple((s, target) for s in sources if target)
        if bool(getattr(task, "pour", True)):
            return cls(pours=pairs, ordered=len(pairs) > 1)
        return cls(places=pairs)

    def __bool__(self) -> bool:
        return bool(self.pours or self.places)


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
    pour_order: list[str] = field(default_factory=list)  # sources in the order their material reached a target


RULES = ("transfer", "broken", "order", "placed", "source_in_hand", "source_tilt", "source_offset", "arm_contact")


@dataclass
class TrialOutcome:
    """The verdict of one trial, the measurements it rests on, and the thresholds applied."""

    success: bool
    measured_by: str
    reasons: list[str]
    world: WorldState
    thresholds: OutcomeThresholds
    failed_rules: list[str] = field(default_factory=list)  # the rule (of RULES) each reason broke, in order

    def as_dict(self) -> dict[str, Any]:
        """Plain-data form (the `outcome` block of a run's JSON)."""
        return _rounded(
            {
                "success": self.success,
                "measured_by": self.measured_by,
                "reasons": self.reasons,
                "failed_rules": self.failed_rules,
                "pours": [asdict(p) for p in self.world.pours],
                "pour_order": self.world.pour_order,
                "sources": [asdict(s) for s in self.world.sources],
                "placed": self.world.placed,
                "unplanned_contacts": self.world.unplanned_contacts,
                "thresholds": asdict(self.thresholds),
            }
        )

    def lines(self) -> list[str]:
        """The outcome block of a run summary, one fact per line, with the thresholds."""
        return outcome_lines(self.as_dict())


def outcome_lines(doc: dict[str, Any]) -> list[str]:
    """The printable outcome block of an outcome document (`TrialOutcome.as_dict()`), one fact per line."""
    th = doc["thresholds"]
    out = [f"outcome: {'success' if doc['success'] else 'FAILED'} (measured by {doc['measured_by']})"]
    for p in doc["pours"]:
        if p["kind"] not in ("liquid", "granular", "discrete"):
            out.append(f"  {p['source']} -> {p['target']}: no known material to measure [{p['model']}]")
        elif p["kind"] == "discrete":
            n = p["pieces"]
            out.append(
                f"  {p['source']} -> {p['target']} ({p['material']}, {n} pieces): "
                f"{round(p['in_target'] * n)} in target, {round(p['spilled'] * n)} spilled, "
                f"{round(p['left_in_source'] * n)} left in source, {p['broken']} broken [{p['model']}]"
            )
        else:
            # The kinematic backend books fill fractions only: it has no material mass to state.
            mass = f", {p['mass_kg'] * 1000:.0f} g" if p["mass_kg"] > 0 else ""
            out.append(
                f"  {p['source']} -> {p['target']} ({p['material']}{mass}): "
                f"{100 * p['in_target']:.1f} % in target (>= {100 * th['min_fraction']:.0f} %), "
                f"{100 * p['spilled']:.1f} % spilled, {100 * p['left_in_source']:.1f} % left in source [{p['model']}]"
            )
    if len(doc.get("pour_order") or []) > 1:
        out.append(f"  poured in this order: {', '.join(doc['pour_order'])}")
    for oid, where in doc["placed"].items():
        out.append(f"  {oid} placed in: {where or 'no container'}")
    for s in doc["sources"]:
        out.append(
            f"  {s['object_id']} returned: tilt {s['tilt_deg']:.1f} deg (<= {th['max_source_tilt_deg']:g}), "
            f"{1000 * s['offset_m']:.0f} mm from its spot (<= {1000 * th['max_source_offset_m']:.0f} mm)"
            + (", still in the hand" if s["in_hand"] else "")
        )
    contacts = doc["unplanned_contacts"]
    listed = ", ".join(f"{c['robot_geom']}-{c['with']} at {c['t']} s ({c['stage']})" for c in contacts[:5])
    out.append("  unplanned arm contacts: " + (listed or "none"))
    for rule, r in zip(doc.get("failed_rules") or [""] * len(doc["reasons"]), doc["reasons"], strict=False):
        out.append(f"  why not ({rule}): {r}" if rule else f"  why not: {r}")
    out.append(f"  thresholds: {OutcomeThresholds(**th).flags()}")
    return out


def trial_outcome(
    world: WorldState, thresholds: OutcomeThresholds | None = None, goals: Goals | None = None
) -> TrialOutcome:
    """Judge a trial from what the backend measured; with `goals.ordered`, the pours must follow their order."""
    th = thresholds or OutcomeThresholds()
    broken: list[tuple[str, str]] = []

    def rule(name: str, reason: str) -> None:
        broken.append((name, reason))

    for p in world.pours:
        if p.kind not in ("liquid", "granular", "discrete"):
            continue  # no known material (e.g. a perceived scene: a camera cannot see contents): nothing to weigh
        if p.kind == "discrete":
            if p.in_target < 1.0 - 1e-9:
                rule("transfer", f"only {round(p.in_target * p.pieces)} of {p.pieces} {p.material} reached {p.target}")
            if p.broken:
                rule("broken", f"{p.broken} of {p.pieces} {p.material} broke")
        elif p.in_target < th.min_fraction:
            rule(
                "transfer",
                f"{100 * p.in_target:.1f} % of the {p.material} reached {p.target} (< {100 * th.min_fraction:.0f} %)",
            )
    if goals is not None and goals.ordered and len(goals.pours) > 1:
        wanted = [s for s, _ in goals.pours]
        done = [s for s in world.pour_order if s in wanted]
        if done != wanted[: len(done)] or len(done) < len(wanted):
            rule("order", f"poured {', '.join(done) or 'nothing'}; the task's order is {', '.join(wanted)}")
    for oid, where in world.placed.items():
        if where is None:
            rule("placed", f"{oid} is not in the target")
    for s in world.sources:
        if s.in_hand:
            rule("source_in_hand", f"{s.object_id} is still in the hand")
        if s.tilt_deg > th.max_source_tilt_deg:
            rule("source_tilt", f"{s.object_id} is tilted {s.tilt_deg:.0f} deg")
        if s.offset_m > th.max_source_offset_m:
            rule("source_offset", f"{s.object_id} is {1000 * s.offset_m:.0f} mm from its spot")
    if world.unplanned_contacts and not th.allow_arm_contact:
        rule("arm_contact", f"{len(world.unplanned_contacts)} unplanned arm contact(s)")
    return TrialOutcome(
        not broken, world.measured_by, [r for _, r in broken], world, th, failed_rules=[n for n, _ in broken]
    )


def measure_world(
    backend: Any,
    scene: Any,
    start_scene: Any,
    pours: list[tuple[str, str]],
    places: list[tuple[str, str]] = (),  # type: ignore[assignment]
    feedback: Iterable[dict[str, Any]] = (),
) -> WorldState:
    """The backend's own measurement if it has one (physics), else the planned state of the scene.

    `feedback` is what the backend measured after each execution, in order (`ToolRuntime.history.feedback`):
    the order in which material reached a target is read from it.
    """
    own = getattr(backend, "measure_world", None)
    if own is not None:
        world = own(scene, start_scene, pours, list(places))
    else:
        world = planned_world(scene, start_scene, pours, list(places), f"planned state ({backend.name} backend)")
    world.pour_order = [p["source"] for fb in feedback for p in fb.get("pours", []) if p.get("in_target", 0) > 0]
    return world


def planned_world(
    scene: Any, start_scene: Any, pours: list[tuple[str, str]], places: list[tuple[str, str]], measured_by: str
) -> WorldState:
    """The trivial truth of a backend that cannot see the world: what the planning scene booked."""
    import math

    from bt_pour.materials import MATERIAL_KINDS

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
