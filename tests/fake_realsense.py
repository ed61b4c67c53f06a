"""A stand-in for Intel's `pyrealsense2` with the calls RealSenseSource makes, behaving as the device does:
a producer thread delivers frame pairs at the stream rate, `wait_for_frames` blocks until the next one
and raises RuntimeError("Frame didn't arrive within N") on timeout; `start` fails when no device is set."""

from __future__ import annotations

import threading
import time

import numpy as np


class stream:  # noqa: N801 - the SDK's names
    depth, color = "depth", "color"


class format:  # noqa: N801, A001
    z16, rgb8 = "z16", "rgb8"


class _Intrinsics:
    def __init__(self, w, h):
        self.width, self.height, self.fx, self.fy = w, h, 612.3, 611.9
        self.ppx, self.ppy = w / 2 - 0.5 + 1.2, h / 2 - 0.5 - 0.7
        self.coeffs = [0.0, 0.0, 0.0, 0.0, 0.0]
        self.model = "brown_conrady"


class _Profile:
    def __init__(self, dev):
        self.dev = dev

    def get_device(self):
        return self

    def first_depth_sensor(self):
        return self

    def get_depth_scale(self):
        return 0.001

    def get_stream(self, kind):
        return self

    def as_video_stream_profile(self):
        return self

    def get_intrinsics(self):
        return _Intrinsics(*self.dev.color_size)


class _Frame:
    def __init__(self, data):
        self._data = data

    def get_data(self):
        return self._data

    def __bool__(self):
        return self._data is not None


class _FrameSet:
    def __init__(self, color, depth):
        self.color, self.depth = color, depth


class config:  # noqa: N801
    def __init__(self):
        self.streams = {}

    def enable_device(self, serial):
        self.serial = serial

    def enable_stream(self, kind, w, h, fmt, fps):
        self.streams[kind] = (w, h, fmt, fps)


class Device:
    """What the fake camera sees: a plane at `z_mm` with a square step nearer, colour stripes."""

    def __init__(self, fps=30, z_mm=800, stall_after=None):
        self.fps, self.z_mm, self.stall_after = fps, z_mm, stall_after
        self.color_size = (640, 480)


DEVICE: Device | None = None  # set by the test; None is "No device connected"


class pipeline:  # noqa: N801
    def __init__(self):
        self._cv = threading.Condition()
        self._latest = None
        self._seq = 0
        self._taken = 0
        self._stop = threading.Event()
        self.waits = []

    def start(self, cfg):
        if DEVICE is None:
            raise RuntimeError("No device connected")
        self.dev = DEVICE
        self.dev.color_size = cfg.streams["color"][:2]
        self._depth_size = cfg.streams["depth"][:2]
        self._thread = threading.Thread(target=self._produce, daemon=True)
        self._thread.start()
        return _Profile(self.dev)

    def _produce(self):
        period = 1.0 / self.dev.fps
        n = 0
        while not self._stop.is_set():
            time.sleep(period)
            if self.dev.stall_after is not None and n >= self.dev.stall_after:
                continue
            w, h = self._depth_size
            depth = np.full((h, w), self.dev.z_mm, np.uint16)
            depth[h // 3 : h // 2, w // 3 : w // 2] = self.dev.z_mm - 200
            cw, ch = self.dev.color_size
            color = np.zeros((ch, cw, 3), np.uint8)
            color[:, :, 0] = (np.arange(cw) % 256).astype(np.uint8)
            with self._cv:
                self._latest = _FrameSet(color, depth)
                self._seq += 1
                self._cv.notify_all()
            n += 1

    def wait_for_frames(self, timeout_ms=5000):
        t0 = time.monotonic()
        with self._cv:
            ok = self._cv.wait_for(lambda: self._seq > self._taken, timeout=timeout_ms / 1000)
            self.waits.append(time.monotonic() - t0)
            if not ok:
                raise RuntimeError(f"Frame didn't arrive within {timeout_ms}")
            self._taken = self._seq
            return self._latest

    def stop(self):
        if self._stop.is_set():
            raise RuntimeError("stop() cannot be called before start()")
        self._stop.set()


class align:  # noqa: N801
    """Aligns depth to colour: nearest-neighbour resampling onto the colour grid (the fake has no baseline)."""

    def __init__(self, to):
        self.to = to

    def process(self, fs):
        ch, cw = fs.color.shape[:2]
        dh, dw = fs.depth.shape
        ys = (np.arange(ch) * dh / ch).astype(int)
        xs = (np.arange(cw) * dw / cw).astype(int)
        return _Aligned(fs.color, fs.depth[ys][:, xs])


class _Aligned:
    def __init__(self, color, depth):
        self._c, self._d = color, depth

    def get_depth_frame(self):
        return _Frame(self._d)

    def get_color_frame(self):
        return _Frame(self._c)
