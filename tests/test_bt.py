"""The behaviour-tree engine: YAML trees, typed blackboard, non-blocking leaves, retry, safe pose, runs."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import py_trees
import pytest
from py_trees.common import Status

from bt_pour.backends.kinematic import KinematicBackend
from bt_pour.bt.blackboard import TaskBlackboard, TaskState
from bt_pour.bt.executor import InProcessExecutor
from bt_pour.bt.loader import BuildOptions, TreeError, TreeLoader
from bt_pour.bt.runner import run_tree
from bt_pour.failures import FailureError
from bt_pour.motion.context import FaultInjector
from bt_pour.protocol.runtime import ToolRuntime
from tests.conftest import ROOT, load, run_cli

TASKS = {
    "t1": ("pour.yaml", TaskState(source="cup_A", target="cup_B")),
    "t2": ("multi_pour.yaml", TaskState(source="cup_A", sources=["cup_A", "cup_C", "cup_D"], target="bowl_T")),
    "t3": ("pour.yaml", TaskState(source="cup_beans", target="bowl_big")),
    "t4": ("pour.yaml", TaskState(source="cup_A", target="cup_B")),
    "fruit": ("pick_place.yaml", TaskState(source="apple", target="bowl", pour=False)),
}


def engine(
    scene: str,
    tree: str,
    task: TaskState,
    seed: int = 0,
    options: BuildOptions | None = None,
    faults: FaultInjector | None = None,
    backend: KinematicBackend | None = None,
):
    rt = ToolRuntime(load(scene), backend or KinematicBackend(), seed=seed, faults=faults)
    ex = InProcessExecutor(rt)
    board = TaskBlackboard(ex.known_ids)
    board.clear()
    board.write_state(task)
    loaded = TreeLoader(rt.registry, ex, options).load(ROOT / "trees" / tree)
    return rt, ex, loaded


@pytest.mark.parametrize("name", list(TASKS))
def test_canonical_trees_succeed_for_ten_seeds(name):
    tree, task = TASKS[name]
    for seed in range(10):
        rt, ex, loaded = engine(name, tree, task, seed=seed * 7)
        summary = run_tree(loaded, ex)
        assert summary.ok, (seed, summary.failure)
        assert rt.scene.held is None
    if name == "t2":
        assert [c[0] for c in ex.calls].count("pour") == 3
        assert rt.scene.get("bowl_T").spec.fill > 0


def test_fruit_runs_with_only_its_tree_and_manifests():
    rt, ex, loaded = engine("fruit", "pick_place.yaml", TASKS["fruit"][1])
    assert run_tree(loaded, ex).ok
    assert rt.scene.get("apple").inside == "bowl"
    assert {c[0] for c in ex.calls} == {"pick", "place", "go_to_safe_pose"}


def test_a_transient_fault_is_recovered_by_retry_at_the_failed_step():
    rt, ex, loaded = engine("t1", "pour.yaml", TASKS["t1"][1], faults=FaultInjector({"move_to_pour": 1}))
    summary = run_tree(loaded, ex)
    assert summary.ok and summary.retries_used == 1
    tools = [c[0] for c in ex.calls]
    # Resumed at move_to_pour: pick ran once; the arm went through the safe pose before the retry.
    assert tools.count("pick") == 1 and tools.count("move_to_pour") == 2
    i = tools.index("move_to_pour")
    assert tools[i + 1] == "go_to_safe_pose"


def test_the_same_fault_is_fatal_without_retry():
    rt, ex, loaded = engine(
        "t1", "pour.yaml", TASKS["t1"][1], options=BuildOptions(retry=False), faults=FaultInjector({"move_to_pour": 1})
    )
    summary = run_tree(loaded, ex)
    assert not summary.ok
    assert summary.failure["code"] == "PlanningFailed" and "move_to_pour" in summary.failure["stage"]
    assert [c[0] for c in ex.calls].count("move_to_pour") == 1


def test_non_transient_failures_are_not_retried(tmp_path):
    tree = tmp_path / "bad_target.yaml"
    tree.write_text("name: x\nroot:\n  retry: {skill: pick, args: {object: ghost}}\n  attempts: 5\n")
    rt = ToolRuntime(load("t1"), KinematicBackend())
    ex = InProcessExecutor(rt)
    loaded = TreeLoader(rt.registry, ex).load(tree)
    summary = run_tree(loaded, ex)
    assert not summary.ok and summary.failure["code"] == "UnknownObject"
    assert len(ex.calls) == 1 and summary.retries_used == 0


def test_no_safe_pose_skips_the_safe_pose_moves():
    rt, ex, loaded = engine("t1", "pour.yaml", TASKS["t1"][1], options=BuildOptions(safe_pose=False))
    assert run_tree(loaded, ex).ok
    assert "go_to_safe_pose" not in [c[0] for c in ex.calls]


def test_a_tick_never_blocks_while_a_skill_runs():
    rt, ex, loaded = engine(
        "t1",
        "pick_place.yaml",
        TaskState(source="cup_A", target="cup_B", pour=False),
        backend=KinematicBackend(speed=4.0),
    )
    bt = py_trees.trees.BehaviourTree(loaded.root)
    bt.tick()
    leaf = loaded.leaves[0]
    assert leaf.status == Status.RUNNING and loaded.root.status == Status.RUNNING
    loaded.root.stop(Status.INVALID)  # preempting stops the arm


@pytest.mark.parametrize("scene", ["t1", "t2", "t3", "t4", "fruit", "default"])
def test_the_scripted_baseline_runs_on_every_scene(scene):
    rt = ToolRuntime(load(scene), KinematicBackend())
    ex = InProcessExecutor(rt)
    TaskBlackboard.clear()
    loaded = TreeLoader(rt.registry, ex).load(ROOT / "trees" / "baselines" / f"{scene}.yaml")
    assert not loaded.slots and not loaded.retries
    assert run_tree(loaded, ex).ok


def test_typed_blackboard_rejects_bad_writes_and_changes_nothing():
    board = TaskBlackboard(lambda: {"cup_A", "cup_B"})
    board.clear()
    board.write("task.target", "cup_B")
    with pytest.raises(FailureError) as err:
        board.write("task.target", "cup_Z")
    assert err.value.failure.code.value == "UnknownObject"
    with pytest.raises(FailureError) as err:
        board.write("task.tilt_deg", 500.0)
    assert err.value.failure.code.value == "SchemaInvalid"
    with pytest.raises(FailureError):
        board.write("task.pour", "maybe")
    with pytest.raises(FailureError):
        board.write("task.joint2", 1.0)
    assert board.read().target == "cup_B" and board.read().tilt_deg is None


@pytest.mark.parametrize(
    ("text", "line", "reason"),
    [
        ("name: x\nroot:\n  sequence:\n    - {skill: throw, args: {}}\n", 4, "unknown skill 'throw'"),
        ("name: x\nroot:\n  skill: pick\n  args: {object: {slot: task.cup}}\n", 3, "unbound slot 'task.cup'"),
        ("name: x\nroot:\n  skill: pick\n  args: {object: {slot: task.tilt_deg}}\n", 3, "holds a number"),
        (
            "name: x\nroot:\n  sequence:\n    - {skill: pour, args: {target: cup_B, tilt_deg: 400}}\n",
            4,
            "tilt_deg = 400 deg must be at most 135",
        ),
        ("name: x\nroot:\n  skill: pick\n  args: {}\n", 3, "needs 'object'"),
        ("name: x\nroot:\n  skill: pick\n  args: {object: cup_A, joint: 2}\n", 3, "no parameter 'joint'"),
        ("name: x\nroot:\n  dance: []\n", 3, "unknown node kind 'dance'"),
    ],
)
def test_malformed_trees_fail_with_file_line_and_reason(tmp_path, text, line, reason):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(TreeError) as err:
        TreeLoader(ToolRuntime(load("t1")).registry).load(f)
    assert err.value.file == str(f.resolve())
    assert err.value.line == line
    assert reason in err.value.reason


def test_include_cycles_are_reported(tmp_path):
    (tmp_path / "a.yaml").write_text(f"name: a\nroot:\n  include: {tmp_path / 'b.yaml'}\n")
    (tmp_path / "b.yaml").write_text(f"name: b\nroot:\n  include: {tmp_path / 'a.yaml'}\n")
    with pytest.raises(TreeError, match="include cycle"):
        TreeLoader(ToolRuntime(load("t1")).registry).load(tmp_path / "a.yaml")


def _cli(*args: str) -> subprocess.CompletedProcess:
    return run_cli(*args)


def test_cli_run_json_summary(tmp_path: Path):
    r = _cli(
        "run",
        "--scene",
        "scenes/t1.yaml",
        "--source",
        "cup_A",
        "--target",
        "cup_B",
        "--json",
        "--audit-log",
        str(tmp_path / "a.jsonl"),
        "--inject-fault",
        "move_to_pour=1",
    )
    assert r.returncode == 0, r.stdout + r.stderr
    doc = json.loads(r.stdout)
    assert doc["ok"] and doc["retries_used"] == 1 and doc["audit_log"].endswith("a.jsonl")
    assert [c["tool"] for c in doc["tool_calls"]][:2] == ["pick", "go_to_safe_pose"]
    r = _cli(
        "run",
        "--scene",
        "scenes/t1.yaml",
        "--source",
        "cup_A",
        "--target",
        "cup_B",
        "--json",
        "--no-retry",
        "--audit-log",
        str(tmp_path / "b.jsonl"),
        "--inject-fault",
        "move_to_pour=1",
    )
    assert r.returncode == 1 and json.loads(r.stdout)["failure"]["code"] == "PlanningFailed"


def test_cli_trees_validate_and_show():
    r = _cli("trees", "validate", *[str(p) for p in sorted((ROOT / "trees").rglob("*.yaml"))])
    assert r.returncode == 0, r.stdout
    r = _cli("trees", "show", "trees/pour.yaml")
    assert r.returncode == 0 and "move_to_pour" in r.stdout
    r = _cli("trees", "show", "trees/pour.yaml", "--dot")
    assert r.returncode == 0 and "digraph" in r.stdout


@pytest.mark.parametrize("name", list(TASKS))
def test_no_task_graph_mode_runs_on_the_same_scenes(name):
    from bt_pour.semantic.sequencer import LABEL, run_sequence

    _, task = TASKS[name]
    rt = ToolRuntime(load(name), KinematicBackend())
    ex = InProcessExecutor(rt)
    doc = run_sequence(task, ex)
    assert doc["ok"], doc["failure"]
    assert doc["sequencer"] == LABEL and doc["mode"] == "no-task-graph"


def test_no_task_graph_mode_retries_transient_faults_too():
    from bt_pour.semantic.sequencer import run_sequence

    rt = ToolRuntime(load("t1"), KinematicBackend(), faults=FaultInjector({"pour into": 1}))
    doc = run_sequence(TASKS["t1"][1], InProcessExecutor(rt))
    assert doc["ok"] and doc["retries_used"] == 1
    rt = ToolRuntime(load("t1"), KinematicBackend(), faults=FaultInjector({"pour into": 1}))
    doc = run_sequence(TASKS["t1"][1], InProcessExecutor(rt), retry=False)
    assert not doc["ok"] and doc["failure"]["code"] == "PlanningFailed"


def test_leaves_can_call_the_tools_through_mcp(tmp_path):
    r = _cli(
        "run",
        "--scene",
        "scenes/t1.yaml",
        "--source",
        "cup_A",
        "--target",
        "cup_B",
        "--via-mcp",
        "--json",
        "--audit-log",
        str(tmp_path / "a.jsonl"),
    )
    assert r.returncode == 0, r.stdout + r.stderr
    doc = json.loads(r.stdout)
    assert doc["ok"] and doc["via"] == "mcp"
    assert [c["tool"] for c in doc["tool_calls"]] == [
        "pick",
        "go_to_safe_pose",
        "move_to_pour",
        "pour",
        "go_to_safe_pose",
        "place",
    ]
    from bt_pour.protocol.audit import read_log

    assert any(rec["session"].startswith("stdio") for rec in read_log(tmp_path / "a.jsonl"))
