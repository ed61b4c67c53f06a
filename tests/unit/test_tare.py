"""The table tare (bt_pour.perception.tare) and what perception does with it: the depth's smooth error measured on
the table and taken out, a depth-using detector asked again, a detector's edge loss added back to a width."""

from __future__ import annotations

import math
from dataclasses import replace

import cv2
import numpy as np
import pytest

from bt_pour.perception.camera import load_camera_file, mount_pose
from bt_pour.perception.depth import apply_sensor_model
from bt_pour.perception.detection import Detection
from bt_pour.perception.frames import RGBDFrame
from bt_pour.perception.lifting import Lifter
from bt_pour.perception.pipeline import TARE_ROUNDS, tared_detections
from bt_pour.perception.tare import measure, raised_table, table_range
from bt_pour.scene.description import Table
from tests.helpers import synthetic_cylinder


@pytest.fixture(scope="module")
def camera():
    return load_camera_file().with_extrinsic(mount_pose(None))


def _field(shape: tuple[int, int], correlation_px: float, pct: float, seed: int) -> np.ndarray:
    """A smooth relative depth error like the simulated sensor's (coarse normal draws, cubic interpolation)."""
    h, w = shape
    rng = np.random.default_rng(seed)
    gh, gw = max(2, round(h / correlation_px) + 1), max(2, round(w / correlation_px) + 1)
    f = cv2.resize(rng.standard_normal((gh, gw)).astype(np.float32), (w, h), interpolation=cv2.INTER_CUBIC)
    return f / max(float(f.std()), 1e-6) * pct / 100.0


def test_table_range_puts_every_table_pixel_on_the_table_top(camera):
    z, inside = table_range(camera, Table())
    rx, ry = camera.intrinsics.ray_grid()
    ys, xs = np.nonzero(inside)
    pick = np.linspace(0, len(ys) - 1, 200).astype(int)
    pts = np.stack([rx[ys[pick], xs[pick]], ry[ys[pick], xs[pick]], np.ones(200)], axis=1) * z[ys[pick], xs[pick], None]
    base = camera.to_base(pts)
    assert np.abs(base[:, 2]).max() < 1e-5
    assert inside.mean() > 0.5  # most of the image shows the table


@pytest.mark.parametrize(("correlation_px", "seed"), [(80, 0), (80, 1), (120, 2), (120, 3)])
def test_the_field_is_taken_out_of_an_object_the_table_surrounds(camera, correlation_px, seed):
    depth, mask = synthetic_cylinder(camera.T_base_camera, camera.intrinsics, (0.45, -0.1), 0.035, 0.10)
    field = _field(depth.shape, correlation_px, 1.0, seed)
    seen = np.where(depth > 0, depth * (1 + field), 0).astype(np.float32)
    tare = measure(seen, camera, Table(), mask)
    assert tare is not None
    before = np.abs(field[mask]).mean()
    after = np.abs(field[mask] - tare.field[mask]).mean()
    assert after < 0.5 * before, (before, after)
    tared = tare.apply(seen)
    assert np.abs(tared[mask] / depth[mask] - 1).mean() < 0.5 * before


def test_without_a_field_the_tare_changes_the_depth_by_less_than_a_tenth_of_a_percent(camera):
    depth, mask = synthetic_cylinder(camera.T_base_camera, camera.intrinsics, (0.45, -0.1), 0.035, 0.10)
    noisy = apply_sensor_model(depth, camera.depth, np.random.default_rng(0), camera.intrinsics.fx)
    tare = measure(noisy, camera, Table(), mask)
    assert tare is not None
    assert tare.correction_pct_p95 < 0.1 and tare.negligible
    assert np.abs(noisy - depth)[mask & (noisy > 0)].max() > 0.003  # the sensor's own noise is there


def test_with_no_table_in_view_the_look_is_left_untared(camera):
    depth = np.full((camera.intrinsics.height, camera.intrinsics.width), 0.3, np.float32)  # a wall in front
    assert measure(depth, camera, Table(), None) is None


