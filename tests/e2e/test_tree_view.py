"""The running behaviour tree, live in the browser beside the meshcat scene and in the run report (issue 27.12)."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from bt_pour.engine import Engine
from bt_pour.run_mode import TreeMode
from tests.helpers import CHROMIUM_FLAGS, colour_counts, screenshot


def _dom(url: str, tmp_path) -> str:
    """The page's DOM after its scripts ran, from headless Chromium."""
    chromium = shutil.which("chromium")
    if not chromium:
        pytest.skip("Debian's chromium is not installed (scripts/setup.sh --test installs it with apt when it can)")
    r = subprocess.run(
        [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={tmp_path / 'dom-profile'}", "--virtual-time-budget=2000",
         "--dump-dom", url],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout


@pytest.fixture(scope="module")
def failed_run():
    """A T1 run whose pour fails (an injected fault, no retry), with every tree snapshot it sent."""
    snaps: list[dict] = []
    with Engine("t1", audit_log=False, faults={"pour": 1}) as engine:
        engine.subscribe(lambda ev: snaps.append(ev.data) if ev.kind == "tree" else None)
        result = engine.run(engine.task("cup_A", "cup_B"), TreeMode(retry=False))
        yield engine, result, snaps


def test_the_run_sends_the_whole_tree_whenever_a_status_changes(failed_run):
    _, result, snaps = failed_run
    assert not result.ok and len(snaps) >= 4
    running = [n for s in snaps for n in s["nodes"] if n["status"] == "RUNNING" and n["kind"] == "skill"]
    assert {n["name"] for n in running} >= {"pick", "move_to_pour"}  # leaves seen while they run
    last = snaps[-1]
    assert last["status"] == "FAILURE" and last["failing_leaf"] == "pour"
    assert last["blackboard"]["task.source"] == "cup_A" and last["blackboard"]["task.target"] == "cup_B"
    assert last["last_failure"]["code"] == "PlanningFailed"
    pour = next(n for n in last["nodes"] if n["name"] == "pour")
    assert pour["args"] == {"target": "cup_B"} and pour["status"] == "FAILURE"


@pytest.mark.slow
def test_the_live_page_shows_the_tree_beside_the_scene_and_follows_the_run(failed_run, tmp_path):
    from bt_pour.viz.viewer import SceneViewer

    engine, _, snaps = failed_run
    viewer = SceneViewer(engine.runtime.robot, engine.scene.copy())
    try:
        middle = next(s for s in snaps if any(n["name"] == "move_to_pour" and n["status"] == "RUNNING"
                                              for n in s["nodes"]))  # fmt: skip
        viewer.show_tree(middle)
        dom = _dom(viewer.tree_url, tmp_path)
        assert '<iframe id="scene" src="/static/"' in dom  # the meshcat scene beside the tree
        assert "tree pour: running" in dom and "<b>move_to_pour</b>" in dom
        assert "last failure" not in dom
        viewer.show_tree(snaps[-1])  # the page follows: the next poll shows the failed end
        dom = _dom(viewer.tree_url, tmp_path)
        assert "tree pour: failed" in dom and 'class="failure failing"' in dom
        assert "last failure: pour PlanningFailed" in dom and "task.source" in dom
        png = tmp_path / "live.png"
        for _attempt in range(3):  # the scene's websocket messages can come after the first screenshot
            screenshot(viewer.tree_url, png, tmp_path)
            left = colour_counts(png)
            if left["robot orange"] > 300:
                break
        assert left["robot orange"] > 300, left  # the robot is drawn in the scene pane
        import numpy as np
        from PIL import Image

        panel = np.asarray(Image.open(png).convert("RGB")).astype(int)[:, 640:]
        reds = int(((panel[..., 0] > 190) & (panel[..., 1] < 80) & (panel[..., 2] < 80)).sum())
        assert reds > 50  # the failing leaf's red mark, in the panel on the right
    finally:
        viewer.close()


def test_viz_html_alone_starts_no_server(tmp_path, monkeypatch):
    from bt_pour.viz import viewer as viewer_module
    from tests.helpers import run_inproc

    def no_server(*a, **k):
        raise AssertionError("--viz-html started a live server")

    monkeypatch.setattr(viewer_module, "LoopbackServer", no_server)
    out = tmp_path / "p.html"
    r = run_inproc("plan", "--scene", "t1", "--source", "cup_A", "--target", "cup_B", "--viz-html", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    assert out.stat().st_size > 100_000 and "http://127.0.0.1" not in r.stderr
