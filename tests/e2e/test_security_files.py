"""Files and manifests under the second outside attack (issue 26, points 9, 11 and 12)."""

from __future__ import annotations

import json
import math
import os
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

import numpy as np
import pytest

from bt_pour.bt import loader as loader_module
from bt_pour.bt.loader import TreeError, TreeLoader
from bt_pour.failures import FailureError
from bt_pour.perception.camera import CameraFileError, load_camera_file
from bt_pour.protocol import manifest as manifest_module
from bt_pour.protocol.manifest import ManifestError, default_skill_dirs, load_manifests, pour_limits
from bt_pour.protocol.perceived import validate_perceived_scene
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.scene.description import SceneError, load_scene_file
from tests.helpers import ROOT, load, run_cli

CUP = "{id: a, class: cup, position: [0.4, 0, %s], radius: 0.03, height: 0.1}"


# -- 12: camera files ----------------------------------------------------------------------------------------------


def _scene_with_camera(tmp_path: Path, camera: str) -> Path:
    p = tmp_path / "scene.yaml"
    p.write_text("name: s\nobjects: []\ncamera: " + camera + "\n")
    return p


@pytest.mark.parametrize("kind", ["dev_zero", "fifo"])
def test_a_camera_file_that_is_no_file_is_a_structured_error_not_a_hang(tmp_path, kind):
    """Point 12: `camera.file: /dev/zero` read 3.4 GB then MemoryError, a FIFO hung. Both are now one structured
    error naming the file and field, at once."""
    if kind == "fifo":
        path = tmp_path / "cam.fifo"
        os.mkfifo(path)
    else:
        path = Path("/dev/zero")
    scene = _scene_with_camera(tmp_path, f"{{file: {path}}}")
    r = run_cli("calibrate", "--scene", str(scene), "--out", str(tmp_path / "c.yaml"), "--json", timeout=120)
    doc = json.loads(r.stdout)
    assert r.returncode == 1 and "Traceback" not in r.stdout + r.stderr
    assert doc["failure"]["code"] == "SchemaInvalid" and str(path) in doc["failure"]["message"]
    with pytest.raises(CameraFileError) as exc:  # (in this process only once the CLI has shown it does not hang)
        load_camera_file(path)
    assert exc.value.file == str(path) and "regular file" in exc.value.expected


def test_a_camera_at_1e300_m_is_a_structured_error(tmp_path):
    """Point 12: a camera at 1e300 m was a traceback (MuJoCo: 'yaxis too small'); a scene's camera mount and a
    camera file's T_base_camera are now bounded to the workspace, with the file and field named."""
    scene = _scene_with_camera(tmp_path, "{position: [1.0e300, 0, 1.0]}")
    with pytest.raises(SceneError) as exc:
        load_scene_file(scene)
    assert exc.value.field == "camera.position[0]"
    r = run_cli("calibrate", "--scene", str(scene), "--out", str(tmp_path / "c.yaml"), "--json")
    f = json.loads(r.stdout)["failure"]
    assert r.returncode == 1 and "Traceback" not in r.stdout + r.stderr and "camera.position" in f["field"]
    text = (ROOT / "bt_pour" / "perception" / "data" / "d435i.yaml").read_text()
    far = tmp_path / "far.yaml"
    far.write_text(text + "T_base_camera: [[1, 0, 0, 1.0e300], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n")
    with pytest.raises(CameraFileError) as exc2:
        load_camera_file(far)
    assert exc2.value.field == "T_base_camera" and "within" in exc2.value.expected


# -- 12: images in calibrate ---------------------------------------------------------------------------------------


