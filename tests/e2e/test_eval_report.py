"""The report counts everything (retries over all trials, world-by-world rescues, causes, exclusions), says which
code made each record and refuses to mix codes; resume trusts nothing it cannot check; the same seed is the same run."""

from __future__ import annotations

import importlib.util
import json

import pytest

from bt_pour.eval import report
from bt_pour.eval.harness import TrialOptions, stamp
from bt_pour.eval.store import validate_for_resume
from tests.helpers import cli

FAST_ARGS = ("--backend", "kinematic", "--perception", "none", "--planner-profile", "exhaustive")


def _rec(task, cond, seed, success, calls=(), code="abc123", retries=0, failure=None, **kw):
    return {
        "task": task,
        "condition": cond,
        "seed": seed,
        "success": success,
        "retries_used": retries,
        "tool_calls": [{"tool": t, "ok": ok, **({"failure": f} if f else {})} for t, ok, f in calls],
        "failure": failure,
        "stamp": {"code": code, "config_sha256": "c0ffee", "versions": {"python": "3.11"}},
        **kw,
    }


PICK_RETRIED = [("pick", False, "GraspFailed"), ("go_to_safe_pose", True, None), ("pick", True, None)]


def test_retries_and_rescues_count_over_all_trials_and_world_by_world():
    """Retries per success hid the retries of failed trials; rescues are also read off pairs of the same world."""
    failed = {"code": "PlanningFailed", "stage": "place original spot / place poses"}
    records = [
        _rec("t1", "ours", 0, True, PICK_RETRIED, retries=1),
        _rec("t1", "ours", 1, False, [*PICK_RETRIED, ("place", False, "PlanningFailed")], retries=3, failure=failed),
        _rec("t1", "no_retry", 0, False, [("pick", False, "GraspFailed")], failure={"code": "GraspFailed"}),
        _rec("t1", "no_retry", 1, False, [("place", False, "PlanningFailed")], failure=failed),
        _rec("t1", "ours", 2, False, failure={"code": "InternalError", "message": "MuJoCo went unstable"}),
    ]
    cells = report.summarise(records)[("exhaustive", "none")]
    ours = cells["t1/ours"]
    assert ours["n"] == 2 and ours["k"] == 1  # the internal error is excluded, and listed
    assert ours["excluded"] == [(2, "MuJoCo went unstable")]
    assert ours["retries"] == 4 and ours["retried_trials"] == 2  # the failed trial's 3 retries count too
    assert ours["rescued_by_retry"] == 1 and ours["rescued_through_safe_pose"] == 1
    paired = report.paired_rows(cells)
    assert paired == [["ours vs no_retry", "2", "0", "1", "0", "1"]]
    causes = {row[0]: row[1] for row in report.cause_rows(cells)}
    assert "1 x PlanningFailed at place original spot / place poses" in causes["ours"]


def test_a_trial_whose_refusal_a_look_again_lifted_counts_as_rescued_by_it():
    looked = [{"tool": "resolve", "by": "camera", "look": 1, "refused": "there is no eggs in the scene"}]
    records = [
        _rec("t3", "ours", 0, True, reobserved=[{**looked[0], "resolved": True}]),
        _rec("t3", "ours", 1, False, reobserved=[{**looked[0], "resolved": False}], failure={"code": "X"}),
        _rec("t3", "ours", 2, True, reobserved=[{"tool": "pick", "by": "color", "before": True}]),
    ]
    ours = report.summarise(records)[("exhaustive", "none")]["t3/ours"]
    assert ours["rescued_by_a_look_again"] == 1 and ours["reobserved"] == 3
    row = report.recovery_rows({"t3/ours": ours})[0]
    assert row[4] == "1" and row[5] == "3"


def test_the_report_refuses_records_of_different_code_unless_asked(tmp_path):
    records = [_rec("t1", "ours", 0, True, code="aaa"), _rec("t1", "ours", 1, True, code="bbb+dirty")]
    with pytest.raises(report.MixedRecords, match="aaa .*bbb"):
        report.write(tmp_path, records)
    paths = report.write(tmp_path, records, mixed_ok=True)
    text = paths["md"].read_text()
    assert "## Provenance" in text and "| aaa | 1 |" in text and "| bbb+dirty | 1 |" in text


