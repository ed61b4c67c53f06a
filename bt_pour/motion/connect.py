"""Connectors: collision-free joint-space paths with OMPL's RRTConnect, a pinocchio + coal validity
checker and OMPL's path simplifier. `JointSpacePlanner` is the planner on its own, for any
validity function (see `bt_pour.motion.standalone` for any URDF plus primitive obstacles)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from bt_pour.failures import FailureCode, fail
from bt_pour.motion.constraints import UprightChart, holds_container
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PathPiece, PlanState, Solution
from bt_pour.motion.stages import Connector

ou.setLogLevel(ou.LOG_NONE)
CHECKS_PER_SECOND = 25_000  # validity checks RRTConnect may spend per second of its nominal timeout


@dataclass
class PlannerResult:
    """Outcome of one query: waypoints (None on failure), status text, validity checks and time."""

    path: np.ndarray | None
    status: str
    checks: int
    time_s: float
    straight_line: bool = False


def interpolate(path: np.ndarray, resolution: float) -> np.ndarray:
    """Insert points so consecutive waypoints are at most `resolution` apart (max-norm)."""
    out = [path[0]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        n = max(1, int(math.ceil(float(np.max(np.abs(b - a))) / resolution)))
        for k in range(1, n + 1):
            out.append(a + (b - a) * (k / n))
    return np.array(out)


class JointSpacePlanner:
    """RRTConnect between two configurations of a box-bounded space with a validity callback."""

    def __init__(
        self,
        is_valid: Callable[[np.ndarray], bool],
        lower: np.ndarray,
        upper: np.ndarray,
        resolution: float = math.radians(1.0),
        simplify_time: float = 0.05,
        range: float | None = 1.0,  # noqa: A002 - OMPL's name for the extension step
        window: float | None = math.pi,
    ) -> None:
        self.is_valid_q = is_valid
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.dim = len(self.lower)
        self.resolution = resolution
        self.simplify_time = simplify_time
        self.range = range
        self.window = window
        self.checks = 0

    def bounds(self, start: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Sampling bounds: the limits, narrowed for joints that turn more than a revolution.

        A joint with a 4 pi range is sampled only within `window` of the span between start
        and goal: the other revolutions add volume but no way around obstacles.
        """
        lo, hi = self.lower.copy(), self.upper.copy()
        if self.window is None:
            return lo, hi
        wide = (hi - lo) > 2 * math.pi + 1e-6
        lo[wide] = np.maximum(lo[wide], np.minimum(start, goal)[wide] - self.window)
        hi[wide] = np.minimum(hi[wide], np.maximum(start, goal)[wide] + self.window)
        return lo, hi

    def _valid(self, x: np.ndarray) -> bool:
        self.checks += 1
        return bool(self.is_valid_q(x))

    def motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight segment a -> b is valid at the planner's resolution."""
        n = max(1, int(math.ceil(float(np.max(np.abs(b - a))) / self.resolution)))
        return all(self._valid(a + (b - a) * (k / n)) for k in range(1, n + 1))

    def plan(
        self, start: np.ndarray, goal: np.ndarray, timeout: float = 1.0, try_straight: bool = True
    ) -> PlannerResult:
        """A simplified collision-free polyline from start to goal (inclusive), or the reason there is none."""
        t0 = time.perf_counter()
        self.checks = 0
        start, goal = np.asarray(start, float), np.asarray(goal, float)
        if not self._valid(start):
            return PlannerResult(None, "invalid start", self.checks, time.perf_counter() - t0)
        if not self._valid(goal):
            return PlannerResult(None, "invalid goal", self.checks, time.perf_counter() - t0)
        if try_straight and self.motion_valid(start, goal):
            return PlannerResult(np.array([start, goal]), "straight line", self.checks, time.perf_counter() - t0, True)

        space = ob.RealVectorStateSpace(self.dim)
        bounds = ob.RealVectorBounds(self.dim)
        lo, hi = self.bounds(start, goal)
        for i in range(self.dim):
            bounds.setLow(i, float(lo[i]))
            bounds.setHigh(i, float(hi[i]))
        space.setBounds(bounds)
        si = ob.SpaceInformation(space)
        dim = self.dim
        si.setStateValidityChecker(lambda s: self._valid(np.fromiter((s[i] for i in range(dim)), float, dim)))
        si.setStateValidityCheckingResolution(self.resolution / space.getMaximumExtent())
        si.setup()
        s, g = space.allocState(), space.allocState()
        space.copyFromReals(s, start.tolist())
        space.copyFromReals(g, goal.tolist())
        pdef = ob.ProblemDefinition(si)
        pdef.setStartAndGoalStates(s, g)
        planner = og.RRTConnect(si)
        if self.range is not None:
            planner.setRange(self.range)
        planner.setProblemDefinition(pdef)
        planner.setup()
        # Stop on a budget of validity checks, not on the clock alone: the same query gets the same
        # effort on a loaded machine (CHECKS_PER_SECOND is what this machine does unloaded); the
        # clock only caps a pathological case.
        budget = self.checks + int(timeout * CHECKS_PER_SECOND)
        t_cap = time.perf_counter() + 4 * timeout
        status = planner.solve(
            ob.PlannerTerminationCondition(lambda: self.checks >= budget or time.perf_counter() >= t_cap)
        )
        if not pdef.hasExactSolution():
            return PlannerResult(None, f"RRTConnect: {status.asString()}", self.checks, time.perf_counter() - t0)
        path = pdef.getSolutionPath()
        og.PathSimplifier(si).simplify(path, self.simplify_time)
        wps = np.array([[path.getState(i)[j] for j in range(dim)] for i in range(path.getStateCount())])
        wps[0], wps[-1] = start, goal
        return PlannerResult(wps, "RRTConnect", self.checks, time.perf_counter() - t0)


