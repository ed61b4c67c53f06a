"""What every stage shares while planning: robot, IK, collision worlds per revision, seed, report, hooks."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode, FailureError, fail
from bt_pour.materials import TRANSPORT_TILT_MAX
from bt_pour.motion.path import PlanState
from bt_pour.motion.timing import TimingLimits
from bt_pour.robot.ik import IKSolver
from bt_pour.robot.model import RobotModel
from bt_pour.scene.collision import CollisionWorld
from bt_pour.scene.planning_scene import PlanningScene


@dataclass
class PlannerSettings:
    """Tunable planning parameters (documented in the README)."""

    cartesian_step: float = 0.005  # m between Cartesian waypoints
    rotation_step: float = np.radians(2.0)  # rad between tilt waypoints
    max_joint_step: float = np.radians(6.0)  # largest joint change between Cartesian waypoints (IK continuity)
    connect_resolution: float = np.radians(1.0)  # collision-check spacing along connections
    connect_timeout: float = 0.5  # s per RRTConnect query
    connect_attempts: int = 2
    tilt_bound: float = TRANSPORT_TILT_MAX  # held container tilt allowed outside pour stages
    wrist_clearance: float = np.radians(20.0)  # |q5| the upright chart keeps first (wrist singularity at 0)
    upright_paths: int = 2  # upright chart paths searched per connection; the quickest for the arm is kept
    # rad: connections search within this of their start-goal span first (None: the joint limits only)
    sampling_box: float | None = 0.3
    approach_distance: float = 0.08
    lift_height: float = 0.10
    retreat_distance: float = 0.08
    max_candidates: int = 24  # generator candidates tried before a stage gives up
    min_manipulability: float = 1.5e-3  # planning margin above the verifier's 1e-3
    collision_padding: float = 0.004  # m; planning keeps this clearance, the verifier requires none
    # Where recovery lives inside a planning call (the `exhaustive` profile; `single_attempt` turns it down):
    # IK: "closed_form" refines every analytic branch; "numerical" runs damped least squares from the current
    # state only (as KDL does in a default MoveIt set-up), plus `ik_restarts` random restarts.
    ik: str = "closed_form"
    ik_restarts: int = 0
    # Fallbacks of a connection: a search near the straight line first then anywhere, a second wrist clearance,
    # other wrist windings. Without them a connection is one search over the whole joint range.
    fallbacks: bool = True
    checks_per_second: int = 150_000  # work per second of `connect_timeout` (validity queries + distance evaluations)


PROFILES = ("exhaustive", "single_attempt")
# KDL (MoveIt's default kinematics plugin) starts from the current state and restarts from random seeds until its
# 5 ms timeout; four restarts of at most 60 damped least-squares iterations each stand in for that budget here.
SINGLE_ATTEMPT_IK_RESTARTS = 4


def planner_settings(profile: str = "exhaustive") -> PlannerSettings:
    """The settings of a planner profile: where recovery lives inside one planning call.

    exhaustive: today's planner (24 candidates a generator, every IK branch, 2 RRTConnect attempts each searched
    near the straight line and then anywhere, wrist clearance and winding fallbacks). single_attempt: what a
    MoveIt stack does by default: one planning attempt (move_group's `num_planning_attempts` 1) with move_group's
    default 5 s `allowed_planning_time` at this planner's stated work rate, a numerical IK seeded from the current
    state with a few random restarts (KDL's), a few grasp/place/pour candidates (4), no range, clearance or
    winding fallback, and one verification attempt (MotionPlanner).
    """
    if profile == "exhaustive":
        return PlannerSettings()
    if profile == "single_attempt":
        return PlannerSettings(
            connect_timeout=5.0,
            connect_attempts=1,
            upright_paths=1,
            max_candidates=4,
            ik="numerical",
            ik_restarts=SINGLE_ATTEMPT_IK_RESTARTS,
            fallbacks=False,
        )
    raise ValueError(f"unknown planner profile {profile!r} (known: {', '.join(PROFILES)})")


@dataclass
class StageRecord:
    """Report line of one stage: how many candidates it tried, what it found, why it failed, how long."""

    name: str
    kind: str
    order: int  # when the pipeline first reached this stage (0: the first): its evaluation order
    tried: int = 0
    succeeded: int = 0
    failed: int = 0
    time_s: float = 0.0
    failures: dict[str, int] = field(default_factory=dict)
    last_failure: Failure | None = None
    base_name: str = ""

    def as_dict(self) -> dict[str, Any]:
        """Plain-data form for JSON reports."""
        return {
            "stage": self.name,
            "kind": self.kind,
            "tried": self.tried,
            "succeeded": self.succeeded,
            "failed": self.failed,
            "time_s": round(self.time_s, 6),
            "result": "ok" if self.succeeded else ("failed" if self.failed else "not reached"),
            "failures": dict(self.failures),
        }


def stage_matches(pattern: str, stage: str) -> bool:
    """Whether a fault pattern names a stage: its full name or an enclosing one, one of its parts, or its skill.

    The skill's stage may be named by its leading words: `pour` and `pour into` name "pour into cup_B"
    and the stages inside it, not "move_to_pour cup_B" nor "move_to_pour cup_B / pour poses"; a stage
    inside is named whole (`transfer`, `pour poses`); `pick cup_A / lift` names that stage only.
    """
    if stage == pattern or stage.startswith(pattern + " / "):
        return True
    head, *rest = stage.split(" / ")
    return pattern in rest or head == pattern or head.startswith(pattern + " ")


class FaultInjector:
    """Test hook: make named stages fail transiently a given number of times."""

    def __init__(self, plan: dict[str, int] | None = None) -> None:
        self.remaining = dict(plan or {})
        self.injected: list[str] = []

    def pending(self, stage: str) -> bool:
        """Whether planning this stage would meet an injected fault now."""
        return any(n > 0 and pattern in stage for pattern, n in self.remaining.items())

    def check(self, stage: str) -> None:
        """Raise an injected PlanningFailed if this stage still has faults queued."""
        for pattern, n in self.remaining.items():
            if n > 0 and stage_matches(pattern, stage):
                self.remaining[pattern] = n - 1
                self.injected.append(stage)
                raise fail(FailureCode.PlanningFailed, "injected transient fault", stage=stage, injected=True)


def count_blocker(named: dict[str, int], body_a: str, body_b: str) -> None:
    """Count one contact of a pair of bodies into `named` (pair "a / b" -> contacts), as failures report them."""
    pair = f"{body_a} / {body_b}"
    named[pair] = named.get(pair, 0) + 1


def top_blockers(named: dict[str, int], k: int = 3) -> str:
    """The `k` pairs counted most often, most first, as a failure message names them."""
    return ", ".join(pair for pair, _ in sorted(named.items(), key=lambda kv: -kv[1])[:k])


class PlanContext:
    """Shared planning context for one query; owns the IK solver, collision worlds and the stage report."""

    def __init__(
        self,
        robot: RobotModel,
        settings: PlannerSettings | None = None,
        seed: int = 0,
        faults: FaultInjector | None = None,
        cancel: CancelToken | None = None,
        progress: Callable[[str], None] | None = None,
    ) -> None:
        self.robot = robot
        self.settings = settings or PlannerSettings()
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.ik = IKSolver(robot)
        self.faults = faults or FaultInjector()
        self.cancel = cancel
        self.progress = progress
        self.records: dict[int, StageRecord] = {}
        self.recovery: dict[str, int] = {}  # how much recovery this call used inside the planner (see `count`)
        self._stages: list[Any] = []
        self._worlds: dict[tuple[str, int], CollisionWorld] = {}
        self.deadline: float | None = None  # on this thread's CPU clock (time.thread_time)
        # The limits the plan will be timed with (the planner's), so stages can rank paths by duration.
        self.timing: TimingLimits = TimingLimits.for_robot(robot.velocity_limit)

    def world(self, scene: PlanningScene, padding: float | None = None) -> CollisionWorld:
        """The collision world of a scene revision (built once, then cached); `padding` 0 is the verifier's view."""
        pad = self.settings.collision_padding if padding is None else padding
        key = (scene.uid, scene.revision_number, pad)
        w = self._worlds.get(key)
        if w is None:
            w = self._worlds[key] = CollisionWorld(self.robot, scene, pad)
        return w

    def jitter(self, scale: float = 0.3) -> float:
        """Random cost perturbation for seed > 0 (a retry explores other candidates first); 0 for seed 0."""
        return float(self.rng.uniform(0.0, scale)) if self.seed else 0.0

    def count(self, what: str, n: int = 1) -> None:
        """Count one use of in-planner recovery (an RRT query, a range fallback, an IK restart, ...)."""
        self.recovery[what] = self.recovery.get(what, 0) + n

    def validity(self, scene: PlanningScene) -> Callable[[np.ndarray], bool]:
        """q -> whether q is collision-free in this scene (with the planning padding)."""
        return self.world(scene).is_valid

    def solve_ik(
        self, pose: pin.SE3, state: PlanState, max_solutions: int = 2, stats: dict[str, Any] | None = None
    ) -> list[np.ndarray]:
        """Valid IK solutions for a TCP pose, nearest first, with the start's elbow and wrist branch first.

        Solutions away from singularities are required (the pose is a stage boundary where a
        Cartesian move starts or ends). With a container in the hand only the start's wrist branch
        is allowed: the upright chart cannot cross q5 = 0. `stats` accumulates how many poses were
        kinematically reachable and how many solutions collisions rejected, so generators can tell
        "out of reach" (TargetUnreachable) from "reachable but blocked" (PlanningFailed).
        """
        world = self.world(state.scene)
        robot, data, mu = self.robot, self.ik.data, self.settings.min_manipulability

        def valid(q: np.ndarray) -> bool:
            if not world.is_valid(q):
                if stats is not None:
                    n = stats["rejected"] = stats.get("rejected", 0) + 1
                    if n & (n - 1) == 0:  # the 1st, 2nd, 4th, 8th ... rejection: a few contact queries, spread out
                        named = stats.setdefault("blocked_by", {})
                        for c in world.contacts(q):
                            count_blocker(named, c.body_a, c.body_b)
                return False
            if robot.manipulability(q, data) < mu:
                if stats is not None:
                    stats["near_singularity"] = stats.get("near_singularity", 0) + 1
                return False
            return True

        if self.settings.ik == "numerical":
            res = self.ik.solve_numerical(pose, state.q, valid, self.rng, self.settings.ik_restarts)
        else:
            res = self.ik.solve(pose, state.q, valid, self.rng, max_solutions=8)
        self.count("ik_queries")
        self.count("ik_solutions_found", len(res.solutions))
        if stats is not None:
            stats["poses"] = stats.get("poses", 0) + 1
            reachable = bool(res.solutions) or res.rejected_by_collision > 0
            stats["reachable"] = stats.get("reachable", 0) + int(reachable)
            stats["blocked"] = stats.get("blocked", 0) + res.rejected_by_collision
        elbow, wrist = self.ik.branches(state.q)
        sols = res.solutions
        if state.scene.held is not None and state.scene.objects[state.scene.held.object_id].spec.is_container:
            sols = [q for q in sols if self.ik.branches(q)[1] == wrist]
        sols = sorted(sols, key=lambda q: (self.ik.branches(q) != (elbow, wrist), float(np.linalg.norm(q - state.q))))
        return sols[:max_solutions]

    def unreachable(self, stage: str, what: str, stats: dict[str, Any], target_xyz: Sequence[float]) -> FailureError:
        """The right failure when a generator found no valid IK: blocked by obstacles, or out of reach."""
        xyz = [round(float(v), 4) for v in target_xyz]
        if stats.get("reachable", 0):
            blockers = sorted(stats.get("blocked_by", {}).items(), key=lambda kv: -kv[1])
            said = f": {top_blockers(dict(blockers))} collide" if blockers else ""
            return fail(
                FailureCode.PlanningFailed,
                f"every reachable {what} is in collision{said}",
                stage=stage,
                candidates_tried=stats.get("poses", 0),
                colliding_solutions=stats.get("blocked", 0),
                near_singularity=stats.get("near_singularity", 0),
                blocked_by=dict(blockers),
                target_xyz=xyz,
            )
        return fail(
            FailureCode.TargetUnreachable,
            f"no {what} is within the arm's reach",
            stage=stage,
            candidates_tried=stats.get("poses", 0),
            target_xyz=xyz,
        )

    @property
    def collision_checks(self) -> int:
        """Collision queries made so far."""
        return sum(w.checks for w in self._worlds.values())

    def check_cancel(self) -> None:
        """Raise Cancelled if the caller asked to stop."""
        if self.cancel is not None:
            self.cancel.check("planning")
        if self.deadline is not None and time.thread_time() > self.deadline:
            raise fail(FailureCode.PlanningFailed, "planning CPU budget exhausted", stage="planner")

    def record(self, stage: Any) -> StageRecord:
        """The report line of a stage, keyed by the stage itself (created on first use, in pipeline order).

        Two stages of one name (T2: each source's `place original spot`) keep their own lines; the
        later one is labelled `name (2)`.
        """
        rec = self.records.get(id(stage))
        if rec is None:
            same = sum(1 for r in self.records.values() if r.base_name == stage.name)
            label = stage.name if not same else f"{stage.name} ({same + 1})"
            rec = self.records[id(stage)] = StageRecord(label, stage.kind, order=len(self.records))
            rec.base_name = stage.name
            self._stages.append(stage)  # keep it alive: its id keys the record
        return rec

    @contextmanager
    def timed(self, rec: StageRecord) -> Iterator[None]:
        """Accumulate time spent inside a stage."""
        t0 = time.perf_counter()
        try:
            yield
        finally:
            rec.time_s += time.perf_counter() - t0

    def note_failure(self, rec: StageRecord, failure: Failure) -> None:
        """Count a failed candidate with its reason."""
        rec.failed += 1
        rec.failures[failure.message] = rec.failures.get(failure.message, 0) + 1
        rec.last_failure = failure

    def deepest_failure(self) -> Failure | None:
        """The failure of the stage reached last among those that failed: how far the pipeline got, the most
        informative one (as MTC reports it)."""
        failed = [r for r in self.records.values() if r.last_failure is not None and not r.succeeded]
        if not failed:
            failed = [r for r in self.records.values() if r.last_failure is not None]
        if not failed:
            return None
        return max(failed, key=lambda r: (r.order, r.failed)).last_failure

    def report(self) -> list[dict[str, Any]]:
        """Every stage's report line in pipeline order."""
        return [r.as_dict() for r in sorted(self.records.values(), key=lambda r: r.order)]
