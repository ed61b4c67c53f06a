"""Shared fixtures: the robot model, scene loading and a planner."""

from __future__ import annotations

import os
from pathlib import Path

# Offscreen rendering (perception, video) needs the GL backend chosen before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

import pytest

from bt_pour.planner import MotionPlanner
from bt_pour.robot.model import default_robot
from bt_pour.scene.planning_scene import PlanningScene

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
TEST_SCENES = ROOT / "tests" / "scenes"


@pytest.fixture(scope="session")
def robot():
    return default_robot()


@pytest.fixture(scope="session")
def planner(robot):
    return MotionPlanner(robot)


def load(name: str) -> PlanningScene:
    """A shipped scene, or one of the test scenes."""
    path = SCENES / f"{name}.yaml"
    if not path.exists():
        path = TEST_SCENES / f"{name}.yaml"
    return PlanningScene.load(path)


def run_cli(*args: str, env: dict | None = None, timeout: float = 300):
    """Run `bt-pour ARGS` as a user would (new process, repo root, no stdin)."""
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "bt_pour.cli.main", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=timeout,
        stdin=subprocess.DEVNULL,
        env=env,
    )
