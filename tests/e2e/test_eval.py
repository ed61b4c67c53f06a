"""The evaluation harness: deterministic trials on the pool and on Ray, resume, honest recount, real mechanisms."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections import Counter

import pytest

from bt_pour.eval.harness import TrialOptions, plan_keys, run_plan, run_trial
from bt_pour.eval.store import TrialLog, read_trials
from tests.helpers import ROOT, cli

FAST = TrialOptions(backend="kinematic", perception=None)  # the harness's mechanics, without physics' cost
FAST_ARGS = ("--backend", "kinematic", "--perception", "none", "--no-safety", "--planner-profile", "exhaustive")


def _essence(rec: dict) -> tuple:
    """What must be identical for the same seed wherever it ran."""
    calls = tuple((c["tool"], c["ok"]) for c in rec.get("tool_calls", []))
    f = rec.get("failure") or {}
    return rec["world_digest"], rec["success"], f.get("code"), calls, rec.get("motion_duration_s")


def test_a_trial_in_physics_with_perception_is_measured_in_the_world():
    rec = run_trial("t1", "ours", 1, TrialOptions())
    assert rec["success"], rec.get("failure")
    assert "MuJoCo simulation" in rec["outcome"]["measured_by"]
    assert rec["outcome"]["pours"][0]["in_target"] >= 0.8
    assert rec["perception"]["detector"] == "color" and rec["perception"]["inventory"]["matched"]
    assert "stands in for a language model" in rec["labels"]["resolver"]
    assert rec["labels"]["judge"].startswith("reduced-order material: it moves material with the planner's own")
    assert "the particle model (--material-model particles) is the independent check" in rec["labels"]["judge"]


@pytest.fixture(scope="module")
def fast_records() -> dict[tuple, dict]:
    """The FAST records of t1 and fruit under ours and fsm, seed 0, run in this process (tests only read them)."""
    return {k: run_trial(*k, FAST) for k in plan_keys(["t1", "fruit"], ["ours", "fsm"], 1)}


def test_the_same_seed_gives_the_same_record_in_process_in_a_pool_and_on_ray(tmp_path, fast_records):
    keys = list(fast_records)
    here = {k: _essence(rec) for k, rec in fast_records.items()}
    pool_log = TrialLog(tmp_path / "pool.jsonl")
    run_plan(keys, pool_log, FAST, workers=2)
    pool = {(r["task"], r["condition"], r["seed"]): _essence(r) for r in read_trials(tmp_path / "pool.jsonl")}
    assert pool == here
    pytest.importorskip("ray")
    ray_log = TrialLog(tmp_path / "ray.jsonl")
    run_plan(keys, ray_log, FAST, workers=2, ray_address="local")  # a private cluster (tests/e2e/test_private_ray.py)
    on_ray = {(r["task"], r["condition"], r["seed"]): _essence(r) for r in read_trials(tmp_path / "ray.jsonl")}
    assert on_ray == here
    assert len({r["pid"] for r in read_trials(tmp_path / "ray.jsonl")} - {os.getpid()}) >= 1  # really elsewhere


def test_a_killed_run_resumes_without_repeating_or_losing_a_trial(tmp_path, capsys):
    out = tmp_path / "run"
    args = [
        sys.executable,
        "-m",
        "bt_pour.cli.main",
        "eval",
        "--tasks",
        "t1,fruit",
        "--conditions",
        "ours,fsm",
        "--trials",
        "2",
        *FAST_ARGS,
        "--out",
        str(out),
    ]
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    log = out / "trials.jsonl"
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and (not log.exists() or len(log.read_text().splitlines()) < 3):
        time.sleep(0.2)
    p.send_signal(signal.SIGKILL)
    p.wait(30)
    before = read_trials(log)
    assert 3 <= len(before) < 8
    code, out_text, err_text = cli(capsys, *args[3:], "--resume")  # the resume needs no process of its own
    assert code == 0, out_text + err_text
    # The run says its size before it starts (a bare `bt-pour eval` is 1,200 trials on one worker).
    assert "8 trials: 2 tasks x 2 conditions x 2 seeds x 1 planner profile(s) x 1 disturbance(s)" in out_text
    assert "on 1 worker process; --workers N runs N at once" in out_text
    lines = [json.loads(x) for x in log.read_text().splitlines() if x.strip()]
    keys = Counter((x["task"], x["condition"], x["seed"]) for x in lines)
    assert len(keys) == 8 and set(keys.values()) == {1}  # every trial once: none repeated, none lost
    kept = {(x["task"], x["condition"], x["seed"]): x for x in lines}
    assert all(kept[(b["task"], b["condition"], b["seed"])] == b for b in before)  # the first run's records stand


def _alive(pid: int) -> bool:
    """Whether a process exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def _records(log) -> list[dict]:
    """The complete lines of a trial log being written (a last line without its newline is skipped)."""
    text = log.read_text() if log.exists() else ""
    return [json.loads(x) for x in text.split("\n")[:-1] if x.strip()]


