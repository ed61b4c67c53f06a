"""Physics backend benchmarks: trial times per material model, and the two material models compared.

Run: .venv/bin/python bench/bench_physics.py [--runs 5] [--grid] [--out bench/results_physics.md]

* trials: a T1 trial (pick -> safe pose -> move_to_pour -> pour -> safe pose -> place, as the canonical
  tree calls them) and a T3 trial (the water, the beans and the eggs poured in turn in one world) on
  the MuJoCo backend with the reduced-order material model, median of --runs; the same T1 on the
  kinematic backend (the default must not get slower); one T1 with MuJoCo particles (wall time,
  simulated time, real-time factor, particle count, solver).
* grid (--grid): the same tilt-and-hold of a source cup about its lip, driven kinematically in a
  world of two cups, with both material models, over a grid of pour geometries (lip height above
  the target's rim, lip inset from the target's axis, fill, target radius): fraction in the target.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import platform
import statistics
import time
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from bt_pour.backends.kinematic import KinematicBackend
from bt_pour.backends.mujoco.backend import MujocoBackend
from bt_pour.backends.mujoco.materials import make_material_model
from bt_pour.backends.mujoco.model import physics_settings
from bt_pour.backends.mujoco.sim import Simulation
from bt_pour.backends.outcome import measure_world, trial_outcome
from bt_pour.motion.pour import _smooth_lip_table, pour_plan, tilted
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.resources import SHIPPED_POURS
from bt_pour.robot.spec import SAFE_Q
from bt_pour.scene.description import parse_scene
from bt_pour.scene.planning_scene import PlanningScene

ROOT = Path(__file__).resolve().parents[1]


def machine() -> str:
    cpu = "unknown CPU"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    import os

    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, MuJoCo {mujoco.__version__}"


def pour_calls(source: str, target: str) -> list[tuple[str, dict]]:
    return [
        ("pick", {"object": source}),
        ("go_to_safe_pose", {}),
        ("move_to_pour", {"target": target}),
        ("pour", {"target": target}),
        ("go_to_safe_pose", {}),
        ("place", {}),
    ]


def trial(scene: str, pours: list[tuple[str, str]], backend_factory, seed: int = 0) -> dict:
    """One trial: wall time, simulated time, outcome."""
    sc = PlanningScene.load(ROOT / "scenes" / f"{scene}.yaml")
    start = sc.copy()
    be = backend_factory()
    rt = ToolRuntime(sc, be, seed=seed)
    t0 = time.perf_counter()
    ok = True
    pour_s = 0.0  # planned motion of the pour calls
    for src, tgt in pours:
        for tool, args in pour_calls(src, tgt):
            res = rt.call(tool, args)
            if tool == "pour":
                pour_s += float((res.get("summary") or {}).get("duration_s") or 0.0)
            if not res["ok"]:
                ok = False
                break
    wall = time.perf_counter() - t0
    out = trial_outcome(measure_world(be, rt.scene, start, pours))
    return {
        "wall": wall,
        "sim": getattr(be, "sim_s", 0.0),
        "sim_wall": getattr(be, "wall_s", 0.0),
        "ok": ok and out.success,
        "pour_s": pour_s,
        "fractions": [round(p.in_target, 4) for p in out.world.pours],
        "spilled": [round(p.spilled, 4) for p in out.world.pours],
        "broken": [p.broken for p in out.world.pours],
        "particles": be.material.particle_count() if hasattr(getattr(be, "material", None), "particle_count") else 0,
    }


def bench_trials(runs: int) -> list[str]:
    lines = [
        "| trial | backend, material | runs | wall median (s) | simulated (s) | real-time factor | in target | ok |"
    ]
    lines.append("|---|---|---|---|---|---|---|---|")
    cases = [
        ("T1", "t1", [("cup_A", "cup_B")]),
        ("T3", "t3", [("cup_water", "cup_target"), ("cup_beans", "bowl_big"), ("mug_eggs", "bowl_big")]),
    ]
    for label, scene, pours in cases:
        rs = [trial(scene, pours, lambda: MujocoBackend(material_model="reduced"), seed=k) for k in range(runs)]
        med = statistics.median(r["wall"] for r in rs)
        sim = statistics.median(r["sim"] for r in rs)
        rtf = sim / statistics.median(r["sim_wall"] for r in rs)
        frac = ", ".join(f"{min(r['fractions'][i] for r in rs):.3f}" for i in range(len(pours)))
        ok = sum(r["ok"] for r in rs)
        lines.append(
            f"| {label} | mujoco, reduced-order | {runs} | {med:.2f} | {sim:.1f} | {rtf:.1f} | min {frac} | "
            f"{ok}/{runs} |"
        )
        print(lines[-1], flush=True)
    rs = [trial("t1", [("cup_A", "cup_B")], lambda: KinematicBackend(), seed=k) for k in range(runs)]
    lines.append(
        f"| T1 | kinematic (default) | {runs} | {statistics.median(r['wall'] for r in rs):.2f} | - | - | planned | "
        f"{sum(r['ok'] for r in rs)}/{runs} |"
    )
    print(lines[-1], flush=True)
    r = trial("default", [("cup_water", "cup_red")], lambda: MujocoBackend(material_model="particles"))
    s = physics_settings()
    lines.append(
        f"| T1 (default scene) | mujoco, particles ({r['particles']} spheres) | 1 | {r['wall']:.1f} | {r['sim']:.1f} | "
        f"{r['sim'] / r['sim_wall']:.2f} | {r['fractions'][0]:.3f} | {int(r['ok'])}/1 |"
    )
    print(lines[-1], flush=True)
    sol = s["solver"]
    lines.append("")
    lines.append(
        f"Solver: timestep {sol['timestep']} s, {sol['integrator']}, {sol['cone']} cones, impratio {sol['impratio']}, "
        f"noslip {sol['noslip_iterations']}, {sol['solver_rigid']} (rigid) / {sol['solver_particles']} (particles), "
        f"sleeping islands {'on' if sol.get('sleep') else 'off'}; particles: liquid r >= "
        f"{s['materials']['particles']['liquid']['radius'] * 1000:.0f} mm, at most "
        f"{s['materials']['particles']['liquid']['max_count']}."
    )
    return lines


def bench_scenes(models: tuple[str, ...], seeds: int = 1) -> list[str]:
    """Every shipped pour, canonical calls, on the MuJoCo backend in each material model, over `seeds` seeds.

    A cell: the fraction in the target (lowest over the seeds, and the highest if they differ), the most
    spilled, eggs broken, the pour call's planned motion, the wall time of one trial.
    """
    head = "| scene | source -> target | material | " + " | ".join(f"{m}: in target" for m in models) + " |"
    lines = [f"{seeds} seed(s) per cell (the runtime's and the backend's seed).", "", head]
    lines.append("|---|---|---|" + "---|" * len(models))
    for scene, src, tgt in SHIPPED_POURS:
        cells = []
        material = PlanningScene.load(ROOT / "scenes" / f"{scene}.yaml").objects[src].spec.material
        for m in models:
            rs = [
                trial(scene, [(src, tgt)], lambda m=m, k=k: MujocoBackend(material_model=m, seed=k), seed=k)
                for k in range(seeds)
            ]
            fr = [r["fractions"][0] if r["fractions"] else float("nan") for r in rs]
            lo, hi = f"{100 * min(fr):.1f} %", f"{100 * max(fr):.1f} %"
            span = lo if lo == hi else f"{lo}-{hi}"
            spilled = max(r["spilled"][0] if r["spilled"] else 0.0 for r in rs)
            broken = f", {max(r['broken'][0] for r in rs)} broken" if material == "eggs" else ""
            failed = sum(not r["ok"] for r in rs)
            pour_s, wall = statistics.median(r["pour_s"] for r in rs), statistics.median(r["wall"] for r in rs)
            cells.append(
                f"{span}{broken}, spilled <= {100 * spilled:.1f} %; pour {pour_s:.1f} s ({wall:.0f} s wall)"
                + (f" {failed} FAILED" if failed else "")
            )
        lines.append(f"| {scene} | {src} -> {tgt} | {material} | " + " | ".join(cells) + " |")
        print(lines[-1], flush=True)
    return lines


# -- the two material models on a grid of pour geometries -----------------------------------------
def rig_scene(target_radius: float, fill: float) -> PlanningScene:
    """Two cups on the table: a water source and an empty target of the given radius."""
    data = {
        "name": "rig",
        "objects": [
            {"id": "src", "class": "cup", "position": [0.45, 0.15], "radius": 0.035, "height": 0.10,
             "material": "water", "fill": fill, "color": "blue"},
            {"id": "tgt", "class": "cup", "position": [0.45, -0.10], "radius": target_radius, "height": 0.10,
             "color": "white"},
        ],
    }  # fmt: skip
    return PlanningScene.from_description(parse_scene(data, "rig"))


def rig_pour(material: str, lip_height: float, inset: float, fill: float, target_radius: float) -> float:
    """Tilt the source about its lip over the target (kinematically driven), return the fraction in the target."""
    sc = rig_scene(target_radius, fill)
    settings = {**physics_settings(), "solver": {**physics_settings()["solver"], "sleep": False}}
    sim = Simulation(sc, SAFE_Q, settings)  # no sleeping: the source is moved by hand
    mat = make_material_model(material, sim.settings)
    mat.bind(sim)
    src, tgt = sc.objects["src"], sc.objects["tgt"]
    plan = pour_plan(src.spec, tgt.spec)
    plan = dataclasses.replace(plan, inset=inset, lip_low=lip_height, lip_table=())
    plan = dataclasses.replace(plan, lip_table=_smooth_lip_table(plan))
    # Upright pour pose: lip `inset` from the target's axis, toward the source; base above the rim.
    t_xy = tgt.pose.translation[:2]
    b = np.array([*(t_xy - src.pose.translation[:2]), 0.0])
    b /= np.linalg.norm(b)
    rs = src.spec.radius
    rim = tgt.top_z
    lip0 = np.array([*(t_xy - inset * b[:2]), rim + plan.lip_high])
    upright = pin.SE3(np.eye(3), lip0 - rs * b - np.array([0, 0, src.spec.height]))
    a = np.cross([0.0, 0.0, 1.0], b)
    # Time profile: as the planner does (fast to below the spill angle, then the flow model's schedule for this
    # lip, the hold until the model's flow has stopped and its margin, back upright at the fast rate).
    dt = 0.01
    w_max = math.radians(40.0)  # the planned T1 pour's fast tilt averages ~40 deg/s (45 deg in 1.2 s)
    from bt_pour.motion.pour import flow_schedule  # here: the shipped-pour rows also run against older planners

    sched = flow_schedule(plan, math.radians(60.0))
    angles = list(np.arange(0.0, plan.fast_tilt, w_max * dt))
    t_flow = np.arange(0.0, sched.time[-1], dt)
    angles += list(np.interp(t_flow, sched.time, sched.tilt)) + [plan.max_tilt]
    angles += [plan.max_tilt] * int((sched.stop_s + plan.profile.hold_margin_s) / dt)
    angles += list(np.linspace(plan.max_tilt, 0.0, int(plan.max_tilt / w_max / dt) + 2))

    def pose_at(th: float) -> pin.SE3:
        p = tilted(upright, a, lip0, th)
        drop = (lip0[2] - rim) - plan.lip_height(th)
        return pin.SE3(p.rotation, p.translation - max(0.0, drop) * np.array([0, 0, 1.0]))

    sub = int(round(dt / sim.model.opt.timestep))
    prev = pose_at(0.0)

    def place(pose: pin.SE3) -> tuple[int, int]:
        jnt = sim.model.body_jntadr[sim.body["src"]]
        qadr = sim.model.jnt_qposadr[jnt]
        q = pin.Quaternion(pose.rotation)
        sim.data.qpos[qadr : qadr + 7] = [*pose.translation, q.w, q.x, q.y, q.z]
        mujoco.mj_forward(sim.model, sim.data)
        return qadr, sim.model.jnt_dofadr[jnt]

    place(prev)
    mat.before_pour(sim, "src", "tgt")  # particles: spawned now in the upright pour pose (recompiled in place)
    qadr, vadr = place(prev)
    for th in angles:
        nxt = pose_at(th)
        v = (nxt.translation - prev.translation) / dt
        w = pin.log3(nxt.rotation @ prev.rotation.T) / dt
        for j in range(sub):
            u = (j + 1) / sub
            p = prev.translation + u * (nxt.translation - prev.translation)
            r = pin.exp3(pin.log3(nxt.rotation @ prev.rotation.T) * u) @ prev.rotation
            sim.data.qpos[qadr : qadr + 3] = p
            q = pin.Quaternion(r)
            sim.data.qpos[qadr + 3 : qadr + 7] = [q.w, q.x, q.y, q.z]
            sim.data.qvel[vadr : vadr + 3] = v
            sim.data.qvel[vadr + 3 : vadr + 6] = r.T @ w
            mujoco.mj_step(sim.model, sim.data)
            mat.substep(sim)
        mat.update(sim, dt)
        prev = nxt
    for _ in range(int(0.5 / sim.model.opt.timestep)):
        mujoco.mj_step(sim.model, sim.data)
    m = mat.measure(sim, "src", "tgt")
    rig_pour.last = mat.where_from(sim, "src")  # type: ignore[attr-defined]
    return m.in_target


def bench_grid() -> list[str]:
    lines = [
        "(Source cup driven kinematically about its lip in a two-cup world: the fast tilt at 40 deg/s, then the "
        "planner's flow schedule for this lip and inset, its hold, back upright at 40 deg/s.)",
        "",
        "| lip above rim (mm) | inset (mm) | fill | target r (mm) | reduced-order | particles | difference |",
    ]
    lines.append("|---|---|---|---|---|---|---|")
    diffs, agree, total = [], 0, 0
    for target_radius in (0.035, 0.05):
        for fill in (0.4, 0.7):
            for lip in (0.03, 0.06):
                for inset in (0.0, 0.03):
                    red = rig_pour("reduced", lip, inset, fill, target_radius)
                    par = rig_pour("particles", lip, inset, fill, target_radius)
                    diffs.append(abs(red - par))
                    total += 1
                    agree += (red >= 0.95) == (par >= 0.95)
                    lines.append(
                        f"| {lip * 1000:.0f} | {inset * 1000:.0f} | {fill} | {target_radius * 1000:.0f} | "
                        f"{red:.3f} | {par:.3f} | {red - par:+.3f} |"
                    )
                    print(lines[-1], flush=True)
    lines.append("")
    lines.append(
        f"Agreement over {total} geometries: mean |difference| {statistics.mean(diffs):.3f}, "
        f"max {max(diffs):.3f}; same verdict at the 95 % mark in {agree}/{total}."
    )
    return lines


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--grid", action="store_true", help="also compare the two material models on a grid")
    ap.add_argument("--no-trials", action="store_true")
    ap.add_argument("--scenes", action="store_true", help="every shipped pour in both material models")
    ap.add_argument("--scene-seeds", type=int, default=1, help="seeds per shipped pour and material model")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results_physics.md"))
    args = ap.parse_args()
    out = [f"# Physics benchmarks ({time.strftime('%Y-%m-%d')})", "", f"Machine: {machine()}", ""]
    if not args.no_trials:
        out += ["## Trials", "", *bench_trials(args.runs), ""]
    if args.scenes:
        out += [
            "## Every shipped pour (MuJoCo backend)",
            "",
            *bench_scenes(("reduced", "particles"), args.scene_seeds),
            "",
        ]
    if args.grid:
        out += ["## Reduced-order vs particles: fraction of the water in the target", "", *bench_grid(), ""]
    Path(args.out).write_text("\n".join(out) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
