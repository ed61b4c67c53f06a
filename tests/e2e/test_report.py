"""`bt-pour report` and `run --report`: HTML and Markdown reports with plots that tell the truth."""

from __future__ import annotations

import numpy as np
import pytest

from bt_pour.engine import Engine
from tests.helpers import SCENES, cli


@pytest.mark.parametrize("suffix", [".html", ".md"])
def test_report_has_the_stage_table_plots_and_verdict(tmp_path, suffix, capsys):
    out = tmp_path / f"t1{suffix}"
    code, _, err = cli(capsys, "report", "--scene", "scenes/t1.yaml", "--source", "cup_A", "--target", "cup_B",
                       "--out", str(out))  # fmt: skip
    assert code == 0, err
    text = out.read_text()
    assert "pick cup_A / grasp poses" in text and "Verifier verdict" in text
    assert "verified: every executed motion passed the verifier" in text
    assert "{'ok'" not in text  # the verdict is a table, not a dict's repr
    assert "least clearance of any checked pair" in text and "where the least clearance is" in text
    assert oct(out.stat().st_mode & 0o777) == oct(0o666 & ~_umask())
    if suffix == ".html":  # one self-contained file: its plots inline, nothing beside it
        assert text.count("data:image/png;base64,") == 2
        assert sorted(p.name for p in tmp_path.iterdir()) == ["t1.html"]
    else:
        for name in ("t1_clearance.png", "t1_joints.png"):
            png = tmp_path / name
            assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
            assert name in text


def _umask() -> int:
    import os

    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def test_an_html_and_a_markdown_report_keep_their_own_plots(tmp_path, capsys):
    base = ["report", "--scene", "scenes/t1.yaml", "--target", "cup_B"]
    assert cli(capsys, *base, "--source", "cup_A", "--out", str(tmp_path / "r.html"))[0] == 0
    page = (tmp_path / "r.html").read_text()
    assert cli(capsys, *base, "--source", "cup_A", "--no-safe-pose", "--out", str(tmp_path / "r.md"))[0] == 0
    assert (tmp_path / "r.html").read_text() == page  # its plots are inside it: untouched by the second report
    assert (tmp_path / "r_joints.png").exists()


@pytest.mark.parametrize("command", ["run", "report"])
def test_a_report_that_is_not_html_or_markdown_is_refused_before_anything_runs(tmp_path, capsys, command):
    out = tmp_path / "r.pdf"
    if command == "run":
        args = ["run", "pour the water into the cup on the right", "--report", str(out)]
        args += ["--audit-log", str(tmp_path / "a.jsonl")]
    else:
        args = ["report", "--scene", "t1", "--source", "cup_A", "--target", "cup_B", "--out", str(out)]
    code, stdout, _ = cli(capsys, *args)
    assert code == 1 and "a report is .html or .md, not .pdf" in stdout
    assert not out.exists() and not (tmp_path / "a.jsonl").exists()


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
    assert (tmp_path / "run_joints.png").exists() and (tmp_path / "run_clearance.png").exists()
    # the choices the planner made, and the tree as it ended
    choices = text.split("## Choices")[1].split("##")[0]
    assert "pick cup_water / grasp poses: side grasp" in choices
    assert "## Behaviour tree (as the run ended)" in text and "- success: pick (skill)" in text


def test_the_executed_trajectory_is_continuous_with_real_velocities():
    e = Engine(SCENES / "t1.yaml", audit_log=False)
    assert e.run(e.task("cup_A", "cup_B")).ok
    traj = e.executed_trajectory()
    assert np.all(np.diff(traj.t) > 0)
    assert all(b.i0 == a.i1 for a, b in zip(traj.segments[:-1], traj.segments[1:], strict=True))
    assert np.abs(traj.qd).max() > 0.1  # the arm really moves, at the speeds it was timed with
    rep = e.runtime.planner.verifier.check(traj, e.runtime.history.executed[0].start_scene)
    assert rep.ok, rep.failures
