"""The canonical tree's recovery, for calls no tree makes: a language model's own calls, a flat replay of the tree's.

The seed's "LLM without task graph" keeps the same retry and safe-pose recovery and removes only the
sequencing; so the recovery is read off the canonical tree (`recovery_rules`: per skill, the attempts its
`retry` decorator gives it and whether it goes through the safe pose before each new attempt) and applied
by `RecoveringExecutor` to whatever calls the sequencer makes, exactly as the tree would apply it. One
definition: the tree file; no copy of its rules elsewhere.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from bt_pour.bt.behaviours import SkillCall
from bt_pour.bt.decorators import SAFE_POSE
from bt_pour.bt.executor import Call, ToolExecutor
from bt_pour.bt.loader import LoadedTree
from bt_pour.protocol.results import ToolResult


@dataclass(frozen=True)
class RetryRule:
    """How a skill is retried: attempts in all, and whether the arm goes through the safe pose before each new one."""

    attempts: int
    safe_pose_first: bool


def recovery_rules(tree: LoadedTree) -> dict[str, RetryRule]:
    """Per skill, the retry the tree gives it (a tree loaded without retry gives none)."""
    rules: dict[str, RetryRule] = {}
    for r in tree.retries:
        for node in r.decorated.iterate():
            if isinstance(node, SkillCall) and node.skill != SAFE_POSE:
                rules.setdefault(node.skill, RetryRule(r.attempts, r.safe_pose_first))
    return rules


class RecoveringExecutor:
    """An executor that retries each transient failure as the tree's rule for that skill says, then reports.

    A result that is still a failure has had every attempt its rule allows; the result says how many
    (`recovery`), so whoever sequences the calls knows retrying again is not the runtime's to do.
    """

    def __init__(self, inner: ToolExecutor, rules: dict[str, RetryRule]) -> None:
        self.inner = inner
        self.rules = rules
        self.retries_used = 0
        self.safe_pose_moves = 0

    @property
    def calls(self) -> list[Call]:
        """Every call made, the retries and safe-pose moves included, in order."""
        return self.inner.calls

    def call(self, name: str, arguments: dict[str, Any]) -> ToolResult:
        """Make the call; on a transient failure go through the safe pose (if the rule says so) and try again."""
        rule = self.rules.get(name)
        res = self.inner.call(name, arguments)
        attempts, moves = 1, 0
        while rule is not None and not res.ok and attempts < rule.attempts and _transient(res):
            if rule.safe_pose_first:
                moves += 1
                self.safe_pose_moves += 1
                safe = self.inner.call(SAFE_POSE, {})
                if not safe.ok:
                    res = dataclasses.replace(safe, tool=name, recovery_failed="the safe pose before the retry failed")
                    break
            self.retries_used += 1
            attempts += 1
            res = self.inner.call(name, arguments)
        if attempts > 1 or moves:
            recovery = {"attempts": attempts, "of": rule.attempts if rule else 1, "safe_pose": moves}
            res = dataclasses.replace(res, recovery=recovery)
        return res

    def stop(self) -> None:
        """Stop through the executor underneath."""
        self.inner.stop()

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)


def _transient(res: ToolResult) -> bool:
    return res.failure is not None and res.failure.transient
