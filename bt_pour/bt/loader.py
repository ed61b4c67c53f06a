"""Behaviour trees as YAML (trees/*.yaml), validated and built into py_trees trees.

A node is a mapping with exactly one kind key and only that kind's options:

    {sequence: [...]}  {selector: [...]}  {parallel: [...], policy: all|one}
    {retry: NODE, attempts: 3, safe_pose_before_retry: true}
    {safe_pose: NODE, before: true, after: false, on_failure: false}
    {timeout: NODE, seconds: 60}  {inverter: NODE}
    {skill: pick, args: {object: {slot: task.source}, tilt_deg: 90}}
    {condition: holding, slot: task.source}  {condition: slot_set, slot: task.target}
    {for_each: task.sources, as: task.source, do: NODE}
    {clarify: {}, max_questions: 2}   (the clarification leaf: read-only tools and questions)
    {include: other.yaml}             (relative to the including file)

Any node may carry `name:`. Loading reports every problem in the file, each with file, line and
reason: an unknown skill, kind or option, an unbound or ill-typed slot, a literal outside the
manifest's bounds, an include cycle. YAML aliases are refused (no "billion laughs"), and so is a
tree whose includes expand it past MAX_TREE_NODES nodes or MAX_TREE_BYTES of files read (four
small files each including the next K times are K^4 nodes: the same blow-up by other means).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
import yaml

from bt_pour.bt.behaviours import Holding, SkillCall, SlotSet, skill_class
from bt_pour.bt.blackboard import NAMESPACE, SLOT_TYPES, TaskBlackboard, slot_key
from bt_pour.bt.clarify import ClarificationAgent, ClarificationLeaf
from bt_pour.bt.decorators import SAFE_POSE, TransientRetry, around_safe_pose, retried
from bt_pour.bt.executor import ToolExecutor
from bt_pour.failures import FailureError
from bt_pour.protocol.manifest import SkillManifest, load_manifests
from bt_pour.protocol.validation import Validator
from bt_pour.resources import data_dir
from bt_pour.yamlfile import StrictLoader, YamlFileError, strict_mapping
from bt_pour.yamlfile import read_yaml as read_strict_yaml

# Each node kind and the options it accepts besides its kind key and `name`.
OPTIONS: dict[str, set[str]] = {
    "sequence": set(),
    "selector": set(),
    "parallel": {"policy"},
    "retry": {"attempts", "safe_pose_before_retry"},
    "safe_pose": {"before", "after", "on_failure"},
    "timeout": {"seconds"},
    "inverter": set(),
    "skill": {"args"},
    "condition": {"slot"},
    "for_each": {"as", "do"},
    "include": set(),
    "clarify": {"max_questions"},
}
KINDS = tuple(OPTIONS)
MAX_ATTEMPTS = 20
MAX_TREE_NODES = 5000  # nodes of a whole tree with its includes expanded (the shipped trees have < 100)
MAX_TREE_BYTES = 4_000_000  # bytes of tree files read to build one tree (an include counts each time it is used)
MAX_TIMEOUT_S = 3600.0
_LINE = "__line__"
_COMPATIBLE = {
    "object_id": {"object_id"},
    "number": {"number"},
    "integer": {"number"},
    "boolean": {"boolean"},
    "string": {"object_id"},
}


class TreeError(ValueError):
    """A tree file that cannot be loaded: every problem found, each with file, line and reason."""

    def __init__(self, file: str, line: int | None, reason: str, more: list[TreeError] | None = None) -> None:
        self.file, self.line, self.reason = file, line, reason
        self.errors: list[TreeError] = [self, *(more or [])]
        super().__init__("\n".join(f"{e.file}:{e.line or '?'}: {e.reason}" for e in self.errors))


class _TreeTooLarge(TreeError):
    """The whole tree is over its bound: loading stops at once (not one error per remaining node)."""


class _LineLoader(StrictLoader):
    """The strict loader (no aliases, bounded nesting, no duplicate keys) that remembers each mapping's line."""


def _mapping(loader: _LineLoader, node: yaml.MappingNode) -> dict:
    data = strict_mapping(loader, node)
    data[_LINE] = node.start_mark.line + 1
    return data


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def read_yaml(path: Path, what: str = "tree") -> Any:
    """Parse one YAML file with line numbers; TreeError naming the file for anything unreadable."""
    try:
        return read_strict_yaml(path, what, _LineLoader)
    except YamlFileError as exc:
        raise TreeError(exc.file, exc.line, exc.reason) from None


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
    retries: list[TransientRetry] = field(default_factory=list)
    description: str = ""
    namespace: str = NAMESPACE
    path: Path | None = None


