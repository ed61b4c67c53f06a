"""Behaviour trees as YAML (trees/*.yaml), validated and built into py_trees trees.

A node is a mapping with exactly one kind key:

    {sequence: [...]}  {selector: [...]}  {parallel: [...], policy: all|one}
    {retry: NODE, attempts: 3}  {safe_pose: NODE, before: true, after: false, on_failure: false}
    {timeout: NODE, seconds: 60}  {inverter: NODE}
    {skill: pick, args: {object: {slot: task.source}, tilt_deg: 90}}
    {condition: holding, slot: task.source}  {condition: slot_set, slot: task.target}
    {for_each: task.sources, as: task.source, do: NODE}
    {clarify: {}, max_questions: 2}   (the clarification leaf: read-only tools and questions)
    {include: trees/other.yaml}

Any node may carry `name:`. Loading fails with file, line and reason for an unknown skill or
kind, an unbound or ill-typed slot, a literal outside the manifest's bounds, or an include cycle.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
import yaml

from bt_pour.bt.behaviours import ForEach, Holding, SkillCall, SlotSet, skill_class
from bt_pour.bt.blackboard import SLOT_TYPES, TaskBlackboard
from bt_pour.bt.clarify import ClarificationAgent, Clarify
from bt_pour.bt.decorators import Retry, SafePose
from bt_pour.bt.executor import ToolExecutor
from bt_pour.failures import FailureError
from bt_pour.protocol.manifest import SkillManifest
from bt_pour.protocol.validation import Validator
from bt_pour.resources import data_dir

KINDS = (
    "sequence",
    "selector",
    "parallel",
    "retry",
    "safe_pose",
    "timeout",
    "inverter",
    "skill",
    "condition",
    "for_each",
    "include",
    "clarify",
)
_LINE = "__line__"
_COMPATIBLE = {
    "object_id": {"object_id"},
    "number": {"number"},
    "integer": {"number"},
    "boolean": {"boolean"},
    "string": {"object_id"},
}


class TreeError(ValueError):
    """A tree file that cannot be loaded: file, line, reason."""

    def __init__(self, file: str, line: int | None, reason: str) -> None:
        self.file, self.line, self.reason = file, line, reason
        super().__init__(f"{file}:{line or '?'}: {reason}")


class _LineLoader(yaml.SafeLoader):
    """YAML loader that remembers each mapping's line."""


def _mapping(loader: _LineLoader, node: yaml.MappingNode) -> dict:
    data = loader.construct_mapping(node, deep=True)
    data[_LINE] = node.start_mark.line + 1
    return data


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


@dataclass
class BuildOptions:
    """Engine conditions for comparisons."""

    retry: bool = True
    safe_pose: bool = True
    attempts_override: int | None = None


@dataclass
class LoadedTree:
    """A built tree and what it needs."""

    name: str
    root: py_trees.behaviour.Behaviour
    slots: set[str] = field(default_factory=set)
    leaves: list[SkillCall] = field(default_factory=list)
    retries: list[Retry] = field(default_factory=list)
    description: str = ""


