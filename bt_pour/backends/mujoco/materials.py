"""Two material models behind one interface: a reduced-order flow model and MuJoCo particles.

Both carry a liquid or granular fill as lumped mass of its container until it moves, and both
treat discrete material (eggs, candy) as rigid bodies of the world (their real size and mass).

* `ReducedOrderMaterial` (the default): every control step it reads the container's simulated
  pose, compares the bulk with the tilted cylinder's capacity C(tilt) (granular: the surface at its
  angle of repose), lets the excess out over the lip at the weir rate, and sends it along a
  ballistic jet (Torricelli exit speed plus the lip's own velocity) to the first container whose
  rim plane it crosses inside the opening; the rest is spilled. Milliseconds per trial.
* `ParticleMaterial` (validation, video): when a pour starts, the fill becomes MuJoCo spheres
  (counts, radii, friction in physics.yaml) that flow by themselves; the solver switches to CG.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from bt_pour.backends.base import PourMeasure
from bt_pour.backends.mujoco.model import inner_height, inner_radius, inner_volume
from bt_pour.backends.mujoco.sim import Simulation
from bt_pour.materials import MATERIAL_KINDS, capacity
from bt_pour.motion import flow
from bt_pour.scene.description import SceneObject

SPILLED = "spilled"


@dataclass
class Vessel:
    """A container's material book: what it holds (kg) by the source it came from."""

    id: str
    spec: SceneObject
    radius: float  # inner
    depth: float  # floor to rim
    shell_mass: float
    inertia: np.ndarray
    material: str | None
    holdings: dict[str, float] = field(default_factory=dict)
    fill_geom: int = -1

    @property
    def mass(self) -> float:
        """Material mass held (kg)."""
        return float(sum(self.holdings.values()))


