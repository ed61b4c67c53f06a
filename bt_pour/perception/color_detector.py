"""The `color` detector: OpenCV segmentation by colour, height above the table plane and depth discontinuities.

No weights and no simulator ground truth: it sees only the colour image and the aligned depth. Steps:
fit the dominant plane (the table) to the depth by RANSAC; the foreground is what stands above it
(and holes whose colour is not the table's); cut it along depth discontinuities and colour-group
boundaries; merge the pieces whose footprints on the plane overlap (a cup's rim, inside and fill);
name each part's colour from its hue (or value, if achromatic) and its class from shape and size
priors (`data/classes.yaml`); keep those above their class's confidence threshold.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import cv2
import numpy as np
import yaml

from bt_pour.perception.camera import Intrinsics
from bt_pour.perception.detection import Detection, Thresholds, check_image
from bt_pour.resources import package_file

ARC_GAP_PX = 14  # image gap (px) across which two arcs of one rim may still be joined (a bowl's floor between)
FACE_SHARE = 0.6  # a piece with this much of its footprint inside a touching piece's is one of its faces
TRANSPARENT_HOLES = 0.35  # a silhouette with more of its pixels depthless than this is a transparent object
# What a lifted width lacks (px at EDGE_LOSS_FX): the outermost columns of a silhouette, shaded at grazing angles,
# fall out of the colour threshold. Measured on the simulator's renders at the packaged D435i's 640 x 480 (fx 615 px)
# on 40 undisturbed worlds no study uses (bench/bench_silhouette.py, bench/results_silhouette.md): median 2.03 px for
# the 91 cups (the task vessels), 2.32 px over all 154 cylinders (bowls and glasses 3.5 px). A real camera's rim is
# another number: measure it with that bench's method on its own images.
EDGE_LOSS_PX, EDGE_LOSS_FX = 2.1, 615.0
TABLE_BUMP_M = 0.04  # a table-coloured part lower than this is the table, raised by the depth's smooth error
TABLE_COLOUR_LAB = 30  # L1 distance in 8-bit CIELAB under which a part has the table's colour


@lru_cache(maxsize=1)
def color_table() -> dict[str, Any]:
    """The named colours (data/colors.yaml)."""
    return yaml.safe_load(package_file(__package__, "data", "colors.yaml").read_text())


@lru_cache(maxsize=1)
def class_priors() -> dict[str, dict[str, Any]]:
    """Shape and size priors per class (data/classes.yaml)."""
    return yaml.safe_load(package_file(__package__, "data", "classes.yaml").read_text())


@lru_cache(maxsize=1)
def _hue_lut() -> tuple[np.ndarray, list[str]]:
    """Hue (0..180) -> colour-group index (1..n; 0 is achromatic), and the group names."""
    names: list[str] = []
    lut = np.zeros(256, dtype=np.uint8)
    for name, lo, hi in color_table()["hues"]:
        if name not in names:
            names.append(name)
        lut[int(lo) : int(hi)] = names.index(name) + 1
    return lut, names


def cielab(rgb_pixels: np.ndarray) -> np.ndarray:
    """CIELAB (OpenCV's 8-bit scaling) of N x 3 RGB pixels, as int16."""
    return cv2.cvtColor(rgb_pixels.reshape(-1, 1, 3), cv2.COLOR_RGB2LAB).reshape(-1, 3).astype(np.int16)


def chromatic(saturation: np.ndarray, value: np.ndarray) -> np.ndarray:
    """Which pixels have a hue worth naming: saturated enough and bright enough (the colour table's thresholds)."""
    t = color_table()
    return (saturation.astype(int) >= t["achromatic_s"]) & (value.astype(int) >= t["hue_min_v"])


def name_color(hsv_pixels: np.ndarray) -> str:
    """The colour name of a set of HSV pixels (N x 3): hue mode if mostly saturated, else white/gray/black."""
    t = color_table()
    if len(hsv_pixels) == 0:
        return "unknown"
    v = hsv_pixels[:, 2].astype(int)
    chroma = chromatic(hsv_pixels[:, 1], hsv_pixels[:, 2])
    if chroma.mean() < 0.4:
        bright = float(np.median(v))
        return "white" if bright >= t["white_v"] else ("gray" if bright >= t["black_v"] else "black")
    lut, names = _hue_lut()
    groups = lut[hsv_pixels[chroma, 0]]
    counts = np.bincount(groups, minlength=len(names) + 1)
    counts[0] = 0
    name = names[int(np.argmax(counts)) - 1]
    if name in ("orange", "red") and float(np.percentile(v[chroma], 90)) < t["brown_v"]:
        return "brown"
    return name


@dataclass(frozen=True)
class Plane:
    """A plane n.p + d = 0 in the camera frame, n oriented toward the camera (heights above it are positive)."""

    normal: np.ndarray
    offset: float
    inlier_fraction: float

    def basis(self) -> tuple[np.ndarray, np.ndarray]:
        """Two orthonormal in-plane axes (footprint coordinates)."""
        n = self.normal
        a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        e1 = np.cross(n, a)
        e1 /= np.linalg.norm(e1)
        return e1, np.cross(n, e1)


def fit_plane(points: np.ndarray, rng: np.random.Generator, iterations: int = 80, tol: float = 0.008) -> Plane | None:
    """The dominant plane of a point cloud (RANSAC, then least squares on the inliers), or None."""
    n_pts = len(points)
    if n_pts < 50:
        return None
    best, best_count = None, 0
    idx = rng.integers(0, n_pts, size=(iterations, 3))
    for i, j, k in idx:
        a, b, c = points[i], points[j], points[k]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n)
        if norm < 1e-9:
            continue
        n /= norm
        d = -float(n @ a)
        count = int((np.abs(points @ n + d) < tol).sum())
        if count > best_count:
            best, best_count = (n, d), count
    if best is None:
        return None
    n, d = best
    inl = points[np.abs(points @ n + d) < tol]
    centre = inl.mean(axis=0)
    _, _, vt = np.linalg.svd(inl - centre, full_matrices=False)
    n = vt[2]
    d = -float(n @ centre)
    if d < 0:  # the camera (origin) is on the positive side
        n, d = -n, -d
    return Plane(n, d, best_count / n_pts)


