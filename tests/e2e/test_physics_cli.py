"""`bt-pour run/serve --backend mujoco` as a user runs them: the outcome block, the thresholds, the video.

`run` is called in this process (main(argv)); `serve` is a process of its own, and a `bt-pour run` process is
the wheel test's (test_engine) and the bad-scene test's (test_cli)."""

from __future__ import annotations

import json

import pytest

pytest.importorskip("mujoco", reason="the [physics] extra (mujoco) is not installed")

from tests.helpers import (
    run_inproc,  # noqa: E402
    run_stdio,  # noqa: E402
)


def test_run_with_the_physics_backend_prints_the_outcome_block_and_thresholds(tmp_path):
    r = run_inproc(
        "run", "pour the water into the cup on the right", "--scene", "scenes/default.yaml",
        "--backend", "mujoco", "--quiet", "--min-transfer", "0.9", "--audit-log", str(tmp_path / "a.jsonl"),
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr
    # The judge says how far it goes: the reduced model shares the planner's outflow relations.
    assert (
        "outcome: success (measured by MuJoCo simulation (reduced-order material: it moves material with the "
        "planner's own outflow relations" in r.stdout
    )
    assert "% in target (>= 90 %)" in r.stdout
    assert "thresholds: --min-transfer 0.9 --max-source-tilt 10 --max-source-offset 0.03" in r.stdout


def test_run_json_carries_the_measured_outcome_and_each_calls_feedback(tmp_path):
    r = run_inproc(
        "run", "--scene", "scenes/t1.yaml", "--source", "cup_A", "--target", "cup_B", "--backend", "mujoco",
        "--json", "--audit-log", str(tmp_path / "a.jsonl"),
    )  # fmt: skip
    doc = json.loads(r.stdout)
    assert doc["ok"] and doc["backend"] == "mujoco"
    pour = doc["outcome"]["pours"][0]
    assert pour["in_target"] >= 0.95 and pour["model"] == "reduced-order"
    assert doc["outcome"]["sources"][0]["tilt_deg"] < 10 and doc["outcome"]["sources"][0]["offset_m"] < 0.03
    assert doc["outcome"]["thresholds"]["min_fraction"] == 0.8


def test_kinematic_run_reports_the_planned_outcome_as_such(tmp_path):
    r = run_inproc(
        "run", "--scene", "scenes/t1.yaml", "--source", "cup_A", "--target", "cup_B", "--quiet",
        "--audit-log", str(tmp_path / "a.jsonl"),
    )  # fmt: skip
    assert r.returncode == 0
    assert "outcome: success (measured by planned state (kinematic backend))" in r.stdout


@pytest.mark.slow
def test_serve_with_the_physics_backend_returns_feedback():
    async def go(s):
        return await s.call_tool("pick", {"object": "cup_A"})

    res = run_stdio(go, "--backend", "mujoco")
    assert res.structured_content["ok"], res.structured_content
    fb = res.structured_content["feedback"]
    assert fb["measured_by"].startswith("MuJoCo") and fb["grasps"][0]["held"]


def test_the_cli_threshold_defaults_are_the_outcome_defaults():
    """The flags state no numbers of their own: without them the outcome's rules apply, with one only its field."""
    import argparse

    from bt_pour.backends.outcome import OutcomeThresholds
    from bt_pour.cli import physics
    from bt_pour.eval.harness import TrialOptions

    p = argparse.ArgumentParser()
    physics.add_backend_arguments(p)
    assert physics.thresholds(p.parse_args([])) == OutcomeThresholds()
    assert physics.thresholds(p.parse_args(["--max-source-tilt", "5"])) == OutcomeThresholds(max_source_tilt_deg=5.0)
    t, o = OutcomeThresholds(), TrialOptions()
    assert (o.min_fraction, o.max_source_tilt_deg, o.max_source_offset_m) == (
        t.min_fraction,
        t.max_source_tilt_deg,
        t.max_source_offset_m,
    )


def test_bad_physics_flags_are_structured_failures(tmp_path):
    r = run_inproc("run", "--scene", "t1", "--source", "cup_A", "--target", "cup_B", "--backend", "mujoco",
                   "--video", str(tmp_path / "x.avi"), "--json")  # fmt: skip
    assert r.returncode == 1
    doc = json.loads(r.stdout)
    assert doc["failure"]["code"] == "SchemaInvalid" and ".mp4" in doc["failure"]["message"]