class JointConnector(Connector):
    """Connect two states; with a container in the hand, plan in the upright chart so it never tilts."""

    def connect(self, a: PlanState, b: PlanState, ctx: PlanContext) -> Solution:
        """A verified-ready path piece from a to b."""
        if a.scene.revision != b.scene.revision:
            raise fail(
                FailureCode.PlanningFailed, "states to connect belong to different scene states", stage=self.name
            )
        s = ctx.settings
        robot = ctx.robot
        if holds_container(a.scene):
            piece = self._connect_upright(a, b, ctx)
        else:
            planner = JointSpacePlanner(ctx.validity(a.scene), robot.lower, robot.upper, s.connect_resolution)
            result = None
            for _ in range(s.connect_attempts):
                result = planner.plan(a.q, b.q, s.connect_timeout)
                if result.path is not None:
                    break
            if result.path is None:
                raise fail(
                    FailureCode.PlanningFailed,
                    f"no collision-free joint path ({result.status})",
                    stage=self.name,
                    checks=result.checks,
                )
            piece = PathPiece(self.name, "connect", result.path, dense=False, scene=a.scene)
        return Solution([piece], PlanState(piece.end, a.scene), cost=piece.length)

    def _connect_upright(self, a: PlanState, b: PlanState, ctx: PlanContext) -> PathPiece:
        s = ctx.settings
        if ctx.ik.branches(a.q)[1] != ctx.ik.branches(b.q)[1]:
            raise fail(
                FailureCode.PlanningFailed,
                "keeping the container upright, the goal's wrist branch is unreachable (q5 = 0 lies between)",
                stage=self.name,
            )
        chart = UprightChart(ctx.ik, a.scene.held.tcp_to_object, math.copysign(1.0, a.q[4]))
        xa, xb = chart.encode(a.q), chart.encode(b.q)
        xb[3] = xa[3] + (xb[3] - xa[3] + math.pi) % (2 * math.pi) - math.pi
        q_valid = ctx.validity(a.scene)

        def valid(x: np.ndarray) -> bool:
            q = chart.decode(x)
            return q is not None and q_valid(q)

        robot = ctx.robot
        last = "no upright collision-free path"
        # The yaw is an angle: the goal's yaw and yaw +- 2 pi reach the same pose with the wrist
        # wound differently; try the nearest first.
        for turn in (0.0, 2 * math.pi, -2 * math.pi):
            goal = xb.copy()
            goal[3] += turn
            lo = np.concatenate([robot.lower[:3], [min(xa[3], goal[3]) - math.pi / 2]])
            hi = np.concatenate([robot.upper[:3], [max(xa[3], goal[3]) + math.pi / 2]])
            planner = JointSpacePlanner(valid, lo, hi, resolution=s.connect_resolution / 2)
            result = planner.plan(xa, goal, s.connect_timeout)
            if result.path is None:
                last = f"no upright collision-free path ({result.status})"
                continue
            dense = interpolate(result.path, s.connect_resolution)
            qs = [a.q.copy()]
            for x in dense[1:]:
                q = chart.decode(x, qs[-1])
                if q is None:
                    break
                qs.append(q)
            else:
                # The goal may be reached with a multi-turn joint one revolution away from b.q:
                # the same pose; the serial container shifts the rest of the plan to match.
                turns = np.round((qs[-1] - b.q) / (2 * math.pi))
                if float(np.max(np.abs(qs[-1] - b.q - 2 * math.pi * turns))) > 1e-3:
                    last = "upright path does not reach the goal"
                    continue
                qs[-1] = b.q + 2 * math.pi * turns
                wps = np.array(qs)
                if robot.within_limits(wps.max(axis=0)) and robot.within_limits(wps.min(axis=0)):
                    return PathPiece(self.name, "connect", wps, dense=True, scene=a.scene)
                last = "upright path crosses a wrist joint limit"
                continue
            last = "upright path leaves the wrist's range"
        raise fail(FailureCode.PlanningFailed, last, stage=self.name)
