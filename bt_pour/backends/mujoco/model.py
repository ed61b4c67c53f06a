"""The MJCF world of a scene: the UF850 and its gripper generated from uf850.yaml, the table and every object.

Nothing here is hand-written robot XML: joint origins, axes and limits come from the robot spec
(`bt_pour/robot/data/uf850.yaml`), collision proxies from `bt_pour.robot.urdf.link_proxies` (the same
ones the URDF carries), physical settings from `physics.yaml` beside this file. Scene objects come
from a `SceneDescription` (or a live `PlanningScene`): containers become open thin-walled vessels,
boxes boxes, fruit ellipsoids; each object's colour is the scene's `color`.

Stable interface (other parts build on it; keep it):

* `build_world_xml(scene, cameras=None, planes=(), settings=None) -> str` — the MJCF text.
* `build_world(scene, cameras=None, planes=(), settings=None) -> World` — compiled: `World.model`,
  `World.xml`, `World.spec` (the `mujoco.MjSpec` it was compiled from) and name look-ups.
* Names: object `ID` is body `object/ID` (geoms `object/ID/...`); material pieces of container
  `ID` are bodies `material/ID/...`; the table is geom `table`; robot links keep the URDF names
  (`link_base` .. `link6`, `xarm_gripper_base_link`, `left_finger`, `right_finger`); site `tcp` is
  the tool centre point. `World.object_of_geom(geom_id)` maps a geom to its object id (or "table",
  "robot", None) — what a segmentation render needs.
* `Camera(name, pos, target=None, xyaxes=None, fovy=45.0, body=None, resolution=(640, 480))`: a
  camera in the world or mounted on a body (e.g. `body="xarm_gripper_base_link"`); the defaults
  `overview` and `wrist` come from physics.yaml when `cameras` is None.
* `TexturedPlane(name, image, size, pos, quat=(1, 0, 0, 0), body=None)`: a thin visual-only
  plate showing a PNG image once across `size` (m) — e.g. a ChArUco board on the table.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np
import pinocchio as pin
import yaml

from bt_pour.materials import MATERIAL_KINDS
from bt_pour.resources import package_file
from bt_pour.robot.spec import RobotSpec, load_spec
from bt_pour.robot.urdf import FINGER_DEPTH, FINGER_THICKNESS, FINGER_Z, GRIPPER_BODY, GRIPPER_LINK, link_proxies
from bt_pour.scene.description import SceneDescription, SceneObject
from bt_pour.scene.planning_scene import PlanningScene

# Collision bits: scene (table, objects) touches everything; the arm and the fingers touch only the
# scene (the verifier already excludes self-collision); particles touch the scene and each other.
SCENE_BIT, ARM_BIT, FINGER_BIT, PARTICLE_BIT = 1, 2, 4, 8

COLORS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.12, 0.10),
    "blue": (0.12, 0.30, 0.85),
    "green": (0.15, 0.65, 0.20),
    "white": (0.93, 0.93, 0.91),
    "black": (0.08, 0.08, 0.08),
    "gray": (0.55, 0.55, 0.55),
    "grey": (0.55, 0.55, 0.55),
    "orange": (0.95, 0.55, 0.10),
    "yellow": (0.95, 0.85, 0.15),
    "brown": (0.45, 0.28, 0.12),
    "purple": (0.50, 0.20, 0.65),
    "pink": (0.95, 0.55, 0.70),
}
MATERIAL_RGBA: dict[str, tuple[float, float, float, float]] = {
    "liquid": (0.35, 0.55, 0.95, 0.75),
    "granular": (0.30, 0.18, 0.08, 1.0),
    "discrete": (0.96, 0.92, 0.80, 1.0),
}


@lru_cache(maxsize=1)
def _physics_file() -> dict[str, Any]:
    return yaml.safe_load(package_file(__package__, "physics.yaml").read_text())


def physics_settings(overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """The backend's physical settings (physics.yaml beside this module), with their reasons as comments; with
    `overrides` (a disturbance's physics: pad_friction, torsional_m, noslip_iterations, grip_force_scale,
    table_friction, vessel_mass_kg) a copy changed to the evaluation's world."""
    if not overrides:
        return _physics_file()
    s = copy.deepcopy(_physics_file())
    o = overrides
    pad = s["gripper"]["pad"]
    if "pad_friction" in o:
        pad["friction"][0] = float(o["pad_friction"])
    if "torsional_m" in o:
        pad["friction"][1] = float(o["torsional_m"])
    if "noslip_iterations" in o:
        s["solver"]["noslip_iterations"] = int(o["noslip_iterations"])
    if "grip_force_scale" in o:
        s["gripper"]["force_limit"] = float(s["gripper"]["force_limit"]) * float(o["grip_force_scale"])
    if "table_friction" in o:
        s["objects"]["table_friction"][0] = float(o["table_friction"])
    if "vessel_mass_kg" in o:
        s["objects"]["vessel_mass_kg"] = {str(k): float(v) for k, v in o["vessel_mass_kg"].items()}
    return s