class _CountingDetector:
    """A detector that finds the cylinder by depth (or by nothing), counting how often it is asked."""

    name = "counting"
    is_oracle = False

    def __init__(self, mask: np.ndarray, uses_depth: bool) -> None:
        self.mask, self.uses_depth, self.calls = mask, uses_depth, 0

    def detect(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> list[Detection]:
        self.calls += 1
        ys, xs = np.nonzero(self.mask)
        # a box that depends on the depth it is given: asked on a tared depth, the detections change once
        grow = 0 if self.calls > 1 else 2
        box = (int(xs.min()) - grow, int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1)
        return [Detection("cup", 0.9, box, self.mask, "red", self.name)]


def _red_cup_on_wood(mask: np.ndarray) -> np.ndarray:
    """The colour image: a wooden table, the mask's pixels red."""
    rgb = np.zeros((*mask.shape, 3), np.uint8)
    rgb[...], rgb[mask] = (170, 95, 40), (200, 20, 20)
    return rgb


@pytest.mark.parametrize("uses_depth", [True, False])
def test_a_depth_using_detector_is_asked_again_on_the_tared_depth(camera, uses_depth):
    depth, mask = synthetic_cylinder(camera.T_base_camera, camera.intrinsics, (0.45, -0.1), 0.035, 0.10)
    seen = np.where(depth > 0, depth * (1 + _field(depth.shape, 80, 1.5, 7)), 0).astype(np.float32)
    frame = RGBDFrame(_red_cup_on_wood(mask), seen, camera.intrinsics, 0.0, 0, "test")
    det = _CountingDetector(mask, uses_depth)
    tared, detections, report = tared_detections(frame, camera, det, Table())
    assert report["applied"] and report["correction_pct_p95"] > 0.2
    assert det.calls == (3 if uses_depth else 1)  # once, again on the tared depth, a third time to see it settle
    assert report["rounds"] == (2 if uses_depth else 1) <= TARE_ROUNDS  # the third ask found the boxes settled
    ys, xs = np.nonzero(mask)
    grown = 0 if uses_depth else 2  # the boxes are the last ask's: on the tared depth, when asked again
    assert detections[0].box == (int(xs.min()) - grown, int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1)
    np.testing.assert_allclose(tared, measure(seen, camera, Table(), mask).apply(seen), atol=2e-3)


def test_a_masks_stated_edge_loss_lifts_to_the_true_radius(camera):
    exact = replace(camera, depth=replace(camera.depth, subpixel=0.0))
    depth, mask = synthetic_cylinder(exact.T_base_camera, exact.intrinsics, (0.45, -0.1), 0.035, 0.10)
    eroded = cv2.erode(mask.astype(np.uint8), np.ones((1, 3), np.uint8)).astype(bool)  # a column off each side
    ys, xs = np.nonzero(eroded)
    box = (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1)
    plain = Detection("cup", 0.9, box, eroded, "red", "test")
    stated = replace(plain, edge_loss_px=2.0)
    (whole,), _ = Lifter(exact, Table()).lift([replace(plain, mask=mask)], depth)  # the mask that lacks nothing
    (short,), _ = Lifter(exact, Table()).lift([plain], depth)
    (ignored,), _ = Lifter(exact, Table()).lift([stated], depth)  # without corrections the stated loss is data only
    (fixed,), _ = Lifter(exact, Table(), edge_loss=True).lift([stated], depth)
    assert ignored.radius == short.radius
    assert short.radius < whole.radius - 0.0015  # two pixels at ~1.1 m: ~3.6 mm of width, ~1.8 mm of radius
    assert fixed.radius == pytest.approx(whole.radius, abs=0.0006)
    # with the width right, the fixed-radius circle fit puts the axis back where the whole mask puts it
    assert math.dist(fixed.position, whole.position) < 0.35 * math.dist(short.position, whole.position)


class _CoveringDetector(_CountingDetector):
    """Asked again, it finds one thing covering the whole frame (so too little table is left to tare on)."""

    def detect(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> list[Detection]:
        if self.calls >= 1:
            self.calls += 1
            h, w = self.mask.shape
            return [Detection("box", 0.9, (0, 0, w, h), np.ones_like(self.mask), "gray", self.name)]
        return super().detect(rgb, depth)


def test_a_round_that_finds_too_little_table_keeps_the_last_tare(camera):
    depth, mask = synthetic_cylinder(camera.T_base_camera, camera.intrinsics, (0.45, -0.1), 0.035, 0.10)
    seen = np.where(depth > 0, depth * (1 + _field(depth.shape, 80, 1.5, 7)), 0).astype(np.float32)
    frame = RGBDFrame(_red_cup_on_wood(mask), seen, camera.intrinsics, 0.0, 0, "test")
    first = measure(seen, camera, Table(), mask)
    tared, detections, report = tared_detections(frame, camera, _CoveringDetector(mask, True), Table())
    assert report["applied"] and report["rounds"] == 1
    np.testing.assert_array_equal(tared, first.apply(seen))  # the first round's tare, and the boxes its depth gave
    assert detections[0].box == (0, 0, depth.shape[1], depth.shape[0])


def test_holes_and_non_finite_depth_are_neither_measured_nor_made_up(camera):
    depth, mask = synthetic_cylinder(camera.T_base_camera, camera.intrinsics, (0.45, -0.1), 0.035, 0.10)
    field = _field(depth.shape, 120, 1.0, 4)
    seen = np.where(depth > 0, depth * (1 + field), 0).astype(np.float32)
    seen[100:140, 200:300] = 0.0
    seen[300:310, 50:600] = np.nan
    seen[20:25, :] = np.inf
    tare = measure(seen, camera, Table(), mask)
    assert tare is not None and np.isfinite(tare.field).all()
    tared = tare.apply(seen)
    assert (tared[100:140, 200:300] == 0).all() and (tared[300:310, 50:600] == 0).all() and (tared[20:25] == 0).all()
    ok = np.isfinite(seen) & (seen > 0) & ~mask
    assert np.abs(tared[ok] / depth[ok] - 1).mean() < 0.5 * np.abs(field[ok]).mean()


def _crest(camera, colour_inside: tuple[int, int, int]):
    """A table-only look whose depth error has one crest (3 %, 30 px) under a detection's mask, and its RGB."""
    z, inside = table_range(camera, Table())
    h, w = z.shape
    yy, xx = np.mgrid[0:h, 0:w]
    cy, cx = 300, 330
    bump = 0.03 * np.exp(-((yy - cy) ** 2 + (xx - cx) ** 2) / (2 * 30.0**2))
    noise = np.random.default_rng(5).normal(0.0, 0.003, z.shape)  # the stereo noise at this range (~0.3 %)
    depth = np.where(inside, z * (1 + bump + noise), 0).astype(np.float32)
    mask = (yy - cy) ** 2 + (xx - cx) ** 2 < 45**2
    rgb = np.zeros((h, w, 3), np.uint8)
    rgb[...] = (170, 95, 40)  # the table's wood
    rgb[mask] = colour_inside
    return depth, mask, rgb, bump


def test_a_table_coloured_patch_at_a_crest_of_the_error_is_measured_as_table(camera):
    depth, mask, rgb, bump = _crest(camera, (170, 95, 40))
    blind = measure(depth, camera, Table(), mask)
    assert raised_table(mask, depth, table_range(camera, Table()), camera)  # nothing of it rises, nothing hidden
    seeing = measure(depth, camera, Table(), mask, rgb=rgb, raised=mask)
    assert blind is not None and seeing is not None
    err_blind = np.abs(blind.field[mask] - bump[mask]).mean()
    err_seeing = np.abs(seeing.field[mask] - bump[mask]).mean()
    assert err_seeing < 0.3 * err_blind, (err_blind, err_seeing)
    assert seeing.table_coloured_pixels > 0.8 * mask.sum()
    assert blind.table_coloured_pixels == 0


def test_a_patch_of_another_colour_stays_out_of_the_tare(camera):
    depth, mask, rgb, _ = _crest(camera, (30, 60, 200))
    blind = measure(depth, camera, Table(), mask)
    seeing = measure(depth, camera, Table(), mask, rgb=rgb, raised=mask)
    assert seeing.table_coloured_pixels == 0
    assert np.array_equal(seeing.field, blind.field)


@pytest.mark.parametrize(("radius", "height"), [(0.035, 0.10), (0.05, 0.05), (0.037, 0.04)])
def test_a_thing_of_the_tables_own_colour_is_not_taken_for_raised_table(camera, radius, height):
    # a wooden cup, bowl or fruit-sized thing on the wooden table: it rises out of the band or hides the table
    # behind it, so its pixels stay out of the tare and the tared depth leaves it as it is
    depth, mask = synthetic_cylinder(camera.T_base_camera, camera.intrinsics, (0.45, -0.1), radius, height)
    noise = np.random.default_rng(3).normal(0.0, 0.003, depth.shape)
    seen = np.where(depth > 0, depth * (1 + noise), 0).astype(np.float32)
    ranges = table_range(camera, Table())
    assert not raised_table(mask, seen, ranges, camera)
    wood = np.zeros((*mask.shape, 3), np.uint8)
    wood[...] = (170, 95, 40)
    frame = RGBDFrame(wood, seen, camera.intrinsics, 0.0, 0, "test")
    tared, _, report = tared_detections(frame, camera, _CountingDetector(mask, True), Table())
    assert "table_coloured_pixels" not in report
    assert np.abs(tared[mask] / seen[mask] - 1).max() < 0.01  # no more than the table round it says