@dataclass(frozen=True)
class _Site:
    """Where a node is being built: its file, the include chain, the tree, its line, its name, its error maker."""

    file: Path
    stack: tuple[Path, ...]
    tree: LoadedTree
    line: int | None
    name: str
    err: Callable[[str], TreeError]


class TreeLoader:
    """Validates tree files against the skill manifests and builds them under one blackboard namespace."""

    def __init__(
        self,
        registry: dict[str, SkillManifest],
        executor: ToolExecutor | None = None,
        options: BuildOptions | None = None,
        root_dir: Path | None = None,
        clarifier: ClarificationAgent | None = None,
        board: TaskBlackboard | None = None,
        namespace: str | None = None,
    ) -> None:
        self.clarifier = clarifier
        self.board = board
        self.namespace = namespace or (board.namespace if board is not None else NAMESPACE)
        self.registry = registry
        self.executor = executor
        self.options = options or BuildOptions()
        self.root_dir = root_dir or data_dir("trees").parent
        self.validator = Validator(registry)
        self._errors: list[TreeError] = []
        self._nodes = 0  # built so far for the tree being loaded (includes expanded)
        self._bytes = 0  # tree file bytes read for it

    @classmethod
    def for_shipped_skills(cls) -> TreeLoader:
        """A loader that checks and builds tree files against the shipped skill manifests, with nothing to call."""
        return cls(load_manifests(), executor=None)

    # -- files ------------------------------------------------------------------------------------
    def read(self, path: str | Path, stack: tuple[Path, ...] = ()) -> dict:
        """Parse a tree file (with line numbers)."""
        p = self.resolve(path)
        if p in stack:
            chain = " -> ".join(str(s) for s in (*stack, p))
            raise TreeError(str(stack[-1]), None, f"include cycle: {chain}")
        try:
            self._bytes += p.stat().st_size if p.is_file() else 0
        except OSError:
            pass  # read_yaml names the problem
        if self._bytes > MAX_TREE_BYTES:
            top = stack[0] if stack else p
            raise _TreeTooLarge(
                str(top), None, f"the tree reads more than {MAX_TREE_BYTES} bytes of files (includes count each use)"
            )
        data = read_yaml(p)
        if not isinstance(data, dict) or "root" not in data:
            raise TreeError(str(p), 1, "a tree file is a mapping with `name` and `root`")
        unknown = sorted(k for k in data if k not in ("name", "description", "root", _LINE))
        if unknown:
            raise TreeError(str(p), 1, f"unknown top-level key {unknown[0]!r} (allowed: name, description, root)")
        return data

    def resolve(self, path: str | Path, relative_to: Path | None = None) -> Path:
        """A tree path: absolute; else relative to the including file (or the working directory), then shipped."""
        p = Path(path)
        if p.is_absolute():
            return p.resolve()
        first = relative_to.parent if relative_to is not None else Path.cwd()
        for base in (first, self.root_dir, self.root_dir / "trees"):
            if (base / p).exists():
                return (base / p).resolve()
        return (first / p).resolve()

    def load(self, path: str | Path) -> LoadedTree:
        """Validate and build a tree file; TreeError lists every problem found."""
        self._errors = []
        self._nodes = self._bytes = 0
        p = self.resolve(path)
        data = self.read(p)  # a tree over its bound raises _TreeTooLarge, a TreeError, at once
        tree = LoadedTree(
            str(data.get("name", p.stem)),
            None,
            description=str(data.get("description", "")),
            namespace=self.namespace,
            path=p,
        )
        tree.root = self._node(data["root"], p, (p,), tree)
        if self._errors:
            first, *rest = self._errors
            raise TreeError(first.file, first.line, first.reason, rest)
        return tree

    def validate(self, path: str | Path) -> LoadedTree:
        """Load without an executor: checks only (leaves are built against a null executor)."""
        return self.load(path)

    # -- nodes ------------------------------------------------------------------------------------
    def _node(self, node: Any, file: Path, stack: tuple[Path, ...], tree: LoadedTree) -> py_trees.behaviour.Behaviour:
        """Build one node; its own problems are collected (not raised) so the rest of the file is checked."""
        self._nodes += 1
        if self._nodes > MAX_TREE_NODES:
            raise _TreeTooLarge(
                str(stack[0]), None, f"the tree expands to more than {MAX_TREE_NODES} nodes (includes count each use)"
            )
        try:
            return self._build(node, file, stack, tree)
        except _TreeTooLarge:
            raise
        except TreeError as exc:
            self._errors.extend(exc.errors)
            return py_trees.behaviours.Failure(name="(invalid node)")

    def _build(self, node: Any, file: Path, stack: tuple[Path, ...], tree: LoadedTree) -> py_trees.behaviour.Behaviour:
        if not isinstance(node, dict):
            raise TreeError(str(file), None, f"a node must be a mapping, got {str(node)[:60]!r}")
        line = node.get(_LINE)
        keys = [k for k in node if k != _LINE]
        kinds = [k for k in KINDS if k in node]

        def err(reason: str) -> TreeError:
            return TreeError(str(file), line, reason)

        if len(kinds) != 1:
            unknown = [k for k in keys if k != "name" and k not in KINDS and not any(k in o for o in OPTIONS.values())]
            why = f"unknown node kind {unknown[0]!r}" if unknown and not kinds else f"exactly one of {', '.join(KINDS)}"
            raise err(f"{why} (got keys {sorted(str(k) for k in keys)})")
        kind = kinds[0]
        extra = sorted(str(k) for k in keys if k not in ({kind, "name"} | OPTIONS[kind]))
        if extra:
            allowed = ", ".join(sorted(OPTIONS[kind] | {"name"}))
            raise err(f"{kind}: unknown option {extra[0]!r} (allowed: {allowed})")
        site = _Site(file, stack, tree, line, str(node.get("name") or ""), err)
        return self._builders[kind](node, site)

    # -- node kinds (one builder each, as BehaviorTree.CPP's factory registers them) ------------------
    @functools.cached_property
    def _builders(self) -> dict[str, Callable[[dict, _Site], py_trees.behaviour.Behaviour]]:
        return {
            "sequence": self._composite,
            "selector": self._composite,
            "parallel": self._composite,
            "retry": self._retry,
            "safe_pose": self._safe_pose,
            "timeout": self._timeout,
            "inverter": self._inverter,
            "include": self._include,
            "condition": self._condition,
            "clarify": self._clarify,
            "for_each": self._for_each,
            "skill": lambda node, site: self._skill(node, site.file, site.line, site.tree),
        }

    def _children(self, node: Any, site: _Site) -> py_trees.behaviour.Behaviour:
        return self._node(node, site.file, site.stack, site.tree)

    def _composite(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        kind = next(k for k in ("sequence", "selector", "parallel") if k in node)
        kids = node[kind]
        if not isinstance(kids, list) or not kids:
            raise site.err(f"{kind} needs a non-empty list of children")
        children = [self._children(k, site) for k in kids]
        name = site.name or kind
        if kind == "sequence":
            return py_trees.composites.Sequence(name=name, memory=True, children=children)
        if kind == "selector":
            return py_trees.composites.Selector(name=name, memory=True, children=children)
        policy = node.get("policy", "all")
        if policy not in ("all", "one"):
            raise site.err(f"parallel policy must be all or one, got {policy!r}")
        pol = (
            py_trees.common.ParallelPolicy.SuccessOnOne()
            if policy == "one"
            else py_trees.common.ParallelPolicy.SuccessOnAll()
        )
        return py_trees.composites.Parallel(name=name, policy=pol, children=children)

    def _retry(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        child = self._children(node["retry"], site)
        attempts = node.get("attempts", 3)
        if isinstance(attempts, bool) or not isinstance(attempts, int) or not 1 <= attempts <= MAX_ATTEMPTS:
            raise site.err(f"retry attempts must be an integer from 1 to {MAX_ATTEMPTS}, got {attempts!r}")
        before = self._flag(node, "safe_pose_before_retry", True, site.err)
        if not self.options.retry:
            return child
        safe = (lambda: self._safe_leaf(site.tree)) if before and self.options.safe_pose else None
        n = self.options.attempts_override or attempts
        r = retried(site.name or f"retry x{n}", child, n, safe)
        site.tree.retries.append(r)
        return r

    def _safe_pose(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        child = self._children(node["safe_pose"], site)
        flags = {
            k: self._flag(node, k, d, site.err) for k, d in (("before", True), ("after", False), ("on_failure", False))
        }
        if not self.options.safe_pose:
            return child
        return around_safe_pose(site.name or f"{child.name} via the safe pose", child,
                                lambda: self._safe_leaf(site.tree), **flags)  # fmt: skip

    def _timeout(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        child = self._children(node["timeout"], site)
        seconds = node.get("seconds", 60)
        ok = isinstance(seconds, int | float) and not isinstance(seconds, bool)
        if not ok or not math.isfinite(seconds) or not 0 < seconds <= MAX_TIMEOUT_S:
            raise site.err(f"timeout seconds must be a number in (0, {MAX_TIMEOUT_S:g}], got {seconds!r}")
        return py_trees.decorators.Timeout(name=site.name or "timeout", child=child, duration=float(seconds))

    def _inverter(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        return py_trees.decorators.Inverter(name=site.name or "inverter", child=self._children(node["inverter"], site))

    def _include(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        sub = self.resolve(str(node["include"]), relative_to=site.file)
        try:
            data = self.read(sub, site.stack)
        except _TreeTooLarge:
            raise
        except TreeError as exc:
            raise site.err(f"include {node['include']!r}: {exc.reason}") from None
        return self._node(data["root"], sub, (*site.stack, sub), site.tree)

    def _condition(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        cond, slot = node["condition"], node.get("slot")
        if slot is not None:
            self._check_slot(slot, None, site.file, site.line, site.tree)
        if cond == "holding":
            key = slot_key(str(slot), self.namespace) if slot else None
            return Holding(site.name or f"holding {slot or 'anything'}?", self.executor, key)
        if cond == "slot_set":
            if slot is None:
                raise site.err("condition slot_set needs `slot`")
            return SlotSet(site.name or f"{slot} set?", slot_key(str(slot), self.namespace))
        raise site.err(f"unknown condition {cond!r} (holding, slot_set)")

    def _clarify(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        mq = node.get("max_questions", 2)
        if isinstance(mq, bool) or not isinstance(mq, int) or not 0 <= mq <= 10:
            raise site.err(f"clarify max_questions must be an integer from 0 to 10, got {mq!r}")
        return ClarificationLeaf(site.name or "clarify", self.clarifier, self.board, mq)

    def _for_each(self, node: dict, site: _Site) -> py_trees.behaviour.Behaviour:
        items, as_slot = node["for_each"], node.get("as")
        if SLOT_TYPES.get(str(items).removeprefix("task.")) != "list":
            raise site.err(f"for_each needs a list slot, got {items!r}")
        if as_slot is None:
            raise site.err("for_each needs `as: task.<slot>`")
        if "do" not in node:
            raise site.err("for_each needs `do: NODE`")
        self._check_slot(as_slot, None, site.file, site.line, site.tree)
        site.tree.slots.add(str(items).removeprefix("task."))
        child = self._children(node["do"], site)
        return py_trees.decorators.ForEach(
            name=site.name or f"for each {items}",
            child=child,
            source_key=slot_key(str(items), self.namespace),
            target_key=slot_key(str(as_slot), self.namespace),
        )

    @staticmethod
    def _flag(node: dict, key: str, default: bool, err: Any) -> bool:
        value = node.get(key, default)
        if not isinstance(value, bool):
            raise err(f"{key} must be true or false, got {value!r}")
        return value

    def _skill(self, node: dict, file: Path, line: int | None, tree: LoadedTree) -> SkillCall:
        name = node["skill"]
        m = self.registry.get(name) if isinstance(name, str) else None
        if m is None:
            raise TreeError(str(file), line, f"unknown skill {name!r} (known: {', '.join(sorted(self.registry))})")
        args = node.get("args") or {}
        if not isinstance(args, dict):
            raise TreeError(str(file), line, f"skill {name}: args must be a mapping, got {args!r}")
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
                if set(value) - {"slot", _LINE}:
                    raise TreeError(str(file), line, f"skill {name}: {key}: a slot binding is {{slot: task.<name>}}")
                self._check_slot(value["slot"], p.type, file, line, tree)
                slots[key] = value["slot"]
            else:
                literals[key] = value
        for key, p in m.parameters.items():
            if p.required and key not in literals and key not in slots:
                raise TreeError(str(file), line, f"skill {name} needs {key!r}: bind it to a slot or give a literal")
        if literals:
            try:
                self.validator.check_fields(name, literals)
            except FailureError as exc:
                raise TreeError(str(file), line, f"skill {name}: {exc.failure.message}") from None
        leaf = skill_class(m)(str(node.get("name") or name), self.executor, literals, slots, self.namespace)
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
        leaf = skill_class(self.registry[SAFE_POSE])(SAFE_POSE, self.executor, {}, {}, self.namespace)
        tree.leaves.append(leaf)
        return leaf
