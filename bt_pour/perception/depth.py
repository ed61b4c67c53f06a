"""Depth images: linearising MuJoCo's depth buffer, and the D435i-like noise and dropouts the simulated sensor adds.

Noise is applied in the sensor, never in the estimator. Everything here is per frame and vectorised.
"""

from __future__ import annotations

import numpy as np

from bt_pour.perception.camera import DepthSensor


def linearize_depth(buffer: np.ndarray, near: float, far: float, reversed_z: bool = True) -> np.ndarray:
    """Metric z (m) of an OpenGL depth buffer read by `mjr_readPixels`.

    A perspective depth buffer is non-linear in z: with d = 0 at the near plane and 1 at the far
    plane, z = near / (1 - d (1 - near / far)). MuJoCo 4 renders reverse-Z by default
    (`mjDEPTH_ZEROFAR`: d = 1 at near, 0 at far; better precision far away), which is the same
    formula with d replaced by 1 - d. Computed in float64: float32 loses millimetres at a metre.
    """
    d = np.asarray(buffer, dtype=np.float64)
    if reversed_z:
        d = 1.0 - d
    return near / (1.0 - d * (1.0 - near / far))


def stereo_occlusion(z: np.ndarray, focal_px: float, baseline_m: float) -> np.ndarray:
    """Pixels the second imager cannot see (the band left of near objects where a D435 returns nothing).

    The depth is computed in the left imager; the right one sits `baseline_m` to its right, so a pixel
    at column u lands at u - f b / z in the right image. It is occluded when a pixel farther right
    lands at or left of it there (something nearer hides it): compare with the running minimum of
    u - f b / z taken from the right edge of each row.
    """
    h, w = z.shape
    valid = z > 0
    disparity = np.where(valid, focal_px * baseline_m / np.where(valid, z, 1.0), 0.0)
    x_right = np.arange(w, dtype=np.float64)[None, :] - disparity
    x_right = np.where(valid, x_right, np.inf)
    # min over columns strictly to the right of u
    rev_min = np.minimum.accumulate(x_right[:, ::-1], axis=1)[:, ::-1]
    right_min = np.concatenate([rev_min[:, 1:], np.full((h, 1), np.inf)], axis=1)
    return valid & (right_min < x_right - 0.5)


def discontinuities(z: np.ndarray, step_m: float) -> np.ndarray:
    """Pixels beside a jump in depth larger than `step_m` (either side), or next to a hole."""
    out = np.zeros(z.shape, dtype=bool)
    dx = np.abs(np.diff(z, axis=1)) > step_m
    dy = np.abs(np.diff(z, axis=0)) > step_m
    out[:, 1:] |= dx
    out[:, :-1] |= dx
    out[1:, :] |= dy
    out[:-1, :] |= dy
    return out


def blotches(shape: tuple[int, int], fraction: float, rng: np.random.Generator, cell: int = 6) -> np.ndarray:
    """A mask covering about `fraction` of the image in smooth patches (holes are blobs, not salt and pepper)."""
    if fraction <= 0:
        return np.zeros(shape, dtype=bool)
    if fraction >= 1:
        return np.ones(shape, dtype=bool)
    h, w = shape
    coarse = rng.random((h // cell + 2, w // cell + 2))
    # bilinear upsampling of the coarse field keeps the threshold's area fraction near `fraction`
    ys = np.linspace(0, coarse.shape[0] - 1.001, h)
    xs = np.linspace(0, coarse.shape[1] - 1.001, w)
    y0, x0 = ys.astype(int), xs.astype(int)
    fy, fx = (ys - y0)[:, None], (xs - x0)[None, :]
    a = coarse[y0][:, x0]
    b = coarse[y0][:, x0 + 1]
    c = coarse[y0 + 1][:, x0]
    d = coarse[y0 + 1][:, x0 + 1]
    field = (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy
    return field < np.quantile(field, fraction)


def apply_sensor_model(
    z: np.ndarray,
    sensor: DepthSensor,
    rng: np.random.Generator,
    color_focal_px: float,
    transparent: np.ndarray | None = None,
    glossy: np.ndarray | None = None,
) -> np.ndarray:
    """A D435i-like depth image (float32 m, 0 = no data) from the rendered true z aligned to colour.

    In order: range limits; stereo occlusion (geometry, with the baseline scaled to colour pixels);
    flying pixels removed at discontinuities with probability `edge_dropout`; holes on transparent and
    glossy surfaces in patches; axial Gaussian noise sigma(z) = z^2 s / (f b); quantisation to the
    depth units.
    """
    z = np.asarray(z, dtype=np.float64)
    out = np.where((z >= sensor.min_m) & (z <= sensor.max_m), z, 0.0)
    holes = stereo_occlusion(out, color_focal_px, sensor.baseline_m)
    edges = discontinuities(out, sensor.discontinuity_m)
    holes |= edges & (rng.random(z.shape) < sensor.edge_dropout)
    if transparent is not None and transparent.any():
        holes |= transparent & blotches(z.shape, sensor.transparent_dropout, rng)
    if glossy is not None and glossy.any():
        holes |= glossy & blotches(z.shape, sensor.glossy_dropout, rng)
    noisy = out + rng.standard_normal(z.shape) * sensor.sigma(out)
    noisy = np.round(noisy / sensor.units_m) * sensor.units_m
    noisy[holes | (out <= 0)] = 0.0
    return noisy.astype(np.float32)