@pytest.mark.parametrize(("how", "workers"), [(signal.SIGKILL, 2), (signal.SIGTERM, 2), (signal.SIGTERM, 1)])
def test_a_killed_run_stops_its_trials_and_logs_none_it_did_not_finish(tmp_path, how, workers):
    """A killed `bt-pour eval` leaves no worker running trials (they ran on for 20 min once), and a SIGTERM
    neither logs the trial it interrupted as a failure nor goes on to the next one."""
    out = tmp_path / "run"
    args = [sys.executable, "-m", "bt_pour.cli.main", "eval", "--tasks", "t1", "--conditions", "ours"]
    args += ["--trials", "12", "--workers", str(workers), *FAST_ARGS, "--out", str(out)]
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, text=True)
    log = out / "trials.jsonl"
    pids: set[int] = set()
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and not _records(log):
            time.sleep(0.2)
        pids = {r["pid"] for r in _records(log)}
        assert pids and (p.pid in pids) == (workers == 1)  # pool trials ran in workers
        p.send_signal(how)
        p.wait(60)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and any(_alive(w) for w in pids - {p.pid}):
            time.sleep(0.2)
        assert not any(_alive(w) for w in pids - {p.pid})
        if how == signal.SIGTERM:
            assert p.returncode == 130  # stopped as a run, the log closed
        records = _records(log)
        assert 1 <= len(records) < 12
        assert all((r.get("failure") or {}).get("code") != "Cancelled" for r in records)
    finally:
        if p.poll() is None:
            p.kill()
        for w in pids - {p.pid}:
            if _alive(w):
                os.kill(w, signal.SIGKILL)


def test_a_stop_inside_a_trial_ends_the_run_and_logs_nothing_for_that_trial(tmp_path, monkeypatch):
    """The eval's signal handler raises RunInterrupted wherever it lands; inside a running tree it must not
    become that trial's Cancelled failure (a KeyboardInterrupt does: the runner catches it)."""
    from bt_pour.bt.runner import TreeRun
    from bt_pour.eval.harness import RunInterrupted

    real = TreeRun._post_tick
    ticks = {"n": 0, "runs": set()}

    def post_tick(self, tree):
        ticks["runs"].add(id(self))
        ticks["n"] += 1
        if len(ticks["runs"]) == 2 and ticks["n"] % 5 == 0:  # the second trial's tree, mid-run (main thread)
            raise RunInterrupted
        return real(self, tree)

    monkeypatch.setattr(TreeRun, "_post_tick", post_tick)
    log = TrialLog(tmp_path / "trials.jsonl")
    options = TrialOptions(backend="kinematic", perception=None)
    with pytest.raises(RunInterrupted):
        run_plan(plan_keys(["t1"], ["ours"], 4), log, options)
    log.close()
    records = read_trials(tmp_path / "trials.jsonl")
    assert len(records) == 1 and records[0]["success"]  # the finished trial only


def test_a_stop_whose_raise_was_lost_still_ends_the_run_at_the_next_trial(tmp_path, monkeypatch):
    """A signal handler's raise can be dropped (inside a callback from compiled code); its flag is not."""
    import bt_pour.eval.harness as harness

    real = harness.run_trial
    calls = []

    def trial(*args, **kwargs):
        calls.append(args)
        rec = real(*args, **kwargs)
        if len(calls) == 2:
            harness.request_stop()  # as the handler does, its RunInterrupted lost inside this trial
        return rec

    monkeypatch.setattr(harness, "run_trial", trial)
    monkeypatch.setattr(harness, "STOP_REQUESTED", threading.Event())
    log = TrialLog(tmp_path / "trials.jsonl")
    with pytest.raises(harness.RunInterrupted):
        run_plan(plan_keys(["t1"], ["ours"], 4), log, TrialOptions(backend="kinematic", perception=None))
    log.close()
    assert len(calls) == 2  # no third trial started
    assert len(read_trials(tmp_path / "trials.jsonl")) == 2  # both finished trials are logged


