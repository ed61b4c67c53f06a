"""Run trials: one world per (task, seed), one condition, every outcome measured in the simulated world.

`run_trial` is a plain function of picklable arguments, so the same call runs in this process, in
a local process pool or as a Ray task, and gives the same record for the same seed (every planning
query seeds OMPL from its own seed; the world and the engine are built from the seed). Records are
written to the trial log as each trial ends, each stamped with the code and configuration that made
it; `run_plan` skips what the log already holds.
"""

from __future__ import annotations

import logging
import os
import threading
import time
import traceback
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from typing import Any

import numpy as np

from bt_pour.backends.outcome import OutcomeThresholds
from bt_pour.eval.conditions import CONDITIONS, fsm_file
from bt_pour.eval.store import TrialLog, pending
from bt_pour.eval.worlds import generate
from bt_pour.failures import Failure, FailureCode, document_of

logger = logging.getLogger(__name__)


ADDED_OFF = ("perception_corrections",)  # TrialOptions fields added after records were shipped, off by default


@dataclass(frozen=True)
class TrialOptions:
    """What every trial of a run shares: backend, material model, perception, resolver, success thresholds."""

    backend: str = "mujoco"
    material_model: str = "reduced"
    perception: str | None = "color"  # detector name, or None to start from the scene file's poses
    resolver: str = "offline"
    model: str | None = None  # the resolver's model name (None: its default)
    model_options: dict[str, Any] = field(default_factory=dict)  # base_url, model_path (no key: keys stay in the env)
    min_fraction: float = OutcomeThresholds.min_fraction  # the seed's definition (bt_pour.backends.outcome)
    max_source_tilt_deg: float = OutcomeThresholds.max_source_tilt_deg
    max_source_offset_m: float = OutcomeThresholds.max_source_offset_m
    run_timeout_s: float = 600.0
    faults: dict[str, int] | None = None  # test hook: stages that fail transiently N times (same in every trial)
    extra: dict[str, Any] = field(default_factory=dict)
    planner_profile: str = "exhaustive"  # where recovery lives inside a planning call (exhaustive | single_attempt)
    sequencer: str | None = None  # the language model that sequences no_task_graph's calls (None: not run)
    sequencer_model: str | None = None
    disturbance: str = "none"  # the world's disturbance profile or factor
    replay_llm: str | None = None  # an earlier run's --out: its trials' models answer from their recorded exchanges
    perception_corrections: bool = False  # every look tares its depth against the table (bt_pour.perception.tare)

    def variant(self) -> tuple[str, str]:
        """The part of a trial's identity the options give: planner profile and disturbance."""
        return self.planner_profile, self.disturbance


def run_trial(task: str, condition: str, seed: int, options: TrialOptions) -> dict[str, Any]:
    """One trial, start to finish, as a record; an internal error is a record too (code InternalError)."""
    t0, c0 = time.perf_counter(), time.process_time()
    trial = generate(task, seed, options.disturbance)
    base = {
        "task": task,
        "condition": condition,
        "seed": seed,
        "planner_profile": options.planner_profile,
        "disturbance": options.disturbance,
        "world_digest": trial.digest,
        "instruction": trial.instruction,
        "tags": trial.tags,
        "options": asdict(options),
        "stamp": stamp(options),
        "pid": os.getpid(),
    }
    try:
        body = _run(trial, CONDITIONS[condition], seed, options)
    except Exception as exc:  # noqa: BLE001 - a broken trial is data, the run goes on
        body = {
            "success": False,
            "failure": Failure(
                code=FailureCode.InternalError, stage="harness", message=f"{type(exc).__name__}: {exc}"
            ).document(),
            "traceback": traceback.format_exc()[-4000:],
        }
    body["wall_s"] = round(time.perf_counter() - t0, 3)
    body["cpu_s"] = round(time.process_time() - c0, 3)
    return {**base, **body}


