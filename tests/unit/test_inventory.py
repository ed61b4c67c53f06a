"""The inventory association (bt_pour.perception.inventory): names and kinds from the scene file, poses and sizes
from the camera, and a proxy the inventory's kind reshaped kept clear of its neighbours."""

from __future__ import annotations

import math

import pytest
from pydantic import ValidationError

from bt_pour.perception.inventory import MIN_RESHAPED_SCALE, associate
from bt_pour.scene.description import SceneDescription


def _scene(objects: list[dict]) -> SceneDescription:
    return SceneDescription.model_validate({"name": "t", "objects": objects})


INVENTORY = _scene(
    [
        {"id": "cup_water", "class": "cup", "position": [0.45, 0.0], "radius": 0.035, "height": 0.1,
         "material": "water", "fill": 0.5, "color": "white"},
        {"id": "box_gray", "class": "box", "position": [0.45, 0.1], "size": [0.06, 0.03, 0.1], "color": "gray"},
    ]
)  # fmt: skip


def _perceived(box_y: float, short_side: float = 0.066) -> SceneDescription:
    """The cup seen as a box obstacle (90 mm along x, `short_side` along y), and the gray box beside it."""
    return _scene(
        [
            {"id": "obstacle_white", "class": "obstacle", "position": [0.45, 0.002],
             "size": [0.09, short_side, 0.1], "color": "white"},
            {"id": "box_gray", "class": "box", "position": [0.45, box_y], "size": [0.06, 0.03, 0.1], "color": "gray"},
        ]
    )  # fmt: skip


def test_names_and_contents_come_from_the_inventory_sizes_from_the_camera():
    seen = _scene([{"id": "cup_white", "class": "cup", "position": [0.452, 0.001], "radius": 0.033, "height": 0.098}])
    out, report = associate(seen, INVENTORY)
    (cup,) = out.objects
    assert cup.id == "cup_water" and cup.material == "water" and cup.fill == 0.5
    assert cup.radius == 0.033 and cup.position[:2] == (0.452, 0.001)
    assert report["not_seen"] == ["box_gray"]


def test_a_reshaped_proxy_is_shrunk_just_enough_to_clear_its_neighbour():
    # the 90 mm box becomes a cylinder of radius 45 mm at y = 2 mm, reaching 2 mm into the box's face at y = 45 mm
    seen = _perceived(0.06)
    with pytest.raises(ValidationError, match="interpenetrate"):
        associate(seen, INVENTORY)  # the old behaviour, and the default: the look is refused
    out, report = associate(seen, INVENTORY, clear_reshaped=True)
    cup = next(o for o in out.objects if o.id == "cup_water")
    assert cup.object_class == "cup"
    # just touching the face (the scene allows a millimetre more), no smaller
    assert cup.radius == pytest.approx(0.045 - 0.002, abs=0.0002)
    assert report["reshaped_shrunk_by"]["cup_water"] == pytest.approx(0.002 / 0.045, abs=0.005)
    assert next(o for o in out.objects if o.id == "box_gray").size == (0.06, 0.03, 0.1)  # the neighbour as seen


def test_a_reshaped_proxy_never_shrinks_below_what_the_camera_measured():
    # a 90 x 80 mm box: the cylinder across it (r 45 mm) may not shrink below 40 mm, though 3/4 (33.75 mm) would
    # clear the face at y = 41.5 mm (it needs 39.5 mm); the look is refused instead
    seen = _perceived(0.0565, short_side=0.08)
    with pytest.raises(ValidationError, match="interpenetrate"):
        associate(seen, INVENTORY, clear_reshaped=True)
    assert 0.0395 / 0.045 >= MIN_RESHAPED_SCALE  # 3/4 alone would have allowed it


def test_a_reshaped_proxy_already_clear_keeps_its_size():
    out, report = associate(_perceived(0.1), INVENTORY, clear_reshaped=True)
    assert next(o for o in out.objects if o.id == "cup_water").radius == 0.045
    assert "reshaped_shrunk_by" not in report


def test_a_cylinder_turned_box_is_turned_clear_of_its_neighbour_never_shrunk():
    # the inventory's box seen as a cylinder: the 70 mm square round the 35 mm circle reaches 10 mm into a neighbour
    # 72 mm away on the diagonal; turned 45 deg about its axis it clears it, and it still holds the whole circle
    red = [0.45 + 0.0509, 0.0509]
    inventory = _scene(
        [
            {"id": "box_tea", "class": "box", "position": [0.45, 0.0], "size": [0.04, 0.04, 0.1]},
            {"id": "cup_red", "class": "cup", "position": red, "radius": 0.033, "height": 0.1},
        ]
    )
    seen = _scene(
        [
            {"id": "cup_gray", "class": "cup", "position": [0.45, 0.0], "radius": 0.035, "height": 0.1},
            {"id": "cup_red", "class": "cup", "position": red, "radius": 0.033, "height": 0.1},
        ]
    )
    desc, report = associate(seen, inventory, clear_reshaped=True)
    box = next(o for o in desc.objects if o.id == "box_tea")
    assert box.size[0] == box.size[1] == 0.07  # the measured circle's square, not cut
    assert 0 < report["reshaped_turned_deg"]["box_tea"] < 90 and abs(box.yaw) > 0
    with pytest.raises(ValidationError, match="interpenetrate"):
        associate(seen, inventory)  # without the corrections, refused as before


def test_a_square_no_turn_clears_is_refused():
    # two neighbours 69 mm away, 135 deg apart round it (45 deg apart as the square sees them): each clears the
    # 35 mm circle, but whichever way the square turns, a corner side reaches into one of them
    far = [0.45 + 0.069 * math.cos(math.radians(135)), 0.069 * math.sin(math.radians(135))]
    near = {"class": "cup", "radius": 0.033, "height": 0.1}
    others = [{"id": "cup_red", "position": [0.45 + 0.069, 0.0], **near}, {"id": "cup_blue", "position": far, **near}]
    inventory = _scene([{"id": "box_tea", "class": "box", "position": [0.45, 0.0], "size": [0.04, 0.04, 0.1]}, *others])
    seen = _scene(
        [{"id": "cup_gray", "class": "cup", "position": [0.45, 0.0], "radius": 0.035, "height": 0.1}, *others]
    )
    with pytest.raises(ValidationError, match="interpenetrate"):
        associate(seen, inventory, clear_reshaped=True)


def test_a_reshaped_proxy_that_needs_more_than_a_quarter_is_still_refused():
    seen = _perceived(0.050)  # the box's face at y = 35 mm: the cup's 45 mm would have to shrink to 33 mm
    with pytest.raises(ValidationError, match="interpenetrate"):
        associate(seen, INVENTORY, clear_reshaped=True)
