"""The table tare: each look measures its depth's own error against the table top and takes it out.

A stereo camera's depth error is smooth (waves tens of pixels across, from the matcher's subpixel bias): a flat
target at a known distance measures it, which is Intel's own "tare" for the D400 series (Intel RealSense
self-calibration white paper, rev. 2.5). Here the target is the table: the extrinsic (from the ChArUco pipeline,
colour only) gives the range at which every pixel's ray meets the table top, and every pixel that shows the table
(not in a detection grown by `DETECTION_MARGIN_PX`, inside the table by `EDGE_MARGIN_M`, within the depth
sensor's `range_bound` of that range: 3x the datasheet's 2 % RMS) measures the depth's relative error there. A
normalised convolution spreads those measurements into the pixels of objects (and the arm), with the narrowest
Gaussian of a ladder that finds enough table round each pixel; one robust re-pass drops table pixels more than
`OUTLIER_SIGMA` off the first field (a flat thing the detector missed). The tared depth is depth / (1 + error).
A detection that may be the table itself, raised by the error where the field crests (`raised_table`), has its
pixels of the table's colour measured too, so the crest under it is not left out.

It trusts the scene's table height and the extrinsic over the depth: an error of either reads as a uniform depth
error and is "taken out" with it (the report's `offset_pct`, and a warning above `OFFSET_WARN_PCT`).
Limits: a field that bends within an object (waves narrower than the object) is not followed; where no table
surrounds a pixel (the arm's image at the top of the frame) the widest rung's estimate is all there is.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from bt_pour.perception.camera import CameraModel
from bt_pour.scene.description import Table

DETECTION_MARGIN_PX = 4  # a detection's mask grown by this is not table (its silhouette's shaded rim)
EDGE_MARGIN_M = 0.03  # table pixels this far inside the table's edge (its rim and what hangs over it are not)
COARSE = 4  # the field is estimated on a grid this much coarser than the image (it is smooth)
SIGMAS_PX = (4.0, 8.0, 16.0, 32.0, 64.0)  # the spreading ladder, in image pixels
SUPPORT = 0.3  # a rung is used where table pixels carry at least this share of its Gaussian's weight
OUTLIER_SIGMA = 4.0  # the re-pass drops table pixels this many robust sigmas off the first field
MIN_TABLE_PIXELS = 2000  # fewer table pixels than this: the look is left untared (nothing to measure against)
# A mask whose top edge hides the table in fewer than this share of its columns hides nothing behind it: measured on
# colour-detector segments of harsh looks (seeds no study result depends on: t1/3, t3/0, t3/13, t2/24): patches of
# raised table 0.00-0.08, things of the table's colour 0.10-0.85, most above 0.27.
RAISED_MAX_OCCLUDING = 0.1
OCCLUDING_ROWS = 4  # how far above a column's top (px) a hidden table shows
RAISED_MAX_ABOVE = 0.02  # share of a mask's pixels above the table's band beyond which it is a thing, not table
NEGLIGIBLE_PCT = 0.2  # a tare moving the depth less than this (p95, %) changes no detection: the detector is asked once
# The tare trusts the table's stated height and the extrinsic over the depth: a uniform error this large over the
# whole table is more likely theirs (1 cm of table height reads as ~1 % at this mount's range) than a depth error
# with zero mean, and the report says so.
OFFSET_WARN_PCT = 0.5
OFFSET_WARNING = (
    "the depth errs uniformly over the whole table: check the scene's table height and the camera's extrinsic "
    "(the tare trusts both over the depth)"
)


@dataclass
class Tare:
    """One look's measured depth error: the field (relative, H x W) and what it rests on."""

    field: np.ndarray
    table_pixels: int
    error_pct_p50: float
    error_pct_p95: float
    offset_pct: float  # the signed median error over the table: its uniform part
    correction_pct_p95: float  # how much the tare moves the look's valid depth (p95 of |error|, %)
    table_coloured_pixels: int = 0  # table-coloured pixels of raised-table detections offered (before the re-pass)

    @property
    def negligible(self) -> bool:
        """Whether the tare moves the depth too little to change a detection (`NEGLIGIBLE_PCT`)."""
        return self.correction_pct_p95 < NEGLIGIBLE_PCT

    def apply(self, depth: np.ndarray) -> np.ndarray:
        """The tared depth (invalid pixels, 0 or not finite, become 0)."""
        valid = np.isfinite(depth) & (depth > 0)
        return np.where(valid, depth / (1.0 + self.field), 0.0).astype(np.float32)