def _run(trial: Any, cond: Any, seed: int, options: TrialOptions) -> dict[str, Any]:
    from bt_pour.backends.outcome import Goals
    from bt_pour.engine import Engine
    from bt_pour.failures import FailureError
    from bt_pour.scene.description import parse_scene

    backend_options = {"material_model": options.material_model} if options.backend == "mujoco" else {}
    if trial.disturbance:
        if options.backend != "mujoco":
            raise ValueError("disturbances change the simulated world and sensor: they need --backend mujoco")
        backend_options.update(world=_true_world(trial), physics=trial.physics)
    models: dict[str, Any] = {"resolver": options.resolver, "sequencer": options.sequencer}
    if options.replay_llm is not None:
        from bt_pour.eval.replay_llm import replayed_models

        key = (trial.task, cond.name, seed, options.planner_profile, options.disturbance)
        replayed = replayed_models(options.replay_llm, key)
        if replayed is None:
            why = f"--replay-llm {options.replay_llm}: the recording holds no trial {'/'.join(map(str, key))}"
            failure = Failure(code=FailureCode.PreconditionFailed, stage="replay", message=why)
            return {"success": False, "failure": failure.document()}
        models = replayed
    engine = Engine(
        parse_scene(trial.scene, f"trial {trial.task} seed {seed}"),
        backend=options.backend,
        backend_options={**backend_options, **options.extra.get("backend_options", {})},
        resolver=models["resolver"],
        model=options.model,
        sequencer=models["sequencer"],
        sequencer_model=options.sequencer_model,
        model_options=models.get("model_options", options.model_options or None),
        audit_log=False,
        seed=seed,
        faults=dict(options.faults) if options.faults else None,
        run_timeout_s=options.run_timeout_s,
        planner_profile=options.planner_profile,
        perception_corrections=options.perception_corrections,
    )
    perceived = None
    happened: dict[str, Any] = {}
    if options.perception:
        try:
            camera, conditions = _sensor(trial)
        except FailureError as exc:  # the recalibration itself failed: the robot cannot see, so nothing runs
            return {"success": False, "run_ok": False, "failure": exc.failure.model_dump(mode="json")}
        perceived = engine.perceive(options.perception, camera=camera, conditions=conditions)
        if isinstance(perceived, Failure):
            failed = {"failure": perceived.document()}
            return {"success": False, **failed, "perception": failed}
    _world_events(engine, trial, happened)
    result = engine.run(
        trial.instruction,
        cond.run_mode(fsm_file(trial.task), trial.fsm_params),
        goals=Goals(tuple(trial.pours), tuple(trial.places), ordered=trial.ordered),
        thresholds=OutcomeThresholds(options.min_fraction, options.max_source_tilt_deg, options.max_source_offset_m),
    )
    failure = document_of(result.failure)
    outcome = result.outcome
    if result.failure is not None and result.failure.code == FailureCode.InternalError:
        failure = {**result.failure.document(), "excluded": "an internal error (the simulation, not the robot): "
                   "not counted in rates"}  # fmt: skip
    return {
        "success": bool(result.ok),
        "run_ok": result.run_ok,
        "outcome_ok": None if outcome is None else outcome["success"],
        "failed_rules": [] if outcome is None else outcome["failed_rules"],
        "failure": failure,
        "outcome": outcome,
        "retries_used": result.retries_used,
        "tool_calls": [
            {"tool": c["tool"], "ok": c["ok"], **({"failure": c["failure"]} if "failure" in c else {})}
            for c in result.tool_calls
        ],
        "planner_recovery": result.planner_recovery,
        "reobserved": result.reobserved,
        "planning_time_s": round(result.planning_time_s, 4),
        "execution_time_s": round(result.execution_time_s, 4),
        "motion_duration_s": round(result.motion_duration_s, 3),
        "labels": {**result.labels, **engine.backend.labels()},
        "resolution": result.resolution,
        "perception": perceived,
        **({"world_events": happened} if trial.disturbance else {}),
        # every model exchange, so `bt-pour eval --replay-llm` can re-run this trial offline
        **({"model_exchanges": engine.model_exchanges} if engine.model_exchanges else {}),
    }


def _true_world(trial: Any) -> Any:
    """The world as it really is (true fills and sizes; an obstacle parked out of sight), for the simulation."""
    import pinocchio as pin

    from bt_pour.scene.description import SceneObject, parse_scene
    from bt_pour.scene.planning_scene import ObjectState, PlanningScene

    world = PlanningScene.from_description(parse_scene(trial.world or trial.scene, f"world of {trial.task}"))
    appear = trial.events.get("appear")
    if appear:
        spec = SceneObject.model_validate(appear["spec"])
        x, y = appear["at"]
        world.objects[spec.id] = ObjectState(spec, pin.SE3(np.eye(3), np.array([x, y, appear["parked_z"]])))
    return world


