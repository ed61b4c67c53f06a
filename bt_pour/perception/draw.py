"""What the robot believes, as a picture: detections on the colour image beside the colourised depth."""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np

from bt_pour.perception.pipeline import PerceptionResult

_PALETTE = [(0, 255, 0), (255, 128, 0), (0, 200, 255), (255, 0, 255), (255, 255, 0), (0, 128, 255), (128, 255, 128)]


def colourised_depth(depth: np.ndarray, near: float = 0.3, far: float = 1.6) -> np.ndarray:
    """BGR image of a depth map (turbo colours, black where there is no depth)."""
    z = np.clip((depth - near) / (far - near), 0, 1)
    img = cv2.applyColorMap((255 * (1 - z)).astype(np.uint8), cv2.COLORMAP_TURBO)
    img[depth <= 0] = 0
    return img


def overlay(result: PerceptionResult, errors: dict[str, Any] | None = None) -> np.ndarray:
    """BGR picture: masks, boxes and ids on the colour image | the same on the colourised depth."""
    rgb = cv2.cvtColor(result.frame.rgb, cv2.COLOR_RGB2BGR)
    dep = colourised_depth(result.frame.depth)
    by_box = {o.box: o for o in result.objects}
    err = {r["perceived"]: r for r in (errors or {}).get("matched", [])}
    for k, det in enumerate(result.detections):
        colour = _PALETTE[k % len(_PALETTE)]
        obj = by_box.get(tuple(det.box))
        for img in (rgb, dep):
            if det.mask is not None:
                edge = cv2.morphologyEx(det.mask.astype(np.uint8), cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8))
                img[edge.astype(bool)] = colour
            x0, y0, x1, y1 = det.box
            cv2.rectangle(img, (x0, y0), (x1 - 1, y1 - 1), colour, 1)
            text = f"{obj.id if obj else det.label} {det.score:.2f}"
            if obj is not None and obj.id in err:
                text += f" err {err[obj.id]['position_error_mm']:.0f}mm"
            cv2.putText(img, text, (x0, max(y0 - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.38, (0, 0, 0), 3, cv2.LINE_AA)
            cv2.putText(img, text, (x0, max(y0 - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.38, colour, 1, cv2.LINE_AA)
    title = f"detector: {result.detector}" + (" (ORACLE: simulator ground truth)" if result.oracle else "")
    for img, what in ((rgb, title), (dep, "aligned depth (m): 0.3 red .. 1.6 blue, black = no data")):
        cv2.putText(img, what, (6, img.shape[0] - 8), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
    return np.hstack([rgb, dep])


def write_overlay(result: PerceptionResult, path: str, errors: dict[str, Any] | None = None) -> str:
    """Write the picture as PNG; returns the path."""
    if not cv2.imwrite(path, overlay(result, errors)):
        raise OSError(f"{path}: could not write the image")
    return path