@dataclass(frozen=True)
class Camera:
    """A camera in the world or on a body; it looks at `target` (world cameras) or along `xyaxes`."""

    name: str
    pos: tuple[float, float, float]
    target: tuple[float, float, float] | None = None
    xyaxes: tuple[float, float, float, float, float, float] | None = None
    fovy: float = 45.0
    body: str | None = None
    resolution: tuple[int, int] = (640, 480)


@dataclass(frozen=True)
class TexturedPlane:
    """A thin visual-only plate carrying a PNG image stretched once over `size` (width, height in m)."""

    name: str
    image: str | Path
    size: tuple[float, float]
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    body: str | None = None


def default_cameras() -> list[Camera]:
    """The fixed overview camera and the wrist camera of physics.yaml."""
    out = []
    for name, c in physics_settings()["cameras"].items():
        out.append(
            Camera(
                name,
                tuple(c["pos"]),
                tuple(c["target"]) if "target" in c else None,
                tuple(c["xyaxes"]) if "xyaxes" in c else None,
                float(c.get("fovy", 45.0)),
                c.get("body"),
            )
        )
    return out


def object_body(object_id: str) -> str:
    """Body name of a scene object."""
    return f"object/{object_id}"


def _f(values: Any) -> str:
    return " ".join(f"{float(v):.9g}" for v in np.atleast_1d(values))


def _quat(rot: np.ndarray) -> np.ndarray:
    q = pin.Quaternion(rot)
    return np.array([q.w, q.x, q.y, q.z])


def _rpy_quat(rpy: tuple[float, float, float]) -> np.ndarray:
    return _quat(pin.rpy.rpyToMatrix(*rpy))


