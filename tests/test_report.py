"""`bt-pour report`: HTML and Markdown reports with plots."""

from __future__ import annotations

import pytest

from tests.conftest import run_cli


@pytest.mark.parametrize("suffix", [".html", ".md"])
def test_report_has_the_stage_table_plots_and_verdict(tmp_path, suffix):
    out = tmp_path / f"t1{suffix}"
    r = run_cli(
        "report", "--scene", "scenes/t1.yaml", "--source", "cup_A", "--target", "cup_B", "--out", str(out), timeout=300
    )
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert "pick cup_A / grasp poses" in text and "Verifier verdict" in text
    for name in ("t1_clearance.png", "t1_joints.png"):
        png = tmp_path / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
        assert name in text


def test_report_of_a_failed_plan_says_why(tmp_path):
    out = tmp_path / "far.md"
    r = run_cli(
        "report",
        "--scene",
        "tests/scenes/far.yaml",
        "--source",
        "cup_far",
        "--target",
        "cup_B",
        "--out",
        str(out),
        timeout=300,
    )
    assert r.returncode == 1
    assert "TargetUnreachable" in out.read_text()


def test_run_report_of_what_was_executed(tmp_path):
    out = tmp_path / "run.md"
    r = run_cli(
        "run",
        "pour the water into the cup on the right",
        "--report",
        str(out),
        "--quiet",
        "--audit-log",
        str(tmp_path / "a.jsonl"),
        timeout=300,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    text = out.read_text()
    assert "pick cup_water / grasp poses" in text and "place original spot / release" in text
    assert (tmp_path / "run_joints.png").exists() and (tmp_path / "run_clearance.png").exists()
