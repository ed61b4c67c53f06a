"""What `bt-pour` prints to a person and to a program (issue 27: points 3, 7, 8, 10 and 11)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys

import pytest

from tests.helpers import ROOT, cli, run_inproc

POUR = "pour the water into the cup on the right"


def _log(tmp_path) -> list[str]:
    return ["--audit-log", str(tmp_path / "a.jsonl")]


# -- point 3: nothing ran, no outcome --------------------------------------------------------------------------
@pytest.mark.parametrize(
    "extra",
    [
        ["pour the milk into the cup on the right"],  # refused
        ["pour it into the cup"],  # ambiguous, nobody to ask
        [POUR, "--resolver", "claude"],  # no key
    ],
)
def test_a_run_that_made_no_call_prints_no_outcome(extra, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "ANTHROPIC_API_KEY"}
    r = run_inproc("run", *extra, *_log(tmp_path), env=env)
    assert r.returncode == 1 and "outcome:" not in r.stdout and "failed:" in r.stdout, r.stdout
    r = run_inproc("run", *extra, "--json", *_log(tmp_path), env=env)
    doc = json.loads(r.stdout)
    assert doc["ok"] is False and doc.get("outcome") is None and doc["tool_calls"] == []


# -- point 7: scene names --------------------------------------------------------------------------------------
@pytest.mark.parametrize("value", ["t1", "T1", "scenes/t1", "scenes/t1.yaml", "./scenes/T1.yaml"])
def test_a_scene_is_found_by_name_or_path_as_typed(value, monkeypatch):
    from bt_pour.scene.names import scene_path

    monkeypatch.chdir(ROOT)
    assert scene_path(value).name == "t1.yaml" and scene_path(value).is_file()


def test_a_misspelt_scene_name_suggests_the_nearest(capsys):
    code, out, _ = cli(capsys, "resolve", POUR, "--scene", "defualt")
    assert code == 1 and "did you mean 'default'?" in out and "shipped scenes: default, fruit, t1" in out
    code, out, _ = cli(capsys, "perceive", "--scene", "scenes/t9")
    assert code == 1 and "shipped scenes:" in out and "scenes/scenes" not in out


def test_perceive_takes_a_shipped_scene_name(capsys):
    code, out, _ = cli(capsys, "perceive", "--scene", "T4", "--detector", "oracle", "--json")
    assert code == 0, out
    assert json.loads(out)["ok"]


# -- point 8: what to add when the camera's objects have no contents -------------------------------------------
def test_the_perception_hint_says_what_the_user_must_give():
    from bt_pour.cli.run import perception_hint

    perception = {
        "objects": [{"id": "cup_blue"}, {"id": "cup_red"}],
        "inventory": {"unmatched_perceived": ["cup_blue"], "not_seen": ["cup_water"], "max_distance_mm": 60},
    }
    doc = {"ok": False, "failure": {"code": "PreconditionFailed", "stage": "resolver", "message": "no water"}}
    hint = perception_hint(perception, doc)
    assert "cup_blue matched no object of the scene file's inventory" in hint
    assert "`material:` and `fill:`" in hint and "--source ID --target ID" in hint
    assert perception_hint(perception, {"ok": True}) is None


# -- point 10: readable output ---------------------------------------------------------------------------------
def test_resolve_prints_text_not_a_dict(capsys):
    code, out, _ = cli(capsys, "resolve", POUR)
    assert code == 0 and out.strip() == "task: pour cup_water into cup_red"
    code, out, _ = cli(capsys, "resolve", "put the apple and the orange into the bowl", "--scene", "fruit")
    assert out.strip() == "task: put apple and orange into bowl"
    code, out, _ = cli(capsys, "resolve", "throw the cup")
    assert code == 1 and out.startswith("refused: ") and "{" not in out


def test_a_missing_extra_is_a_readable_line(capsys, monkeypatch):
    import bt_pour.cli.resolve as resolve

    def missing(args):
        raise ModuleNotFoundError("No module named 'mujoco'", name="mujoco")

    monkeypatch.setattr(resolve, "run", missing)
    code, out, _ = cli(capsys, "resolve", POUR)
    assert code == 1
    assert out.startswith("failed: PreconditionFailed at bt-pour: this needs bt_pour's optional part [physics]")
    assert "pip install 'bt_pour[physics]'" in out and not out.startswith("{")
    code, out, _ = cli(capsys, "resolve", POUR, "--json")
    assert json.loads(out)["failure"]["code"] == "PreconditionFailed"


def test_output_files_get_the_mode_open_would_give(tmp_path):
    from bt_pour.outputs import write_text_atomic

    mask = os.umask(0o022)
    try:
        assert (write_text_atomic(tmp_path / "x.json", "{}").stat().st_mode & 0o777) == 0o644
    finally:
        os.umask(mask)


# -- point 11: the command line --------------------------------------------------------------------------------
def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        cli(capsys, "--version")
    assert exc.value.code == 0
    assert capsys.readouterr().out.startswith("bt-pour 0.")


def test_run_help_is_grouped_with_help_and_defaults_for_every_option():
    from bt_pour.cli.main import build_parser

    run = build_parser("run")._subparsers._group_actions[0].choices["run"]
    titles = [g.title for g in run._action_groups]
    for group in ("language", "task engine", "motion", "backend", "perception", "output"):
        assert group in titles
    no_help = [a.option_strings for a in run._actions if not a.help]
    assert no_help == []
    text = run.format_help()
    assert "(default: 0.5)" in text and "(default: kinematic)" in text and "(default: 0)" in text


def test_run_takes_velocity_scaling_and_writes_the_trajectory(tmp_path, capsys):
    out = tmp_path / "traj.json"
    code, stdout, _ = cli(capsys, "run", POUR, "--velocity-scaling", "0.1", "--trajectory-out", str(out),
                          "--json", *_log(tmp_path))  # fmt: skip
    assert code == 0, stdout
    slow = json.loads(stdout)["motion_duration_s"]
    traj = json.loads(out.read_text())
    assert traj["joint_names"][0] == "joint1" and abs(traj["t"][-1] - slow) < 0.5
    code, stdout, _ = cli(capsys, "run", POUR, "--json", *_log(tmp_path))
    assert json.loads(stdout)["motion_duration_s"] < slow - 5  # the joints' moves at a tenth of their speed
    code, stdout, _ = cli(capsys, "run", POUR, "--velocity-scaling", "2", *_log(tmp_path))
    assert code == 1 and "--velocity-scaling 2 must be in (0, 1]" in stdout


def test_fault_patterns_name_stages_exactly():
    from bt_pour.motion.context import stage_matches

    assert stage_matches("pour", "pour into cup_B") and stage_matches("pour", "pour into cup_B / tilt and hold")
    assert not stage_matches("pour", "move_to_pour cup_B") and not stage_matches(
        "pour", "move_to_pour cup_B / pour poses"
    )
    assert stage_matches("transfer", "move_to_pour cup_B / transfer")
    assert stage_matches("pour poses", "move_to_pour cup_B / pour poses")
    assert stage_matches("pick cup_A / lift", "pick cup_A / lift") and not stage_matches(
        "pick cup_A / lift", "pick cup_A"
    )


def test_an_unknown_fault_stage_is_refused_for_an_instruction_too(capsys, tmp_path):
    code, out, _ = cli(capsys, "run", POUR, "--inject-fault", "trnasfer=5", "--json", *_log(tmp_path))
    doc = json.loads(out)
    assert code == 1 and "'trnasfer' matches no stage" in doc["failure"]["message"] and doc["tool_calls"] == []


def test_injected_faults_are_reported(capsys, tmp_path):
    code, out, _ = cli(capsys, "run", POUR, "--inject-fault", "transfer=2", *_log(tmp_path))
    assert code == 0 and "injected faults: 2 x move_to_pour cup_red / transfer" in out


def test_tick_lines_keep_the_running_leaf_of_a_deep_tree(capsys, tmp_path):
    code, out, _ = cli(capsys, "run", "--scene", "t2", "--source", "cup_A", "--source", "cup_C", "--target",
                       "bowl_T", *_log(tmp_path))  # fmt: skip
    assert code == 0, out
    ticks = [line for line in out.splitlines() if line.startswith("[")]
    assert any(line.endswith("*move_to_pour") for line in ticks), ticks  # five levels down


def test_the_summary_says_why_motion_and_wall_time_differ(capsys, tmp_path):
    code, out, _ = cli(capsys, "run", POUR, "--quiet", *_log(tmp_path))
    assert code == 0
    assert "s of robot motion; the command took" in out and "does not wait" not in out
    assert "books the verified motion without waiting for it (--realtime paces it)" in out


def test_ctrl_c_while_starting_exits_130_without_a_traceback(capsys, monkeypatch):
    import bt_pour.cli.main as main

    def interrupted(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(main, "import_module", interrupted)
    code, out, err = cli(capsys, "run", POUR)
    assert code == 130 and "Traceback" not in out + err and "interrupted" in err


@pytest.mark.slow
def test_ctrl_c_during_a_run_stops_it_and_exits_130(tmp_path):
    proc = subprocess.Popen(
        [sys.executable, "-m", "bt_pour.cli.main", "run", POUR, "--realtime", *_log(tmp_path)],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, stdin=subprocess.DEVNULL,
    )  # fmt: skip
    try:
        for line in proc.stdout:  # wait for the pick to be running (paced at real time: it takes seconds)
            if "*pick" in line:
                break
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, out + err
    assert "Cancelled" in out and "Traceback" not in out + err


@pytest.mark.slow
def test_run_via_mcp_ends_without_the_bindings_shutdown_noise(tmp_path):
    from tests.helpers import run_cli

    r = run_cli("run", POUR, "--via-mcp", "--quiet", *_log(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "nanobind" not in r.stderr and "leaked" not in r.stderr  # the server's stderr is ours too


def test_a_reader_that_goes_away_is_no_internal_error(tmp_path):
    """`bt-pour trees show ... | head -1`: the pipe closes under the writer; the command stops quietly (141)."""
    r_fd, w_fd = os.pipe()
    os.close(r_fd)  # the reader is gone before the first line
    env = {**os.environ, "BT_POUR_AUDIT_DIR": str(tmp_path)}
    p = subprocess.run(
        [sys.executable, "-m", "bt_pour.cli.main", "trees", "show", "trees/pour.yaml"],
        cwd=ROOT,
        stdout=w_fd,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        text=True,
        env=env,
        timeout=120,
    )
    os.close(w_fd)
    assert p.returncode == 141, p.stderr
    assert "Traceback" not in p.stderr and "internal error" not in p.stderr, p.stderr
    assert not (tmp_path / "internal-errors.log").exists()


def test_perceive_names_a_missing_scene_once():
    r = run_inproc("perceive", "--scene", "nope")
    assert r.returncode == 1
    assert r.stdout.count("no such file or scene") == 1 and r.stdout.count("nope") == 1, r.stdout
