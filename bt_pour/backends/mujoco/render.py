"""Offscreen rendering (EGL, OSMesa as fallback) and the MP4 of a run: a fixed camera beside the wrist view."""

from __future__ import annotations

import os
from typing import Any

import mujoco
import numpy as np


def load_before_gl() -> None:
    """Import triton (torch's GPU kernel compiler, which torchvision pulls in) before the first GL context, if it is
    installed: it and Mesa's llvmpipe each bundle LLVM, and triton loaded after Mesa crashes the process
    (measured here: a segfault in triton/knobs.py when the YOLO detector ran after a render)."""
    import importlib.util
    import sys

    if "triton" not in sys.modules and importlib.util.find_spec("triton") is not None:
        import triton  # noqa: F401


def gl_context(width: int, height: int) -> Any:
    """An offscreen GL context, current: the one MUJOCO_GL names, else EGL, else OSMesa (RuntimeError if none)."""
    load_before_gl()
    errors = []
    for name in dict.fromkeys([os.environ.get("MUJOCO_GL", "egl"), "egl", "osmesa"]):
        try:
            if name == "egl":
                from mujoco.egl import GLContext
            elif name == "osmesa":
                from mujoco.osmesa import GLContext
            else:
                continue
            ctx = GLContext(width, height)
            ctx.make_current()
            return ctx
        except Exception as exc:  # noqa: BLE001 - try the next GL platform
            errors.append(f"{name}: {type(exc).__name__}: {exc}")
    raise RuntimeError("no offscreen OpenGL (tried " + "; ".join(errors) + ")")


class OffscreenRenderer:
    """Renders named cameras of a model to RGB arrays, on its own GL context."""

    def __init__(self, model: Any, width: int = 480, height: int = 360) -> None:
        self.width, self.height = width, height
        self.ctx = gl_context(width, height)
        self.model = model
        self.scene = mujoco.MjvScene(model, maxgeom=4000)
        self.con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.con)
        self.opt = mujoco.MjvOption()
        self.cam = mujoco.MjvCamera()
        self.viewport = mujoco.MjrRect(0, 0, width, height)
        self.rgb = np.zeros((height, width, 3), dtype=np.uint8)

    def rebind(self, model: Any) -> None:
        """A recompiled model (particles added): new scene and render context."""
        if model is self.model:
            return
        self.ctx.make_current()
        self.model = model
        self.scene = mujoco.MjvScene(model, maxgeom=4000)
        self.con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.con)

    def render(self, data: Any, camera: str) -> np.ndarray:
        """RGB image of a named camera."""
        self.ctx.make_current()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self.cam.fixedcamid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        mujoco.mjv_updateScene(self.model, data, self.opt, None, self.cam, mujoco.mjtCatBit.mjCAT_ALL.value, self.scene)
        mujoco.mjr_render(self.viewport, self.scene, self.con)
        mujoco.mjr_readPixels(self.rgb, None, self.viewport, self.con)
        return np.flipud(self.rgb).copy()

    def close(self) -> None:
        """Release the GL context."""
        self.con.free()
        self.ctx.free()


class VideoRecorder:
    """Writes frames (overview | wrist, side by side) to an H.264 MP4 through imageio-ffmpeg."""

    def __init__(self, path: str, fps: float = 25.0, size: tuple[int, int] = (480, 360)) -> None:
        import imageio.v2 as imageio

        self.path = path
        self.fps = fps
        self.size = size
        self.writer = imageio.get_writer(path, fps=fps, codec="libx264", quality=7, macro_block_size=8)
        self.renderer: OffscreenRenderer | None = None
        self.frames = 0

    def frame(self, sim: Any) -> None:
        """Render the overview and wrist cameras now and append them as one frame."""
        if self.renderer is None:
            self.renderer = OffscreenRenderer(sim.model, *self.size)
        self.renderer.rebind(sim.model)
        left = self.renderer.render(sim.data, "overview")
        right = self.renderer.render(sim.data, "wrist")
        self.writer.append_data(np.concatenate([left, right], axis=1))
        self.frames += 1

    def close(self) -> None:
        """Finish the file."""
        self.writer.close()
        if self.renderer is not None:
            self.renderer.close()
