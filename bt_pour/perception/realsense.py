"""A real Intel RealSense (D435i) behind the frame-source interface, through Intel's `pyrealsense2` SDK.

Colour 640x480 RGB8 and depth 848x480 Z16 at 30 fps; depth is aligned to colour by the SDK's
`rs.align`, scaled by the device's depth scale to metres. The colour stream's own factory intrinsics
replace the camera file's (the extrinsic still comes from `bt-pour calibrate`). `read` blocks until
a frame arrives (`wait_for_frames`) and turns a timeout or a lost device into PerceptionFailed.
What needs the hardware (tested here only against a fake SDK) is listed in the README.
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import Any

import numpy as np

from bt_pour.failures import FailureCode, fail
from bt_pour.perception.camera import CameraModel, Intrinsics, load_camera_file
from bt_pour.perception.frames import RGBDFrame


def _sdk() -> Any:
    try:
        import pyrealsense2 as rs
    except ImportError:
        raise fail(
            FailureCode.PreconditionFailed,
            "the RealSense source needs Intel's SDK (pip install 'bt_pour[realsense]')",
            stage="realsense",
        ) from None
    return rs


class RealSenseSource:
    """Aligned RGB-D frames from a RealSense device (`rs` may be a stand-in module with the same API, for tests)."""

    def __init__(
        self,
        camera: CameraModel | None = None,
        rs: Any = None,
        color_size: tuple[int, int] = (640, 480),
        depth_size: tuple[int, int] = (848, 480),
        fps: int = 30,
        serial: str | None = None,
    ) -> None:
        self.rs = rs or _sdk()
        self.camera = camera or load_camera_file()
        self.name = "realsense"
        self._count = 0
        rsm = self.rs
        # with nothing plugged in, pipeline.start waits 15 s before it says so; the device list answers at once
        if hasattr(rsm, "context") and len(rsm.context().query_devices()) == 0:
            raise fail(FailureCode.PerceptionFailed, "RealSense: No device connected", stage="realsense")
        self.pipeline = rsm.pipeline()
        config = rsm.config()
        if serial:
            config.enable_device(serial)
        config.enable_stream(rsm.stream.depth, depth_size[0], depth_size[1], rsm.format.z16, fps)
        config.enable_stream(rsm.stream.color, color_size[0], color_size[1], rsm.format.rgb8, fps)
        try:
            profile = self.pipeline.start(config)
        except RuntimeError as exc:
            raise fail(
                FailureCode.PerceptionFailed, f"RealSense: cannot start the camera: {exc}", stage="realsense"
            ) from None
        self.depth_scale = float(profile.get_device().first_depth_sensor().get_depth_scale())
        vsp = profile.get_stream(rsm.stream.color).as_video_stream_profile()
        ri = vsp.get_intrinsics()
        coeffs = tuple(float(c) for c in list(ri.coeffs)[:5]) or (0.0,) * 5
        self.intrinsics = Intrinsics(int(ri.width), int(ri.height), ri.fx, ri.fy, ri.ppx, ri.ppy, coeffs)
        self.camera = replace(self.camera, intrinsics=self.intrinsics)
        self.align = rsm.align(rsm.stream.color)

    def read(self, timeout_s: float = 5.0) -> RGBDFrame:
        """Block until the next frame pair, align depth to colour, return it (PerceptionFailed on timeout)."""
        try:
            frames = self.pipeline.wait_for_frames(int(timeout_s * 1000))
        except RuntimeError as exc:
            raise fail(
                FailureCode.PerceptionFailed, f"RealSense: no frame within {timeout_s:g} s ({exc})", stage="realsense"
            ) from None
        aligned = self.align.process(frames)
        depth, color = aligned.get_depth_frame(), aligned.get_color_frame()
        if not depth or not color:
            raise fail(FailureCode.PerceptionFailed, "RealSense: a frame without colour or depth", stage="realsense")
        z = np.asanyarray(depth.get_data()).astype(np.float32) * np.float32(self.depth_scale)
        rgb = np.ascontiguousarray(np.asanyarray(color.get_data()), dtype=np.uint8)
        if rgb.shape[:2] != z.shape or rgb.shape[:2] != (self.intrinsics.height, self.intrinsics.width):
            raise fail(
                FailureCode.PerceptionFailed,
                f"RealSense: aligned depth {z.shape} does not match colour {rgb.shape[:2]}",
                stage="realsense",
            )
        self._count += 1
        return RGBDFrame(rgb, z, self.intrinsics, time.time(), self._count, self.name)

    def close(self) -> None:
        """Stop the pipeline (idempotent)."""
        if self.pipeline is not None:
            try:
                self.pipeline.stop()
            except RuntimeError:
                pass
            self.pipeline = None
