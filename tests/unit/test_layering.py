"""Data flows one way: a layer imports only the layers before it."""

from __future__ import annotations

import ast

from tests.helpers import ROOT

ORDER = [
    "resources",
    "yamlfile",
    "outputs",
    "failures",
    "cancel",
    "robot",
    "materials",  # contents and vessels for everyone (kinds, spill and tilt bounds) and the robot's catalogue
    "scene",
    "motion",
    "verify",
    "planner",
    "backends",
    "perception",  # renders through backends.mujoco's world; the runtime (protocol) consumes its scenes
    "protocol",
    "bt",
    "fsm",
    "semantic",
    "run_mode",  # which engine runs a task, with its options (Engine.run's one mode argument)
    "engine",
    "sensing",  # the camera on its own (perceive, calibrate), wired as the engine wires a run
    "viz",
    "eval",
    "cli",
]
PKG = ROOT / "bt_pour"


def _layer(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "bt_pour" or len(parts) < 2:
        return None
    return parts[1] if parts[1] in ORDER else None  # bt_pour/planner.py is the layer "planner"


def _imports(path) -> list[str]:
    """Every module a file imports, at any depth (a function's lazy imports count)."""
    names: list[str] = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.append(node.module)
        elif isinstance(node, ast.Import):
            names.extend(a.name for a in node.names)
    return names


def test_no_module_imports_a_later_layer():
    bad = []
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(PKG.parent).with_suffix("")
        own = _layer(".".join(rel.parts))
        if own is None:
            continue
        for name in _imports(path):
            dep = _layer(name)
            if dep is not None and ORDER.index(dep) > ORDER.index(own):
                bad.append(f"{rel} imports {name}")
    assert not bad, bad


FRONTS = {"serve": {"protocol"}, "audit": {"protocol"}}  # the commands that front a package, and which


def test_the_cli_parses_and_prints_the_engine_wires():
    """A CLI command reaches protocol, verify and perception only through the Engine (or `bt_pour.sensing`);
    only `serve` and `audit` front the protocol package itself."""
    bad = []
    for path in sorted((PKG / "cli").glob("*.py")):
        allowed = FRONTS.get(path.stem, set())
        for name in _imports(path):
            layer = _layer(name)
            if layer in {"protocol", "verify", "perception"} and layer not in allowed:
                bad.append(f"cli/{path.name} imports {name}")
    assert not bad, bad


PLANNERS_POUR = {"bt_pour.motion.pour", "bt_pour.motion.flow", "bt_pour.motion.pour_profiles"}


def _imported_modules(path) -> set[str]:
    """Modules a file imports, `from a import b` counted as a.b too (b may be a module)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
    return names


def test_the_judges_take_material_facts_from_the_neutral_module_not_the_planners_pour():
    """The verifier never imports the planner's pour code; in the simulation only the reduced-order material
    does (its outflow relations), and every result it measures says so (the particle model is the independent
    check)."""
    bad = []
    for folder in ("verify", "backends"):
        for path in sorted((PKG / folder).rglob("*.py")):
            used = _imported_modules(path) & PLANNERS_POUR
            rel = path.relative_to(PKG).as_posix()
            if used and not (rel == "backends/mujoco/materials.py" and used == {"bt_pour.motion.flow"}):
                bad.append(f"{rel} imports {sorted(used)}")
    assert not bad, bad
    text = (PKG / "backends" / "mujoco" / "materials.py").read_text()
    assert "the particle model (--material-model particles) is the independent" in text