def test_report_only_keeps_the_safety_section_and_refuses_mixed_logs(tmp_path, capsys):
    out = tmp_path / "run"
    code, _, _ = cli(capsys, "eval", "--tasks", "t1", "--conditions", "ours", "--trials", "1", *FAST_ARGS,
                     "--out", str(out))  # fmt: skip
    assert code == 0 and "## Safety" in (out / "report.md").read_text()
    code, _, _ = cli(capsys, "eval", "--out", str(out), "--report-only")
    assert code == 0 and "## Safety" in (out / "report.md").read_text()  # the recount dropped it
    with (out / "trials.jsonl").open("a") as f:
        f.write(json.dumps(_rec("t1", "ours", 7, True, code="someone-else")) + "\n")
    code, stdout, _ = cli(capsys, "eval", "--out", str(out), "--report-only")
    assert code == 1 and "different code" in json.loads(stdout)["failure"]["message"]
    code, _, _ = cli(capsys, "eval", "--out", str(out), "--report-only", "--mixed-commits")
    assert code == 0


@pytest.mark.parametrize(
    ("bad", "why"),
    [
        ({"seed": "1"}, "seed must be a non-negative integer"),
        ({"seed": 2.9}, "seed must be a non-negative integer"),
        ({"stamp": None}, "no stamp"),
        ({"success": "yes"}, "success must be"),
    ],
)
def test_resume_refuses_records_it_cannot_trust(tmp_path, bad, why):
    """A forged trials.jsonl reported 2/2 with nothing run; seeds "1" and 2.9 counted as done and then vanished."""
    options = TrialOptions(backend="kinematic", perception=None)
    good = _rec("t1", "ours", 0, True, code=stamp(options)["code"])
    good["stamp"]["config_sha256"] = stamp(options)["config_sha256"]
    log = tmp_path / "trials.jsonl"
    log.write_text(json.dumps(good) + "\n" + json.dumps({**good, **bad}) + "\n")
    assert why in validate_for_resume(log, [options])
    log.write_text(json.dumps(good) + "\n")
    assert validate_for_resume(log, [options]) is None
    other = TrialOptions(backend="kinematic", perception=None, min_fraction=0.5)
    why = validate_for_resume(log, [other])
    assert "another configuration" in why and why.endswith("resume with the same options, or choose another --out")


@pytest.mark.parametrize(
    ("args", "word"),
    [
        (["--trials", "200000000"], "--trials must be"),
        (["--out", "/proc/self"], "under /proc"),
    ],
)
def test_bad_run_arguments_are_clear_errors(capsys, tmp_path, args, word):
    code, out, _ = cli(capsys, "eval", *args, *FAST_ARGS)
    assert code == 1 and word in json.loads(out)["failure"]["message"]


def test_an_out_that_is_a_file_is_a_clear_error(capsys, tmp_path):
    f = tmp_path / "a_file"
    f.write_text("x")
    code, out, _ = cli(capsys, "eval", "--out", str(f), *FAST_ARGS)
    assert code == 1 and "is a file" in json.loads(out)["failure"]["message"]


def test_a_missing_extra_fails_at_once(capsys, tmp_path, monkeypatch):
    """On a core-only install it logged 40 InternalErrors (No module named 'mujoco'), exited 0 and wrote a 0 % table."""
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "mujoco" else real(name, *a))
    code, out, _ = cli(capsys, "eval", "--tasks", "t1", "--trials", "1", "--out", str(tmp_path / "o"))
    failure = json.loads(out)["failure"]
    assert code == 1 and "pip install 'bt_pour[physics]'" in failure["message"]
    assert not (tmp_path / "o" / "trials.jsonl").exists()


def test_the_same_seed_gives_the_same_run():
    """Two runs with seed 0 gave different trajectory digests: OMPL's generator was seeded in two places with two
    formulas and not at all by `bt-pour run`. Now every planning query seeds it from its own seed."""
    from bt_pour.engine import Engine

    def digests(seed):
        out = []
        with Engine("t4", audit_log=False, seed=seed) as e:
            e.subscribe(lambda ev: out.append(ev.data["result"].get("trajectory_sha256")) if ev.kind == "call" else 0)
            assert e.run(e.task("cup_A", "cup_B")).ok
        return out

    first = digests(0)
    assert first == digests(0) and all(first)
