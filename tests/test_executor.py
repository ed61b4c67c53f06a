"""The in-process executor: a stop that lands as a leaf's call starts cancels that call."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from bt_pour.backends.kinematic import KinematicBackend
from bt_pour.bt.blackboard import TaskBlackboard, TaskState
from bt_pour.bt.executor import InProcessExecutor
from bt_pour.bt.loader import TreeLoader
from bt_pour.protocol.runtime import ToolRuntime
from tests.conftest import ROOT, load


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
        assert result is not None and not result["ok"] and not result.get("executed")
        assert result["failure"]["code"] == "Cancelled"
        assert rt.scene.held is None
