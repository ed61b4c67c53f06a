"""The FSM task engine: YAML machines validated like trees, fixed-rule bindings, no retry, no resolver."""

from __future__ import annotations

import json

import pytest

from bt_pour.bt.loader import TreeError
from bt_pour.engine import Engine
from bt_pour.failures import Failure, FailureCode
from bt_pour.fsm.machine import FsmRun, bind_references, load_machine
from bt_pour.protocol.audit import read_log
from bt_pour.protocol.manifest import load_manifests
from bt_pour.protocol.results import ToolResult
from bt_pour.run_mode import FsmMode
from tests.helpers import ROOT, SCENES, cli, load

REGISTRY = load_manifests()


def test_every_shipped_machine_validates():
    for p in sorted((ROOT / "trees" / "fsm").glob("*.yaml")):
        spec = load_machine(p, REGISTRY)
        assert spec.initial in spec.states and spec.bind


@pytest.mark.parametrize(
    ("text", "line", "reason"),
    [
        ("states:\n  a: {skill: throw, next: done}\n", 2, "unknown skill 'throw'"),
        ("states:\n  a: {skill: pick, args: {object: $cup}, next: done}\n", 2, "unbound reference '$cup'"),
        (
            "bind: {t: cup_B}\nstates:\n  a: {skill: pour, args: {target: $t, tilt_deg: 400}, next: done}\n",
            3,
            "at most 135",
        ),  # fmt: skip
        ("states:\n  a: {skill: go_to_safe_pose, next: b}\n", 2, "'b' is not a state"),
        ("states:\n  a: {skill: go_to_safe_pose, next: done, retries: 3}\n", 2, "unknown option 'retries'"),
        ("bind: {s: {colour: red}}\nstates:\n  a: {skill: go_to_safe_pose, next: done}\n", 1, "unknown filter"),
        (
            "states:\n  a: {skill: go_to_safe_pose, next: done}\n  b: {skill: go_to_safe_pose, next: done}\n",
            3,
            "unreachable",
        ),  # fmt: skip
    ],
)
def test_malformed_machines_fail_with_file_line_and_reason(tmp_path, text, line, reason):
    f = tmp_path / "bad.yaml"
    f.write_text("name: x\n" + text)
    with pytest.raises(TreeError) as err:
        load_machine(f, REGISTRY)
    assert any(e.line == line + 1 and reason in e.reason for e in err.value.errors), str(err.value)


def test_references_are_bound_by_fixed_rules_not_by_language():
    spec = load_machine(ROOT / "trees" / "fsm" / "t2.yaml", REGISTRY)
    assert bind_references(spec, load("t2")) == {"first": "cup_A", "second": "cup_C", "third": "cup_D",
                                                 "target": "bowl_T"}  # fmt: skip
    two = bind_references(spec, load("t2"), {"first": "milk", "second": "water", "third": None})
    assert two == {"first": "cup_D", "second": "cup_A", "third": None, "target": "bowl_T"}  # unset: finds nothing
    t3 = load_machine(ROOT / "trees" / "fsm" / "t3.yaml", REGISTRY)
    assert bind_references(t3, load("t3"))["source"] == "cup_beans"  # the file's default parameter
    assert bind_references(t3, load("t3"), {"material": "eggs"})["source"] == "mug_eggs"
    missing = bind_references(t3, load("t3"), {"material": "lemonade"})
    assert isinstance(missing, Failure) and missing.code == "UnknownObject" and "source" in (missing.stage or "")


def test_the_machine_state_is_kept_by_the_fsm_library():
    class Recorder:
        calls: list = []

        def call(self, name, args):
            failure = Failure(code=FailureCode.PlanningFailed, message="no plan") if name == "pour" else None
            self.calls.append((name, args, ToolResult(name, failure)))
            return self.calls[-1][2]

    spec = load_machine(ROOT / "trees" / "fsm" / "t1.yaml", REGISTRY)
    run = FsmRun(spec, Recorder(), {"source": "cup_A", "target": "cup_B"})
    assert run.state == "pick" and run.machine.get_triggers("pick") == ["succeed", "fail"]
    out = run.run()
    assert not out.ok and out.final_state == "failed" and out.path == ["pick", "move", "pour", "failed"]
    assert out.failure.fsm_state == "pour"


