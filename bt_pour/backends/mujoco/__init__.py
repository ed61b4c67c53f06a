"""The MuJoCo physics backend: generated world model, physical execution, material models, rendering."""

import os

# Headless rendering: mujoco reads MUJOCO_GL once, when it is first imported, so it is set before any
# module of this package imports it (EGL here; render.py falls back to OSMesa).
os.environ.setdefault("MUJOCO_GL", "egl")
