"""A stop reaches every call that has arrived, even one whose worker has not begun."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from bt_pour.backends.kinematic import KinematicBackend
from bt_pour.bt.blackboard import TaskBlackboard, TaskState
from bt_pour.bt.executor import InProcessExecutor
from bt_pour.bt.loader import TreeLoader
from bt_pour.cancel import CancelToken
from bt_pour.failures import FailureCode
from bt_pour.protocol.runtime import ToolRuntime
from tests.helpers import ROOT, load


def test_a_stop_right_after_the_first_tick_moves_nothing():
    for _ in range(5):
        rt = ToolRuntime(load("t1"), KinematicBackend(speed=4.0))
        ex = InProcessExecutor(rt)
        board = TaskBlackboard(ex.known_ids)
        board.write_state(TaskState(source="cup_A", target="cup_B", pour=False))
        loaded = TreeLoader(rt.registry, ex, board=board).load(ROOT / "trees" / "pick_place.yaml")
        py_trees.trees.BehaviourTree(loaded.root).tick()  # the first leaf's call is starting on its worker
        loaded.root.stop(Status.INVALID)
        result = loaded.leaves[0].result
        assert result is not None and not result.ok and (result.execution is None or not result.execution.executed)
        assert result.failure is not None and result.failure.code == FailureCode.Cancelled
        assert rt.scene.held is None


def test_the_runtime_cancels_a_call_received_before_a_stop_and_not_one_after():
    rt = ToolRuntime(load("t1"), KinematicBackend(speed=4.0))
    early, late = CancelToken(), CancelToken()
    with rt.receiving(early):  # arrived; its worker has not called the runtime yet
        assert rt.call("stop", {})["ok"]
    assert early.cancelled
    with rt.receiving(late):
        pass
    rt.call("stop", {})
    assert not late.cancelled  # a call that ended before the stop is not touched
    res = rt.call("pick", {"object": "cup_A"}, cancel=early)  # the early call's worker starts after the stop
    assert not res["ok"] and res["failure"]["code"] == "Cancelled" and rt.scene.held is None