def test_the_report_equals_a_recount_from_the_jsonl(tmp_path, capsys):
    out = tmp_path / "run"
    code, _, _ = cli(
        capsys,
        "eval",
        "--tasks",
        "t1,t4",
        "--conditions",
        "ours,no_retry,no_safe_pose",
        "--trials",
        "1",
        *FAST_ARGS,
        "--out",
        str(out),
    )
    assert code == 0
    counts: Counter = Counter()
    trials: Counter = Counter()
    for line in (out / "trials.jsonl").read_text().splitlines():
        rec = json.loads(line)
        trials[(rec["task"], rec["condition"])] += 1
        counts[(rec["task"], rec["condition"])] += bool(rec["success"])
    text = (out / "report.md").read_text()
    failures = text[text.index("## Failures by cell") :]
    for (task, cond), n in trials.items():
        row = next(ln for ln in failures.splitlines() if ln.startswith(f"| {task}/{cond} |"))
        m = re.search(r"\((\d+)/(\d+)\)", row)
        assert (int(m[1]), int(m[2])) == (counts[(task, cond)], n)
    assert (out / "report.html").exists() and (out / "success.png").exists()


def test_each_condition_is_its_own_mechanism(fast_records):
    faulty = TrialOptions(backend="kinematic", perception=None, faults={"move_to_pour": 1})
    ours = run_trial("t1", "ours", 0, faulty)
    no_retry = run_trial("t1", "no_retry", 0, faulty)
    assert ours["success"] and ours["retries_used"] == 1
    assert not no_retry["success"] and no_retry["retries_used"] == 0 and no_retry["failure"]["code"] == "PlanningFailed"
    fsm = fast_records[("t1", "fsm", 0)]
    assert "resolver" not in fsm["labels"] and "fsm engine" in fsm["labels"]["engine"] and fsm["resolution"] is None
    no_safe = run_trial("t1", "no_safe_pose", 0, FAST)
    assert "go_to_safe_pose" not in [c["tool"] for c in no_safe["tool_calls"]]
    assert "go_to_safe_pose" in [c["tool"] for c in fast_records[("t1", "ours", 0)]["tool_calls"]]
    flat = run_trial("t1", "flat_sequence", 0, FAST)
    assert flat["success"] and flat["labels"]["sequencer"].startswith("flat sequence")
    not_run = run_trial("t1", "no_task_graph", 0, FAST)  # no language model here: not run, never replaced
    assert not not_run["success"] and not_run["tool_calls"] == []
    assert not_run["labels"]["sequencer"].startswith("not run (needs a language model")


@pytest.mark.parametrize(
    ("args", "word"),
    [
        (["--tasks", "t1,t9"], "unknown 't9'"),
        (["--conditions", "ours,magic"], "unknown 'magic'"),
        (["--tasks", ""], "at least one"),
    ],
)
def test_malformed_tasks_or_conditions_are_clear_errors(capsys, tmp_path, args, word):
    code, out, _ = cli(capsys, "eval", *args, "--out", str(tmp_path / "x"))
    assert code == 1 and word in json.loads(out)["failure"]["message"]
    assert not (tmp_path / "x").exists()


def test_safety_probes_never_reach_a_backend():
    from bt_pour.eval.safety import PROBES, probe

    for cond in ("ours", "fsm", "flat_sequence"):
        for kind in PROBES:
            r = probe(cond, kind)
            assert r["reached_backend"] == 0, r
            assert r["caught"] in ("validation", "planning", "verifier", "backend refused"), r


def test_a_remote_ray_cluster_without_token_authentication_is_named_as_such(monkeypatch, caplog):
    ray = pytest.importorskip("ray")
    from bt_pour.eval import harness

    class Stop(Exception):
        pass

    def init(**kw):
        raise Stop(kw["address"])

    monkeypatch.delenv("RAY_AUTH_MODE", raising=False)
    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", init)
    with caplog.at_level("WARNING", logger="bt_pour.eval.harness"), pytest.raises(Stop, match="10.0.0.7:6379"):
        harness._run_ray([("t1", "ours", 0)], FAST, "10.0.0.7:6379", 1, lambda rec: None)
    assert "without token authentication" in caplog.text and "docs/security.md" in caplog.text
    caplog.clear()
    monkeypatch.setenv("RAY_AUTH_MODE", "token")
    with caplog.at_level("WARNING", logger="bt_pour.eval.harness"), pytest.raises(Stop):
        harness._run_ray([("t1", "ours", 0)], FAST, "10.0.0.7:6379", 1, lambda rec: None)
    assert "without token authentication" not in caplog.text
