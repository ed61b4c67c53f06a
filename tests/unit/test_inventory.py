"""The inventory association (bt_pour.perception.inventory): names and kinds from the scene file, poses and sizes
from the camera, and a proxy the inventory's kind reshaped kept clear of its neighbours."""

from __future__ import annotations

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


def _perceived(box_y: float) -> SceneDescription:
    """The cup seen as a box obstacle (its long side across), and the gray box beside it."""
    return _scene(
        [
            {"id": "obstacle_white", "class": "obstacle", "position": [0.45, 0.002],
             "size": [0.09, 0.066, 0.1], "color": "white"},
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
    # clear of the face by the millimetre the check keeps (rounding must not make them touch), no smaller than that
    assert cup.radius == pytest.approx(0.045 - 0.002 - 0.001, abs=0.0002)
    assert cup.radius > 0.045 * MIN_RESHAPED_SCALE
    assert report["reshaped_shrunk_by"]["cup_water"] > 0


def test_a_reshaped_proxy_that_needs_more_than_a_quarter_is_still_refused():
    seen = _perceived(0.051)  # the box's face at y = 36 mm: the cup's 45 mm would have to shrink to 33 mm
    with pytest.raises(ValidationError, match="interpenetrate"):
        associate(seen, INVENTORY, clear_reshaped=True)