class MaterialModel:
    """Where material is, as the simulation moves its containers."""

    name = "material"
    judge = "no material model"  # what a pour it measures is worth as a check of the planner's pour

    def __init__(self, settings: dict[str, Any], seed: int = 0) -> None:
        self.s = settings
        self.seed = seed
        self.vessels: dict[str, Vessel] = {}
        self.initial: dict[str, float] = {}  # source id -> kg it held at the start
        self.pieces: dict[str, list[int]] = {}  # source id -> body ids of its rigid pieces
        self.peak_force: dict[int, float] = {}  # piece body -> peak contact force (N)
        self._is_piece: np.ndarray = np.zeros(0, dtype=bool)
        self._piece_of_geom: dict[int, int] = {}
        self.mass_at_pour: dict[str, float] = {}

    # -- set-up ------------------------------------------------------------------------------------
    def bind(self, sim: Simulation) -> None:
        """Book each container's fill and find the rigid pieces."""
        m = sim.model
        for oid, spec in sim.containers.items():
            if not (spec.is_container and spec.is_cylinder):
                continue
            b = sim.body[oid]
            fill_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"object/{oid}/fill")
            lumped = 0.0
            kind = MATERIAL_KINDS.get(spec.material or "none", "none")
            if kind in ("liquid", "granular") and spec.fill > 0:
                lumped = float(self.s["materials"]["density"][spec.material]) * spec.fill * inner_volume(spec, self.s)
            v = Vessel(
                oid,
                spec,
                inner_radius(spec, self.s),
                inner_height(spec, self.s),
                float(m.body_mass[b]) - lumped,
                m.body_inertia[b].copy() / max(float(m.body_mass[b]), 1e-9),
                spec.material if kind in ("liquid", "granular") else None,
                {oid: lumped} if lumped > 0 else {},
                fill_geom,
            )
            self.vessels[oid] = v
            if lumped > 0:
                self.initial[oid] = lumped
        self._find_pieces(sim)

    def _find_pieces(self, sim: Simulation) -> None:
        m = sim.model
        self._is_piece = np.zeros(m.ngeom, dtype=bool)
        for g in range(m.ngeom):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
            if name.startswith("material/") and "/piece_" in name:
                src = name.split("/")[1]
                b = int(m.geom_bodyid[g])
                if b not in self.pieces.setdefault(src, []):
                    self.pieces[src].append(b)
                    self.peak_force.setdefault(b, 0.0)
                self._is_piece[g] = True
                self._piece_of_geom[g] = b

    # -- stepping ----------------------------------------------------------------------------------
    def update(self, sim: Simulation, dt: float) -> None:
        """Move material for one control step of dt seconds (particles move themselves: nothing to do)."""
        return None

    def substep(self, sim: Simulation) -> None:
        """After every physics step: peak contact forces on the rigid pieces (eggs crack on impact)."""
        n = sim.data.ncon
        if not self._piece_of_geom or n == 0:
            return
        con = sim.data.contact
        g1, g2 = con.geom1[:n], con.geom2[:n]
        hits = np.flatnonzero(self._is_piece[g1] | self._is_piece[g2])
        if not len(hits):
            return
        f6 = np.zeros(6)
        for i in hits:
            mujoco.mj_contactForce(sim.model, sim.data, int(i), f6)
            for g in (int(g1[i]), int(g2[i])):
                b = self._piece_of_geom.get(g)
                if b is not None and abs(f6[0]) > self.peak_force[b]:
                    self.peak_force[b] = float(abs(f6[0]))

    def before_pour(self, sim: Simulation, source: str, target: str) -> None:
        """A pour from `source` starts now."""
        self.mass_at_pour[source] = self.mass_from(source)

    # -- measuring ---------------------------------------------------------------------------------
    def mass_from(self, source: str) -> float:
        """Mass (kg) that came from a source, wherever it is now."""
        return sum(v.holdings.get(source, 0.0) for v in self.vessels.values()) + self.spilled(source)

    def spilled(self, source: str) -> float:
        """Mass (kg) from a source that is in no container."""
        return self._spilled.get(source, 0.0) if hasattr(self, "_spilled") else 0.0

    def where_from(self, sim: Simulation, source: str) -> dict[str, float]:
        """Mass (kg) from a source by where it is: container ids and 'spilled'."""
        out = {cid: v.holdings.get(source, 0.0) for cid, v in self.vessels.items() if v.holdings.get(source, 0.0)}
        sp = self.spilled(source)
        if sp:
            out[SPILLED] = sp
        return out

    def measure(self, sim: Simulation, source: str, target: str) -> PourMeasure | None:
        """Fractions of a source's material in the target, spilled, left in the source."""
        spec = sim.containers[source]
        kind = MATERIAL_KINDS.get(spec.material or "none", "none")
        if kind == "discrete":
            return self._measure_pieces(sim, source, target, spec)
        total = self.initial.get(source, 0.0)
        if total <= 0:
            return None
        where = self.where_from(sim, source)
        return PourMeasure(
            source,
            target,
            spec.material or "none",
            kind,
            total,
            in_target=where.get(target, 0.0) / total,
            spilled=where.get(SPILLED, 0.0) / total,
            left_in_source=where.get(source, 0.0) / total,
            model=self.name,
        )

    def _measure_pieces(self, sim: Simulation, source: str, target: str, spec: SceneObject) -> PourMeasure | None:
        bodies = self.pieces.get(source, [])
        if not bodies:
            return None
        counts = {target: 0, source: 0, SPILLED: 0}
        for b in bodies:
            where = self.container_at(sim, sim.data.xpos[b])
            counts[where if where in counts else SPILLED] += 1
        n = len(bodies)
        brk = float(self.s["materials"]["discrete"]["break_force"])
        broken = sum(1 for b in bodies if self.peak_force.get(b, 0.0) > brk)
        mass = float(sum(sim.model.body_mass[b] for b in bodies))
        return PourMeasure(
            source,
            target,
            spec.material or "none",
            "discrete",
            mass,
            in_target=counts[target] / n,
            spilled=counts[SPILLED] / n,
            left_in_source=counts[source] / n,
            pieces=n,
            broken=broken,
            model=f"{self.name} (rigid pieces)",
        )

    def container_at(self, sim: Simulation, p: np.ndarray) -> str:
        """The container whose inside holds a world point, else 'spilled'."""
        for cid, v in self.vessels.items():
            pose = sim.object_pose(cid)
            local = pose.actInv(np.asarray(p, float))
            if math.hypot(local[0], local[1]) <= v.radius + 0.002 and -0.01 <= local[2] <= v.spec.height + 0.01:
                return cid
        return SPILLED

    def peak_forces(self, source: str) -> list[float]:
        """Peak contact force (N) on each rigid piece of a source."""
        return [self.peak_force.get(b, 0.0) for b in self.pieces.get(source, [])]

    # -- lumped masses -----------------------------------------------------------------------------
    def _sync_mass(self, sim: Simulation, v: Vessel) -> None:
        """The container body carries its shell plus what it holds; the fill's picture follows the level."""
        b = sim.body[v.id]
        total = v.shell_mass + v.mass
        sim.model.body_mass[b] = total
        sim.model.body_inertia[b] = v.inertia * total
        if v.fill_geom >= 0:
            rho = float(self.s["materials"]["density"].get(v.material or "water", 1000.0)) if v.material else 1000.0
            depth = min(v.depth, v.mass / rho / (math.pi * v.radius * v.radius)) if v.mass > 0 else 0.0
            tb = float(self.s["objects"]["bottom_thickness"])
            sim.model.geom_size[v.fill_geom][1] = max(depth / 2, 1e-5)
            sim.model.geom_pos[v.fill_geom][2] = tb + depth / 2
            sim.model.geom_rgba[v.fill_geom][3] = 0.75 if depth > 1e-4 else 0.0


