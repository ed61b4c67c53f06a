"""The MuJoCo physics backend: verified trajectories run on a simulated UF850 with a force-limited gripper.

The arm's servos track every verified sample (position reference plus its velocity, at the
simulation's own 2 ms step, linearly interpolated between the 10 ms samples). The gripper closes
with a limited force and holds the object by contact friction only (no weld, no teleport): if it
slips, it slips. Material flows by itself under the chosen material model. After each execution
the backend reports what the simulation did (`Feedback`): grasps held or not, drops, releases,
where the material went, unplanned contacts of the arm, and the tracking error.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.backends.base import (
    Backend,
    DropEvent,
    ExecutionResult,
    Feedback,
    GraspCheck,
    ReleaseCheck,
)
from bt_pour.backends.mujoco.materials import MaterialModel, make_material_model, material_model_class
from bt_pour.backends.mujoco.model import physics_settings
from bt_pour.backends.mujoco.sim import Simulation
from bt_pour.backends.outcome import SourceState, WorldState, planned_world
from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode
from bt_pour.motion.path import GripperEvent, PourEvent
from bt_pour.robot.spec import SAFE_Q
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import VerifiedTrajectory

LOST_AFTER_S = 0.1  # both pads off the object this long while carrying: it was dropped
SETTLE_S = 0.15  # hold at the end of every trajectory: the arm and what it moved come to rest


class MujocoBackend(Backend):
    """Physics backend over MuJoCo (CPU, headless)."""

    name = "mujoco"

    def __init__(
        self,
        q0: np.ndarray | None = None,
        material_model: str = "reduced",
        video: str | None = None,
        realtime: float = 0.0,
        seed: int = 0,
        settings: dict[str, Any] | None = None,
        video_fps: float = 25.0,
        world: PlanningScene | None = None,
        physics: dict[str, Any] | None = None,
    ) -> None:
        super().__init__()
        self.q0 = np.array(SAFE_Q if q0 is None else q0, dtype=float)
        self.material_name = material_model
        self.settings = settings or physics_settings(physics)
        # The world as it really is, when it differs from the scene the robot starts from (an evaluation world:
        # true fills, sizes, an obstacle parked out of sight); None: the world is that scene.
        self.true_world = world
        self.seed = seed
        self.realtime = realtime
        self.sim: Simulation | None = None
        self.material: MaterialModel | None = None
        self.video_path = video
        self.video_fps = video_fps
        self.recorder: Any = None
        self.start_poses: dict[str, pin.SE3] = {}
        self.picked_from: dict[str, pin.SE3] = {}  # where each object stood in the world when it was last grasped
        self._spot_before_grasp: dict[str, pin.SE3] = {}  # every object's pose as the current motion began
        self.world_source: PlanningScene | None = None
        self.wall_s = 0.0  # wall time spent simulating
        self.sim_s = 0.0  # simulated time
        self.contacts_seen: list[dict[str, Any]] = []

    # -- world -------------------------------------------------------------------------------------
    def bind_scene(self, scene: PlanningScene) -> None:
        """Build the simulated world from a scene (the ground truth: its object poses) and reset the arm.

        Called for a new world (the runtime's start, `setup_scene`). A planning scene that changes
        identity later (a perceived scene, a re-observation) is a new belief about the same world:
        the world is not rebuilt from it.
        """
        if self.true_world is not None:
            scene, self.true_world = self.true_world, None  # the first world only; a set-up later builds its own
        self.sim = Simulation(scene, self.q0, self.settings)
        self.world_source = scene.copy()
        self.material = make_material_model(self.material_name, self.settings, self.seed)
        self.material.bind(self.sim)
        self.start_poses = {oid: self.sim.object_pose(oid) for oid in scene.objects}
        self.picked_from = {}
        self.contacts_seen = []
        if self.video_path and self.recorder is None:
            from bt_pour.backends.mujoco.render import VideoRecorder

            self.recorder = VideoRecorder(self.video_path, self.video_fps)

    def _ensure(self, scene: PlanningScene) -> Simulation:
        if self.sim is None:
            self.bind_scene(scene)
        return self.sim

    def world_scene(self) -> PlanningScene | None:
        """The simulated world as it stands now (every object at its simulated pose: what a camera sees), or None."""
        if self.world_source is None:
            return None
        scene = self.world_source.copy()
        if self.sim is not None:
            for oid, st in scene.objects.items():
                st.pose = self.sim.object_pose(oid)
        return scene

    def displace(self, object_id: str, dx: float, dy: float) -> None:
        """Move an object in the simulated world only (tests: the world differs from the planning scene), with what
        it holds: a nudged mug takes its eggs along (left behind, they would be inside its wall and tip it over)."""
        import mujoco

        sim = self.sim
        m = sim.model
        bodies = [sim.body[object_id], *self._held_by(object_id)]
        for b in bodies:
            adr = m.jnt_qposadr[m.body_jntadr[b]]
            sim.data.qpos[adr : adr + 2] += (dx, dy)
        mujoco.mj_forward(sim.model, sim.data)
        sim.hold(sim.arm_state(), 0.1)

    def _held_by(self, object_id: str) -> list[int]:
        """The free material bodies (rigid pieces, particles; whichever source they came from) inside an object's
        proxy now: within its radius of its axis and its height (and 2 cm) of its pose, so what a pour moved into
        another vessel goes with that one."""
        import mujoco

        sim, m = self.sim, self.sim.model
        spec = self.world_source.objects[object_id].spec if self.world_source is not None else None
        if spec is None or spec.radius is None:
            return []
        base = sim.object_pose(object_id).translation
        out = []
        for b in range(m.nbody):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) or ""
            if not name.startswith(("material/", "particle/")) or m.body_jntnum[b] == 0:
                continue
            p = sim.data.xpos[b]
            if math.dist(p[:2], base[:2]) < float(spec.radius) and abs(p[2] - base[2]) <= spec.height + 0.02:
                out.append(b)
        return out

    def place_object(self, object_id: str, x: float, y: float) -> None:
        """Set an object down at (x, y) on the table in the simulated world only (an evaluation's event: someone
        puts a bottle in the way). A fixed obstacle is moved as a body; a free one by its joint."""
        sim = self.sim
        b = sim.body[object_id]
        import mujoco

        z = self.world_source.table_height if self.world_source is not None else 0.0
        if sim.model.body_jntnum[b] == 0:
            sim.model.body_pos[b] = (x, y, z)
        else:
            adr = sim.model.jnt_qposadr[sim.model.body_jntadr[b]]
            sim.data.qpos[adr : adr + 3] = (x, y, z)
        mujoco.mj_forward(sim.model, sim.data)
        sim.hold(sim.arm_state(), 0.05)

    # -- Backend -----------------------------------------------------------------------------------
    def joint_state(self) -> np.ndarray:
        """Measured arm joints (the start configuration before the world exists)."""
        return self.sim.arm_state() if self.sim is not None else self.q0.copy()

    def set_gripper(self, width: float) -> None:
        """Drive the fingers to a gap and wait for them (0.6 s of simulated time)."""
        if self.sim is None:
            return
        self.sim.command_gap(width)
        self.sim.hold(self.sim.arm_state(), 0.6)

    def close(self) -> None:
        """Finish the video, if one is being written."""
        if self.recorder is not None:
            self.recorder.close()
            self.recorder = None

    def execute(
        self,
        vt: VerifiedTrajectory,
        scene: PlanningScene,
        progress: Callable[[float, float], None] | None,
        cancel: CancelToken,
    ) -> ExecutionResult:
        """Track the samples at the simulation's step; close, carry, release and pour physically."""
        sim = self._ensure(scene)
        broken = sim.instability()
        if broken is not None:
            return self._unstable(broken, 0.0, Feedback(measured_by="MuJoCo simulation (unstable)"))
        for oid in scene.objects:
            if oid not in sim.body:  # a perceived scene's name: the world's object nearest where it believes it is
                sim.alias[oid] = self._world_id(oid, scene)
        mat = self.material
        traj = vt.trajectory
        dt = traj.dt
        # Where everything stands as this motion begins: an object grasped in it was picked from there.
        self._spot_before_grasp = {oid: sim.object_pose(oid) for oid in sim.body}
        sub = max(1, int(round(dt / sim.model.opt.timestep)))
        g = self.settings["gripper"]
        fb = Feedback(measured_by=f"MuJoCo simulation ({mat.name} material)")
        starts = {s.i0: s for s in traj.segments if s.kind == "gripper" and isinstance(s.event, GripperEvent)}
        ends = {s.i1: s for s in traj.segments if s.event is not None}
        pour_segs = [s for s in traj.segments if s.kind == "pour"]
        pour_event = next((s.event for s in traj.segments if isinstance(s.event, PourEvent)), None)
        ramp: tuple[int, int, float, float] | None = None  # (k0, k1, gap0, gap1)
        pending_grasp: dict[str, Any] | None = None
        pending_release: list[tuple[str, pin.SE3 | None, str | None]] = []
        allowed: set[str] = set()  # objects the hand may touch now (being grasped, held, just released)
        if scene.held is not None:
            allowed.add(sim.resolve(scene.held.object_id))
            pending_grasp = self._grasp_state(scene.held.object_id, scene.held.opening, carried=True)
        releasing = False
        lost_for = 0
        max_err = 0.0
        t_wall0 = time.perf_counter()
        sim_t0 = sim.t
        next_frame = sim.t
        stage_of = _stage_lookup(traj)
        for k in range(len(traj.t)):
            if cancel.cancelled:
                return self._stopped(k, traj, cancel, fb, max_err)
            seg = starts.get(k)
            if seg is not None:
                ev = seg.event
                gap1 = max(0.0, ev.width - float(g["close_margin"])) if ev.action == "close" else ev.width
                ramp = (seg.i0, seg.i1, sim.commanded_gap(), gap1)
                if ev.action == "close" and ev.object_id:
                    allowed.add(sim.resolve(ev.object_id))
                releasing = ev.action == "open"
            if pour_event is not None and pour_segs and k == pour_segs[0].i0:
                mat.before_pour(sim, sim.resolve(pour_event.source), sim.resolve(pour_event.target))
            q_next = traj.q[min(k + 1, len(traj.t) - 1)]
            qd_next = traj.qd[min(k + 1, len(traj.t) - 1)]
            for j in range(sub):
                a = (j + 1) / sub
                sim.servo(traj.q[k] + a * (q_next - traj.q[k]), traj.qd[k] + a * (qd_next - traj.qd[k]))
                if ramp is not None:
                    k0, k1, g0, g1 = ramp
                    u = min(1.0, (k + a - k0) / max(1, k1 - k0 - 1))
                    sim.command_gap(g0 + u * (g1 - g0))
                sim.step()
                mat.substep(sim)
            mat.update(sim, dt)
            broken = sim.instability()
            if broken is not None:
                return self._unstable(broken, float(traj.t[k]), fb)
            max_err = max(max_err, float(np.max(np.abs(sim.arm_state() - q_next))))
            self._watch_contacts(sim, allowed, stage_of(k), fb)
            if self.recorder is not None and sim.t >= next_frame:
                self.recorder.frame(sim)
                next_frame += 1.0 / self.video_fps
            # Carrying: the object must stay between the pads.
            if pending_grasp is not None and pending_grasp.get("attached") and not releasing:
                forces = sim.pad_contact(pending_grasp["object"])
                lost_for = lost_for + 1 if min(forces.values()) <= 0.0 else 0
                self._track_slip(sim, pending_grasp)
                if lost_for * dt >= LOST_AFTER_S and scene.held is not None:
                    return self._dropped(k, traj, scene, sim, pending_grasp, stage_of(k), fb, max_err)
            end = ends.get(k)
            if end is not None:
                ev = end.event
                if isinstance(ev, GripperEvent) and ev.action == "close" and ev.object_id:
                    opening = ramp[2] if ramp is not None else float(g["stroke"])
                    ramp = None
                    pending_grasp = self._close_check(sim, scene, ev, fb)
                    if not pending_grasp["attached"]:
                        return self._release_failed_grasp(k, traj, scene, opening, fb, max_err)
                elif isinstance(ev, GripperEvent) and ev.action == "open":
                    ramp = None
                    if scene.held is not None:
                        pending_release.append((scene.held.object_id, ev.object_pose, ev.inside))
                        ev.apply(scene)
                    else:
                        scene.set_gripper(ev.width)
                    pending_grasp = None
                    releasing = False
                elif isinstance(ev, GripperEvent):
                    ramp = None
                    scene.set_gripper(ev.width)
                # A PourEvent is booked from the measurement at the end of the trajectory.
            if self.realtime > 0:
                lag = (sim.t - sim_t0) / self.realtime - (time.perf_counter() - t_wall0)
                if lag > 0 and cancel.wait(lag):
                    continue
            if progress is not None and k % 100 == 0:
                progress(float(traj.t[k]), traj.duration)
        sim.hold(traj.q[-1], SETTLE_S)
        self._finish(sim, scene, fb, pending_grasp, pending_release, pour_event)
        broken = sim.instability()
        if broken is not None:
            return self._unstable(broken, traj.duration, fb)
        fb.max_tracking_error_rad = max_err
        fb.held_object = scene.held.object_id if scene.held is not None else None
        fb.finger_gap_m = sim.finger_gap()
        if scene.held is not None:
            oid = scene.held.object_id
            fb.payload_kg = round(max(0.0, sim.pad_load(oid)) / 9.81, 4)
            rel = sim.tcp_pose().actInv(sim.object_pose(oid))
            fb.held_in_tcp = [*np.round(rel.translation, 5).tolist(), *np.round(pin.log3(rel.rotation), 5).tolist()]
        self.wall_s += time.perf_counter() - t_wall0
        self.sim_s += sim.t - sim_t0
        return ExecutionResult(True, traj.duration, sim.arm_state(), feedback=fb)

    def labels(self) -> dict[str, str]:
        """Which material model judged the pours, and whether it is independent of the planner's flow model."""
        model = material_model_class(self.material_name)
        return {"judge": f"{model.name} material: {model.judge}"}

    def measure_world(
        self,
        scene: PlanningScene,
        start_scene: PlanningScene,
        pours: list[tuple[str, str]],
        places: list[tuple[str, str]],
    ) -> WorldState:
        """The trial's end state as simulated: material by where it is, sources by where they stand."""
        mat = self.material
        judged = f"{mat.name} material: {mat.judge}" if mat else "no material model"
        world = WorldState(f"MuJoCo simulation ({judged})")
        sim = self.sim
        if sim is None:
            return planned_world(scene, start_scene, pours, places, "nothing simulated yet")
        # A perceived scene names objects its own way: each id is the world's object nearest where the
        # planning scene (at the start) put it.
        ids = {oid: self._world_id(oid, start_scene) for pair in [*pours, *places] for oid in pair}
        if any(a != b for a, b in ids.items()):
            world.measured_by += ", objects matched to the world by position: " + ", ".join(
                f"{a}={b}" for a, b in ids.items() if a != b
            )
        pours = [(ids[a], ids[b]) for a, b in pours]
        places = [(ids[a], ids[b]) for a, b in places]
        for src, tgt in pours:
            m = self.material.measure(sim, src, tgt)
            if m is not None:
                world.pours.append(m)
        for oid in dict.fromkeys([s for s, _ in pours]):
            # Its spot is where it stood when the robot picked it up (the world may have moved it before that).
            p0, p1 = self.picked_from.get(oid, self.start_poses[oid]), sim.object_pose(oid)
            off = float(np.linalg.norm(p1.translation[:2] - p0.translation[:2]))
            in_hand = max(sim.pad_contact(oid).values()) > 0.0
            world.sources.append(SourceState(oid, sim.tilt_deg(oid), off, in_hand))
        for oid, tgt in places:
            where = self.material.container_at(sim, sim.object_pose(oid).translation + np.array([0, 0, 0.01]))
            world.placed[oid] = tgt if where == tgt else None
        world.unplanned_contacts = list(self.contacts_seen)
        return world

    def _world_id(self, oid: str, scene: PlanningScene) -> str:
        """The world's id of an object the planning scene names (itself, or the nearest world object)."""
        if oid in self.sim.body:
            return oid
        if oid in self.sim.alias:
            return self.sim.alias[oid]
        where = scene.objects[oid].pose.translation[:2] if oid in scene.objects else np.zeros(2)
        return min(self.start_poses, key=lambda w: float(np.linalg.norm(self.start_poses[w].translation[:2] - where)))

    # -- checks ------------------------------------------------------------------------------------
    def _grasp_state(self, oid: str, expected: float, carried: bool = False) -> dict[str, Any]:
        sim = self.sim
        tcp, obj = sim.tcp_pose(), sim.object_pose(oid)
        return {
            "object": oid,
            "expected": expected,
            "attached": True,
            "carried": carried,
            "rel": tcp.actInv(obj),
            "tcp_z": float(tcp.translation[2]),
            "obj_z": float(obj.translation[2]),
            "slip_deg": 0.0,
            "slip_m": 0.0,
            "t": sim.t,
        }

    def _track_slip(self, sim: Simulation, st: dict[str, Any]) -> None:
        rel = sim.tcp_pose().actInv(sim.object_pose(st["object"]))
        d = st["rel"].actInv(rel)
        st["slip_deg"] = max(st["slip_deg"], math.degrees(float(np.linalg.norm(pin.log3(d.rotation)))))
        st["slip_m"] = max(st["slip_m"], float(np.linalg.norm(d.translation)))

    def _close_check(self, sim: Simulation, scene: PlanningScene, ev: GripperEvent, fb: Feedback) -> dict[str, Any]:
        """After closing: held iff both pads press on the object and the gap is a width the object can have.

        The object's width is the planned one within the uncertainty its source states (perception: its
        bound on a perceived radius; a scene file: none) and the pads' own tolerance; a gap outside that
        range means the fingers rest on something else, or on an edge of it.
        """
        gap = sim.finger_gap()
        forces = sim.pad_contact(ev.object_id)
        g = self.settings["gripper"]
        closed = float(g["closed_gap"])
        spec = scene.objects[ev.object_id].spec
        tol = 2 * float(spec.size_uncertainty) + float(g["width_tolerance"])
        lo, hi = ev.width - tol, ev.width + tol
        mm = 1000.0
        free = [side for side, f in forces.items() if f <= 0.0]
        if gap <= closed:
            reason = f"the fingers closed on nothing (gap {gap * mm:.1f} mm, closed below {closed * mm:.1f} mm)"
        elif free:
            reason = f"the {' and '.join(free)} pad{'s' if len(free) > 1 else ''} not on {ev.object_id}" + (
                f" (gap {gap * mm:.1f} mm)"
            )
        elif gap > hi:
            reason = (
                f"the fingers stopped at {gap * mm:.1f} mm, wider than {ev.object_id} can be "
                f"({ev.width * mm:.1f} +- {tol * mm:.1f} mm): they rest on something else"
            )
        elif gap < lo:
            reason = (
                f"the fingers closed to {gap * mm:.1f} mm, narrower than {ev.object_id} can be "
                f"({ev.width * mm:.1f} +- {tol * mm:.1f} mm): they hold an edge of it, not its body"
            )
        else:
            ev.apply(scene)
            world_id = sim.resolve(ev.object_id)
            self.picked_from[world_id] = self._spot_before_grasp.get(world_id, sim.object_pose(world_id))
            return self._grasp_state(ev.object_id, ev.width)
        scene.set_gripper(gap)
        fb.grasps.append(
            GraspCheck(
                ev.object_id,
                False,
                gap,
                ev.width,
                sim.t,
                {
                    "pad_force_n": {k: round(v, 2) for k, v in forces.items()},
                    "width_range_m": [round(lo, 4), round(hi, 4)],
                    "closed_on_nothing": gap <= closed,
                    "reason": reason,
                },
            )
        )
        return {"object": ev.object_id, "attached": False}

    def _release_failed_grasp(
        self, k: int, traj: Any, scene: PlanningScene, opening: float, fb: Feedback, max_err: float
    ) -> ExecutionResult:
        """A close that did not grasp: open the fingers where the arm is, before anything else moves, back out
        along the approach it came in on, and stop.

        Lifting on would carry whatever the fingers touch (a cup judged not held may still be pinched) into
        motion planned for an empty hand; staying would leave the open fingers round the object, where no plan
        can start. The way out is the approach's own verified samples run backwards (every configuration of it
        was verified on this scene, with the fingers open as wide). The skill check names the failed grasp.
        """
        sim = self.sim
        sim.command_gap(opening)
        sim.hold(sim.arm_state(), 0.6)
        scene.set_gripper(sim.finger_gap())
        back = [seg for seg in traj.segments if seg.i1 <= k and seg.kind == "cartesian"]
        t_back = 0.0
        if back:
            seg = back[-1]  # the approach: the last Cartesian segment before the close
            sub = max(1, int(round(traj.dt / sim.model.opt.timestep)))
            for j in range(seg.i1, seg.i0 - 1, -1):
                for _ in range(sub):
                    sim.servo(traj.q[j], -traj.qd[j])
                    sim.step()
                    self.material.substep(sim)
                self.material.update(sim, traj.dt)
                t_back += traj.dt
            sim.hold(traj.q[seg.i0], SETTLE_S)
        fb.max_tracking_error_rad = max_err
        fb.held_object = None
        fb.finger_gap_m = sim.finger_gap()
        return ExecutionResult(False, float(traj.t[k]) + t_back, sim.arm_state(), None, fb)

    def _finish(
        self,
        sim: Simulation,
        scene: PlanningScene,
        fb: Feedback,
        grasp: dict[str, Any] | None,
        releases: list[tuple[str, pin.SE3 | None, str | None]],
        pour_event: PourEvent | None,
    ) -> None:
        """Checks that need the whole motion: held after the lift, where released objects rest, the pour."""
        if grasp is not None and grasp.get("attached") and not grasp.get("carried"):
            oid = grasp["object"]
            forces = sim.pad_contact(oid)
            gap = sim.finger_gap()
            rise_hand = sim.tcp_pose().translation[2] - grasp["tcp_z"]
            rise_obj = sim.object_pose(oid).translation[2] - grasp["obj_z"]
            lifted = rise_hand < 0.02 or rise_obj >= 0.5 * rise_hand
            pressed = min(forces.values()) > 0.0 and gap > float(self.settings["gripper"]["closed_gap"])
            held = pressed and lifted
            fb.grasps.append(
                GraspCheck(
                    oid,
                    held,
                    gap,
                    grasp["expected"],
                    sim.t,
                    {
                        "pad_force_n": {k: round(v, 2) for k, v in forces.items()},
                        "hand_rise_m": round(float(rise_hand), 4),
                        "object_rise_m": round(float(rise_obj), 4),
                        "slip_deg": round(grasp["slip_deg"], 2),
                        "slip_m": round(grasp["slip_m"], 4),
                        **(
                            {}
                            if held
                            else {
                                "reason": (
                                    f"it stayed behind while the hand rose {100 * rise_hand:.1f} cm "
                                    f"(it rose {100 * rise_obj:.1f} cm)"
                                    if pressed
                                    else "it left the pads while the hand rose"
                                )
                            }
                        ),
                    },
                )
            )
            if not held and scene.held is not None and scene.held.object_id == oid:
                scene.detach(scene.held.picked_from or scene.objects[oid].pose, opening=gap)
        elif grasp is not None and grasp.get("carried") and scene.held is not None:
            fb.grasps.append(
                GraspCheck(
                    grasp["object"],
                    True,
                    sim.finger_gap(),
                    grasp["expected"],
                    sim.t,
                    {"carried": True, "slip_deg": round(grasp["slip_deg"], 2), "slip_m": round(grasp["slip_m"], 4)},
                )
            )
        for oid, planned, _inside in releases:
            pose = sim.object_pose(oid)
            offset = None
            if planned is not None:
                offset = float(np.linalg.norm(pose.translation[:2] - planned.translation[:2]))
            forces = sim.pad_contact(oid)
            fb.releases.append(ReleaseCheck(oid, sim.tilt_deg(oid), offset, max(forces.values()) <= 0.0, sim.t))
        if pour_event is not None:
            m = self.material.measure(sim, sim.resolve(pour_event.source), sim.resolve(pour_event.target))
            if m is not None:
                fb.pours.append(m)
                # Book what the simulation measured (one pour per source): the target gets what landed in
                # it, the source keeps what stayed in it, the rest is gone (spilled).
                fill0 = scene.objects[pour_event.source].spec.fill
                if fill0 > 0:
                    scene.transfer(pour_event.source, pour_event.target, min(1.0, m.in_target))
                    scene.set_fill(pour_event.source, fill0 * m.left_in_source)

    def _watch_contacts(self, sim: Simulation, allowed: set[str], stage: str, fb: Feedback) -> None:
        """Record the first contact of each arm part with anything but the object it is handling."""
        seen = {(c["robot_geom"], c["with"]) for c in self.contacts_seen}
        import mujoco

        for g1, g2, f in sim.contacts():
            for a, b in ((g1, g2), (g2, g1)):
                if not sim.robot_geom[a] or sim.robot_geom[b]:
                    continue
                other = sim.owner[b] or "material"
                if other in allowed or other == "material" or f <= 0.0:
                    continue
                key = (mujoco.mj_id2name(sim.model, mujoco.mjtObj.mjOBJ_GEOM, a), other)
                if key in seen:
                    continue
                seen.add(key)
                rec = {
                    "robot_geom": key[0],
                    "with": other,
                    "t": round(sim.t, 3),
                    "stage": stage,
                    "force_n": round(f, 2),
                }
                self.contacts_seen.append(rec)
                fb.unplanned_contacts.append(rec)

    # -- early ends --------------------------------------------------------------------------------
    def _dropped(
        self,
        k: int,
        traj: Any,
        scene: PlanningScene,
        sim: Simulation,
        grasp: dict[str, Any],
        stage: str,
        fb: Feedback,
        max_err: float,
    ) -> ExecutionResult:
        """The object fell out of the hand: stop here, let it land, tell the scene the hand is empty."""
        oid = grasp["object"]
        sim.hold(sim.arm_state(), 0.5)
        believed = sim.tcp_pose() * scene.held.tcp_to_object
        scene.detach(believed, opening=sim.finger_gap())
        ev = DropEvent(
            oid,
            float(traj.t[k]),
            stage,
            {"finger_gap_m": round(sim.finger_gap(), 4), "slip_deg": round(grasp["slip_deg"], 2)},
        )
        fb.drops.append(ev)
        fb.max_tracking_error_rad = max_err
        fb.held_object = None
        fb.finger_gap_m = sim.finger_gap()
        failure = Failure(
            code=FailureCode.ObjectDropped,
            stage=f"{self.name} backend: {stage}",
            message=f"{oid} left the hand while it was carried; the arm stopped",
            evidence={"object": oid, "t": round(float(traj.t[k]), 3)},
        )
        return ExecutionResult(False, float(traj.t[k]), sim.arm_state(), failure, fb)

    def fault(self) -> Failure | None:
        """An InternalError once the simulation has blown up (it stays invalid), else None."""
        what = self.sim.instability() if self.sim is not None else None
        return None if what is None else self._unstable_failure(what, self.sim.t)

    def _unstable_failure(self, what: str, t: float) -> Failure:
        return Failure(
            code=FailureCode.InternalError,
            stage=f"{self.name} backend",
            message=f"{what}; the simulated world is no longer valid, so this run says nothing about the robot",
            evidence={"t": round(t, 3)},
        )

    def _unstable(self, what: str, t: float, fb: Feedback) -> ExecutionResult:
        """The simulation blew up: an internal error, never a robot failure; every later motion is refused too."""
        return ExecutionResult(False, t, self.sim.arm_state(), self._unstable_failure(what, t), fb)

    def _stopped(self, k: int, traj: Any, cancel: CancelToken, fb: Feedback, max_err: float) -> ExecutionResult:
        """A stop: the servos hold where the arm is; nothing more moves."""
        sim = self.sim
        q = sim.arm_state()
        sim.hold(q, 0.05)
        res = self.stopped_result(float(traj.t[k]), sim.arm_state(), cancel)
        fb.max_tracking_error_rad = max_err
        res.feedback = fb
        return res


def _stage_lookup(traj: Any) -> Callable[[int], str]:
    bounds = [(s.i0, s.i1, s.stage) for s in traj.segments]

    def stage_at(k: int) -> str:
        for i0, i1, name in bounds:
            if i0 <= k <= i1:
                return name
        return "trajectory"

    return stage_at
