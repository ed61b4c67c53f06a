"""Backend and outcome options shared by `bt-pour run` and `bt-pour serve`: build the backend, print the outcome.

Kept apart from the commands so they can be wired into any front end: `add_backend_arguments`
(flags), `backend_from_args` (the Backend the flags ask for, or a structured failure) and
`outcome_block` (the trial outcome measured by that backend, as data and as printable lines).
"""

from __future__ import annotations

import argparse
from typing import Any

from bt_pour.backends.base import Backend
from bt_pour.backends.outcome import OutcomeThresholds, TrialOutcome, measure_world, trial_outcome

BACKEND_CHOICES = ["kinematic", "mujoco", "xarm"]


def add_backend_arguments(p: argparse.ArgumentParser, outcome: bool = True) -> None:
    """Physics flags (--material-model, --video, --physics-realtime) and, for run, the outcome thresholds."""
    p.add_argument(
        "--material-model",
        choices=["reduced", "particles"],
        default="reduced",
        help="with --backend mujoco: fast reduced-order flow (default) or MuJoCo particles",
    )
    p.add_argument("--video", metavar="FILE.mp4", help="with --backend mujoco: render the run (overview | wrist)")
    if outcome:
        p.add_argument(
            "--realtime",
            nargs="?",
            const=1.0,
            type=float,
            default=0.0,
            metavar="SPEED",
            help="pace execution at SPEED x real time (default 1 when given; 0: as fast as possible)",
        )
        t = OutcomeThresholds()
        p.add_argument("--min-transfer", type=float, default=t.min_fraction, help="mass fraction into the target")
        p.add_argument("--max-source-tilt", type=float, default=t.max_source_tilt_deg, help="deg")
        p.add_argument("--max-source-offset", type=float, default=t.max_source_offset_m, help="m")
        p.add_argument("--allow-arm-contact", action="store_true", help="unplanned arm contact does not fail a trial")


def backend_from_args(args: argparse.Namespace, realtime: float | None = None) -> Backend | dict[str, Any] | None:
    """The backend the flags ask for (None: the kinematic default), or a failure dict naming the flag."""
    name = getattr(args, "backend", "kinematic")
    speed = float(realtime if realtime is not None else getattr(args, "realtime", 0.0) or 0.0)
    if name == "mujoco":
        try:
            from bt_pour.backends.mujoco.backend import MujocoBackend
        except ImportError as exc:
            return {
                "code": "PreconditionFailed",
                "field": "--backend",
                "message": f"--backend mujoco needs the [physics] extra (pip install 'bt_pour[physics]'): {exc}",
            }
        video = getattr(args, "video", None)
        if video and not str(video).endswith(".mp4"):
            return {"code": "SchemaInvalid", "field": "--video", "message": "--video must name an .mp4 file"}
        return MujocoBackend(
            material=getattr(args, "material_model", "reduced"),
            video=video,
            realtime=speed,
            seed=int(getattr(args, "seed", 0) or 0),
        )
    if name == "kinematic" and speed > 0:
        from bt_pour.backends.kinematic import KinematicBackend

        return KinematicBackend(speed=speed)
    return None


def thresholds_from_args(args: argparse.Namespace) -> OutcomeThresholds:
    """The outcome thresholds the flags set."""
    return OutcomeThresholds(
        min_fraction=args.min_transfer,
        max_source_tilt_deg=args.max_source_tilt,
        max_source_offset_m=args.max_source_offset,
        allow_arm_contact=args.allow_arm_contact,
    )


def outcome_block(
    args: argparse.Namespace, backend: Backend, scene: Any, start_scene: Any, task: Any
) -> tuple[dict[str, Any], list[str], TrialOutcome]:
    """The trial outcome of a task as the backend measured it: (data, printable lines, the outcome)."""
    sources = list(getattr(task, "sources", None) or ([task.source] if getattr(task, "source", None) else []))
    target = getattr(task, "target", None)
    pours = [(s, target) for s in sources if target] if getattr(task, "pour", True) else []
    places = [(s, target) for s in sources if target] if not getattr(task, "pour", True) else []
    world = measure_world(backend, scene, start_scene, pours, places)
    out = trial_outcome(world, thresholds_from_args(args))
    return out.as_dict(), out.lines(), out


def close_backend(backend: Backend | None) -> None:
    """Finish what a backend writes at the end of a run (the video)."""
    close = getattr(backend, "close", None)
    if close is not None:
        close()
