"""Where the project's data lives: skills, trees, agent assets and scenes, inside the package or the checkout.

A wheel carries the top-level `skills/`, `trees/`, `agent/` and `scenes/` folders as
`bt_pour/_data/<kind>` (pyproject's force-include); a source checkout (editable install) reads
them where they stand. Both are found through `importlib.resources`; a missing folder is an error.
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


def data_dir(kind: DataKind) -> Path:
    """The folder of one kind of shipped data (raise MissingData if it is absent)."""
    if kind not in KINDS:
        raise ValueError(f"unknown data kind {kind!r} (known: {', '.join(KINDS)})")
    packaged = Path(str(files("bt_pour").joinpath("_data", kind)))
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
