"""bt_pour: behaviour-tree task engine for safe, language-guided pouring with a UFactory 850."""

from importlib.resources import files
from pathlib import Path

__version__ = "0.1.0"


def data_path(*parts: str) -> Path:
    """Return the path of a file shipped inside the package (URDF, robot spec)."""
    return Path(str(files("bt_pour").joinpath(*parts)))
