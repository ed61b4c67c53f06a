"""`bt-pour report` and `run --report`: HTML and Markdown reports with plots that tell the truth."""

from __future__ import annotations

import numpy as np
import pytest

from bt_pour.engine import Engine
from tests.conftest import SCENES, cli


@pytest.mark.parametrize("suffix", [".html", ".md"])
def test_report_has_the_stage_table_plots_and_verdict(tmp_path, suffix, capsys):
    out = tmp_path / f"t1{suffix}"
    code, _, err = cli(capsys, "report", "--scene", "scenes/t1.yaml", "--source", "cup_A", "--target", "cup_B",
                       "--out", str(out))  # fmt: skip
    assert code == 0, err
    text = out.read_text()
    assert "pick cup_A / grasp poses" in text and "Verifier verdict" in text
    assert "verified: every executed motion passed the verifier" in text
    for name in (f"t1{suffix}_clearance.png", f"t1{suffix}_joints.png"):
        png = tmp_path / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
        assert name in text


def test_an_html_and_a_markdown_report_keep_their_own_plots(tmp_path, capsys):
    base = ["report", "--scene", "scenes/t1.yaml", "--target", "cup_B"]
    assert cli(capsys, *base, "--source", "cup_A", "--out", str(tmp_path / "r.html"))[0] == 0
    html_png = (tmp_path / "r.html_joints.png").read_bytes()
    assert cli(capsys, *base, "--source", "cup_A", "--no-safe-pose", "--out", str(tmp_path / "r.md"))[0] == 0
    assert (tmp_path / "r.html_joints.png").read_bytes() == html_png  # untouched by the second report


def test_report_of_a_failed_plan_says_why(tmp_path, capsys):
    out = tmp_path / "far.md"
    code, _, _ = cli(capsys, "report", "--scene", "tests/scenes/far.yaml", "--source", "cup_far", "--target",
                     "cup_B", "--out", str(out))  # fmt: skip
    assert code == 1
    assert "TargetUnreachable" in out.read_text()


def test_run_report_shows_the_verdict_and_real_velocities_of_what_ran(tmp_path, capsys):
    out = tmp_path / "run.md"
    code, stdout, _ = cli(capsys, "run", "pour the water into the cup on the right", "--report", str(out),
                          "--quiet", "--audit-log", str(tmp_path / "a.jsonl"))  # fmt: skip
    assert code == 0, stdout
    text = out.read_text()
    assert "pick cup_water / grasp poses" in text and "place original spot / release" in text
    assert "verified: every executed motion passed the verifier" in text and "not verified" not in text
    assert "discontinuity" not in text
    assert (tmp_path / "run.md_joints.png").exists() and (tmp_path / "run.md_clearance.png").exists()


def test_the_executed_trajectory_is_continuous_with_real_velocities():
    e = Engine(SCENES / "t1.yaml", audit_log=False)
    assert e.run(e.task("cup_A", "cup_B")).ok
    traj = e.executed_trajectory()
    assert np.all(np.diff(traj.t) > 0)
    assert all(b.i0 == a.i1 for a, b in zip(traj.segments[:-1], traj.segments[1:], strict=True))
    assert np.abs(traj.qd).max() > 0.1  # the arm really moves, at the speeds it was timed with
    rep = e.runtime.planner.verifier.check(traj, e.runtime.executed[0].start_scene)
    assert rep.ok, rep.failures
