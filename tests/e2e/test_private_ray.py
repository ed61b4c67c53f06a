"""`eval --ray`'s local cluster listens only inside a private network namespace; where none can be made, it refuses."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bt_pour.eval import private_ray
from bt_pour.eval.harness import TrialOptions, run_trial
from tests.helpers import ROOT, cli

pytest.importorskip("ray")
pytestmark = pytest.mark.skipif(private_ray.isolation_problem() is not None, reason="no private network namespace")

FAST = TrialOptions(backend="kinematic", perception=None)


def _listening_inodes(net: str) -> set[int]:
    """Socket inodes listening for TCP in the network namespace whose /proc net folder is `net`."""
    found = set()
    for table in ("tcp", "tcp6"):
        for row in Path(net, table).read_text().splitlines()[1:]:
            cols = row.split()
            if cols[3] == "0A":
                found.add(int(cols[9]))
    return found


def _tree(root: int) -> set[int]:
    """`root` and every process descended from it."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            parents[int(entry.name)] = int(stat.rsplit(")", 1)[1].split()[1])
    tree, grew = {root}, True
    while grew:
        more = {pid for pid, ppid in parents.items() if ppid in tree} - tree
        tree |= more
        grew = bool(more)
    return tree


def _socket_inodes(pid: int) -> set[int]:
    """The socket inodes a process holds open."""
    found = set()
    try:
        for fd in Path(f"/proc/{pid}/fd").iterdir():
            target = os.readlink(fd)
            if target.startswith("socket:["):
                found.add(int(target[8:-1]))
    except OSError:
        pass
    return found


def test_the_local_cluster_listens_only_inside_its_own_namespace_whose_only_interface_is_loopback():
    seen = {}

    def look(facts: private_ray.ClusterFacts) -> None:
        # Called while the cluster is up and before any trial starts (the driver waits for it).
        procs = _tree(facts.driver_pid)
        held = set().union(*(_socket_inodes(p) for p in procs))
        seen.update(
            facts=facts,
            procs=procs,
            own_ns=os.readlink(f"/proc/{facts.driver_pid}/ns/net"),
            inside=held & _listening_inodes(f"/proc/{facts.driver_pid}/net"),
            outside=held & _listening_inodes("/proc/self/net"),
        )

    records: list[dict] = []
    keys = [("t1", "ours", 0), ("fruit", "fsm", 0)]
    assert private_ray.run_private(keys, FAST, 2, records.append, on_cluster=look) == 2
    facts = seen["facts"]
    assert facts.interfaces == ("lo",)
    assert seen["own_ns"] != os.readlink("/proc/self/ns/net")
    # Ray's GCS, raylet and workers do listen (the check would see them), but only in the private namespace.
    assert len(seen["inside"]) >= 3, seen
    assert seen["outside"] == set()
    assert facts.listening and all(
        a.rsplit(":", 1)[0] in ("127.0.0.1", "::ffff:127.0.0.1", "::1") for a in facts.listening
    )
    here = {(k, run_trial(*k, FAST)["world_digest"]) for k in keys}
    assert {((r["task"], r["condition"], r["seed"]), r["world_digest"]) for r in records} == here


def test_a_local_cluster_that_cannot_be_isolated_is_refused_before_any_trial(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(private_ray.shutil, "which", lambda name: None)
    private_ray.isolation_problem.cache_clear()
    try:
        args = ["--tasks", "t1", "--conditions", "ours", "--trials", "1", "--backend", "kinematic", "--perception"]
        code, out, _ = cli(capsys, "eval", *args, "none", "--no-safety", "--ray", "--out", str(tmp_path / "run"))
    finally:
        private_ray.isolation_problem.cache_clear()
    failure = json.loads(out)["failure"]
    assert code == 1 and failure["code"] == "PreconditionFailed"
    assert "every network interface" in failure["message"] and "--workers N" in failure["message"]
    assert not (tmp_path / "run" / "trials.jsonl").exists()


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_a_killed_run_on_the_local_cluster_leaves_no_ray_process(tmp_path, how):
    """Ray's GCS, raylet and workers end with the run, however it ends; the finished trials stay logged."""
    out = tmp_path / "run"
    args = [sys.executable, "-m", "bt_pour.cli.main", "eval", "--tasks", "t1", "--conditions", "ours", "--trials"]
    args += ["40", "--backend", "kinematic", "--perception", "none", "--no-safety", "--ray", "--out", str(out)]
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = out / "trials.jsonl"
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and not (log.exists() and log.read_text().count("\n") >= 1):
            time.sleep(0.2)
        cluster = _tree(p.pid) - {p.pid}
        assert len(cluster) >= 4, cluster  # the driver, GCS, raylet and at least one worker
        p.send_signal(how)
        p.wait(60)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and any(_alive(q) for q in cluster):
            time.sleep(0.2)
        assert not [q for q in cluster if _alive(q)]
        assert log.read_text().count("\n") >= 1
    finally:
        if p.poll() is None:
            p.kill()


def _alive(pid: int) -> bool:
    """Whether a process exists and is not a zombie."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False
