"""The `oracle` detector: the simulator's segmentation render as detections. A stand-in, labelled as such.

It reads the ground truth of the simulated sensor's last frame (which objects cover which pixels,
their true class and colour), so it measures what lifting, depth noise and calibration cost when
detection is perfect. Every result that uses it says `oracle`.
"""

from __future__ import annotations

import numpy as np

from bt_pour.failures import FailureCode, fail
from bt_pour.perception.detection import Detection, Thresholds, check_image
from bt_pour.perception.sensor import SimulatedRGBD

MIN_PIXELS = 40


class OracleDetector:
    """Detections from the simulator's segmentation of the frame just rendered (ground truth; not a real detector)."""

    name = "oracle"
    is_oracle = True

    def __init__(self, sensor: SimulatedRGBD, thresholds: Thresholds | None = None) -> None:
        self.sensor = sensor
        self.thresholds = thresholds or Thresholds()

    def detect(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> list[Detection]:
        """One detection per scene object visible in the sensor's last frame (which must be this image)."""
        rgb, depth = check_image(rgb, depth)
        frame = self.sensor.last_frame
        if frame is None or frame.rgb is not rgb or frame.truth is None:
            raise fail(
                FailureCode.PreconditionFailed,
                "the oracle detector only sees frames its simulated sensor has just rendered",
                stage="detector",
                field="rgb",
            )
        truth = frame.truth
        out = []
        for oid, st in self.sensor.scene.objects.items():
            mask = truth.object_mask(oid)
            n = int(mask.sum())
            if n < MIN_PIXELS:
                continue
            ys, xs = np.nonzero(mask)
            box = (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1)
            out.append(
                Detection(
                    st.spec.object_class, 1.0, box, mask, st.spec.color, self.name, {"oracle_object": oid, "pixels": n}
                )
            )
        return self.thresholds.filter(out)
