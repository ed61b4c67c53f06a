"""The FSM task engine: YAML machines validated like trees, fixed-rule bindings, no retry, no resolver."""

from __future__ import annotations

import json

import pytest

from bt_pour.bt.loader import TreeError
from bt_pour.engine import Engine
from bt_pour.fsm.machine import FsmRun, bind_references, load_machine
from bt_pour.protocol.audit import read_log
from bt_pour.protocol.manifest import load_manifests
from tests.conftest import ROOT, SCENES, cli, load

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
    assert bind_references(spec, load("t2")) == {"first": "cup_A", "second": "cup_D", "third": "cup_C",
                                                 "target": "bowl_T"}  # fmt: skip
    t3 = load_machine(ROOT / "trees" / "fsm" / "t3.yaml", REGISTRY)
    assert bind_references(t3, load("t3"))["source"] == "cup_beans"  # the file's default parameter
    assert bind_references(t3, load("t3"), {"material": "eggs"})["source"] == "mug_eggs"
    missing = bind_references(t3, load("t3"), {"material": "lemonade"})
    assert missing["failure"]["code"] == "UnknownObject" and "source" in missing["failure"]["stage"]


def test_the_machine_state_is_kept_by_the_fsm_library():
    class Recorder:
        calls: list = []

        def call(self, name, args):
            self.calls.append((name, args, {"ok": name != "pour", "failure": {"code": "PlanningFailed"}}))
            return self.calls[-1][2]

    spec = load_machine(ROOT / "trees" / "fsm" / "t1.yaml", REGISTRY)
    run = FsmRun(spec, Recorder(), {"source": "cup_A", "target": "cup_B"})
    assert run.state == "pick" and run.machine.get_triggers("pick") == ["succeed", "fail"]
    out = run.run()
    assert not out.ok and out.final_state == "failed" and out.path == ["pick", "move", "pour", "failed"]
    assert out.failure["fsm_state"] == "pour"


def test_a_transient_fault_is_not_retried_by_the_fsm(tmp_path):
    e = Engine(SCENES / "t1.yaml", audit_log=tmp_path / "a.jsonl", faults={"move_to_pour": 1})
    res = e.run("pour the water into the cup on the right", mode="fsm")
    assert not res.ok and res.failure["code"] == "PlanningFailed" and res.retries_used == 0
    assert [c["tool"] for c in res.tool_calls] == ["pick", "move_to_pour"]
    assert not [r for r in read_log(tmp_path / "a.jsonl") if r.get("type") == "resolver"]  # the resolver never ran


def test_cli_engine_fsm(capsys, tmp_path):
    code, out, _ = cli(capsys, "run", "--engine", "fsm", "--scene", "t3", "--fsm-param", "material=eggs", "--json",
                       "--audit-log", str(tmp_path / "a.jsonl"))  # fmt: skip
    doc = json.loads(out)
    assert code == 0 and doc["ok"] and doc["tool_calls"][0]["arguments"] == {"object": "mug_eggs"}
    assert "source=mug_eggs" in doc["labels"]["bindings"]