_CALIBRATED: dict[tuple, Any] = {}


def _sensor(trial: Any) -> tuple[Any, Any]:
    """The camera (recalibrated per block of trials from degraded views, under the calibration factor) and the
    conditions of every look (the perception factor), for this trial."""
    from bt_pour.perception.sensor import Conditions

    values = (trial.disturbance or {}).get("values", {})
    conditions = Conditions.of(values.get("perception"))
    cal = values.get("calibration")
    if not cal:
        return None, conditions
    from bt_pour.failures import Failure, FailureError
    from bt_pour.perception.pipeline import calibrated_camera_for
    from bt_pour.scene.description import parse_scene

    key = tuple(sorted((k, v) for k, v in cal.items()))
    if key not in _CALIBRATED:  # one recalibration per block of trials (and per process), failed or not
        desc = parse_scene(trial.scene, "calibration")
        try:
            _CALIBRATED[key] = calibrated_camera_for(desc, seed=int(cal["block"]), degraded=cal)
        except FailureError as exc:  # the same views fail the same way for every trial of the block
            _CALIBRATED[key] = exc.failure
    got = _CALIBRATED[key]
    if isinstance(got, Failure):
        raise FailureError(got)  # a fresh error each time: a re-raised one would grow its traceback per trial
    return got, conditions


def _world_events(engine: Any, trial: Any, happened: dict[str, Any]) -> None:
    """The world's events of a trial: the source nudged now (after the look), an obstacle set down after the pick."""
    displace = trial.events.get("displace")
    if displace:
        engine.backend.displace(displace["object"], displace["dx"], displace["dy"])
        happened["displaced"] = displace
    appear = trial.events.get("appear")
    if not appear:
        return

    def on_call(ev: Any) -> None:
        if (
            ev.kind == "call"
            and ev.data["tool"] == "pick"
            and ev.data["result"].get("ok")
            and "appeared" not in happened
        ):
            engine.backend.place_object(appear["object"], *appear["at"])
            happened["appeared"] = {"object": appear["object"], "at": appear["at"], "after": "pick"}

    engine.subscribe(on_call)


def plan_keys(
    tasks: Iterable[str], conditions: Iterable[str], trials: int, first_seed: int = 0
) -> list[tuple[str, str, int]]:
    """Every (task, condition, seed) of a run, interleaved so partial results cover every cell."""
    tasks, conditions = list(tasks), list(conditions)
    return [(t, c, s) for s in range(first_seed, first_seed + trials) for t in tasks for c in conditions]


_STAMPS: dict[str, dict[str, Any]] = {}


def stamp(options: TrialOptions) -> dict[str, Any]:
    """What made a record: the code (commit and dirty flag, or the installed version), a hash of the run's
    configuration and the versions of the libraries the outcome depends on (computed once per process)."""
    import hashlib
    import json

    if "code" not in _STAMPS:
        _STAMPS["code"] = code_stamp()
    fields = asdict(options)
    for name in ADDED_OFF:  # options added later hash as before while off, so earlier runs resume as they were
        if fields.get(name) is False:
            del fields[name]
    config = json.dumps(fields, sort_keys=True, default=str)
    return {**_STAMPS["code"], "config_sha256": hashlib.sha256(config.encode()).hexdigest()[:16]}