class ReducedOrderMaterial(MaterialModel):
    """Quasi-static outflow from C(tilt), weir rate, Torricelli exit speed and a ballistic jet."""

    name = "reduced-order"
    judge = (
        "it moves material with the planner's own outflow relations (bt_pour.motion.flow), so it cannot catch an "
        "error in them; the particle model (--material-model particles) is the independent check"
    )
    LANES = np.array([-0.8, -0.4, 0.0, 0.4, 0.8])  # across the wetted lip, as fractions of its half-width

    def __init__(self, settings: dict[str, Any], seed: int = 0) -> None:
        super().__init__(settings, seed)
        self._spilled: dict[str, float] = {}
        w = (1 - self.LANES**2) ** 1.5
        self._lane_w = w / w.sum()
        self.landings: list[tuple[float, np.ndarray, str]] = []  # (t, landing point, where) for plots and tests

    def bind(self, sim: Simulation) -> None:
        """Book fills; containers with a lumped fill get their masses in sync."""
        super().bind(sim)
        for v in self.vessels.values():
            self._sync_mass(sim, v)

    def update(self, sim: Simulation, dt: float) -> None:
        """Let each over-full container overflow for dt seconds."""
        for v in list(self.vessels.values()):
            if v.mass <= 1e-7 or v.material is None:
                continue
            kind = MATERIAL_KINDS[v.material]
            p = self.s["materials"][kind]
            rho = float(self.s["materials"]["density"][v.material])
            pose = sim.object_pose(v.id)
            axis = pose.rotation[:, 2]
            tilt = math.acos(max(-1.0, min(1.0, float(axis[2]))))
            eff = tilt - math.radians(float(p["repose_deg"]))
            volume = v.mass / rho
            excess = volume - capacity(v.radius, v.depth, eff)
            if excess <= 1e-9:
                continue
            head = min(excess / flow.surface_area(v.radius, v.depth, eff), 2 * v.radius)
            dv = min(excess, flow.weir_flow(v.radius, eff, head, float(p["discharge_coefficient"])) * dt)
            if kind == "granular" and eff >= math.pi / 2:
                dv = excess  # past 90 deg + repose nothing holds the grains: they avalanche out
            # The lowest rim point (the lip) and the pour direction (horizontal, away from the axis).
            down = np.array([0.0, 0.0, -1.0]) - axis * (-axis[2])
            nd = np.linalg.norm(down)
            if nd < 1e-9:
                continue
            down /= nd
            rim = pose.translation + axis * float(v.spec.height)
            lip = rim + down * v.radius
            # The stream leaves along the tilt: over the lip below 90 deg, along the cup's lower wall past it.
            b = np.array([axis[0], axis[1], 0.0])
            b /= max(np.linalg.norm(b), 1e-9)
            side = np.cross([0.0, 0.0, 1.0], b)
            speed = flow.exit_speed(head, float(p["velocity_coefficient"]))
            vel = speed * b + sim.point_velocity(v.id, lip)
            half = flow.wetted_half_width(v.radius, max(eff, 1e-3), head)
            moved = dv * rho
            share = {k: val * moved / v.mass for k, val in v.holdings.items()}
            for k in v.holdings:
                v.holdings[k] -= share[k]
            touched = {v.id}
            for lane, w in zip(self.LANES, self._lane_w, strict=True):
                where = self._land(sim, v.id, lip + side * lane * half, vel)
                self.landings.append((sim.t, lip + side * lane * half, where))
                touched.add(where)
                for origin, kg in share.items():
                    self._deposit(where, origin, kg * w)
            for cid in touched & set(self.vessels):
                self._sync_mass(sim, self.vessels[cid])

    def _deposit(self, where: str, origin: str, kg: float) -> None:
        if where == SPILLED:
            self._spilled[origin] = self._spilled.get(origin, 0.0) + kg
            return
        dst = self.vessels[where]
        dst.holdings[origin] = dst.holdings.get(origin, 0.0) + kg
        if dst.material is None:
            dst.material = self.vessels[origin].material if origin in self.vessels else None

    def _land(self, sim: Simulation, source: str, p0: np.ndarray, v0: np.ndarray) -> str:
        """The container a parcel leaving p0 at v0 falls into: the first rim plane it crosses inside an opening."""
        best, best_z = SPILLED, -math.inf
        for cid, v in self.vessels.items():
            if cid == source:
                continue
            pose = sim.object_pose(cid)
            if pose.rotation[2, 2] < 0.9:  # a tipped container catches nothing
                continue
            rim_z = float(pose.translation[2] + v.spec.height)
            c = pose.translation[:2]
            if p0[2] <= rim_z:
                if math.hypot(p0[0] - c[0], p0[1] - c[1]) <= v.radius and p0[2] > pose.translation[2]:
                    return cid
                continue
            # z(t) = z0 + vz t - g t^2 / 2 = rim_z
            a, bq, cq = -0.5 * flow.G, float(v0[2]), float(p0[2] - rim_z)
            t = (-bq - math.sqrt(bq * bq - 4 * a * cq)) / (2 * a)
            x, y = p0[0] + v0[0] * t, p0[1] + v0[1] * t
            if math.hypot(x - c[0], y - c[1]) <= v.radius and rim_z > best_z:
                best, best_z = cid, rim_z
        return best


