"""bt_pour's standalone planner against its peers on one Franka Panda problem set, in one run.

50 seeded problems: the Panda of example-robot-data (`panda.urdf`, its collision meshes, `panda.srdf`)
on a table among 20 spheres; start and goal are collision-free and the straight joint-space line
between them is not (re-checked with coal every 0.005 rad). Every planner runs RRTConnect with a
10 s timeout on the same problems, timed in CPU seconds (the machine is shared):

* bt_pour: `StandalonePlanner` (OMPL RRTConnect, straight-line try, OMPL's simplifier; every state
  and edge in the compiled checker, meshes as convex hulls). Its search is lazy: RRTConnect and the
  simplifier test edges by probes, the answer's edges are then certified by distance bounds (an
  answer that cannot be is re-proven from RRTConnect's own path); once more with every edge the
  search tries certified ("every edge proven while searching");
* bare loop: OMPL RRTConnect as SimpleSetup sets it up (auto range, default motion resolution), validity =
  pinocchio + coal broad phase on the meshes, in Python; once as is and once simplified
  (`PathSimplifier.simplifyMax`, what `SimpleSetup.simplifySolution` runs);
* mplib 0.2.1 (OMPL + FCL in C++; RRTConnect, auto range, its simplifier);
* pyroboplan 1.3.1 (pure Python on pinocchio + coal; bidirectional RRT-Connect, no shortcutting: see
  `pyroboplan_planner`).

Every returned path is checked twice: certified by bt_pour's compiled checker (convex hulls, the
whole polyline proven free) and re-sampled with coal on the meshes every 0.005 rad. Path length is
reported against the straight joint-space distance. Run: bench/setup_mplib.sh &&
nice -n 10 bench/.venv-mplib/bin/python bench/vs_peers.py   (-> bench/results_peers.md)
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin
from bench_core import machine
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from bt_pour.motion.standalone import Box, Sphere, StandalonePlanner

ROOT = Path(__file__).resolve().parents[1]
ARM = [f"panda_joint{i}" for i in range(1, 8)]
FINGERS = np.array([0.02, 0.02])
RECHECK = 0.005  # rad
ou.setLogLevel(ou.LOG_NONE)


def share_dir() -> Path:
    """example-robot-data's share folder in this environment (cmeel prefix)."""
    for base in map(Path, sys.path):
        d = base / "cmeel.prefix" / "share"
        if (d / "example-robot-data" / "robots" / "panda_description").is_dir():
            return d
    raise SystemExit("example-robot-data is not installed here: run bench/setup_mplib.sh")


def obstacles(seed: int = 0, n: int = 20) -> list:
    """A table under the arm and n spheres in the reachable shell around it."""
    rng = np.random.default_rng(seed)
    out: list = [Box((0.0, 0.0, -0.03), (2.0, 2.0, 0.04))]
    while len(out) < n + 1:
        p = rng.uniform([-0.8, -0.8, 0.1], [0.8, 0.8, 1.0])
        if 0.35 < np.linalg.norm(p[:2]) < 0.8:
            out.append(Sphere(tuple(float(v) for v in p), float(rng.uniform(0.04, 0.09))))
    return out


@dataclass
class Row:
    """One planner's results over the problem set."""

    name: str
    cpu: list[float] = field(default_factory=list)
    paths: list[np.ndarray | None] = field(default_factory=list)


