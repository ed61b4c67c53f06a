"""Recovery in the tree, as py_trees nodes a viewer can show: a retry of transient failures, its safe-pose gate,
and the safe-pose moves around a step.

Every move the robot makes is a leaf in `children`: a step "through the safe pose" is a py_trees Sequence
with the safe-pose leaf beside it (`around_safe_pose`), and a retry that goes through the safe pose before a
new attempt holds `Sequence([Selector([FirstAttempt, go_to_safe_pose]), step])` (`retried`), so the safe pose
runs on every attempt but the first. The decorators implement `update()` only, as py_trees' own do.
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees
from py_trees.common import Status

from bt_pour.bt.behaviours import SkillCall

SAFE_POSE = "go_to_safe_pose"


def _failed_leaf(node: py_trees.behaviour.Behaviour) -> SkillCall | None:
    """The skill leaf under a node that failed most recently."""
    for n in node.iterate():
        if isinstance(n, SkillCall) and n.status == Status.FAILURE:
            return n
    return None


class TransientRetry(py_trees.decorators.Retry):
    """py_trees' Retry for transient failures only.

    PlanningFailed, TargetUnreachable, VerificationFailed (and GraspFailed) are retried with a new
    seed and the next candidates; SchemaInvalid, UnknownObject, PreconditionFailed, Cancelled and
    the rest fail at once, and so does a failed safe-pose move before a retry. `num_failures` is the
    number of attempts, as in py_trees. `gate`: the node in the child that goes through the safe pose before
    every attempt but the first (see `retried`); a failure of its move ends the retry, a failure of any other
    leaf (the step's own safe-pose moves too) is the step's.
    """

    def __init__(
        self,
        name: str,
        child: py_trees.behaviour.Behaviour,
        attempts: int = 3,
        gate: py_trees.behaviour.Behaviour | None = None,
    ) -> None:
        super().__init__(name=name, child=child, num_failures=attempts)
        self.gate = gate
        self.retries_used = 0

    @property
    def safe_pose_first(self) -> bool:
        """Whether each new attempt goes through the safe pose first."""
        return self.gate is not None

    @property
    def attempts(self) -> int:
        """How many attempts the decorated step gets."""
        return self.num_failures

    def update(self) -> Status:
        """Pass success through; count and retry transient failures; fail on the others."""
        if self.decorated.status != Status.FAILURE:
            return super().update()
        leaf = _failed_leaf(self.decorated)
        failure = leaf.last_failure if leaf is not None else None
        if leaf is None or failure is None or not failure.transient:
            self.feedback_message = "giving up (not transient)"
            return Status.FAILURE
        if self.gate is not None and leaf.parent is self.gate:  # the move before this attempt, not the step's
            self.feedback_message = "safe pose before retry failed"
            return Status.FAILURE
        status = super().update()
        if status == Status.RUNNING:
            self.retries_used += 1
            self.feedback_message = f"retry {self.failures} of {self.attempts - 1} after {failure.code.value}"
        else:
            self.feedback_message = f"giving up ({self.attempts} attempts used)"
        return status


class FirstAttempt(py_trees.behaviour.Behaviour):
    """A condition: SUCCESS on its retry's first attempt, FAILURE on every later one (then the safe pose runs)."""

    def __init__(self, name: str = "first attempt?") -> None:
        super().__init__(name=name)
        self.retry: TransientRetry | None = None  # set once the retry around it is built

    def update(self) -> Status:
        """Whether no attempt failed yet."""
        return Status.SUCCESS if self.retry is None or self.retry.failures == 0 else Status.FAILURE


def retried(
    name: str, step: py_trees.behaviour.Behaviour, attempts: int, safe_pose: Callable[[], SkillCall] | None
) -> TransientRetry:
    """A retry of a step; with `safe_pose` (a factory of safe-pose leaves), through the safe pose before each new
    attempt: Retry(Sequence([Selector([FirstAttempt, go_to_safe_pose]), step]))."""
    if safe_pose is None:
        return TransientRetry(name, step, attempts)
    gate = FirstAttempt()
    recovery = py_trees.composites.Selector(name="safe pose before a retry", memory=True, children=[gate, safe_pose()])
    body = py_trees.composites.Sequence(name=f"{step.name} (attempt)", memory=True, children=[recovery, step])
    r = TransientRetry(name, body, attempts, gate=recovery)
    gate.retry = r
    return r


def around_safe_pose(
    name: str,
    step: py_trees.behaviour.Behaviour,
    safe_pose: Callable[[], SkillCall],
    before: bool = True,
    after: bool = False,
    on_failure: bool = False,
) -> py_trees.behaviour.Behaviour:
    """A step through the safe pose: before it, after it, and/or (on_failure) when it fails, each a leaf of its own
    in a Sequence (a failure's move in a Selector that still fails)."""
    core = step
    if on_failure:
        fallback = py_trees.decorators.SuccessIsFailure(name="safe pose, then fail", child=safe_pose())
        core = py_trees.composites.Selector(
            name=f"{step.name} or the safe pose", memory=True, children=[step, fallback]
        )
    parts = [*([safe_pose()] if before else []), core, *([safe_pose()] if after else [])]
    if len(parts) == 1:
        return core
    return py_trees.composites.Sequence(name=name, memory=True, children=parts)
