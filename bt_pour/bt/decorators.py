"""Decorators: retry on transient failures (resuming at the failed leaf) and moves through the safe pose."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from bt_pour.bt.behaviours import SkillCall


def _failed_leaf(node: py_trees.behaviour.Behaviour) -> SkillCall | None:
    """The skill leaf under a node that failed most recently."""
    for n in node.iterate():
        if isinstance(n, SkillCall) and n.status == Status.FAILURE:
            return n
    return None


class TransientRetry(py_trees.decorators.Retry):
    """py_trees' Retry for transient failures only, through the safe pose before each new attempt.

    PlanningFailed, TargetUnreachable, VerificationFailed (and GraspFailed) are retried with a new
    seed and the next candidates; SchemaInvalid, UnknownObject, PreconditionFailed, Cancelled and
    the rest fail at once. `num_failures` is the number of attempts, as in py_trees.
    """

    def __init__(
        self, name: str, child: py_trees.behaviour.Behaviour, attempts: int = 3, safe_pose: SkillCall | None = None
    ) -> None:
        super().__init__(name=name, child=child, num_failures=attempts)
        self.safe_pose = safe_pose
        self.retries_used = 0
        self._recovering = False

    @property
    def attempts(self) -> int:
        """How many attempts the decorated step gets."""
        return self.num_failures

    def initialise(self) -> None:
        """A fresh run of the decorated step."""
        super().initialise()
        self._recovering = False

    def tick(self):  # noqa: ANN201 - py_trees' generator protocol
        """While recovering, tick the safe-pose leaf instead of the child."""
        if self._recovering and self.safe_pose is not None:
            if self.status != Status.RUNNING:
                self.initialise()
            yield from self.safe_pose.tick()
            if self.safe_pose.status == Status.RUNNING:
                self.status = Status.RUNNING
                yield self
                return
            self._recovering = False
            self.safe_pose.stop(Status.INVALID)
            if self.safe_pose.status == Status.FAILURE:
                self.status = Status.FAILURE
                self.feedback_message = "safe pose before retry failed"
                yield self
                return
            self.status = Status.RUNNING
            yield self
            return
        yield from super().tick()

    def update(self) -> Status:
        """Pass success through; count and retry transient failures; fail on the others."""
        if self.decorated.status != Status.FAILURE:
            return super().update()
        leaf = _failed_leaf(self.decorated)
        if leaf is None or not leaf.transient_failure:
            self.feedback_message = "giving up (not transient)"
            return Status.FAILURE
        status = super().update()
        if status == Status.RUNNING:
            self.retries_used += 1
            self.feedback_message = f"retry {self.failures} of {self.attempts - 1} after {leaf.last_failure['code']}"
            self.decorated.stop(Status.INVALID)
            self._recovering = self.safe_pose is not None
        else:
            self.feedback_message = f"giving up ({self.attempts} attempts used)"
        return status


class SafePose(py_trees.decorators.Decorator):
    """Move through the verified safe pose before the child, after it, and/or when it fails."""

    def __init__(
        self,
        name: str,
        child: py_trees.behaviour.Behaviour,
        safe_pose: SkillCall,
        before: bool = True,
        after: bool = False,
        on_failure: bool = False,
    ) -> None:
        super().__init__(name=name, child=child)
        self.safe_pose = safe_pose
        self.before, self.after, self.on_failure = before, after, on_failure
        self.phase = "before"
        self.child_status = Status.INVALID

    def initialise(self) -> None:
        """Start at the first phase that applies."""
        self.phase = "before" if self.before else "child"
        self.child_status = Status.INVALID

    def tick(self):  # noqa: ANN201 - py_trees' generator protocol
        """Phases: before -> child -> after (or on_failure)."""
        if self.status != Status.RUNNING:
            self.initialise()
        if self.phase in ("before", "after", "on_failure"):
            yield from self.safe_pose.tick()
            st = self.safe_pose.status
            if st == Status.RUNNING:
                self.status = Status.RUNNING
            elif st == Status.FAILURE:
                self.safe_pose.stop(Status.INVALID)
                self.status = Status.FAILURE
                self.feedback_message = f"safe pose ({self.phase}) failed"
            else:
                self.safe_pose.stop(Status.INVALID)
                if self.phase == "before":
                    self.phase = "child"
                    self.status = Status.RUNNING
                else:
                    self.status = self.child_status
            yield self
            return
        yield from self.decorated.tick()
        st = self.decorated.status
        if st == Status.RUNNING:
            self.status = Status.RUNNING
        elif st == Status.SUCCESS and self.after:
            self.child_status, self.phase, self.status = Status.SUCCESS, "after", Status.RUNNING
        elif st == Status.FAILURE and self.on_failure:
            self.child_status, self.phase, self.status = Status.FAILURE, "on_failure", Status.RUNNING
        else:
            self.status = st
        yield self

    def update(self) -> Status:
        """Unused: tick() drives the phases."""
        return self.status

    def terminate(self, new_status: Status) -> None:
        """Preempted: stop the safe-pose leaf too."""
        if new_status == Status.INVALID:
            self.safe_pose.stop(Status.INVALID)
