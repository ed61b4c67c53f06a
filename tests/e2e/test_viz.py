"""The meshcat viewer: loopback-only server, cleanup with its parent, animation and static export."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from bt_pour.robot.spec import SAFE_Q
from tests.helpers import ROOT, canonical_steps, colour_counts, load, run_inproc, screenshot


def _commands(html: str) -> list[dict]:
    """The meshcat commands embedded in a static page (base64 msgpack)."""
    import base64
    import re

    import umsgpack

    out = []
    for b64 in re.findall(r"base64,([A-Za-z0-9+/=]+)", html):
        try:
            out.append(umsgpack.unpackb(base64.b64decode(b64)))
        except Exception:  # noqa: BLE001, S112 - images and other payloads are not commands
            continue
    return [c for c in out if isinstance(c, dict)]


def _listening_addresses(port: int) -> set[str]:
    """Addresses listening on a TCP port, from /proc/net/tcp (hex, little-endian IPv4)."""
    out = set()
    for line in open("/proc/net/tcp").read().splitlines()[1:]:
        fields = line.split()
        addr, p = fields[1].split(":")
        if int(p, 16) == port and fields[3] == "0A":
            out.add(".".join(str(int(addr[i : i + 2], 16)) for i in (6, 4, 2, 0)))
    return out


@pytest.fixture(scope="module")
def viewer_and_plan(planner, robot):
    from bt_pour.viz.viewer import SceneViewer

    scene = load("t1")
    out = planner.plan_sequence(canonical_steps(scene, ["cup_A"], "cup_B"), scene, SAFE_Q)
    assert out.ok
    v = SceneViewer(robot, scene)
    yield v, out
    v.close()


def test_the_server_listens_on_loopback_only(viewer_and_plan):
    v, _ = viewer_and_plan
    port = int(v.url.split(":")[2].split("/")[0])
    assert _listening_addresses(port) == {"127.0.0.1"}
    zmq_port = int(v.server.zmq_url.rsplit(":", 1)[1])
    assert _listening_addresses(zmq_port) == {"127.0.0.1"}


def test_animation_and_static_html(viewer_and_plan, tmp_path):
    v, out = viewer_and_plan
    traj = out.verified.trajectory
    anim = v.animate(traj)
    assert len(anim.clips) > 10  # robot proxies and objects
    html = v.write_static_html(tmp_path / "t1.html").read_text()
    commands = _commands(html)
    paths = {c.get("path", "") for c in commands if c.get("type") == "set_object"}
    assert any(p.endswith("scene/objects/cup_A/body") for p in paths)
    assert any("robot/" in p for p in paths)
    assert any(c.get("type") == "set_animation" for c in commands)
    assert 'src="http' not in html  # self-contained: the viewer's JS is inline


def test_failures_are_drawn(robot, planner):
    from bt_pour.viz.viewer import SceneViewer

    scene = load("far")
    out = planner.plan_sequence(canonical_steps(scene, ["cup_far"], "cup_B"), scene, SAFE_Q)
    v = SceneViewer(robot, scene)
    try:
        v.draw_failure(out.failure, SAFE_Q)
        paths = {c.get("path", "") for c in _commands(v.vis.static_html())}
        assert any("failure/target" in p for p in paths) and any("failure/stage" in p for p in paths)
    finally:
        v.close()


def _is_zombie(pid: int) -> bool:
    """Whether a process has exited and waits to be reaped (state Z in /proc; False where there is no /proc)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] == "Z"
    except OSError:
        return False


def test_the_server_dies_with_its_parent_on_sigterm():
    code = (
        "import sys, time; from bt_pour.robot.model import default_robot; from tests.helpers import load; "
        "from bt_pour.viz.viewer import SceneViewer; v = SceneViewer(default_robot(), load('t1')); "
        "print(v.server.proc.pid, flush=True); time.sleep(60)"
    )
    parent = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    server_pid = int(parent.stdout.readline())
    os.kill(parent.pid, signal.SIGTERM)
    # Bounds that only catch a hang: the child exits in ~2 s even beside four busy processes, but a loaded CI
    # machine once took over 20 s (this is not a speed the test asserts).
    parent.wait(120)
    deadline = time.time() + 60
    while time.time() < deadline:
        try:
            os.kill(server_pid, 0)
        except ProcessLookupError:
            return
        if _is_zombie(server_pid):  # it has exited; only its reaping by whoever adopted it is left
            return
        time.sleep(0.1)
    pytest.fail("the meshcat server outlived its parent")


@pytest.mark.slow
def test_cli_viz_html_for_plan_and_run(tmp_path):
    r = run_inproc(
        "plan",
        "--scene",
        "scenes/t1.yaml",
        "--source",
        "cup_A",
        "--target",
        "cup_B",
        "--viz-html",
        str(tmp_path / "p.html"),
        "--json",
        timeout=300,
    )
    assert r.returncode == 0 and (tmp_path / "p.html").stat().st_size > 100_000
    r = run_inproc(
        "run",
        "pour the water into the cup on the right",
        "--viz-html",
        str(tmp_path / "r.html"),
        "--json",
        "--audit-log",
        str(tmp_path / "a.jsonl"),
        timeout=300,
    )
    assert r.returncode == 0 and (tmp_path / "r.html").stat().st_size > 100_000


@pytest.mark.slow
def test_screenshot_of_the_live_viewer_shows_robot_and_scene(viewer_and_plan, tmp_path):
    v, out = viewer_and_plan
    v.show(out.verified.trajectory.q[0])
    # Chromium's virtual time does not wait for the scene's websocket messages; on a loaded machine the
    # first screenshot can come before the robot's objects arrived, so take up to three.
    for attempt in range(3):
        png = tmp_path / f"viewer{attempt}.png"
        screenshot(v.url, png, tmp_path)
        counts = colour_counts(png)
        if counts["robot orange"] > 300:
            break
    assert counts["robot orange"] > 300 and counts["table brown"] > 3000, counts
    assert counts["distinct colours"] > 100, counts
