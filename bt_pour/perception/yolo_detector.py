"""The `yolo` detector: an ultralytics YOLO model with the user's weights (`--detector yolo --weights FILE`).

Detection or segmentation weights both work: boxes come from `Results.boxes` (xyxy, conf, cls), masks
(if the model segments) from `Results.masks.xy` polygons rasterised at the image's size. Class names
come from the weights; lifting maps them to scene classes (COCO's `cup`, `bowl`, `bottle`, `wine
glass`, `apple`, `orange` ... are known). ultralytics and torch are the `[yolo]` extra.
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from bt_pour.failures import FailureCode, fail
from bt_pour.perception.detection import Detection, Thresholds, check_image


class YoloDetector:
    """Runs an ultralytics YOLO model on the colour image (CPU by default)."""

    name = "yolo"
    is_oracle = False

    def __init__(
        self, weights: str | Path, thresholds: Thresholds | None = None, device: str = "cpu", imgsz: int = 640
    ) -> None:
        path = Path(weights)
        if not path.is_file():
            raise fail(
                FailureCode.SchemaInvalid, f"{path}: weights file not found", stage="detector", field="--weights"
            )
        if _llvm_clash():
            raise fail(
                FailureCode.PreconditionFailed,
                "an OpenGL (Mesa) context was made in this process before torch was loaded; torch's triton and "
                "Mesa both bundle LLVM and loading triton now would crash: create the YOLO detector first",
                stage="detector",
                field="--detector",
            )
        # the weights are local: ultralytics needs no network (no online checks, no usage events)
        os.environ.setdefault("YOLO_OFFLINE", "1")
        try:
            from ultralytics import YOLO
        except ImportError as exc:
            raise fail(
                FailureCode.PreconditionFailed,
                f"the yolo detector needs ultralytics and torch (pip install 'bt_pour[yolo]'): {exc}",
                stage="detector",
                field="--detector",
            ) from None
        try:
            self.model = YOLO(str(path))
        except Exception as exc:  # noqa: BLE001 - any loader error is a bad weights file for the user
            raise fail(
                FailureCode.SchemaInvalid,
                f"{path}: not loadable YOLO weights ({type(exc).__name__}: {exc})",
                stage="detector",
                field="--weights",
            ) from None
        self.weights = str(path)
        self.names: dict[int, str] = dict(self.model.names)
        self.thresholds = thresholds or Thresholds()
        self.device = device
        self.imgsz = imgsz

    def detect(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> list[Detection]:
        """Boxes (and masks) above each class's threshold; depth is not used."""
        rgb, _ = check_image(rgb, depth)
        floor = min([*self.thresholds.per_class.values(), self.thresholds.default])
        bgr = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)  # ultralytics reads numpy images as BGR (OpenCV's order)
        results = self.model.predict(bgr, conf=floor, device=self.device, imgsz=self.imgsz, verbose=False)
        return self.thresholds.filter(self.detections_from_result(results[0], rgb.shape[:2]))

    def detections_from_result(self, result: Any, shape: tuple[int, int]) -> list[Detection]:
        """Detections of one ultralytics `Results` (boxes in pixels of the original image)."""
        boxes = result.boxes
        if boxes is None or len(boxes) == 0:
            return []
        xyxy = boxes.xyxy.cpu().numpy()
        conf = boxes.conf.cpu().numpy()
        cls = boxes.cls.cpu().numpy().astype(int)
        polys = result.masks.xy if getattr(result, "masks", None) is not None else None
        h, w = shape
        names = getattr(result, "names", None) or self.names
        out = []
        for k in range(len(xyxy)):
            x0, y0, x1, y1 = xyxy[k]
            box = (
                int(np.floor(max(x0, 0))),
                int(np.floor(max(y0, 0))),
                int(np.ceil(min(x1, w))),
                int(np.ceil(min(y1, h))),
            )
            mask = None
            if polys is not None and len(polys[k]) >= 3:
                m = np.zeros((h, w), dtype=np.uint8)
                cv2.fillPoly(m, [np.round(polys[k]).astype(np.int32)], 1)
                mask = m.astype(bool)
            label = str(names.get(int(cls[k]), f"class_{cls[k]}"))
            out.append(Detection(label, float(conf[k]), box, mask, None, self.name, {"class_index": int(cls[k])}))
        return out


def _llvm_clash() -> bool:
    """Whether Mesa's LLVM is loaded and triton (its own LLVM) not yet: importing torchvision now would crash."""
    if "triton" in sys.modules or importlib.util.find_spec("triton") is None:
        return False
    try:
        with open("/proc/self/maps", encoding="utf-8") as maps:
            return any("libLLVM" in line for line in maps)
    except OSError:
        return False