def table_range(camera: CameraModel, table: Table) -> tuple[np.ndarray, np.ndarray]:
    """Per pixel: the depth (camera z) at which its ray meets the table top, and whether it meets it well inside."""
    T = camera.T_base_camera
    rx, ry = camera.intrinsics.ray_grid()
    rays = np.stack([rx, ry, np.ones_like(rx)], axis=-1).astype(np.float64)  # camera frame, z = 1
    R, t = np.asarray(T.rotation), np.asarray(T.translation)
    down = rays @ R[2]  # base-frame z of each ray per unit camera depth
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (table.height - t[2]) / down
    hits = np.isfinite(z) & (z > 0)
    z = np.where(hits, z, 0.0)
    x = t[0] + (rays @ R[0]) * z
    y = t[1] + (rays @ R[1]) * z
    cx, cy = table.center
    half_x, half_y = table.size[0] / 2 - EDGE_MARGIN_M, table.size[1] / 2 - EDGE_MARGIN_M
    inside = (np.abs(x - cx) <= half_x) & (np.abs(y - cy) <= half_y)
    return z.astype(np.float32), hits & inside


def measure(
    depth: np.ndarray,
    camera: CameraModel,
    table: Table,
    occupied: np.ndarray | None,
    ranges: tuple[np.ndarray, np.ndarray] | None = None,
    rgb: np.ndarray | None = None,
    raised: np.ndarray | None = None,
) -> Tare | None:
    """The depth error of one look, measured on the table (None if too little table shows); `ranges` is
    `table_range(camera, table)` when the caller has it. With the colour image and `raised` (the masks of the
    detections that may be table raised by the error, `raised_table`), their pixels of the table's own colour are
    measured too (`_table_coloured`)."""
    z_table, on_table = ranges if ranges is not None else table_range(camera, table)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(on_table & (depth > 0), depth / np.maximum(z_table, 1e-6) - 1.0, np.nan)
    usable = np.isfinite(rel) & (np.abs(rel) < camera.depth.range_bound)
    coloured = 0
    if occupied is not None and occupied.any():
        grown = cv2.dilate(occupied.astype(np.uint8), np.ones((2 * DETECTION_MARGIN_PX + 1,) * 2, np.uint8)) > 0
        free = usable & ~grown
        if rgb is not None and raised is not None and raised.any() and int(free.sum()) >= MIN_TABLE_PIXELS:
            extra = usable & raised & _table_coloured(rgb, free)  # the masks' own pixels, not their rims
            coloured = int(extra.sum())
            free |= extra
        usable = free
    if int(usable.sum()) < MIN_TABLE_PIXELS:
        return None
    field = _spread(np.where(usable, rel, 0.0), usable)
    resid = rel - field
    sigma = 1.4826 * float(np.median(np.abs(resid[usable] - np.median(resid[usable]))))
    keep = usable & (np.abs(resid) <= OUTLIER_SIGMA * max(sigma, 1e-5))
    if int(keep.sum()) >= MIN_TABLE_PIXELS and int(keep.sum()) < int(usable.sum()):
        field = _spread(np.where(keep, rel, 0.0), keep)
        usable = keep
    at = np.abs(field[usable]) * 100
    offset = float(np.median(rel[usable])) * 100
    field = field.astype(np.float32)
    valid = depth > 0
    moved = float(np.percentile(np.abs(field[valid]), 95) * 100) if valid.any() else 0.0
    return Tare(field, int(usable.sum()), float(np.median(at)), float(np.percentile(at, 95)), offset, moved, coloured)


def raised_table(
    mask: np.ndarray, depth: np.ndarray, ranges: tuple[np.ndarray, np.ndarray], camera: CameraModel
) -> bool:
    """Whether a detection's mask may be the table itself, raised off its plane by the depth's smooth error (a patch
    at a crest of the field, which the colour detector segments where the table has a thing's colour): almost
    nothing of it lies nearer than the table's range by more than the sensor's bound (`RAISED_MAX_ABOVE`), and its
    top edge hides no table behind it (`occluding_share` under `RAISED_MAX_OCCLUDING`). A thing standing on the
    table does one or the other: a tall one rises out of the band, a low one hides the table beyond its far side."""
    z_table, on_table = ranges
    inside = mask & (depth > 0) & on_table
    if not inside.any():
        return False
    rel = depth[inside] / np.maximum(z_table[inside], 1e-6) - 1.0
    if float((rel < -camera.depth.range_bound).mean()) > RAISED_MAX_ABOVE:
        return False
    return occluding_share(mask, depth, on_table) < RAISED_MAX_OCCLUDING