def problems(sp: StandalonePlanner, n: int, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Start/goal pairs free for both checkers (meshes and hulls) whose straight line collides."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        a, b = rng.uniform(sp.lower, sp.upper), rng.uniform(sp.lower, sp.upper)
        if not (sp.is_valid(a) and sp.is_valid(b)) or sp.in_collision_coal(a) or sp.in_collision_coal(b):
            continue
        if not sp.check_path(np.array([a, b]), RECHECK):
            out.append((a, b))
    return out


def bare_loop(sp: StandalonePlanner, simplify: bool) -> Callable[[np.ndarray, np.ndarray, float], np.ndarray | None]:
    """OMPL RRTConnect (auto range, default resolution), Python validity on pinocchio + coal's broad phase."""
    model, data, manager = sp.model, sp.data, sp.manager
    full = sp.q_full.copy()
    idx = sp.active_q

    def valid(s: ob.State) -> bool:
        for k, i in enumerate(idx):
            full[i] = s[k]
        return not pin.computeCollisions(model, data, manager, full, True)

    def plan(a: np.ndarray, b: np.ndarray, timeout: float) -> np.ndarray | None:
        space = ob.RealVectorStateSpace(len(idx))
        bounds = ob.RealVectorBounds(len(idx))
        for i in range(len(idx)):
            bounds.setLow(i, float(sp.lower[i]))
            bounds.setHigh(i, float(sp.upper[i]))
        space.setBounds(bounds)
        si = ob.SpaceInformation(space)
        si.setStateValidityChecker(valid)
        si.setup()
        s, g = space.allocState(), space.allocState()
        space.copyFromReals(s, a.tolist())
        space.copyFromReals(g, b.tolist())
        pdef = ob.ProblemDefinition(si)
        pdef.setStartAndGoalStates(s, g)
        rrt = og.RRTConnect(si)
        rrt.setProblemDefinition(pdef)
        rrt.setup()
        rrt.solve(timeout)
        if not pdef.hasExactSolution():
            return None
        path = pdef.getSolutionPath()
        if simplify:
            og.PathSimplifier(si).simplifyMax(path)  # what SimpleSetup.simplifySolution() runs
        return np.array([[path.getState(i)[j] for j in range(len(idx))] for i in range(path.getStateCount())])

    return plan


def mplib_planner(urdf: Path, srdf: Path, obs: list) -> Callable[[np.ndarray, np.ndarray, float], np.ndarray | None]:
    """mplib 0.2.1 on the same URDF, meshes and obstacles: OMPL RRTConnect, auto range, simplified."""
    import mplib
    from mplib.collision_detection import fcl
    from mplib.pymp import Pose

    planner = mplib.Planner(urdf=str(urdf), srdf=str(srdf), move_group="panda_hand")
    for i, o in enumerate(obs):
        shape = fcl.Box(list(o.size)) if isinstance(o, Box) else fcl.Sphere(o.radius)
        planner.planning_world.add_object(f"ob{i}", fcl.CollisionObject(shape, Pose(p=list(o.center))))

    def plan(a: np.ndarray, b: np.ndarray, timeout: float) -> np.ndarray | None:
        planner.robot.set_qpos(np.concatenate([a, FINGERS]), True)
        status, path = planner.planner.plan(a, [b], time=timeout, range=0.0, simplify=True)
        return np.asarray(path) if status == "Exact solution" else None

    return plan


def pyroboplan_planner(sp: StandalonePlanner) -> Callable[[np.ndarray, np.ndarray, float], np.ndarray | None]:
    """pyroboplan's bidirectional RRT-Connect on the arm (fingers locked), same geometry.

    Its `shortcut_path` is left out: on this set it returned shortcuts that collide when re-checked
    (its own RRT paths do not), which would make the row measure a bug rather than the planner.
    """
    from pyroboplan.planning.rrt import RRTPlanner, RRTPlannerOptions

    lock = [i for i in range(1, sp.model.njoints) if sp.model.names[i] not in ARM]
    model, geom = pin.buildReducedModel(sp.model, sp.geom, lock, sp.q_full)

    def plan(a: np.ndarray, b: np.ndarray, timeout: float) -> np.ndarray | None:
        opts = RRTPlannerOptions(
            max_step_size=0.05, rrt_connect=True, bidirectional_rrt=True, max_planning_time=timeout, rng_seed=0
        )
        path = RRTPlanner(model, geom, opts).plan(a, b)
        return None if path is None else np.array(path)

    return plan


def urdf_for_mplib(urdf: Path) -> Path:
    """The URDF with package:// mesh URIs made relative, beside the original (mplib resolves no ROS packages)."""
    text = urdf.read_text().replace("package://example-robot-data/robots/panda_description/", "../")
    out = urdf.with_name("panda_bench_mplib.urdf")
    out.write_text(text)
    return out


def joins(path: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
    """Whether a returned path starts at a and ends at b."""
    return len(path) >= 2 and np.allclose(path[0], a, atol=1e-6) and np.allclose(path[-1], b, atol=1e-6)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--problems", type=int, default=50)
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--skip", action="append", default=[], help="planner names to leave out")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results_peers.md"))
    args = ap.parse_args()
    ou.RNG.setSeed(7)  # OMPL's sampler (every OMPL-based planner here shares it): the same searches each run
    share = share_dir()
    d = share / "example-robot-data" / "robots" / "panda_description"
    urdf, srdf = d / "urdf" / "panda.urdf", d / "srdf" / "panda.srdf"
    obs = obstacles()
    full = np.concatenate([np.zeros(7), FINGERS])
    sp = StandalonePlanner(urdf, srdf, obs, active_joints=ARM, fixed_q=full, package_dirs=[str(share)])
    probs = problems(sp, args.problems, seed=1)
    eager = StandalonePlanner(urdf, srdf, obs, active_joints=ARM, fixed_q=full, package_dirs=[str(share)], lazy=False)
    planners: dict[str, Callable[[np.ndarray, np.ndarray, float], np.ndarray | None]] = {
        "bt_pour (certified edges)": lambda a, b, t: sp.plan(a, b, t).path,
        "bt_pour, every edge proven while searching": lambda a, b, t: eager.plan(a, b, t).path,
        "bare loop (OMPL + pinocchio broad phase)": bare_loop(sp, simplify=False),
        "bare loop + simplifyMax": bare_loop(sp, simplify=True),
    }
    notes = []
    peers = (("mplib 0.2.1", lambda: mplib_planner(urdf_for_mplib(urdf), srdf, obs)), ("pyroboplan 1.3.1", None))
    for name, make in peers:
        if any(s in name for s in args.skip):
            continue
        try:
            planners[name] = make() if make is not None else pyroboplan_planner(sp)
        except ImportError as exc:
            notes.append(f"{name} not run: {exc}")
    rows = {name: Row(name) for name in planners}
    for k, (a, b) in enumerate(probs):
        for name, plan in planners.items():
            c0 = time.process_time()
            path = plan(a, b, args.timeout)
            rows[name].cpu.append(time.process_time() - c0)
            if path is not None and not joins(path, a, b):
                path = None  # a path that does not join start and goal is no solution
            rows[name].paths.append(path)
        print(f"problem {k + 1}/{len(probs)}", flush=True)
    lines = [
        f"Machine: {machine()}; {datetime.date.today().isoformat()}; CPU time (the machine is shared), `nice -n 10`.",
        "",
        f"{len(probs)} seeded Panda problems (example-robot-data `panda.urdf` collision meshes + `panda.srdf`, a table "
        f"and {len(obs) - 1} spheres; start and goal free, straight line blocked), RRTConnect, timeout "
        f"{args.timeout:g} s. *certified*: the compiled checker proves the whole polyline free (convex hulls of the "
        f"meshes, conservative); *clean*: coal on the meshes finds no collision every {RECHECK} rad. Length: path "
        "length / straight joint-space distance, median over solved problems.",
        "",
        "| planner | solved | certified | clean at 0.005 rad | median CPU | p90 CPU | CPU ratio to bt_pour "
        "| length / straight |",
        "|---|---|---|---|---|---|---|---|",
    ]
    ours = statistics.median(rows["bt_pour (certified edges)"].cpu)
    for row in rows.values():
        ok = [(p, ab) for p, ab in zip(row.paths, probs, strict=True) if p is not None]
        cert = sum(sp.certify(p) for p, _ in ok)
        clean = sum(sp.check_path(p, RECHECK) for p, _ in ok)
        ratio = [float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)) / np.linalg.norm(b - a)) for p, (a, b) in ok]
        med = statistics.median(row.cpu)
        lines.append(
            f"| {row.name} | {len(ok)}/{len(probs)} | {cert}/{len(ok)} | {clean}/{len(ok)} | {1000 * med:.1f} ms | "
            f"{1000 * float(np.percentile(row.cpu, 90)):.1f} ms | {med / ours:.2f} | "
            f"{statistics.median(ratio) if ratio else float('nan'):.2f} |"
        )
    lines.append("")
    for name in rows:
        if name.startswith("bt_pour"):
            continue
        lines.append(f"bt_pour's median CPU / {name}'s: {ours / statistics.median(rows[name].cpu):.3f}")
    lines.extend(notes)
    text = "\n".join(lines) + "\n"
    Path(args.out).write_text(text)
    print(text)


if __name__ == "__main__":
    main()