class TreeLoader:
    """Validates tree files against the skill manifests and builds them."""

    def __init__(
        self,
        registry: dict[str, SkillManifest],
        executor: ToolExecutor | None = None,
        options: BuildOptions | None = None,
        root_dir: Path | None = None,
        clarifier: ClarificationAgent | None = None,
        board: TaskBlackboard | None = None,
    ) -> None:
        self.clarifier = clarifier
        self.board = board
        self.registry = registry
        self.executor = executor
        self.options = options or BuildOptions()
        self.root_dir = root_dir or data_dir("trees").parent
        self.validator = Validator(registry)
        self._counter = 0

    # -- files ------------------------------------------------------------------------------------
    def read(self, path: str | Path, stack: tuple[Path, ...] = ()) -> dict:
        """Parse a tree file (with line numbers)."""
        p = self._resolve(path)
        if p in stack:
            chain = " -> ".join(str(s) for s in (*stack, p))
            raise TreeError(str(stack[-1]), None, f"include cycle: {chain}")
        try:
            data = yaml.load(p.read_text(), Loader=_LineLoader)  # noqa: S506 - SafeLoader subclass
        except FileNotFoundError:
            raise TreeError(str(path), None, "file not found") from None
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            raise TreeError(str(p), mark.line + 1 if mark else None, f"invalid YAML: {exc}") from None
        if not isinstance(data, dict) or "root" not in data:
            raise TreeError(str(p), 1, "a tree file is a mapping with `name` and `root`")
        return data

    def _resolve(self, path: str | Path) -> Path:
        p = Path(path)
        if not p.is_absolute() and not p.exists():
            p = self.root_dir / p
        return p.resolve()

    def load(self, path: str | Path) -> LoadedTree:
        """Validate and build a tree file."""
        p = self._resolve(path)
        data = self.read(p)
        tree = LoadedTree(str(data.get("name", p.stem)), None, description=str(data.get("description", "")))
        tree.root = self._node(data["root"], p, (p,), tree)
        return tree

    def validate(self, path: str | Path) -> LoadedTree:
        """Load without an executor: checks only (leaves are built against a null executor)."""
        return self.load(path)

    # -- nodes ------------------------------------------------------------------------------------
    def _name(self, node: dict, default: str) -> str:
        self._counter += 1
        return str(node.get("name") or default)

    def _node(self, node: Any, file: Path, stack: tuple[Path, ...], tree: LoadedTree) -> py_trees.behaviour.Behaviour:
        if not isinstance(node, dict):
            raise TreeError(str(file), None, f"a node must be a mapping, got {node!r}")
        line = node.get(_LINE)
        kinds = [k for k in KINDS if k in node]
        if len(kinds) != 1:
            unknown = [k for k in node if k not in (_LINE, "name") and k not in KINDS]
            why = f"unknown node kind {unknown[0]!r}" if unknown and not kinds else f"exactly one of {', '.join(KINDS)}"
            raise TreeError(str(file), line, f"{why} (got keys {sorted(k for k in node if k != _LINE)})")
        kind = kinds[0]
        err = lambda reason: TreeError(str(file), line, reason)  # noqa: E731
        if kind in ("sequence", "selector", "parallel"):
            kids = node[kind]
            if not isinstance(kids, list) or not kids:
                raise err(f"{kind} needs a non-empty list of children")
            children = [self._node(k, file, stack, tree) for k in kids]
            name = self._name(node, kind)
            if kind == "sequence":
                return py_trees.composites.Sequence(name=name, memory=True, children=children)
            if kind == "selector":
                return py_trees.composites.Selector(name=name, memory=True, children=children)
            policy = (
                py_trees.common.ParallelPolicy.SuccessOnOne()
                if node.get("policy") == "one"
                else py_trees.common.ParallelPolicy.SuccessOnAll()
            )
            return py_trees.composites.Parallel(name=name, policy=policy, children=children)
        if kind == "retry":
            child = self._node(node["retry"], file, stack, tree)
            attempts = int(node.get("attempts", 3))
            if attempts < 1:
                raise err("retry attempts must be at least 1")
            if not self.options.retry:
                return child
            safe = (
                self._safe_leaf(tree) if node.get("safe_pose_before_retry", True) and self.options.safe_pose else None
            )
            r = Retry(self._name(node, f"retry x{attempts}"), child, self.options.attempts_override or attempts, safe)
            tree.retries.append(r)
            return r
        if kind == "safe_pose":
            child = self._node(node["safe_pose"], file, stack, tree)
            if not self.options.safe_pose:
                return child
            return SafePose(
                self._name(node, "safe pose"),
                child,
                self._safe_leaf(tree),
                before=bool(node.get("before", True)),
                after=bool(node.get("after", False)),
                on_failure=bool(node.get("on_failure", False)),
            )
        if kind == "timeout":
            child = self._node(node["timeout"], file, stack, tree)
            return py_trees.decorators.Timeout(
                name=self._name(node, "timeout"), child=child, duration=float(node.get("seconds", 60))
            )
        if kind == "inverter":
            return py_trees.decorators.Inverter(
                name=self._name(node, "inverter"), child=self._node(node["inverter"], file, stack, tree)
            )
        if kind == "include":
            sub = self._resolve(node["include"])
            data = self.read(sub, stack)
            return self._node(data["root"], sub, (*stack, sub), tree)
        if kind == "condition":
            cond = node["condition"]
            slot = node.get("slot")
            if slot is not None:
                self._check_slot(slot, None, file, line, tree)
            if cond == "holding":
                return Holding(self._name(node, f"holding {slot or 'anything'}?"), self.executor, slot)
            if cond == "slot_set":
                if slot is None:
                    raise err("condition slot_set needs `slot`")
                return SlotSet(self._name(node, f"{slot} set?"), slot)
            raise err(f"unknown condition {cond!r} (holding, slot_set)")
        if kind == "clarify":
            return Clarify(self._name(node, "clarify"), self.clarifier, self.board, int(node.get("max_questions", 2)))
        if kind == "for_each":
            items, as_slot = node["for_each"], node.get("as")
            if SLOT_TYPES.get(str(items).removeprefix("task.")) != "list":
                raise err(f"for_each needs a list slot, got {items!r}")
            if as_slot is None:
                raise err("for_each needs `as: task.<slot>`")
            self._check_slot(as_slot, None, file, line, tree)
            tree.slots.add(str(items).removeprefix("task."))
            child = self._node(node.get("do"), file, stack, tree)
            return ForEach(self._name(node, f"for each {items}"), items, as_slot, child)
        return self._skill(node, file, line, tree)

    def _skill(self, node: dict, file: Path, line: int | None, tree: LoadedTree) -> SkillCall:
        name = node["skill"]
        m = self.registry.get(name)
        if m is None:
            raise TreeError(str(file), line, f"unknown skill {name!r} (known: {', '.join(sorted(self.registry))})")
        args = node.get("args") or {}
        literals, slots = {}, {}
        for key, value in args.items():
            if key == _LINE:
                continue
            if key not in m.parameters:
                raise TreeError(
                    str(file),
                    line,
                    f"skill {name} has no parameter {key!r} (parameters: {', '.join(m.parameters) or 'none'})",
                )
            p = m.parameters[key]
            if isinstance(value, dict) and "slot" in value:
                self._check_slot(value["slot"], p.type, file, line, tree)
                slots[key] = value["slot"]
            else:
                literals[key] = value
        for key, p in m.parameters.items():
            if p.required and key not in literals and key not in slots:
                raise TreeError(str(file), line, f"skill {name} needs {key!r}: bind it to a slot or give a literal")
        if literals:
            try:
                self.validator._schema(name, literals)
                self.validator._range(m, literals)
            except FailureError as exc:
                raise TreeError(str(file), line, f"skill {name}: {exc.failure.message}") from None
        leaf = skill_class(m)(self._name(node, name), self.executor, literals, slots)
        tree.leaves.append(leaf)
        return leaf

    def _check_slot(self, slot: Any, param_type: str | None, file: Path, line: int | None, tree: LoadedTree) -> None:
        s = str(slot).removeprefix("task.")
        if not str(slot).startswith("task.") or s not in SLOT_TYPES:
            raise TreeError(str(file), line, f"unbound slot {slot!r} (slots: task.{', task.'.join(SLOT_TYPES)})")
        if param_type is not None and SLOT_TYPES[s] not in _COMPATIBLE.get(param_type, {param_type}):
            raise TreeError(str(file), line, f"slot {slot} holds a {SLOT_TYPES[s]}, the parameter needs a {param_type}")
        tree.slots.add(s)

    def _safe_leaf(self, tree: LoadedTree) -> SkillCall:
        leaf = skill_class(self.registry["go_to_safe_pose"])("go_to_safe_pose", self.executor, {}, {})
        tree.leaves.append(leaf)
        return leaf
