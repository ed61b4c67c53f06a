"""A retry re-observes: after a transient failure the next call of that tool takes a fresh look with the camera
(a new frame with its own noise, the detector, lifting) and re-plans on what it saw; the record says what changed."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the [physics] extra (mujoco) is not installed")
pytest.importorskip("cv2", reason="the [perception] extra (OpenCV) is not installed")

from bt_pour.engine import Engine  # noqa: E402
from bt_pour.failures import Failure  # noqa: E402
from bt_pour.perception.sensor import egl_unavailable_reason  # noqa: E402
from tests.helpers import SCENES, runtime  # noqa: E402

_NO_EGL = egl_unavailable_reason()


def _moved_cup_run(look_first: bool) -> tuple[list, object, object, object]:
    """t1 in physics: the camera looks, then the cup is pushed 3 cm; the run (pick's look before acting on or off)."""
    calls = []
    with Engine(SCENES / "t1.yaml", backend="mujoco", audit_log=False) as e:
        if not look_first:
            reg = e.runtime.registry
            reg["pick"] = reg["pick"].model_copy(update={"observe_first": False})
        assert not isinstance(e.perceive("color"), Failure)
        believed = e.scene.objects["cup_A"].pose.translation[:2].copy()
        radial = believed / np.linalg.norm(believed)
        e.backend.displace("cup_A", *(0.03 * radial))  # someone pushed the cup 3 cm after the camera looked
        e.subscribe(lambda ev: calls.append(ev.data) if ev.kind == "call" else None)
        res = e.run(e.task("cup_A", "cup_B"))
        after = e.scene.objects["cup_A"].pose.translation[:2].copy()
    return calls, res, believed, after


@pytest.mark.skipif(_NO_EGL is not None, reason=f"needs offscreen rendering: {_NO_EGL}")
def test_a_look_before_the_grasp_finds_a_moved_cup_and_nothing_is_touched():
    calls, res, believed, after = _moved_cup_run(look_first=True)
    pick = next(c["result"] for c in calls if c["tool"] == "pick")
    assert pick["ok"] and pick["reobserved"]["before"] and 20 <= pick["reobserved"]["moved_mm"]["cup_A"] <= 40
    assert res.ok, res.failure  # no grasp on the old belief, no contact: the trial holds
    assert np.linalg.norm(after - believed) > 0.02


@pytest.mark.skipif(_NO_EGL is not None, reason=f"needs offscreen rendering: {_NO_EGL}")
def test_an_object_moved_after_the_look_is_found_again_by_the_retry():
    """Without the look before acting, the retry's fresh look is what finds the cup again."""
    calls, res, believed, after = _moved_cup_run(look_first=False)
    picks = [c["result"] for c in calls if c["tool"] == "pick"]
    assert picks[0]["failure"]["code"] == "GraspFailed"
    look = picks[1]["reobserved"]
    assert look["by"] == "color" and 20 <= look["moved_mm"]["cup_A"] <= 40  # it saw where the cup is now
    assert picks[1]["ok"] and res.retries_used >= 1
    assert np.linalg.norm(after - believed) > 0.02  # and the belief followed the world
    # The cup went back to where it was picked up from; the first approach did touch the moved cup (a real contact:
    # the seed's rule fails the trial for it, and a look before the grasp is what would have avoided it).
    assert res.outcome["failed_rules"] == ["arm_contact"], res.outcome["reasons"]
    assert res.outcome["unplanned_contacts"][0]["stage"] == "pick cup_A / approach"


def test_without_a_camera_the_retry_says_it_replans_on_the_same_belief():
    rt = runtime("t1", faults=None)
    rt._retry_of = "pick"  # as after a transient failure of pick
    res = rt.call("pick", {"object": "cup_A"})
    assert res["ok"] and res["reobserved"]["by"] is None and "same belief" in res["reobserved"]["note"]


def _unseen_cup_run(back_before_run: bool) -> tuple[object, list, object]:
    """t1 in physics: cup_A is off to the side, out of the camera's view, when the camera looks (the person still
    has it in hand); it is set down on its spot before the instruction is given, or not."""
    calls: list = []
    with Engine(SCENES / "t1.yaml", backend="mujoco", audit_log=False) as e:
        e.backend.displace("cup_A", 0.0, 0.5)
        assert not isinstance(e.perceive("color"), Failure)
        assert "cup_A" not in e.scene.objects  # the first look did not see it
        if back_before_run:
            e.backend.displace("cup_A", 0.0, -0.5)
        q0 = np.array(e.backend.joint_state())
        e.subscribe(lambda ev: calls.append(ev.data) if ev.kind == "call" else None)
        res = e.run("pour the water into the white cup")
        moved = float(np.abs(np.array(e.backend.joint_state()) - q0).max())
    return res, calls, moved


@pytest.mark.skipif(_NO_EGL is not None, reason=f"needs offscreen rendering: {_NO_EGL}")
def test_a_refusal_of_what_the_first_look_missed_looks_again_and_runs():
    res, calls, _ = _unseen_cup_run(back_before_run=True)
    looks = [e for e in res.reobserved if e["tool"] == "resolve"]
    assert [(e["look"], e["resolved"]) for e in looks] == [(1, True)], looks
    assert "no water" in looks[0]["refused"] and "cup_A" in looks[0]["inventory"]["distance_to_inventory_mm"]
    assert res.task is not None and res.task.source == "cup_A" and res.task.target == "cup_B"
    assert res.ok, res.failure


@pytest.mark.skipif(_NO_EGL is not None, reason=f"needs offscreen rendering: {_NO_EGL}")
def test_a_refusal_stands_when_every_look_sees_the_same_and_nothing_moves():
    res, calls, moved = _unseen_cup_run(back_before_run=False)
    looks = [e for e in res.reobserved if e["tool"] == "resolve"]
    assert [(e["look"], e["resolved"]) for e in looks] == [(1, False), (2, False)], looks
    assert res.failure.stage == "resolver" and "no water" in res.failure.message
    assert not calls and moved == 0.0  # refused before anything was planned or moved


def test_a_refusal_on_the_scene_files_scene_takes_no_look():
    with Engine(SCENES / "t1.yaml", audit_log=False) as e:
        res = e.run("pour the milk into the white cup")
    assert res.failure.stage == "resolver" and res.reobserved == []


@pytest.mark.skipif(_NO_EGL is not None, reason=f"needs offscreen rendering: {_NO_EGL}")
def test_a_look_that_sees_an_object_at_another_size_keeps_its_belief_of_it():
    """A realistic t1 world (seed 15): the source is nudged 1.5 cm after the camera looked, and the look before the
    grasp saw it fused with the clutter beside it, 114 mm wider. That segment is not the cup: the look keeps the
    belief of it (before, the pick refused the cup as 287 mm across, wider than the fingers open)."""
    from bt_pour.eval import harness
    from bt_pour.eval.worlds import generate
    from bt_pour.scene.description import parse_scene

    trial = generate("t1", 15, "realistic")
    options = {"material_model": "reduced", "world": harness._true_world(trial), "physics": trial.physics}
    with Engine(parse_scene(trial.scene, "t1 15"), backend="mujoco", backend_options=options, audit_log=False,
                seed=15) as e:  # fmt: skip
        camera, conditions = harness._sensor(trial)
        assert not isinstance(e.perceive("color", camera=camera, conditions=conditions), Failure)
        believed = e.scene.objects["cup_src"].spec.radius
        nudge = trial.events["displace"]
        e.backend.displace("cup_src", nudge["dx"], nudge["dy"])
        res = e.runtime.invoke("pick", {"object": "cup_src"})
        assert res.ok, res.failure  # grasped on the belief it kept (a 1.5 cm nudge is within the open fingers)
        look = res.reobserved
        assert look is not None and look["before"] and look["not_itself_mm"]["cup_src"] > 50, look
        held = e.scene.held
        assert held is not None and held.object_id == "cup_src"
        truth = next(o for o in trial.world["objects"] if o["id"] == "cup_src")["radius"]
        # What the hand then measured across the cup revised the belief: the true cup, not the fused segment.
        assert abs(e.scene.objects["cup_src"].spec.radius - truth) < abs(believed - truth) + 0.003


def test_a_look_at_another_size_is_not_taken_unless_the_belief_was_the_odd_one():
    """The rule on its own: the scene file states cup_A's radius; a look is taken within 10 mm of the belief, or
    within 10 mm of the stated size when the belief strays from it (a first look that was itself a fused segment)."""
    with Engine(SCENES / "t1.yaml", audit_log=False) as e:
        stated = e.scene.objects["cup_A"].spec.radius
        base = e.scene.description

        def scene(r: float):
            objects = [o.model_copy(update={"radius": r}) if o.id == "cup_A" else o for o in base.objects]
            return base.model_copy(update={"objects": objects})

        assert e._not_itself(scene(stated + 0.004), scene(stated)) == {}  # the camera's own noise
        assert e._not_itself(scene(stated + 0.030), scene(stated)) == {"cup_A": 30.0}  # fused with a neighbour
        assert e._not_itself(scene(stated), scene(stated + 0.030)) == {}  # the belief was the odd one
        assert e._not_itself(scene(stated - 0.020), scene(stated + 0.030)) == {"cup_A": -50.0}  # both odd
