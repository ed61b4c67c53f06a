"""The canonical task as tool calls, read off its behaviour tree: one source for `plan`, reports and sequencers.

Walking the tree's nominal path (first child of a selector, every child of a sequence or
parallel, each item of a for-each; the safe-pose moves are leaves like any other; a retry's safe
pose sits behind a first-attempt condition, and conditions add nothing) with the task's slot values
gives the list of calls a run makes when nothing fails.
"""

from __future__ import annotations

from typing import Any

import py_trees

from bt_pour.bt.behaviours import SkillCall
from bt_pour.bt.blackboard import TaskState
from bt_pour.bt.decorators import SAFE_POSE
from bt_pour.bt.loader import LoadedTree

Step = tuple[str, dict[str, Any]]


def tree_steps(tree: LoadedTree, task: TaskState, safe_pose: bool = True) -> list[Step]:
    """The calls of the tree's nominal path for this task, in order (safe-pose moves included if asked)."""
    out: list[Step] = []
    _walk(tree.root, task.model_dump(), out, safe_pose)
    return out


def _walk(node: py_trees.behaviour.Behaviour, slots: dict[str, Any], out: list[Step], safe_pose: bool) -> None:
    if isinstance(node, SkillCall):
        if node.skill == SAFE_POSE and not safe_pose:
            return
        args = dict(node.literals)
        for port, slot in node.slots.items():
            value = slots.get(slot.removeprefix("task."))
            if value is not None:
                args[port] = value
        out.append((node.skill, args))
    elif isinstance(node, py_trees.decorators.ForEach):
        items = slots.get(node.source_key.rsplit("/", 1)[1]) or []
        name = node.target_key.rsplit("/", 1)[1]
        for item in items:
            _walk(node.decorated, {**slots, name: item}, out, safe_pose)
    elif isinstance(node, py_trees.composites.Selector):
        if node.children:
            _walk(node.children[0], slots, out, safe_pose)
    elif isinstance(node, py_trees.composites.Composite):
        for child in node.children:
            _walk(child, slots, out, safe_pose)
    elif isinstance(node, py_trees.decorators.Decorator):
        _walk(node.decorated, slots, out, safe_pose)


def uncovered_sources(task: TaskState, steps: list[Step]) -> list[str]:
    """The task's sources that no step picks (a tree that binds task.source only, given several)."""
    picked = {a.get("object") for name, a in steps if name == "pick"}
    return [s for s in dict.fromkeys(task.sources) if s not in picked]
