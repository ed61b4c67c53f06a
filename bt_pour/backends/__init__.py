"""Backends: execute VerifiedTrajectories (kinematic simulation, physics, the UF850 through its SDK).

`BACKENDS` names every backend and where it lives; `make_backend` imports only the one asked for,
so the kinematic default never pays for MuJoCo or the arm's SDK.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

from bt_pour.backends.base import Backend

BACKENDS: dict[str, str] = {
    "kinematic": "bt_pour.backends.kinematic:KinematicBackend",
    "xarm": "bt_pour.backends.xarm:XArmBackend",
    "mujoco": "bt_pour.backends.mujoco.backend:MujocoBackend",
}


def make_backend(name: str, **options: Any) -> Backend:
    """Build a backend by name with its own options (ValueError naming the known ones otherwise)."""
    if name not in BACKENDS:
        raise ValueError(f"unknown backend {name!r} (known: {', '.join(BACKENDS)})")
    module, _, cls = BACKENDS[name].partition(":")
    return getattr(import_module(module), cls)(**options)
