"""Shared fixtures: the robot model, scene loading and a planner."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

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


def runtime(scene: str = "t1", **kw: Any) -> Any:
    """A ToolRuntime over a shipped or test scene on the kinematic backend."""
    from bt_pour.backends.kinematic import KinematicBackend
    from bt_pour.protocol.runtime import ToolRuntime

    return ToolRuntime(load(scene), KinematicBackend(), **kw)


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


def cli(capsys, *args: str) -> tuple[int, str, str]:
    """Run `bt-pour ARGS` in this process (main(argv)); exit code, stdout, stderr."""
    import os

    from bt_pour.cli.main import main

    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        capsys.readouterr()
        code = main(list(args))
    finally:
        os.chdir(cwd)
    out, err = capsys.readouterr()
    return code, out, err


def run_inproc(*args: str, env: dict | None = None, timeout: float | None = None):
    """`bt-pour ARGS` in this process (main(argv)), with run_cli's result shape: returncode, stdout, stderr."""
    import contextlib
    import io
    import os
    import subprocess

    from bt_pour.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    saved_env, cwd = dict(os.environ), os.getcwd()
    if env is not None:
        os.environ.clear()
        os.environ.update(env)
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(list(args))
    finally:
        os.chdir(cwd)
        os.environ.clear()
        os.environ.update(saved_env)
    return subprocess.CompletedProcess(list(args), code, out.getvalue(), err.getvalue())


def canonical_steps(scene: PlanningScene, sources: list[str], target: str, pour: bool = True) -> list:
    """The canonical task's (template, arguments) steps for a scene, read off its tree (no safe-pose moves)."""
    from bt_pour.engine import Engine

    e = Engine(scene.copy(), audit_log=False, feasibility_check=False)
    return e.template_steps(e.task(sources, target, pour), safe_pose=False)
