"""Backend and outcome options shared by `bt-pour run` and `bt-pour serve`: build the backend, print the outcome.

Kept apart from the commands so any front end can wire them in: `add_backend_arguments` (flags),
`backend_options` (the Engine's backend name and options the flags ask for) and `attach_outcome`
(the trial outcome measured by that backend, put into a run's document with printable lines).
Imports stay inside the functions: `bt-pour --help` must not load numpy or MuJoCo.
"""

from __future__ import annotations

import argparse
from typing import Any

# The defaults of bt_pour.backends.outcome.OutcomeThresholds (a test keeps them equal).
MIN_TRANSFER, MAX_SOURCE_TILT_DEG, MAX_SOURCE_OFFSET_M = 0.8, 10.0, 0.03


def add_backend_arguments(p: argparse.ArgumentParser, outcome: bool = True) -> None:
    """Physics flags (--material-model, --video) and, for run, --realtime and the outcome thresholds."""
    p.add_argument(
        "--material-model",
        choices=["reduced", "particles"],
        default="reduced",
        help="with --backend mujoco: fast reduced-order flow (default) or MuJoCo particles",
    )
    p.add_argument("--video", metavar="FILE.mp4", help="with --backend mujoco: render the run (overview | wrist)")
    if not outcome:
        return
    p.add_argument(
        "--realtime",
        nargs="?",
        const=1.0,
        type=float,
        default=0.0,
        metavar="SPEED",
        help="pace execution at SPEED x real time (1 when given alone; default 0: as fast as possible)",
    )
    p.add_argument("--min-transfer", type=float, default=MIN_TRANSFER, help="mass fraction that must reach the target")
    p.add_argument("--max-source-tilt", type=float, default=MAX_SOURCE_TILT_DEG, help="deg from upright, at the end")
    p.add_argument("--max-source-offset", type=float, default=MAX_SOURCE_OFFSET_M, help="m from its spot, at the end")
    p.add_argument("--allow-arm-contact", action="store_true", help="unplanned arm contact does not fail a trial")


def backend_options(args: argparse.Namespace, realtime: float | None = None) -> tuple[str, dict[str, Any]]:
    """The Engine's backend name and options for kinematic or mujoco (ValueError naming a bad flag)."""
    name = getattr(args, "backend", "kinematic")
    speed = float(realtime if realtime is not None else getattr(args, "realtime", 0.0) or 0.0)
    if speed < 0:
        raise ValueError("--realtime must be >= 0")
    if name == "mujoco":
        video = getattr(args, "video", None)
        if video and not str(video).endswith(".mp4"):
            raise ValueError(f"--video {video!r}: expected an .mp4 file")
        import importlib.util

        # Looked up, not imported: mujoco picks its GL platform (MUJOCO_GL) when first imported.
        if importlib.util.find_spec("mujoco") is None:
            raise ValueError("--backend mujoco needs the [physics] extra (pip install 'bt_pour[physics]')")
        return "mujoco", {
            "material_model": getattr(args, "material_model", "reduced"),
            "video": video,
            "realtime": speed,
            "seed": int(getattr(args, "seed", 0) or 0),
        }
    if getattr(args, "video", None):
        raise ValueError("--video needs --backend mujoco")
    return name, ({"speed": speed} if name == "kinematic" else {})


def thresholds(args: argparse.Namespace) -> Any:
    """The outcome thresholds the flags set."""
    from bt_pour.backends.outcome import OutcomeThresholds

    return OutcomeThresholds(
        min_fraction=args.min_transfer,
        max_source_tilt_deg=args.max_source_tilt,
        max_source_offset_m=args.max_source_offset,
        allow_arm_contact=args.allow_arm_contact,
    )


def outcome_block(args: argparse.Namespace, backend: Any, scene: Any, start_scene: Any, task: Any) -> Any:
    """The trial outcome of a task as the backend measured it (a `TrialOutcome`)."""
    from bt_pour.backends.outcome import measure_world, trial_outcome

    sources = list(getattr(task, "sources", None) or ([task.source] if getattr(task, "source", None) else []))
    target = getattr(task, "target", None)
    pour = bool(getattr(task, "pour", True))
    pairs = [(s, target) for s in sources if target]
    world = measure_world(backend, scene, start_scene, pairs if pour else [], [] if pour else pairs)
    return trial_outcome(world, thresholds(args))


def attach_outcome(
    args: argparse.Namespace, doc: dict[str, Any], backend: Any, scene: Any, start_scene: Any, task: Any
) -> list[str]:
    """Put the outcome into a run's document (a failed outcome fails the run); return its printable lines."""
    out = outcome_block(args, backend, scene, start_scene, task)
    doc["outcome"] = out.as_dict()
    doc["backend"] = backend.name
    if doc.get("ok") and not out.success:
        doc["ok"] = False
        doc["failure"] = {"code": "ExecutionFailed", "stage": "trial outcome", "message": "; ".join(out.reasons)}
    return out.lines()