def _membership(x: float, lo: float, hi: float, soft: float = 0.25) -> float:
    """1 inside [lo, hi], falling linearly to 0 at a fraction `soft` of the nearer bound beyond it."""
    if lo <= x <= hi:
        return 1.0
    if x < lo:
        return max(0.0, 1.0 - (lo - x) / (soft * max(lo, 1e-6)))
    return max(0.0, 1.0 - (x - hi) / (soft * max(hi, 1e-6)))


class ColorDetector:
    """Segments objects by colour, height above the table and depth edges; names them from shape and size priors."""

    name = "color"
    is_oracle = False
    uses_depth = True  # its segments come from the depth too: a tared depth is worth asking again

    def __init__(
        self,
        intrinsics: Intrinsics,
        thresholds: Thresholds | None = None,
        min_area_px: int = 120,
        min_height_m: float = 0.012,
        seed: int = 0,
    ) -> None:
        self.intrinsics = intrinsics
        self.thresholds = thresholds or Thresholds()
        self.min_area_px = min_area_px
        self.min_height_m = min_height_m
        self.seed = seed
        # the shaded rim is an angle of the surface: its width in pixels grows with the focal length
        self.edge_loss_px = EDGE_LOSS_PX * intrinsics.fx / EDGE_LOSS_FX
        rx, ry = intrinsics.ray_grid()
        self._rx, self._ry = np.ascontiguousarray(rx), np.ascontiguousarray(ry)
        self.last_plane: Plane | None = None  # the table plane of the last frame (diagnostics)

    # -- the interface ----------------------------------------------------------------------------
    def detect(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> list[Detection]:
        """Detections above their class's threshold (without depth: colour contrast only, classes by box aspect)."""
        rgb, depth = check_image(rgb, depth)
        if depth is None:
            return self.thresholds.filter(self._colour_only(rgb))
        return self.thresholds.filter(self._with_depth(rgb, depth))

    # -- with depth -------------------------------------------------------------------------------
    def _with_depth(self, rgb: np.ndarray, z: np.ndarray) -> list[Detection]:
        rng = np.random.default_rng(self.seed)
        valid = z > 0
        X, Y = self._rx * z, self._ry * z
        sub = valid[::8, ::8]
        pts = np.stack([X[::8, ::8][sub], Y[::8, ::8][sub], z[::8, ::8][sub]], axis=1).astype(np.float64)
        plane = fit_plane(pts, rng)
        self.last_plane = plane
        if plane is None or plane.inlier_fraction < 0.2:
            return self._colour_only(rgb)
        n = plane.normal.astype(np.float32)
        h = X * n[0] + Y * n[1] + z * n[2] + np.float32(plane.offset)
        hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
        table_px = valid[::4, ::4] & (np.abs(h[::4, ::4]) < 0.006)
        sample = rgb[::4, ::4][table_px] if table_px.any() else rgb[::4, ::4].reshape(-1, 3)
        table_lab = np.median(cielab(sample), axis=0)
        raised = valid & (h > self.min_height_m)
        # a hole is foreground only beside something raised and if it is not table-coloured (glass, dropouts
        # on an object); the empty background beyond the sensor's range is neither
        near_raised = cv2.dilate(raised.astype(np.uint8), np.ones((9, 9), np.uint8)).astype(bool)
        fg = raised.copy()
        hole = ~valid & near_raised
        if hole.any():
            fg[hole] = np.abs(cielab(rgb[hole]) - table_lab).sum(axis=1) > 45
        fg = cv2.morphologyEx(fg.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)).astype(bool)
        # cuts: depth steps (relative to depth, above the noise) and boundaries between colour groups
        zz = np.where(valid, z, 0.0)
        step = depth_step(zz)
        cut = np.zeros_like(fg)
        dx = np.abs(np.diff(zz, axis=1)) > step[:, 1:]
        dy = np.abs(np.diff(zz, axis=0)) > step[1:, :]
        cut[:, 1:] |= dx
        cut[1:, :] |= dy
        lut, _ = _hue_lut()
        group = np.where(chromatic(hsv[..., 1], hsv[..., 2]), lut[hsv[..., 0]], 0).astype(np.uint8)
        colour_cut = np.zeros_like(fg)
        colour_cut[:, 1:] = group[:, 1:] != group[:, :-1]
        colour_cut[1:, :] |= group[1:, :] != group[:-1, :]
        cut |= colour_cut
        cut &= valid  # holes are not boundaries
        # holes never connect two pieces (a dropout band between two objects would bridge them); they
        # rejoin their object's mask when it is closed below
        count, labels, stats, _ = cv2.connectedComponentsWithStats((fg & valid & ~cut).astype(np.uint8), connectivity=4)
        e1, e2 = plane.basis()
        pieces = []
        for lab_id in range(1, count):
            x0, y0, w, hh, area = (int(v) for v in stats[lab_id])
            if area < 25:
                continue
            crop = labels[y0 : y0 + hh, x0 : x0 + w] == lab_id
            zc = z[y0 : y0 + hh, x0 : x0 + w][crop]
            ok = zc > 0
            P = np.stack(
                [X[y0 : y0 + hh, x0 : x0 + w][crop][ok], Y[y0 : y0 + hh, x0 : x0 + w][crop][ok], zc[ok]], axis=1
            ).astype(np.float64)
            pieces.append(
                {
                    "ids": [lab_id],
                    "box": [x0, y0, x0 + w, y0 + hh],
                    "area": area,
                    "h": P @ plane.normal + plane.offset,
                    "xy": np.stack([P @ e1, P @ e2], axis=1),
                    "group": int(np.bincount(group[y0 : y0 + hh, x0 : x0 + w][crop]).argmax()),
                }
            )
        parts = _merge_by_footprint(pieces)
        parts = self._join_transparent(parts, labels, stats[:, 4], fg & ~colour_cut, valid)
        out = []
        for part in parts:
            if part["area"] < self.min_area_px or len(part["h"]) < 15:
                continue
            x0, y0, x1, y1 = part["box"]
            mask = np.zeros(z.shape, dtype=bool)
            mask[y0:y1, x0:x1] = np.isin(labels[y0:y1, x0:x1], part["ids"])
            sub_mask = cv2.morphologyEx(mask[y0:y1, x0:x1].astype(np.uint8), cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8))
            mask[y0:y1, x0:x1] = sub_mask.astype(bool) & fg[y0:y1, x0:x1] | mask[y0:y1, x0:x1]
            if "blob" in part:  # a transparent object's mask is its whole silhouette, holes included
                bx0, by0, bmask = part["blob"]
                mask[by0 : by0 + bmask.shape[0], bx0 : bx0 + bmask.shape[1]] |= bmask
            step = max(1, len(part["h"]) // 3000)  # the shape statistics need a few thousand points, not all
            feats = _features(part["h"][::step], part["xy"][::step])
            box_mask = mask[y0:y1, x0:x1]
            feats["invalid_fraction"] = float(1.0 - valid[y0:y1, x0:x1][box_mask].mean())
            if feats["top"] < self.min_height_m:
                continue
            if feats["top"] < TABLE_BUMP_M:
                # Low and the table's own colour: the table itself, lifted off its fitted plane by the depth's
                # smooth error (a D435i's is ~1 % of the range: 1 cm at 1 m), not a thing standing on it.
                own = np.median(cielab(rgb[y0:y1, x0:x1][box_mask][:: max(1, int(box_mask.sum()) // 2000)]), axis=0)
                if float(np.abs(own - table_lab).sum()) < TABLE_COLOUR_LAB:
                    continue
            label, score = _classify(feats)
            px = hsv[y0:y1, x0:x1][box_mask]
            color = name_color(px[:: max(1, len(px) // 2000)])
            out.append(
                Detection(
                    label,
                    score,
                    (x0, y0, x1, y1),
                    mask,
                    color,
                    self.name,
                    {"features": feats},
                    edge_loss_px=self.edge_loss_px,
                )
            )
        return out

    def _join_transparent(
        self,
        parts: list[dict[str, Any]],
        labels: np.ndarray,
        label_area: np.ndarray,
        silhouettes: np.ndarray,
        valid: np.ndarray,
    ) -> list[dict[str, Any]]:
        """Join the depth fragments of a transparent object (glass): a silhouette of one colour whose pixels
        mostly have no depth holds several parts; those lying mostly inside it become one part.

        The silhouette is the foreground with its depthless, not-table-coloured pixels, cut only at
        colour-group boundaries; an opaque object beside the glass keeps its own part (its pixels
        have depth, so it does not lie mostly inside a depthless silhouette).
        """
        count, blobs, stats, _ = cv2.connectedComponentsWithStats(silhouettes.astype(np.uint8), connectivity=4)
        owner = {i: k for k, p in enumerate(parts) for i in p["ids"]}
        joined: dict[int, list[int]] = {}
        for b in range(1, count):
            x0, y0, w, h, area = (int(v) for v in stats[b])
            if area < self.min_area_px:
                continue
            inside = blobs[y0 : y0 + h, x0 : x0 + w] == b
            if float(valid[y0 : y0 + h, x0 : x0 + w][inside].mean()) > 1.0 - TRANSPARENT_HOLES:
                continue
            ids, counts = np.unique(labels[y0 : y0 + h, x0 : x0 + w][inside], return_counts=True)
            within: dict[int, int] = {}
            for i, c in zip(ids.tolist(), counts.tolist(), strict=True):
                if i in owner:
                    within[owner[i]] = within.get(owner[i], 0) + c
            members = sorted(
                k for k, c in within.items() if c >= 0.6 * sum(int(label_area[i]) for i in parts[k]["ids"])
            )
            if members:
                joined[members[0]] = members
                parts[members[0]]["blob"] = (x0, y0, inside)
        if not joined:
            return parts
        drop = set()
        for first, members in joined.items():
            for k in members[1:]:
                if k in drop or k in joined:
                    continue
                blob = parts[first]["blob"]
                parts[first] = _join(parts[first], parts[k])
                parts[first]["blob"] = blob
                drop.add(k)
        return [p for k, p in enumerate(parts) if k not in drop]

    # -- colour only ------------------------------------------------------------------------------
    def _colour_only(self, rgb: np.ndarray) -> list[Detection]:
        """Without depth: regions that differ in colour from the dominant background; classes by box aspect only."""
        lab = cv2.cvtColor(rgb, cv2.COLOR_RGB2LAB).astype(np.int16)
        background = np.median(lab.reshape(-1, 3)[::31], axis=0).astype(np.int16)
        fg = (np.abs(lab - background).sum(axis=2) > 45).astype(np.uint8)
        fg = cv2.morphologyEx(fg, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
        count, labels, stats, _ = cv2.connectedComponentsWithStats(fg, connectivity=4)
        hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
        out = []
        for i in range(1, count):
            x0, y0, w, h, area = (int(v) for v in stats[i])
            if area < self.min_area_px:
                continue
            mask = labels == i
            aspect = h / max(w, 1)
            label = "bottle" if aspect > 2.2 else ("bowl" if aspect < 0.7 else "cup")
            score = 0.5 * min(1.0, area / (w * h) / 0.7)  # no depth: never a confident detection
            box = (x0, y0, x0 + w, y0 + h)
            colour = name_color(hsv[mask])
            out.append(Detection(label, score, box, mask, colour, self.name, edge_loss_px=self.edge_loss_px))
        return out


def depth_step(z: np.ndarray) -> np.ndarray:
    """The depth difference (m) above which neighbouring pixels are not one surface: 1.2 cm + 2 % of the range,
    above the D435i's noise and smooth error at these ranges."""
    return 0.012 + 0.02 * z


def _footprint(piece: dict[str, Any]) -> tuple[np.ndarray, float]:
    """Robust centre and radius of a piece's footprint on the plane (flying pixels do not widen it)."""
    if "footprint" not in piece:
        xy = piece["xy"][:: max(1, len(piece["xy"]) // 1000)]
        lo, hi = np.percentile(xy, 5, axis=0), np.percentile(xy, 95, axis=0)
        piece["footprint"] = ((lo + hi) / 2, 0.5 * float(np.max(hi - lo)))
    return piece["footprint"]


def _share_of_footprint(small: dict[str, Any], big: dict[str, Any], grow: float = 0.006) -> float:
    """Fraction of a piece's footprint points inside another's footprint (its convex hull grown by `grow`, m)."""
    hull = cv2.convexHull(big["xy"][:: max(1, len(big["xy"]) // 1000)].astype(np.float32).reshape(-1, 1, 2))
    pts = small["xy"][:: max(1, len(small["xy"]) // 200)]
    inside = [cv2.pointPolygonTest(hull, (float(x), float(y)), True) > -grow for x, y in pts]
    return float(np.mean(inside)) if inside else 0.0


def _union_radius(a: dict[str, Any], b: dict[str, Any]) -> float:
    """Half the extent of two pieces' footprints together along the line joining their centres (each piece's own
    1st-99th percentile bounds, so a small piece counts in full)."""
    ca, cb = _footprint(a)[0], _footprint(b)[0]
    u = cb - ca
    u = u / max(float(np.linalg.norm(u)), 1e-9)
    pa = a["xy"][:: max(1, len(a["xy"]) // 1000)] @ u
    pb = b["xy"][:: max(1, len(b["xy"]) // 1000)] @ u
    lo = min(np.percentile(pa, 1), np.percentile(pb, 1))
    hi = max(np.percentile(pa, 99), np.percentile(pb, 99))
    return 0.5 * float(hi - lo)


def _one_circle(a: dict[str, Any], b: dict[str, Any], max_radius: float = 0.13, tol: float = 0.004) -> bool:
    """Whether two pieces' footprints lie on one circle (algebraic fit; median residual under `tol`, both pieces)."""
    if len(a["xy"]) < 20 or len(b["xy"]) < 20:
        return False
    pa, pb = a["xy"][:: max(1, len(a["xy"]) // 600)], b["xy"][:: max(1, len(b["xy"]) // 600)]
    xy = np.concatenate([pa, pb])
    A = np.column_stack([2 * xy, np.ones(len(xy))])
    sol, *_ = np.linalg.lstsq(A, (xy**2).sum(axis=1), rcond=None)
    centre, c = sol[:2], sol[2]
    r2 = c + centre @ centre
    if r2 <= 0 or r2 > max_radius**2:
        return False
    r = math.sqrt(r2)
    res_a = np.abs(np.linalg.norm(pa - centre, axis=1) - r)
    res_b = np.abs(np.linalg.norm(pb - centre, axis=1) - r)
    return float(np.median(res_a)) < tol and float(np.median(res_b)) < tol


def _top(piece: dict[str, Any]) -> float:
    if "top" not in piece:
        piece["top"] = float(np.percentile(piece["h"], 97))
    return piece["top"]


def _merge_by_footprint(pieces: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Merge pieces of one object: image-adjacent pieces one of whose footprints holds the other's centre (a cup's
    outer wall, rim, inside and content), whatever their colour."""
    parts = [p for p in pieces if len(p["h"]) >= 5]
    holes = [p for p in pieces if len(p["h"]) < 5]
    kept: set[tuple[tuple[int, ...], tuple[int, ...]]] = set()  # pairs already judged apart (a join makes new ids)
    changed = True
    while changed:
        changed = False
        parts.sort(key=lambda p: -len(p["h"]))
        for i in range(len(parts)):
            for j in range(i + 1, len(parts)):
                a, b = parts[i], parts[j]
                pair = (tuple(a["ids"]), tuple(b["ids"]))
                if pair in kept or not _boxes_touch(a["box"], b["box"], ARC_GAP_PX):
                    continue
                ca, ra = _footprint(a)
                cb, rb = _footprint(b)
                # two arcs of one rim (near outer wall, far inner wall) have centres about a radius apart;
                # pieces of one object share a colour, or one lies inside and below the other (content, floor)
                # a piece within another's footprint (a highlight, a label) is part of it, whatever its colour
                d = float(np.linalg.norm(ca - cb))
                # one lies inside the other's footprint and below its top: a cup's content, a bowl's floor
                inside = (_top(b) < _top(a) - 0.01 and d < ra) or (_top(a) < _top(b) - 0.01 and d < rb)
                related = a["group"] == b["group"] or inside
                touch = _boxes_touch(a["box"], b["box"], 4)
                arcs = related and touch and d < 1.5 * max(ra, rb, 0.01) + 0.005
                # seen from above, a rim splits into the near outer wall and the far inner wall (and a bowl's
                # low floor may lie between them in the image): two arcs whose union is no wider than
                # either (two objects side by side, or one behind the other, would be about twice as wide)
                same_rim = abs(_top(a) - _top(b)) < 0.015
                if related and same_rim and not arcs and d < 2.2 * max(ra, rb, 0.01):
                    arcs = _union_radius(a, b) < 1.2 * max(ra, rb) + 0.006
                # an occluder may hide part of the rim, so that neither arc spans the diameter: then the arcs
                # must share the rim's height and lie on one circle of a container's size
                if related and same_rim and not arcs and d < 0.2:
                    arcs = _one_circle(a, b)
                within = touch and d + min(ra, rb) < max(ra, rb) + 0.005
                # a box's faces split at a shading-made colour boundary (a lit top, a darker side): the side
                # face's footprint is a strip under the top face's edge, inside its footprint, never above it
                if touch and not arcs and not within:
                    within = any(
                        _top(x) < _top(y) + 0.01 and _share_of_footprint(x, y) >= FACE_SHARE
                        for x, y in ((a, b), (b, a))
                    )
                if arcs or within:
                    parts[i] = _join(a, b)
                    del parts[j]
                    changed = True
                    break
                kept.add(pair)
            if changed:
                break
    for hole in holes:  # depthless pieces (glass, dropouts) join the part whose box holds them, if any
        for k, p in enumerate(parts):
            if _boxes_touch(p["box"], hole["box"], 0) and _box_inside(hole["box"], p["box"], 6):
                parts[k] = _join(p, hole)
                break
        else:
            parts.append(hole)
    return parts


def _join(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    return {
        "group": a["group"] if len(a["h"]) >= len(b["h"]) else b["group"],
        "ids": a["ids"] + b["ids"],
        "box": [
            min(a["box"][0], b["box"][0]),
            min(a["box"][1], b["box"][1]),
            max(a["box"][2], b["box"][2]),
            max(a["box"][3], b["box"][3]),
        ],
        "area": a["area"] + b["area"],
        "h": np.concatenate([a["h"], b["h"]]),
        "xy": np.concatenate([a["xy"], b["xy"]]),
    }


def _boxes_touch(a: list[int], b: list[int], margin: int) -> bool:
    return not (a[2] + margin < b[0] or b[2] + margin < a[0] or a[3] + margin < b[1] or b[3] + margin < a[1])


def _box_inside(inner: list[int], outer: list[int], margin: int) -> bool:
    return (
        inner[0] >= outer[0] - margin
        and inner[1] >= outer[1] - margin
        and inner[2] <= outer[2] + margin
        and inner[3] <= outer[3] + margin
    )


def _rect(xy: np.ndarray) -> tuple[np.ndarray, tuple[float, float], np.ndarray, float]:
    """Oriented extent of a noisy footprint: centre, sides (2nd-98th percentile along the hull's rectangle axes),
    axes, and the hull's area over its rectangle's (1 for a box, pi/4 for a disc)."""
    pts = xy.astype(np.float32).reshape(-1, 1, 2)
    hull = cv2.convexHull(pts)
    _, hull_sides, angle = cv2.minAreaRect(hull)
    area = hull_sides[0] * hull_sides[1]
    fill = float(cv2.contourArea(hull) / area) if area > 1e-9 else 0.0
    a = np.radians(angle)
    axes = np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
    proj = xy @ axes.T
    lo, hi = np.percentile(proj, 2, axis=0), np.percentile(proj, 98, axis=0)
    centre = ((lo + hi) / 2) @ axes
    return centre, (float(hi[0] - lo[0]), float(hi[1] - lo[1])), axes, fill


def _features(h: np.ndarray, xy: np.ndarray) -> dict[str, float]:
    """Top height, footprint width and length, rectangularity of the top, and where the top points lie (rim or dome)."""
    top = float(np.percentile(h, 97))
    upper = xy[h > 0.3 * top]
    if len(upper) < 5:
        upper = xy
    centre, sides, _, _ = _rect(upper)
    width, length = max(sides), min(sides)
    top_pts = xy[h > top - max(0.012, 0.12 * top)]
    rect_fill = _rect(top_pts)[3] if len(top_pts) >= 8 else 0.8
    # a container's top is its rim (points far from the axis), a fruit's a dome (points near it)
    rim = (
        float(np.median(np.linalg.norm(top_pts - centre, axis=1)) / (width / 2)) if len(top_pts) >= 8 else float("nan")
    )
    # a sphere narrows toward its top (at 0.78-0.92 of its height it is ~0.83 as wide as across its middle);
    # a cup's walls do not, even when its content fills it to the rim and its top looks like a dome
    mid, upper_band = _band_width(xy, h, 0.3 * top, 0.6 * top), _band_width(xy, h, 0.78 * top, 0.92 * top)
    return {
        "top": top,
        "width": float(width),
        "length": float(length),
        "rect_fill": rect_fill,
        "rim_ratio": rim,
        "taper": upper_band / mid if mid > 1e-6 else float("nan"),
        "points": float(len(h)),
    }


def _band_width(xy: np.ndarray, h: np.ndarray, lo: float, hi: float) -> float:
    """Widest 2nd-98th percentile extent, over eight directions, of the points with heights in (lo, hi) (nan if few)."""
    band = xy[(h > lo) & (h < hi)]
    if len(band) < 20:
        return float("nan")
    a = np.arange(8) * np.pi / 8
    proj = band @ np.stack([np.cos(a), np.sin(a)])
    return float(np.max(np.percentile(proj, 98, axis=0) - np.percentile(proj, 2, axis=0)))


def _classify(f: dict[str, float]) -> tuple[str, float]:
    """The best class for the features and its score (product of soft prior memberships)."""
    is_box = float(np.clip((f["rect_fill"] - 0.84) / 0.08, 0.0, 1.0))
    rim = f["rim_ratio"]
    hollow_score = 0.5 if not np.isfinite(rim) else float(np.clip((rim - 0.55) / 0.2, 0.0, 1.0))
    taper = f.get("taper", float("nan"))
    narrows = float(np.clip((0.96 - taper) / 0.04, 0.0, 1.0)) if np.isfinite(taper) else 1.0
    # straight walls under a domed top: a container filled to its rim (eggs in a mug), not a fruit
    hollow_score = max(hollow_score, 1.0 - narrows)
    transparent = float(np.clip((f.get("invalid_fraction", 0.0) - 0.3) / 0.2, 0.0, 1.0))
    best, best_score = "obstacle", 0.0
    for name, prior in class_priors().items():
        s = _membership(f["top"], *prior["height"]) * _membership(f["width"], *prior["width"])
        s *= is_box if prior["shape"] == "box" else 1.0 - is_box
        if prior["hollow"] is True:
            s *= hollow_score
        elif prior["hollow"] is False:
            s *= (1.0 - hollow_score) * (narrows if name == "fruit" else 1.0)
        s *= transparent if prior.get("transparent") else 1.0 - 0.5 * transparent
        if s > best_score:
            best, best_score = name, s
    quality = min(1.0, f["points"] / 150.0)
    if best_score == 0.0:  # something stands on the table but fits no prior: an obstacle proxy, low confidence
        return "obstacle", 0.25 * quality
    return best, best_score * (0.6 + 0.4 * quality)