def test_a_transient_fault_is_not_retried_by_the_fsm(tmp_path):
    e = Engine(SCENES / "t1.yaml", audit_log=tmp_path / "a.jsonl", faults={"move_to_pour": 1})
    res = e.run("pour the water into the cup on the right", FsmMode())
    assert not res.ok and res.failure.code == "PlanningFailed" and res.retries_used == 0
    assert [c["tool"] for c in res.tool_calls] == ["pick", "move_to_pour"]
    doc = res.as_dict()["failure"]  # where in the machine it failed, written beside the call's own failure
    assert (doc["skill"], doc["fsm_state"], doc["code"]) == ("move_to_pour", "move", "PlanningFailed")
    assert not [r for r in read_log(tmp_path / "a.jsonl") if r.get("type") == "resolver"]  # the resolver never ran


def test_cli_engine_fsm(capsys, tmp_path):
    code, out, _ = cli(capsys, "run", "--engine", "fsm", "--scene", "t3", "--fsm-param", "material=eggs", "--json",
                       "--audit-log", str(tmp_path / "a.jsonl"))  # fmt: skip
    doc = json.loads(out)
    assert code == 0 and doc["ok"] and doc["tool_calls"][0]["arguments"] == {"object": "mug_eggs"}
    assert "source=mug_eggs" in doc["labels"]["bindings"]


def test_an_optional_reference_skips_its_whole_block():
    """The T2 machine with two cups: the third block (pick, move, pour, place) is passed over as one, so no
    move_to_pour runs with an empty hand (it did: `optional` skipped only pick_3, and move_3 failed)."""

    class Recorder:
        def __init__(self):
            self.calls = []

        def call(self, name, args):
            self.calls.append((name, args, ToolResult(name, data={})))
            return self.calls[-1][2]

    spec = load_machine(ROOT / "trees" / "fsm" / "t2.yaml", REGISTRY)
    rec = Recorder()
    out = FsmRun(spec, rec, {"first": "cup_D", "second": "cup_A", "third": None, "target": "bowl_T"}).run()
    assert out.ok and out.final_state == "done" and out.path[-2:] == ["pick_3", "done"]
    assert [n for n, _, _ in rec.calls] == ["pick", "move_to_pour", "pour", "place"] * 2
    assert [a["object"] for n, a, _ in rec.calls if n == "pick"] == ["cup_D", "cup_A"]  # the given order


def test_an_optional_reference_without_skip_to_is_refused(tmp_path):
    f = tmp_path / "m.yaml"
    f.write_text(
        "name: m\nbind: {s: {object_class: cup, optional: true}}\n"
        "states:\n  a: {skill: pick, args: {object: $s}, next: done}\n"
    )
    with pytest.raises(TreeError) as err:
        load_machine(f, REGISTRY)
    assert "skip_to" in str(err.value)


def test_the_pour_follows_the_machines_material_table():
    """A careful engineer's script pours beans at the granular row (130 deg, 2.5 s), water at the liquid row:
    the scripted T3 machine poured everything at 100 deg / 2 s, which cannot empty a cup of beans."""

    class Recorder:
        def __init__(self):
            self.calls = []

        def call(self, name, args):
            self.calls.append((name, args, ToolResult(name, data={})))
            return self.calls[-1][2]

    spec = load_machine(ROOT / "trees" / "fsm" / "t3.yaml", REGISTRY)
    scene = load("t3")
    for material, row in (("coffee_beans", (130, 2.5)), ("water", (100, 1.5)), ("eggs", (120, 2))):
        rec = Recorder()
        FsmRun(spec, rec, bind_references(spec, scene, {"material": material}), scene).run()
        pour = next(a for n, a, _ in rec.calls if n == "pour")
        assert (pour["tilt_deg"], pour["duration_s"]) == row, material


def test_the_machines_table_is_the_pour_skills_documented_class_values():
    """The engineer's table was taken from the skill's class values; if the planner's profiles change, the table is
    re-authored on purpose (this test says so), never left to drift."""
    import math

    import yaml

    from bt_pour.motion.pour_profiles import PROFILES

    table = yaml.safe_load((ROOT / "trees" / "fsm" / "tables" / "pour.yaml").read_text())
    for kind, row in table.items():
        assert math.isclose(row["tilt_deg"], math.degrees(PROFILES[kind].max_tilt)), kind
        assert math.isclose(row["duration_s"], PROFILES[kind].hold_s), kind
