"""Stage kinds and containers after MoveIt Task Constructor.

* A **generator** proposes candidate states ranked by cost (grasp, place, pour, safe poses).
* A **propagator** extends a state by a local motion, forwards or backwards (approach, lift, tilt).
* A **connector** joins two states with a collision-free joint-space path (OMPL).
* **Serial** runs children in order around at most one generator: for each generator candidate it
  propagates backwards to the connector, connects from the start, then solves the children after
  it; any failure backtracks to the next candidate. **Alternatives** offers every child's solutions
  ranked by cost; **Fallbacks** tries children in order and stops at the first that works.

Every stage keeps a report line (candidates tried, successes, failures with reasons, time).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from bt_pour.failures import Failure, FailureCode, FailureError
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PathPiece, PlanState, Solution


@dataclass
class Candidate:
    """A generator's proposal: a state, its cost and a readable label."""

    state: PlanState
    cost: float
    label: str
    pieces: tuple[PathPiece, ...] = ()  # motion the generator itself implies at the state (rare)


class Stage:
    """Base of every stage: a name for reports and failures."""

    kind = "stage"

    def __init__(self, name: str) -> None:
        self.name = name

    def register(self, ctx: PlanContext) -> None:
        """Create this stage's report line (in evaluation order)."""
        ctx.record(self)

    def solve(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        """Solutions from a start state, best first; empty if none."""
        raise NotImplementedError

    def iterate(self) -> Iterator[Stage]:
        """This stage and every stage under it, in evaluation order."""
        yield self
        for child in getattr(self, "children", []):
            yield from child.iterate()


class Generator(Stage):
    """Proposes candidate states independent of the start (ranked by cost)."""

    kind = "generator"

    def candidates(self, start: PlanState, ctx: PlanContext) -> Iterator[Candidate]:
        """Ranked candidates; raise FailureError if none can exist."""
        raise NotImplementedError

    def solve(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        """A generator alone: candidates that coincide with the start need no motion."""
        for cand in _counted(self, self.candidates(start, ctx), ctx):
            yield Solution(list(cand.pieces), cand.state, cand.cost, [f"{self.name}: {cand.label}"])


class Propagator(Stage):
    """Extends a state by a local motion."""

    kind = "propagator"

    def forward(self, state: PlanState, ctx: PlanContext) -> Solution:
        """Motion from the state; raise FailureError on failure."""
        raise NotImplementedError

    def backward(self, state: PlanState, ctx: PlanContext) -> Solution:
        """Motion that ends at the state (its pieces run toward it); raise FailureError on failure."""
        raise NotImplementedError

    def solve(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        """One forward solution, or none."""
        sol = _attempt(self, ctx, lambda: self.forward(start, ctx))
        if sol is not None:
            yield sol


class Connector(Stage):
    """Joins two states by a collision-free path."""

    kind = "connector"

    def connect(self, a: PlanState, b: PlanState, ctx: PlanContext) -> Solution:
        """Path from a to b; raise FailureError on failure."""
        raise NotImplementedError


def _attempt(stage: Stage, ctx: PlanContext, fn: Callable[[], Solution]) -> Solution | None:
    """Run one stage computation with bookkeeping; failures are recorded and turn into None."""
    rec = ctx.record(stage)
    rec.tried += 1
    ctx.check_cancel()
    with ctx.timed(rec):
        try:
            ctx.faults.check(stage.name)
            sol = fn()
        except FailureError as exc:
            if exc.failure.code == FailureCode.Cancelled:
                raise
            ctx.note_failure(rec, exc.failure)
            return None
    rec.succeeded += 1
    return sol


def _counted(stage: Generator, it: Iterator[Candidate], ctx: PlanContext) -> Iterator[Candidate]:
    """Iterate a generator's candidates, counting them and turning a FailureError into a recorded failure."""
    rec = ctx.record(stage)
    n = 0
    while n < ctx.settings.max_candidates:
        ctx.check_cancel()
        with ctx.timed(rec):
            try:
                if n == 0:
                    ctx.faults.check(stage.name)
                cand = next(it)
            except StopIteration:
                if n == 0 and rec.last_failure is None:
                    ctx.note_failure(
                        rec,
                        Failure(code=FailureCode.TargetUnreachable, stage=stage.name, message="no candidate"),
                    )
                return
            except FailureError as exc:
                if exc.failure.code == FailureCode.Cancelled:
                    raise
                ctx.note_failure(rec, exc.failure)
                return
        n += 1
        rec.tried += 1
        rec.succeeded += 1
        yield cand


def _shifted(sol: Solution, delta: np.ndarray, ctx: PlanContext) -> Solution | None:
    """The same motion with joints shifted by whole revolutions (None if that leaves the limits)."""
    pieces = []
    for p in sol.pieces:
        wps = p.waypoints + delta
        if not (ctx.robot.within_limits(wps.max(axis=0)) and ctx.robot.within_limits(wps.min(axis=0))):
            return None
        pieces.append(dataclasses.replace(p, waypoints=wps))
    end = PlanState(sol.end.q + delta, sol.end.scene)
    if not ctx.robot.within_limits(end.q):
        return None
    return Solution(pieces, end, sol.cost, sol.labels)


class Container(Stage):
    """A stage made of child stages, registered after it in evaluation order."""

    def __init__(self, name: str, children: list[Stage]) -> None:
        super().__init__(name)
        self.children = children

    def register(self, ctx: PlanContext) -> None:
        """Register self and children."""
        super().register(ctx)
        for c in self.children:
            c.register(ctx)


class Serial(Container):
    """Children in sequence around at most one generator, with backtracking over its candidates."""

    kind = "serial"

    def __init__(self, name: str, children: list[Stage]) -> None:
        super().__init__(name, children)
        gens = [i for i, c in enumerate(children) if isinstance(c, Generator)]
        if len(gens) > 1:
            raise ValueError(f"{name}: a serial container holds at most one generator")
        self.pivot = gens[0] if gens else None
        before = children[: self.pivot] if self.pivot is not None else []
        for i, c in enumerate(before):
            if isinstance(c, Connector) and i != 0:
                raise ValueError(f"{name}: a connector must come first")
            if not isinstance(c, Connector | Propagator):
                raise ValueError(f"{name}: only a connector and propagators may precede the generator")
        if self.pivot is None and any(isinstance(c, Connector) for c in children):
            raise ValueError(f"{name}: a connector needs a generator after it")

    def register(self, ctx: PlanContext) -> None:
        """Register children in evaluation order: generator, backward propagators, connector, the rest."""
        Stage.register(self, ctx)  # not Container's declared order
        if self.pivot is None:
            for c in self.children:
                c.register(ctx)
            return
        self.children[self.pivot].register(ctx)
        for c in reversed(self.children[: self.pivot]):
            c.register(ctx)
        for c in self.children[self.pivot + 1 :]:
            c.register(ctx)

    def solve(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        """Depth-first over candidates; yields complete solutions best-first."""
        self.register(ctx)
        rec = ctx.record(self)
        rec.tried += 1
        found = False
        if self.pivot is None:
            it = self._forward(self.children, Solution([], start), ctx)
        else:
            it = self._around_generator(start, ctx)
        for sol in it:
            found = True
            rec.succeeded += 1
            yield sol
        if not found:
            rec.failed += 1

    def _around_generator(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        gen = self.children[self.pivot]
        before = self.children[: self.pivot]
        connector = before[0] if before and isinstance(before[0], Connector) else None
        backward = before[1:] if connector else before
        for cand in _counted(gen, gen.candidates(start, ctx), ctx):
            head = Solution(list(cand.pieces), cand.state, cand.cost, [f"{gen.name}: {cand.label}"])
            state, ok = cand.state, True
            for prop in reversed(backward):
                sol = _attempt(prop, ctx, lambda p=prop, s=state: p.backward(s, ctx))
                if sol is None:
                    ok = False
                    break
                head = Solution(sol.pieces + head.pieces, head.end, head.cost + sol.cost, sol.labels + head.labels)
                state = sol.end
            if not ok:
                continue
            if connector is not None:
                sol = _attempt(connector, ctx, lambda s=state: connector.connect(start, s, ctx))
                if sol is None:
                    continue
                delta = sol.end.q - state.q
                if np.any(np.abs(delta) > 1e-9):
                    head = _shifted(head, delta, ctx)
                    if head is None:
                        ctx.note_failure(
                            ctx.record(connector),
                            Failure(
                                code=FailureCode.PlanningFailed,
                                stage=connector.name,
                                message="goal reached a revolution away and the rest leaves the joint limits",
                            ),
                        )
                        continue
                head = Solution(sol.pieces + head.pieces, head.end, head.cost + sol.cost, sol.labels + head.labels)
            yield from self._forward(self.children[self.pivot + 1 :], head, ctx)

    def _forward(self, rest: list[Stage], acc: Solution, ctx: PlanContext) -> Iterator[Solution]:
        if not rest:
            yield acc
            return
        for sol in rest[0].solve(acc.end, ctx):
            yield from self._forward(rest[1:], acc.then(sol), ctx)


class Alternatives(Container):
    """Every child's solutions, ranked together by cost (each child contributes up to `per_child`)."""

    kind = "alternatives"

    def __init__(self, name: str, children: list[Stage], per_child: int = 2) -> None:
        super().__init__(name, children)
        self.per_child = per_child

    def solve(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        """Collect, rank, yield."""
        self.register(ctx)
        pool: list[Solution] = []
        for child in self.children:
            for i, sol in enumerate(child.solve(start, ctx)):
                pool.append(sol)
                if i + 1 >= self.per_child:
                    break
        rec = ctx.record(self)
        rec.tried += 1
        if pool:
            rec.succeeded += 1
        else:
            rec.failed += 1
        yield from sorted(pool, key=lambda s: s.cost)


class Fallbacks(Container):
    """Children in order; the first that yields any solution wins."""

    kind = "fallbacks"

    def solve(self, start: PlanState, ctx: PlanContext) -> Iterator[Solution]:
        """Yield the first child's solutions that has any."""
        self.register(ctx)
        rec = ctx.record(self)
        rec.tried += 1
        for child in self.children:
            any_found = False
            for sol in child.solve(start, ctx):
                any_found = True
                yield sol
            if any_found:
                rec.succeeded += 1
                return
        rec.failed += 1