class ParticleMaterial(MaterialModel):
    """MuJoCo spheres spawned in the source when its pour starts; they flow by themselves."""

    name = "particles"
    judge = "MuJoCo contact dynamics of spheres, independent of the planner's flow model"

    def __init__(self, settings: dict[str, Any], seed: int = 0) -> None:
        super().__init__(settings, seed)
        self.particles: dict[str, list[int]] = {}  # source -> particle body ids
        self.particle_mass: dict[str, float] = {}
        self._names: dict[str, list[str]] = {}

    def bind(self, sim: Simulation) -> None:
        """Book fills as lumped masses until their pour."""
        super().bind(sim)
        for v in self.vessels.values():
            self._sync_mass(sim, v)

    def before_pour(self, sim: Simulation, source: str, target: str) -> None:
        """Replace the source's lumped fill by spheres packed in its current pose, then recompile."""
        super().before_pour(sim, source, target)
        v = self.vessels.get(source)
        if v is None or source in self.particles or v.mass <= 0 or v.material is None:
            return
        kind = MATERIAL_KINDS[v.material]
        ps = self.s["materials"]["particles"]
        cfg = ps[kind]
        # As many spheres as the budget allows, sized so their pile fills the volume the material did.
        volume = v.mass / float(self.s["materials"]["density"][v.material])
        r = float(cfg["radius"])
        n = int(min(cfg["max_count"], max(1, round(volume * ps["packing"] / (4 / 3 * math.pi * r**3)))))
        r = max(r, (volume * ps["packing"] / (n * 4 / 3 * math.pi)) ** (1 / 3))
        points = self._pack(v, r, n)
        pose = sim.object_pose(source)
        each = v.mass / n
        rng = np.random.default_rng(self.seed)
        names = []
        for k, p in enumerate(points):
            jitter = rng.uniform(-0.1 * r, 0.1 * r, 3)
            world = pose.act(p + jitter)
            name = f"particle/{source}/{k}"
            body = sim.spec.worldbody.add_body(name=name, pos=world.tolist())
            body.add_freejoint(name=name)
            body.add_geom(
                name=name,
                type=mujoco.mjtGeom.mjGEOM_SPHERE,
                size=[r, 0, 0],
                mass=each,
                friction=list(cfg["friction"]),
                solref=list(cfg["solref"]),
                condim=int(cfg["condim"]),
                contype=8,
                conaffinity=1 | 8,
                priority=3,  # the particle's own contact parameters (condim, friction) win over the wall's
                rgba=[0.35, 0.55, 0.95, 1.0] if kind == "liquid" else [0.30, 0.18, 0.08, 1.0],
            )
            names.append(name)
        v.holdings = {}
        self._sync_mass(sim, v)
        shell_mass, inertia = sim.model.body_mass[sim.body[source]], sim.model.body_inertia[sim.body[source]].copy()
        sim.recompile()
        sim.model.body_mass[sim.body[source]] = shell_mass
        sim.model.body_inertia[sim.body[source]] = inertia
        for vv in self.vessels.values():
            if vv.id != source:
                self._sync_mass(sim, vv)
        solver = str(self.s["solver"]["solver_particles"]).upper()
        sim.model.opt.solver = getattr(mujoco.mjtSolver, f"mjSOL_{solver}")
        self._names[source] = names
        self.particles[source] = [mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_BODY, nm) for nm in names]
        self.particle_mass[source] = each
        self._find_pieces(sim)

    @staticmethod
    def _pack(v: Vessel, r: float, n: int) -> list[np.ndarray]:
        """n sphere centres on a grid inside the vessel, from its floor up (container frame)."""
        step = 2.05 * r
        pts: list[np.ndarray] = []
        z = 0.005 + r + 0.001
        while len(pts) < n and z < v.spec.height + 0.2:
            for ix in np.arange(-v.radius + r + 0.001, v.radius - r, step):
                for iy in np.arange(-v.radius + r + 0.001, v.radius - r, step):
                    if math.hypot(ix, iy) <= v.radius - r - 0.001 and len(pts) < n:
                        pts.append(np.array([ix, iy, z]))
            z += step
        return pts

    def where_from(self, sim: Simulation, source: str) -> dict[str, float]:
        """Mass by where the source's particles are now (lumped mass if they were never spawned)."""
        if source not in self.particles:
            return super().where_from(sim, source)
        out: dict[str, float] = {}
        ids = [mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_BODY, nm) for nm in self._names[source]]
        for b in ids:
            where = self.container_at(sim, sim.data.xpos[b])
            out[where] = out.get(where, 0.0) + self.particle_mass[source]
        return out

    def particle_count(self) -> int:
        """Spheres in the world."""
        return sum(len(v) for v in self.particles.values())


def make_material_model(name: str, settings: dict[str, Any], seed: int = 0) -> MaterialModel:
    """The material model by name: reduced (default) or particles."""
    return material_model_class(name)(settings, seed)


def material_model_class(name: str) -> type[MaterialModel]:
    """The material model's class by name (what it is and how far its measurements go, before one is built)."""
    models: dict[str, type[MaterialModel]] = {
        "reduced": ReducedOrderMaterial,
        "reduced-order": ReducedOrderMaterial,
        "particles": ParticleMaterial,
    }
    if name not in models:
        raise ValueError(f"unknown material model {name!r} (known: reduced, particles)")
    return models[name]