def _png_bomb(path: Path, side: int = 16384) -> None:
    """A valid grayscale PNG of side x side zeros (~260 kB on disk, side^2 x 3 bytes once decoded as colour)."""
    comp = zlib.compressobj(9)
    row = b"\x00" * (side + 1)  # filter byte + pixels
    data = b"".join(comp.compress(row) for _ in range(side)) + comp.flush()

    def chunk(kind: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    ihdr = struct.pack(">IIBBBBB", side, side, 8, 0, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", data) + chunk(b"IEND", b""))


# The child's own peak (VmHWM belongs to its address space; ru_maxrss would start from the forking parent's).
_PEAK = """
import json, sys
from bt_pour.cli.main import main
code = main(sys.argv[1:])
hwm = next(ln for ln in open("/proc/self/status") if ln.startswith("VmHWM:"))
print(json.dumps({"peak_mb": int(hwm.split()[1]) / 1024}))
"""


@pytest.mark.parametrize("kind", ["bomb", "large", "fifo"])
def test_a_png_bomb_or_a_fifo_image_in_calibrate_is_refused_before_decoding(tmp_path, kind):
    """Point 12: a 243 KiB PNG bomb used 1.8 GB in `calibrate` and a FIFO image hung. The header's pixel count is
    bounded before anything is decoded, and only a regular file is opened."""
    image = tmp_path / ("image.fifo" if kind == "fifo" else "image.png")
    if kind != "fifo":  # 16384^2: past Pillow's own bomb limit; 8192^2 (192 MB decoded): past ours only
        _png_bomb(image, 16384 if kind == "bomb" else 8192)
        assert image.stat().st_size < 400_000
    else:
        os.mkfifo(image)
    views = tmp_path / "views.yaml"
    pose = "[[1, 0, 0, 0.4], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]"
    views.write_text(f"views:\n  - {{image: {image.name}, T_base_plate: {pose}}}\n")
    argv = ["calibrate", "--views", str(views), "--out", str(tmp_path / "c.yaml"), "--json"]
    r = subprocess.run(
        [sys.executable, "-c", _PEAK, *argv], cwd=ROOT, capture_output=True, text=True, timeout=120,
        stdin=subprocess.DEVNULL,
    )  # fmt: skip
    lines = r.stdout.strip().splitlines()
    doc, peak = json.loads("\n".join(lines[:-1])), json.loads(lines[-1])["peak_mb"]
    print(f"{kind}: {doc['failure']['message']}; peak RSS {peak:.0f} MB")
    assert doc["failure"]["field"] == "views[0].image" and str(image) in doc["failure"]["message"]
    assert "Traceback" not in r.stderr
    if kind != "fifo":
        assert "pixels" in doc["failure"]["message"] and "before decoding" in doc["failure"]["message"]
        assert kind == "bomb" or "8192 x 8192" in doc["failure"]["message"]
    if kind == "bomb":
        assert peak < 700  # MB; decoding it alone takes 768 MB
    if kind == "fifo":
        assert "not a regular file" in doc["failure"]["message"]


# -- 12: scene coordinates -----------------------------------------------------------------------------------------


def test_objects_at_z_1e9_are_refused_from_a_file_and_from_perception(tmp_path):
    """Point 12: objects at z = 1e9 m were accepted and planned. The scene model bounds an object's base to at most
    MAX_ABOVE_TABLE over the table top, for scene files and for perceived scenes (setup_scene) alike."""
    p = tmp_path / "s.yaml"
    p.write_text("name: s\nobjects:\n  - " + CUP % "1.0e9" + "\n")
    with pytest.raises(SceneError) as exc:
        load_scene_file(p)
    assert exc.value.field == "objects[0].position" and "above the table top" in exc.value.expected
    data = {"name": "p", "objects": [{"id": "a", "class": "cup", "position": [0.4, 0, 1e9], "radius": 0.03,
                                      "height": 0.1}]}  # fmt: skip
    with pytest.raises(FailureError) as exc2:
        validate_perceived_scene(data, "camera")
    assert exc2.value.failure.code == "OutOfRange" and exc2.value.failure.field == "objects[0].position"
    p.write_text("name: s\nobjects:\n  - " + CUP % "0.5" + "\n")  # a shelf half a metre up still loads
    assert load_scene_file(p).objects[0].position[2] == 0.5


# -- 11: tree includes ---------------------------------------------------------------------------------------------


def _include_chain(tmp_path: Path, k: int) -> Path:
    """Four files, each including the next k times (k^3 leaves below the first): the issue's blow-up."""
    (tmp_path / "t3.yaml").write_text("name: t3\nroot: {skill: get_scene}\n")
    for i in (2, 1, 0):
        kids = "".join(f"    - {{include: t{i + 1}.yaml}}\n" for _ in range(k))
        (tmp_path / f"t{i}.yaml").write_text(f"name: t{i}\nroot:\n  sequence:\n{kids}")
    return tmp_path / "t0.yaml"


def test_tree_includes_are_bounded_in_expanded_size(tmp_path):
    """Point 11: includes brought the billion laughs back (K = 16: 40 s and 413 MB; K = 32 unbounded). The expanded
    tree is now bounded in nodes and bytes read; a small include chain still loads."""
    loader = TreeLoader(load_manifests())
    assert len(loader.load(_include_chain(tmp_path, 3)).leaves) == 27
    t0 = time.process_time()
    with pytest.raises(TreeError) as exc:
        loader.load(_include_chain(tmp_path, 32))
    cpu = time.process_time() - t0
    print(f"K = 32 refused after {cpu:.2f} s CPU")
    assert f"more than {loader_module.MAX_TREE_NODES} nodes" in str(exc.value) and len(exc.value.errors) == 1
    assert str(tmp_path / "t0.yaml") in str(exc.value)
    r = run_cli("trees", "validate", str(tmp_path / "t0.yaml"), timeout=120)
    assert r.returncode == 1 and "nodes" in r.stdout + r.stderr and "Traceback" not in r.stdout + r.stderr


# -- 9: a manifest may only narrow the verifier ------------------------------------------------------------------


def _pour_manifest(folder: Path, name: str, tilt: str, extra: str = "") -> Path:
    folder.mkdir(exist_ok=True)
    (folder / f"{name}.yaml").write_text(
        f"name: {name}\ndescription: x\nkind: actuating\ntemplate: pour\nparameters:\n"
        "  target: {type: object_id, reference: {container: true, not_held: true}}\n"
        f"  tilt_deg: {{type: number, minimum: 0, {tilt} optional: true}}\n{extra}"
        "preconditions: [holding_container, above_target]\n"
    )
    return folder


def test_an_extra_pour_manifest_cannot_loosen_the_verifier(tmp_path):
    """Point 9: one `--skills` manifest bound to the pour template with tilt_deg unbounded set the verifier's tilt,
    rate and hold bounds to None for every pour (`pour_free {tilt_deg: 170}` verified and executed); even one
    bounded at 100 deg that did not expose duration or rate unset those. Now the verifier's bounds are the
    ceiling (the robot's and the materials'), a manifest past it is refused at load, and one within it only
    narrows what it exposes."""
    free = _pour_manifest(tmp_path / "free", "pour_free", "")
    with pytest.raises(ManifestError, match=r"pour_free.yaml: parameters.tilt_deg: no maximum.*only narrow"):
        load_manifests(default_skill_dirs() + [free])
    steep = _pour_manifest(tmp_path / "steep", "pour_steep", "maximum: 170,")
    with pytest.raises(ManifestError, match="maximum 170"):
        load_manifests(default_skill_dirs() + [steep])
    gentle = _pour_manifest(tmp_path / "gentle", "pour_gentle", "maximum: 100,")
    reg = load_manifests(default_skill_dirs() + [gentle])
    limits, ceiling = pour_limits(reg), manifest_module.POUR_CEILING
    assert None not in limits.values()
    assert limits["pour_tilt_max"] == pytest.approx(math.radians(ceiling["tilt_deg"]))  # the shipped pour's
    assert limits["pour_hold_max"] == ceiling["duration_s"]
    assert limits["pour_rate_max"] == pytest.approx(math.radians(ceiling["max_rate_deg_s"]))
    rt = ToolRuntime(load("t1"), registry=reg)
    s = rt.planner.verifier.settings
    assert s.pour_tilt_max is not None and s.pour_rate_max is not None and s.pour_hold_max is not None
    narrow = {k: v for k, v in reg.items() if k != "pour"}  # only the 100 deg manifest binds the pour
    assert pour_limits(narrow)["pour_tilt_max"] == pytest.approx(math.radians(100))
    assert np.isclose(pour_limits(narrow)["pour_hold_max"], ceiling["duration_s"])