def look_at_xyaxes(pos: tuple[float, float, float], target: tuple[float, float, float]) -> tuple[float, ...]:
    """MuJoCo camera axes (x right, y up; it looks along -z) for a camera at pos looking at target."""
    f = np.asarray(target, float) - np.asarray(pos, float)
    f /= np.linalg.norm(f)
    x = np.cross(f, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-9:
        x = np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(x, f)
    return (*x, *y)


def rgba_of(color: str | None, alpha: float = 1.0) -> tuple[float, float, float, float]:
    """RGBA of a scene colour name (grey if unknown)."""
    r, g, b = COLORS.get((color or "gray").lower(), COLORS["gray"])
    return (r, g, b, alpha)


# -- robot ----------------------------------------------------------------------------------------
def _proxy_geoms(link: str, spec: RobotSpec, mass: float, rgba: str) -> list[str]:
    """The URDF's proxies of one link as MuJoCo geoms (cylinder + two end spheres become one capsule)."""
    proxies = link_proxies(spec).get(link, [])
    items: list[tuple[str, float]] = []  # (xml without mass, volume)
    i = 0
    while i < len(proxies):
        p = proxies[i]
        nxt = proxies[i + 1 : i + 3]
        if p.kind == "cylinder" and len(nxt) == 2 and all(n.kind == "sphere" and n.dims[0] == p.dims[0] for n in nxt):
            a, b = np.asarray(nxt[0].xyz), np.asarray(nxt[1].xyz)
            r, length = p.dims[0], float(np.linalg.norm(b - a))
            vol = math.pi * r * r * length + 4 / 3 * math.pi * r**3
            items.append((f'type="capsule" size="{r:.9g}" fromto="{_f(np.concatenate([a, b]))}"', vol))
            i += 3
            continue
        if p.kind == "cylinder":
            r, length = p.dims
            q = _rpy_quat(p.rpy)
            vol = math.pi * r * r * length
            items.append((f'type="cylinder" size="{r:.9g} {length / 2:.9g}" pos="{_f(p.xyz)}" quat="{_f(q)}"', vol))
        elif p.kind == "sphere":
            vol = 4 / 3 * math.pi * p.dims[0] ** 3
            items.append((f'type="sphere" size="{p.dims[0]:.9g}" pos="{_f(p.xyz)}"', vol))
        else:
            half = np.asarray(p.dims) / 2
            vol = float(np.prod(p.dims))
            items.append((f'type="box" size="{_f(half)}" pos="{_f(p.xyz)}" quat="{_f(_rpy_quat(p.rpy))}"', vol))
        i += 1
    total = sum(v for _, v in items) or 1.0
    return [
        f'<geom name="{link}/{k}" {g} mass="{mass * v / total:.9g}" rgba="{rgba}" '
        f'contype="{ARM_BIT}" conaffinity="0" group="1"/>'
        for k, (g, v) in enumerate(items)
    ]


def _gripper_xml(spec: RobotSpec, s: dict[str, Any], indent: str) -> str:
    g = s["gripper"]
    pad = g["pad"]
    half_open = spec.gripper.max_opening / 2
    z0, z1 = FINGER_Z
    gsize = np.asarray(GRIPPER_BODY["size"]) / 2
    lines = [
        f'<body name="{GRIPPER_LINK}" pos="0 0 0" gravcomp="{1 if s["arm"]["gravity_compensation"] else 0}">',
        f'  <inertial pos="0 0 0.048" mass="{g["base_mass"]}" diaginertia="{_f(g["base_inertia"])}"/>',
        f'  <geom name="{GRIPPER_LINK}/0" type="box" size="{_f(gsize)}" pos="{_f(GRIPPER_BODY["xyz"])}" '
        f'mass="0" rgba="0.2 0.2 0.22 1" contype="{ARM_BIT}" conaffinity="0" group="1"/>',
        f'  <site name="tcp" pos="{_f(spec.gripper.tcp_offset_xyz)}" size="0.004" rgba="1 0 0 1" group="4"/>',
    ]
    for side, sign in (("left", 1.0), ("right", -1.0)):
        y = sign * (half_open + FINGER_THICKNESS / 2)
        lines += [
            f'  <body name="{side}_finger" pos="0 0 0" gravcomp="{1 if s["arm"]["gravity_compensation"] else 0}">',
            f'    <joint name="{side}_finger_slide" type="slide" axis="0 {-sign:.0f} 0" range="0 {half_open:.9g}" '
            f'damping="2" armature="0.01"/>',
            f'    <geom name="{side}_finger/pad" type="box" size="{FINGER_DEPTH / 2:.9g} {FINGER_THICKNESS / 2:.9g} '
            f'{(z1 - z0) / 2:.9g}" pos="0 {y:.9g} {(z0 + z1) / 2:.9g}" mass="{g["finger_mass"]}" '
            f'rgba="0.1 0.1 0.1 1" condim="{pad["condim"]}" friction="{_f(pad["friction"])}" '
            f'solref="{_f(pad["solref"])}" solimp="{_f(pad["solimp"])}" priority="1" '
            f'contype="{FINGER_BIT}" conaffinity="0" group="1"/>',
            "  </body>",
        ]
    lines.append("</body>")
    return "".join(f"\n{indent}{ln}" for ln in lines)


def robot_xml(spec: RobotSpec | None = None, settings: dict[str, Any] | None = None) -> tuple[str, str, str]:
    """(worldbody XML, tendon/equality XML, actuator XML) of the arm and gripper, from the robot spec."""
    spec = spec or load_spec()
    s = settings or physics_settings()
    arm = s["arm"]
    grav = 1 if arm["gravity_compensation"] else 0
    body = [
        f'<body name="{spec.base_link}" pos="0 0 0">',
        *_proxy_geoms(spec.base_link, spec, spec.base_mass, "0.85 0.85 0.87 1"),
    ]
    closing: list[str] = []
    indent = "  "
    for k, (jname, jt) in enumerate(spec.joints.items()):
        q = _rpy_quat(jt.rpy)
        mass = float(arm["link_mass"][jt.child])
        rgba = "0.85 0.85 0.87 1" if k % 2 == 0 else "0.75 0.75 0.78 1"
        body.append(f'{indent}<body name="{jt.child}" pos="{_f(jt.xyz)}" quat="{_f(q)}" gravcomp="{grav}">')
        body.append(
            f'{indent}  <joint name="{jname}" type="hinge" axis="0 0 1" range="{jt.lower:.9g} {jt.upper:.9g}" '
            f'armature="{arm["armature"][k]}" damping="{arm["damping"][k]}"/>'
        )
        body += [indent + "  " + gx for gx in _proxy_geoms(jt.child, spec, mass, rgba)]
        closing.append(f"{indent}</body>")
        indent += "  "
    body.append(_gripper_xml(spec, s, indent).lstrip("\n"))
    body += list(reversed(closing))
    body.append("</body>")
    g = s["gripper"]
    half_open = spec.gripper.max_opening / 2
    tendon = (
        '<tendon><fixed name="gripper"><joint joint="left_finger_slide" coef="0.5"/>'
        '<joint joint="right_finger_slide" coef="0.5"/></fixed></tendon>\n'
        '<equality><joint name="finger_coupling" joint1="left_finger_slide" joint2="right_finger_slide" '
        'polycoef="0 1 0 0 0" solref="0.005 1"/></equality>'
    )
    acts = []
    for k, (jname, jt) in enumerate(spec.joints.items()):
        acts.append(
            f'<position name="{jname}" joint="{jname}" kp="{arm["kp"][k]}" ctrlrange="{jt.lower:.9g} {jt.upper:.9g}" '
            f'forcerange="{-jt.effort:.9g} {jt.effort:.9g}"/>'
        )
    for k, (jname, jt) in enumerate(spec.joints.items()):
        acts.append(
            f'<velocity name="{jname}/velocity" joint="{jname}" kv="{arm["kv"][k]}" '
            f'ctrlrange="{-jt.velocity * 1.5:.9g} {jt.velocity * 1.5:.9g}" '
            f'forcerange="{-jt.effort:.9g} {jt.effort:.9g}"/>'
        )
    # Tendon length is the mean slide travel; its force splits half to each finger.
    acts.append(
        f'<position name="gripper" tendon="gripper" kp="{2 * g["kp"]}" kv="{2 * g["kv"]}" '
        f'ctrlrange="0 {half_open:.9g}" forcerange="{-2 * g["force_limit"]} {2 * g["force_limit"]}"/>'
    )
    return "\n".join(body), tendon, "<actuator>\n" + "\n".join(acts) + "\n</actuator>"


# -- scene objects --------------------------------------------------------------------------------
def _material_mass(o: SceneObject, s: dict[str, Any]) -> float:
    """Mass (kg) of the bulk material a container holds at its fill (liquid and granular only)."""
    kind = MATERIAL_KINDS.get(o.material or "none", "none")
    if kind not in ("liquid", "granular") or o.fill <= 0 or not o.is_cylinder:
        return 0.0
    return float(s["materials"]["density"][o.material]) * o.fill * inner_volume(o, s)


def inner_volume(o: SceneObject, s: dict[str, Any] | None = None) -> float:
    """Inner volume (m^3) of an open cylindrical vessel."""
    s = s or physics_settings()
    r, h = inner_radius(o, s), inner_height(o, s)
    return math.pi * r * r * h


def inner_radius(o: SceneObject, s: dict[str, Any] | None = None) -> float:
    """Inner radius of a vessel's wall (m)."""
    s = s or physics_settings()
    return float(o.radius) - float(s["objects"]["wall_thickness"])


def inner_height(o: SceneObject, s: dict[str, Any] | None = None) -> float:
    """Depth of a vessel from its inner floor to the rim (m)."""
    s = s or physics_settings()
    return float(o.height) - float(s["objects"]["bottom_thickness"])


def discrete_pieces(o: SceneObject, s: dict[str, Any] | None = None) -> int:
    """How many rigid pieces (eggs, candy) a container holds at its fill."""
    s = s or physics_settings()
    if MATERIAL_KINDS.get(o.material or "none") != "discrete" or o.fill <= 0 or not o.is_cylinder:
        return 0
    d = s["materials"]["discrete"]
    size = d["egg_size"] if o.material == "eggs" else d["candy_size"]
    vol = 4 / 3 * math.pi * float(np.prod(size))
    return max(1, int(round(o.fill * inner_volume(o, s) * d["packing"] / vol)))


def _vessel(o: SceneObject, s: dict[str, Any], rgba: tuple[float, ...]) -> list[str]:
    """Bottom disc, a ring of wall segments, and the lumped fill (visual-only, carries the material's mass)."""
    ob = s["objects"]
    r, h = float(o.radius), float(o.height)
    t, tb, n = float(ob["wall_thickness"]), float(ob["bottom_thickness"]), int(ob["wall_segments"])
    rho = float(ob["shell_density"])
    col = _f(rgba)
    fr = _f(ob["friction"])
    name = object_body(o.id)
    mid = r - t / 2
    half_w = mid * math.tan(math.pi / n) + t / 2  # segments overlap a little at the corners: no gaps
    wall_h = (h - tb) / 2
    mass = (ob.get("vessel_mass_kg") or {}).get(o.id)
    if mass is not None:  # a stated mass (an evaluation world): the shell's density that gives it
        shell = math.pi * r * r * tb + n * (2 * half_w) * t * (2 * wall_h)
        rho = float(mass) / shell
    grip = bool(ob.get("grip_surface", False))
    # With a grip surface the fingers touch the vessel's true round outside (a massless solid cylinder
    # only they collide with), not the corners of the wall segments.
    wall_aff = 15 & ~FINGER_BIT if grip else 15
    out = [
        f'<geom name="{name}/bottom" type="cylinder" size="{r:.9g} {tb / 2:.9g}" pos="0 0 {tb / 2:.9g}" '
        f'density="{rho}" rgba="{col}" friction="{fr}" contype="{SCENE_BIT}" conaffinity="{wall_aff}"/>'
    ]
    if grip:
        out.append(
            f'<geom name="{name}/grip" type="cylinder" size="{r:.9g} {h / 2:.9g}" pos="0 0 {h / 2:.9g}" '
            f'mass="0" rgba="{col}" friction="{fr}" contype="0" conaffinity="{FINGER_BIT}" group="3"/>'
        )
    for k in range(n):
        a = 2 * math.pi * k / n
        q = _quat(pin.rpy.rpyToMatrix(0.0, 0.0, a))
        out.append(
            f'<geom name="{name}/wall_{k}" type="box" size="{t / 2:.9g} {half_w:.9g} {wall_h:.9g}" '
            f'pos="{mid * math.cos(a):.9g} {mid * math.sin(a):.9g} {tb + wall_h:.9g}" quat="{_f(q)}" '
            f'density="{rho}" rgba="{col}" friction="{fr}" contype="{SCENE_BIT}" conaffinity="{wall_aff}"/>'
        )
    mass = _material_mass(o, s)
    if mass > 0:
        kind = MATERIAL_KINDS[o.material]
        depth = o.fill * (h - tb)
        out.append(
            f'<geom name="{name}/fill" type="cylinder" size="{r - t - 0.001:.9g} {depth / 2:.9g}" '
            f'pos="0 0 {tb + depth / 2:.9g}" mass="{mass:.9g}" rgba="{_f(MATERIAL_RGBA[kind])}" '
            f'contype="0" conaffinity="0" group="2"/>'
        )
    return out


def _pieces_xml(o: SceneObject, pose: pin.SE3, s: dict[str, Any]) -> list[str]:
    """Rigid eggs or candy inside a container, each a free body with its real size and mass."""
    n = discrete_pieces(o, s)
    if not n:
        return []
    d = s["materials"]["discrete"]
    size = np.asarray(d["egg_size"] if o.material == "eggs" else d["candy_size"], float)
    mass = float(d["egg_mass"] if o.material == "eggs" else d["candy_mass"])
    tb = float(s["objects"]["bottom_thickness"])
    out = []
    # Lying on their side, stacked up the container's axis, each across the one below: lying along it,
    # the upper one slid off sideways and wedged the pair between the walls (88 N in one trial world).
    for k in range(n):
        z = tb + size[0] * (2 * k + 1) + 0.002 * (k + 1)
        p = pose.act(np.array([0.0, 0.0, z]))
        lying = _quat(pin.rpy.rpyToMatrix(0.0, 0.0, k * math.pi / 2) @ pin.rpy.rpyToMatrix(0.0, math.pi / 2, 0.0))
        out.append(
            f'<body name="material/{o.id}/piece_{k}" pos="{_f(p)}" quat="{_f(lying)}">'
            f'<freejoint name="material/{o.id}/piece_{k}"/>'
            f'<geom name="material/{o.id}/piece_{k}" type="ellipsoid" size="{_f(size)}" mass="{mass}" '
            f'rgba="{_f(MATERIAL_RGBA["discrete"])}" friction="{_f(d["friction"])}" solref="{_f(d["solref"])}" '
            f'condim="4" priority="2" contype="{SCENE_BIT}" conaffinity="15"/></body>'
        )
    return out


def object_xml(o: SceneObject, pose: pin.SE3, s: dict[str, Any] | None = None) -> str:
    """One scene object as a body (free if movable, fixed if an obstacle) at its pose."""
    s = s or physics_settings()
    ob = s["objects"]
    rgba = rgba_of(o.color)
    name = object_body(o.id)
    fr = _f(ob["friction"])
    head = f'<body name="{name}" pos="{_f(pose.translation)}" quat="{_f(_quat(pose.rotation))}">'
    joint = f'<freejoint name="{name}"/>' if o.object_class != "obstacle" else ""
    if o.is_container and o.is_cylinder:
        geoms = _vessel(o, s, rgba)
    elif o.object_class == "fruit" and o.is_cylinder:
        r, h = float(o.radius), float(o.height)
        geoms = [
            f'<geom name="{name}/body" type="ellipsoid" size="{r:.9g} {r:.9g} {h / 2:.9g}" pos="0 0 {h / 2:.9g}" '
            f'density="{ob["fruit_density"]}" rgba="{_f(rgba)}" friction="{fr}" condim="4" '
            f'contype="{SCENE_BIT}" conaffinity="15"/>',
            # A fruit's flattened base (an apple's or orange's): it stands, it does not roll away.
            f'<geom name="{name}/base" type="cylinder" size="{0.55 * r:.9g} 0.003" pos="0 0 0.003" '
            f'density="{ob["fruit_density"]}" rgba="{_f(rgba)}" friction="{fr}" condim="4" '
            f'contype="{SCENE_BIT}" conaffinity="15"/>',
        ]
    elif o.is_cylinder:
        r, h = float(o.radius), float(o.height)
        geoms = [
            f'<geom name="{name}/body" type="cylinder" size="{r:.9g} {h / 2:.9g}" pos="0 0 {h / 2:.9g}" '
            f'density="{ob["box_density"]}" rgba="{_f(rgba)}" friction="{fr}" contype="{SCENE_BIT}" conaffinity="15"/>'
        ]
    else:
        half = np.asarray(o.size, float) / 2
        geoms = [
            f'<geom name="{name}/body" type="box" size="{_f(half)}" pos="0 0 {half[2]:.9g}" '
            f'density="{ob["box_density"]}" rgba="{_f(rgba)}" friction="{fr}" contype="{SCENE_BIT}" conaffinity="15"/>'
        ]
    return head + joint + "".join(geoms) + "</body>"


def _scene_parts(scene: SceneDescription | PlanningScene) -> tuple[SceneDescription, list[tuple[SceneObject, pin.SE3]]]:
    if isinstance(scene, PlanningScene):
        return scene.description, [(st.spec, st.pose) for st in scene.objects.values()]
    live = PlanningScene.from_description(scene)
    return scene, [(st.spec, st.pose) for st in live.objects.values()]


def build_world_xml(
    scene: SceneDescription | PlanningScene,
    cameras: list[Camera] | None = None,
    planes: tuple[TexturedPlane, ...] | list[TexturedPlane] = (),
    settings: dict[str, Any] | None = None,
    spec: RobotSpec | None = None,
) -> str:
    """The whole world as MJCF text: options, robot, gripper, table, objects, material pieces, cameras, planes."""
    s = settings or physics_settings()
    desc, objects = _scene_parts(scene)
    sol = s["solver"]
    cams = default_cameras() if cameras is None else list(cameras)
    robot_body, tendon, actuators = robot_xml(spec, s)
    tb = desc.table
    top = tb.height
    w = max([c.resolution[0] for c in cams] + [640])
    h = max([c.resolution[1] for c in cams] + [480])
    assets = [
        '<texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.33 0.36" rgb2="0.26 0.27 0.30" '
        'width="256" height="256"/>',
        '<material name="floor" texture="floor_tex" texrepeat="8 8"/>',
        '<texture name="table_tex" type="2d" builtin="flat" rgb1="0.62 0.50 0.36" width="16" height="16"/>',
        '<material name="table" texture="table_tex" rgba="0.62 0.50 0.36 1"/>',
    ]
    world_cams: list[str] = []
    body_cams: dict[str, list[str]] = {}
    for c in cams:
        axes = c.xyaxes or (look_at_xyaxes(c.pos, c.target) if c.target is not None else (1, 0, 0, 0, 1, 0))
        xml = f'<camera name="{c.name}" pos="{_f(c.pos)}" xyaxes="{_f(axes)}" fovy="{c.fovy:.9g}"/>'
        (body_cams.setdefault(c.body, []) if c.body else world_cams).append(xml)
    world_planes: list[str] = []
    body_planes: dict[str, list[str]] = {}
    for p in planes:
        assets.append(f'<texture name={quoteattr(p.name)} type="2d" file={quoteattr(str(Path(p.image).resolve()))}/>')
        assets.append(
            f'<material name={quoteattr(p.name)} texture={quoteattr(p.name)} texrepeat="1 1" texuniform="false"/>'
        )
        xml = (
            f'<geom name={quoteattr("plane/" + p.name)} type="box" '
            f'size="{p.size[0] / 2:.9g} {p.size[1] / 2:.9g} 0.0005" '
            f'pos="{_f(p.pos)}" quat="{_f(p.quat)}" material={quoteattr(p.name)} contype="0" conaffinity="0" mass="0"/>'
        )
        (body_planes.setdefault(p.body, []) if p.body else world_planes).append(xml)
    for bname in set(body_cams) | set(body_planes):
        extra = "".join(body_cams.get(bname, []) + body_planes.get(bname, []))
        marker = f'<body name="{bname}" '
        i = robot_body.find(marker)
        if i < 0:
            raise ValueError(f"camera or plane mounted on unknown body {bname!r}")
        j = robot_body.find(">", i) + 1
        robot_body = robot_body[:j] + extra + robot_body[j:]
    objects_xml = []
    for o, pose in objects:
        objects_xml.append(object_xml(o, pose, s))
        objects_xml += _pieces_xml(o, pose, s)
    return f"""<mujoco model="bt_pour {desc.name}">
<!-- Generated by bt_pour.backends.mujoco.model from uf850.yaml, the URDF's proxies and the scene; do not edit. -->
<compiler angle="radian" autolimits="true"/>
<option timestep="{sol["timestep"]}" integrator="{sol["integrator"]}" cone="{sol["cone"]}" impratio="{sol["impratio"]}"
        noslip_iterations="{sol["noslip_iterations"]}" iterations="{sol["iterations"]}" tolerance="{sol["tolerance"]}"
        solver="{sol["solver_rigid"]}"/>
<size memory="64M"/>
<visual><global offwidth="{w}" offheight="{h}"/><quality shadowsize="0" offsamples="0"/>
<headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/></visual>
<asset>{"".join(assets)}</asset>
<worldbody>
<light name="sun" pos="0.4 0 2.0" dir="0 0 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
<geom name="floor" type="plane" size="3 3 0.1" pos="0 0 {top - tb.thickness - 0.72:.9g}" material="floor"
      contype="{SCENE_BIT}" conaffinity="{PARTICLE_BIT | SCENE_BIT}"/>
<geom name="table" type="box" size="{tb.size[0] / 2:.9g} {tb.size[1] / 2:.9g} {tb.thickness / 2:.9g}"
      pos="{tb.center[0]:.9g} {tb.center[1]:.9g} {top - tb.thickness / 2:.9g}" material="table"
      friction="{_f(s["objects"]["table_friction"])}" contype="{SCENE_BIT}" conaffinity="15"/>
{"".join(world_cams)}{"".join(world_planes)}
{robot_body}
{chr(10).join(objects_xml)}
</worldbody>
{tendon}
{actuators}
</mujoco>
"""


@dataclass
class World:
    """A compiled world: the model, the MJCF it came from, its MjSpec, and name look-ups."""

    xml: str
    spec: Any  # mujoco.MjSpec
    model: Any  # mujoco.MjModel
    object_ids: list[str] = field(default_factory=list)
    _geom_object: list[str | None] = field(default_factory=list)

    def object_of_geom(self, geom_id: int) -> str | None:
        """The scene object id a geom belongs to ("table", "robot", or None for floor/planes/particles)."""
        return self._geom_object[geom_id] if 0 <= geom_id < len(self._geom_object) else None

    def body_id(self, name: str) -> int:
        """Body id by name (KeyError if absent)."""
        import mujoco

        i = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
        if i < 0:
            raise KeyError(name)
        return i


def geom_owners(model: Any) -> list[str | None]:
    """Per geom: its scene object id, "table", "robot" or None — the labels of a segmentation image."""
    import mujoco

    out: list[str | None] = []
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        if name.startswith("object/"):
            out.append(name.split("/")[1])
        elif name.startswith("material/"):
            out.append(None)
        elif name == "table":
            out.append("table")
        elif name in ("floor",) or name.startswith("plane/") or name.startswith("particle/"):
            out.append(None)
        else:
            out.append("robot")
    return out


def build_world(
    scene: SceneDescription | PlanningScene,
    cameras: list[Camera] | None = None,
    planes: tuple[TexturedPlane, ...] | list[TexturedPlane] = (),
    settings: dict[str, Any] | None = None,
    spec: RobotSpec | None = None,
) -> World:
    """Compile the world of a scene (mujoco imported here, never by the kinematic default)."""
    import mujoco

    xml = build_world_xml(scene, cameras, planes, settings, spec)
    mjspec = mujoco.MjSpec.from_string(xml)
    model = mjspec.compile()
    desc, objects = _scene_parts(scene)
    return World(xml, mjspec, model, [o.id for o, _ in objects], geom_owners(model))