def occluding_share(
    mask: np.ndarray,
    depth: np.ndarray,
    on_table: np.ndarray,
    rows: int = OCCLUDING_ROWS,
) -> float:
    """The share of a mask's columns whose top edge hides the table: within `rows` above the column's topmost mask
    pixel (the far side of a thing seen from above), a table pixel farther than it by more than the colour
    detector's `depth_step`. Pixels off the table (the floor beyond its edge) do not count."""
    from bt_pour.perception.color_detector import depth_step

    cols = np.flatnonzero(mask.any(axis=0))
    if len(cols) == 0:
        return 0.0
    top = np.argmax(mask[:, cols], axis=0)
    z_top = depth[top, cols].astype(np.float64)
    seen = z_top > 0
    hides = np.zeros(len(cols), dtype=bool)
    for off in range(1, rows + 1):
        r = top - off
        ok = seen & (r >= 0)
        rr, cc = np.maximum(r, 0), cols
        z_up = depth[rr, cc].astype(np.float64)
        hides |= ok & (z_up > 0) & on_table[rr, cc] & (z_up - z_top > depth_step(z_top))
    return float(hides[seen].mean()) if seen.any() else 0.0


def _table_coloured(rgb: np.ndarray, table: np.ndarray) -> np.ndarray:
    """Per pixel: whether it has the colour of the pixels `table` marks (their median in CIELAB, within the colour
    detector's `TABLE_COLOUR_LAB`). A detection the depth's error raised off a table-coloured table (a patch at a
    crest of the field) is the table itself, and excluding it would leave the crest unmeasured."""
    from bt_pour.perception.color_detector import TABLE_COLOUR_LAB, cielab

    lab = cielab(rgb.reshape(-1, 3)).reshape(rgb.shape)
    ys, xs = np.nonzero(table)
    step = max(1, len(ys) // 20000)
    median = np.median(lab[ys[::step], xs[::step]], axis=0)
    return np.abs(lab - median.astype(np.int16)).sum(axis=2) < TABLE_COLOUR_LAB


def _spread(values: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Normalised convolution of sparse measurements into a full field, narrowest rung with enough support first."""
    h, w = values.shape
    hc, wc = -(-h // COARSE), -(-w // COARSE)
    pad = ((0, hc * COARSE - h), (0, wc * COARSE - w))
    wt = np.pad(weights.astype(np.float64), pad).reshape(hc, COARSE, wc, COARSE).sum(axis=(1, 3))
    num = np.pad(values * weights, pad).reshape(hc, COARSE, wc, COARSE).sum(axis=(1, 3))
    ones = _coverage(h, w)
    out = np.full((hc, wc), np.nan)
    for s in SIGMAS_PX:
        bw, bn, bo = (cv2.GaussianBlur(a, (0, 0), s / COARSE, borderType=cv2.BORDER_CONSTANT) for a in (wt, num, ones))
        est = np.divide(bn, bw, out=np.zeros_like(bn), where=bw > 1e-9)
        good = np.isnan(out) & (bw >= SUPPORT * np.maximum(bo, 1e-9))
        out[good] = est[good]
    rest = np.isnan(out)
    out[rest] = est[rest]  # beyond every rung's support (no table near): the widest rung's estimate, 0 without any
    full = cv2.resize(out, (wc * COARSE, hc * COARSE), interpolation=cv2.INTER_LINEAR)
    return full[:h, :w]


@functools.lru_cache(maxsize=4)
def _coverage(h: int, w: int) -> np.ndarray:
    """Image pixels per coarse cell (COARSE^2 inside, fewer at the padded edges); read only."""
    hc, wc = -(-h // COARSE), -(-w // COARSE)
    pad = ((0, hc * COARSE - h), (0, wc * COARSE - w))
    out = np.pad(np.ones((h, w)), pad).reshape(hc, COARSE, wc, COARSE).sum(axis=(1, 3))
    out.setflags(write=False)
    return out


def report(tare: Tare | None, depth: np.ndarray, rounds: int) -> dict[str, Any]:
    """The perception report's `tare` field."""
    if tare is None:
        return {"table_pixels": 0, "applied": False, "rounds": rounds, "why": "too little table in view"}
    return {
        "applied": True,
        "table_pixels": tare.table_pixels,
        "error_pct_p50": round(tare.error_pct_p50, 3),
        "error_pct_p95": round(tare.error_pct_p95, 3),
        "corrected_pixels": int((depth > 0).sum()),
        "correction_pct_p95": round(tare.correction_pct_p95, 3),
        "negligible": tare.negligible,
        "offset_pct": round(tare.offset_pct, 3),
        **({"table_coloured_pixels": tare.table_coloured_pixels} if tare.table_coloured_pixels else {}),
        "rounds": rounds,
        **({"warning": OFFSET_WARNING} if abs(tare.offset_pct) > OFFSET_WARN_PCT else {}),
    }