def code_stamp() -> dict[str, Any]:
    """The commit of a checkout (and whether tracked files differ from it), or the package version if installed."""
    import platform
    import subprocess
    from importlib import metadata
    from pathlib import Path

    here = Path(__file__).resolve().parents[2]
    commit, dirty = None, None
    if (here / ".git").exists():
        try:
            git = ["git", "-C", str(here)]
            commit = subprocess.run([*git, "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10).stdout
            commit = commit.strip() or None
            status = subprocess.run(
                [*git, "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, timeout=10
            ).stdout
            dirty = bool(status.strip())
        except (OSError, subprocess.SubprocessError):
            commit = None
    versions = {"python": platform.python_version()}
    for pkg in ("bt_pour", "mujoco", "ompl", "pin", "coal", "numpy", "scipy", "py-trees", "opencv-python-headless"):
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            continue
    code = f"{commit[:12]}{'+dirty' if dirty else ''}" if commit else f"bt_pour {versions.get('bt_pour', '?')}"
    return {"code": code, "commit": commit, "dirty": dirty, "versions": versions}


def run_plan(
    keys: list[tuple[str, str, int]],
    log: TrialLog,
    options: TrialOptions,
    workers: int = 1,
    ray_address: str | None = None,
    on_record: Callable[[dict[str, Any]], None] | None = None,
) -> int:
    """Run every trial the log does not hold yet, in this process, a pool of `workers`, or on Ray; returns how many."""
    todo = [k[:3] for k in pending([(*k, *options.variant()) for k in keys], log.done())]

    def done(rec: dict[str, Any]) -> None:
        log.append(rec)
        if on_record is not None:
            on_record(rec)

    if ray_address is not None:
        return _run_ray(todo, options, ray_address, workers, done)
    if workers <= 1:
        for t, c, s in todo:
            check_stop()
            done(run_trial(t, c, s, options))
        check_stop()
        return len(todo)
    # Fresh interpreters (spawn): MuJoCo's and OMPL's global state is never forked mid-use. Workers
    # exit when this process dies; an interrupt ends them and the trials they were running.
    pool = ProcessPoolExecutor(
        max_workers=workers,
        mp_context=get_context("spawn"),
        initializer=exit_with_parent,
        initargs=(os.getpid(),),
    )
    try:
        futures = {pool.submit(run_trial, t, c, s, options) for t, c, s in todo}
        while futures:
            check_stop()
            finished, futures = wait(futures, timeout=0.5, return_when=FIRST_COMPLETED)
            for f in finished:
                done(f.result())
        check_stop()
    except BaseException:
        # Queued trials are already marked running, so cancelling does not stop them, and the
        # interpreter would wait for them at exit: end the workers (their trials are not logged).
        workers_now = list(getattr(pool, "_processes", {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for proc in workers_now:
            proc.terminate()
        for proc in workers_now:
            proc.join(5)
        raise
    pool.shutdown(wait=True)
    return len(todo)


class RunInterrupted(BaseException):  # noqa: N818 - a stop, not an error
    """A stop of the whole run (SIGINT or SIGTERM to `bt-pour eval`): no trial catches it, none is logged for it.

    A BaseException, not KeyboardInterrupt: the behaviour tree's runner turns a KeyboardInterrupt into
    the trial's own Cancelled failure, which would be logged as a trial that failed.
    """


# Set by a stop of the run. A signal handler's raise can be lost where the interpreter drops
# exceptions (a Python callback inside compiled code, a finalizer): the run also stops at the next
# trial boundary it reaches, so a stop is never lost, at worst late by the trial under way.
STOP_REQUESTED = threading.Event()


def request_stop() -> None:
    """Ask the run to stop (a signal handler calls this, then raises RunInterrupted)."""
    STOP_REQUESTED.set()


def check_stop() -> None:
    """Raise RunInterrupted if a stop was asked for."""
    if STOP_REQUESTED.is_set():
        raise RunInterrupted


def exit_with_parent(parent_pid: int, period_s: float = 0.5) -> None:
    """Worker initializer: end this process as soon as its parent is gone (killed, not only interrupted)."""

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(period_s)
        os._exit(1)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def _run_ray(
    todo: list[tuple[str, str, int]], options: TrialOptions, address: str, workers: int, done: Callable[[dict], None]
) -> int:
    """Run the trials as Ray tasks: on a private local cluster ("local"), or on the cluster at `address`."""
    if address == "local":
        from bt_pour.eval.private_ray import run_private

        return run_private(todo, options, workers, done)
    import ray

    if os.environ.get("RAY_AUTH_MODE", "").lower() != "token":
        logger.warning(
            "connecting to the Ray cluster at %s without token authentication (RAY_AUTH_MODE is not 'token'): "
            "whoever can reach that cluster can run code in it; docs/security.md says what a remote cluster needs",
            address,
        )
    if not ray.is_initialized():
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
    remote = ray.remote(num_cpus=1)(run_trial)
    refs = [remote.remote(t, c, s, options) for t, c, s in todo]
    while refs:
        ready, refs = ray.wait(refs, num_returns=1)
        for r in ready:
            done(ray.get(r))
    return len(todo)
