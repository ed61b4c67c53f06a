"""Where bt_pour's shipped files are: the one place that finds them, inside the package or the checkout.

Two kinds of shipped file, both found through `importlib.resources`:

- the project's data folders, `skills/`, `trees/`, `agent/` and `scenes/` (`data_dir`, `data_file`,
  `builtin_scene`): a wheel carries them as `bt_pour/_data/<kind>` (CMakeLists.txt installs them there);
  a source checkout (an editable install) reads them where they stand, so an edit shows at once;
- files kept beside the module that reads them, inside the package in every install (`package_file`):
  the robot description, the colour and class tables of perception, the physics constants, the grammar.

Nothing else in bt_pour opens a shipped file by a path of its own; a missing data folder is an error that
says where it looked.
"""

from __future__ import annotations

from importlib.resources import files
from importlib.util import find_spec
from pathlib import Path
from typing import Literal

DataKind = Literal["skills", "trees", "agent", "scenes"]
KINDS: tuple[str, ...] = ("skills", "trees", "agent", "scenes")


class MissingData(FileNotFoundError):
    """A data folder the package needs is not installed."""


def package_file(package: str, *parts: str) -> Path:
    """A file shipped inside a bt_pour package, beside its modules (`package_file(__package__, "data", "x.yaml")`)."""
    if package != "bt_pour" and not package.startswith("bt_pour."):
        raise ValueError(f"{package!r} is not a bt_pour package")
    return Path(str(files(package).joinpath(*parts)))


def data_dir(kind: DataKind) -> Path:
    """The folder of one kind of shipped data (raise MissingData if it is absent)."""
    if kind not in KINDS:
        raise ValueError(f"unknown data kind {kind!r} (known: {', '.join(KINDS)})")
    packaged = package_file("bt_pour", "_data", kind)
    if packaged.is_dir():
        return packaged
    # An editable install's package spans the checkout and site-packages (the compiled module).
    spec = find_spec("bt_pour")
    looked = [str(packaged)]
    for location in (spec.submodule_search_locations or []) if spec else []:
        checkout = Path(location).parent / kind
        looked.append(str(checkout))
        if checkout.is_dir() and (checkout.parent / "pyproject.toml").is_file():
            return checkout
    raise MissingData(f"bt_pour's {kind}/ folder is not installed (looked in {' and '.join(looked)})")


def data_file(kind: DataKind, *parts: str) -> Path:
    """A file inside one of the data folders (it may not exist; callers say what they expected)."""
    return data_dir(kind).joinpath(*parts)


def builtin_scene(name: str) -> Path:
    """A scene shipped with the package, by name (`default`, `t1`, ...)."""
    return data_file("scenes", f"{name}.yaml")


def builtin_scenes() -> list[str]:
    """Names of the shipped scenes."""
    return sorted(p.stem for p in data_dir("scenes").glob("*.yaml"))


# Every pour the shipped scenes are made for, as (scene, source, target): the physics tests and benchmarks pour
# each one in both material models (T2 pours three cups into one bowl).
SHIPPED_POURS: tuple[tuple[str, str, str], ...] = (
    ("default", "cup_water", "cup_red"),
    ("t1", "cup_A", "cup_B"),
    ("t2", "cup_A", "bowl_T"),
    ("t2", "cup_C", "bowl_T"),
    ("t2", "cup_D", "bowl_T"),
    ("t3", "cup_water", "cup_target"),
    ("t3", "cup_beans", "bowl_big"),
    ("t3", "mug_eggs", "bowl_big"),
    ("t4", "cup_A", "cup_B"),
)
