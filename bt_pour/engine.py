"""The application object: one live scene, one backend, one tool runtime, a resolver and the canonical trees.

Every entry point runs tasks through an `Engine`: the `bt-pour` CLI, the MCP server, the tests,
a notebook and the evaluation harness. A run resolves an instruction (or takes typed slots),
picks the canonical tree, ticks it with py_trees, and reports what happened as data; progress
goes to subscribers as events. Engines share no state: each run keeps its task on its own
blackboard namespace, and each engine has its own runtime, backend and audit log.

    from bt_pour import Engine
    with Engine("default") as engine:
        result = engine.run("pour the water into the cup on the right")
        print(result.ok, result.tool_calls)
"""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import math
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from bt_pour.backends import Backend, make_backend
from bt_pour.backends.outcome import Goals, OutcomeThresholds, measure_world, trial_outcome
from bt_pour.bt.blackboard import TaskBlackboard, TaskState
from bt_pour.bt.executor import CallLog, InProcessExecutor
from bt_pour.bt.loader import BuildOptions, LoadedTree, TreeError, TreeLoader
from bt_pour.bt.recovery import RecoveringExecutor, recovery_rules
from bt_pour.bt.runner import TreeRun
from bt_pour.bt.steps import Step, tree_steps, uncovered_sources
from bt_pour.failures import Failure, FailureCode, FailureError, document_of, fail
from bt_pour.motion.context import FaultInjector, stage_matches
from bt_pour.motion.timing import TimingLimits
from bt_pour.planner import MotionPlanner, PlanOutcome
from bt_pour.protocol.audit import AuditLog, default_audit_path
from bt_pour.protocol.results import ToolResult
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.protocol.skill_checks import check_sequence
from bt_pour.resources import data_file
from bt_pour.robot.model import default_robot
from bt_pour.run_mode import FsmMode, RunMode, SequencedMode, TreeMode
from bt_pour.scene.description import SceneDescription
from bt_pour.scene.names import scene_path
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.model_sequencer import ModelSequencer
from bt_pour.semantic.resolution import AskUser, Resolution, resolve_task
from bt_pour.semantic.resolvers import make_resolver
from bt_pour.semantic.sequencer import run_sequence
from bt_pour.semantic.tool import install as install_resolve_instruction

_log = logging.getLogger(__name__)

Listener = Callable[["EngineEvent"], None]
# Looks the Engine takes before it lets a refusal of a camera's scene stand (a D435i frame is 33 ms at 30 fps; the
# light and what stands where stay, so more looks of the same view add little): see `_resolve_looking`.
LOOKS_BEFORE_REFUSING = 2
FRESH_LOOK_SEEDS = 500  # their frames' noise seeds, apart from the looks a run takes (`_look`: 1, 2, ...)
FSM_LABEL = "fsm engine (scripted state machine; references bound by fixed rules, no resolver, no retry)"


@dataclass(frozen=True)
class EngineEvent:
    """Something that happened during a run: `resolved`, `question`, `tick`, `tree`, `call`, `progress`, `finished`.

    `tree` carries the whole tree as it stands (bt_pour.bt.runner.tree_snapshot) whenever a node's status changes.
    """

    kind: str
    data: dict[str, Any]


@dataclass
class RunResult:
    """What a run did: success or the structured failure, the calls made, times, and where the arm is left."""

    ok: bool
    failure: Failure | None  # written as JSON by `as_dict` (the fields it was made with)
    task: TaskState | None
    mode: str = "tree"
    tree: str | None = None
    tool_calls: list[dict[str, Any]] = field(default_factory=list)
    retries_used: int = 0
    planning_time_s: float = 0.0
    execution_time_s: float = 0.0
    motion_duration_s: float = 0.0
    wall_time_s: float = 0.0
    holding: str | None = None
    questions: list[dict[str, Any]] = field(default_factory=list)
    resolution: dict[str, Any] | None = None
    audit_log: str | None = None
    labels: dict[str, str] = field(default_factory=dict)  # stand-ins used (resolver, sequencer), as text
    via: str = "in-process"
    run_ok: bool | None = None  # the run itself ended without failure (resolution and every call it needed)
    outcome: dict[str, Any] | None = None  # the measured world (`TrialOutcome.as_dict()`); None if nothing ran
    planner_recovery: dict[str, int] = field(default_factory=dict)  # recovery used inside the planner, all calls
    reobserved: list[dict[str, Any]] = field(default_factory=list)  # what each retry's fresh look changed

    def calls_from(self, log: CallLog) -> RunResult:
        """The run's calls and their planning and execution time, from its executor's one call log."""
        self.tool_calls, self.planning_time_s, self.execution_time_s = (
            log.tool_calls,
            log.planning_time_s,
            log.execution_time_s,
        )
        return self

    def as_dict(self) -> dict[str, Any]:
        """Plain data (the `bt-pour run --json` document)."""
        out = dataclasses.asdict(self)
        out["failure"] = document_of(self.failure)
        out["task"] = self.task.model_dump() if self.task is not None else None
        for k in ("planning_time_s", "execution_time_s", "motion_duration_s", "wall_time_s"):
            out[k] = round(out[k], 4)
        return out


_CAMERAS: dict[str, Any] = {}
MIN_VISIBLE = 0.5  # a task object less than half in view is not trusted for a motion (its pose rests on a guess)
ROBOT_SHARE_TRUSTED = 0.1  # a later look's segment with more of its points on the arm than this is not news
# A rigid object keeps its size: a later look's radius within 10 mm of the belief's is the same object seen again
# (look to look in realistic worlds, bench/results_look_sizes.md: p1 -10.4, p99 +7.9 mm of 896 looks; 9 were 20-49 mm
# off, segments fused with a neighbour or cut by one); beyond it the segment is not that object.
LOOK_SIZE_NEWS_M = 0.010


def _first_error(exc: ValidationError) -> str:
    """A pydantic error's first problem, as a sentence."""
    e = exc.errors()[0]
    return f"the perceived scene with the inventory's names: {e['msg'].removeprefix('Value error, ')}"


def _seen_fractions(result: Any, assoc: dict[str, Any]) -> dict[str, tuple[float | None, list[str]]]:
    """Per object (its associated name) that the image border cuts: the share of its width in view, and where."""
    names = assoc.get("matched", {})
    out = {}
    for obj in result.objects:
        sides = obj.evidence.get("cut_by_border")
        if sides and (set(sides) - {"top"}):
            out[names.get(obj.id, obj.id)] = (obj.evidence.get("visible_fraction"), sorted(set(sides) - {"top"}))
    return out


def _calibrated_camera(desc: SceneDescription) -> Any:
    """The scene's camera, calibrated once per process and mount (ChArUco in simulation; it costs seconds)."""
    from bt_pour.perception.pipeline import calibrated_camera_for

    key = desc.camera.model_dump_json() if desc.camera is not None else "default"
    if key not in _CAMERAS:
        _CAMERAS[key] = calibrated_camera_for(desc)
    return _CAMERAS[key]


@dataclass(frozen=True)
class Clearance:
    """A trajectory's clearance profile: the smallest distance to anything at each verified sample time."""

    t: list[float]
    m: list[float]
    min_at: dict[str, Any] | None = (
        None  # the pair of bodies and the time of the smallest clearance, as the verifier names it
    )

    @property
    def min_m(self) -> float | None:
        """The smallest clearance in metres (None for an empty profile)."""
        return round(min(self.m), 4) if self.m else None

    def summary(self) -> dict[str, Any]:
        """The smallest clearance and where it is, as reports and `plan --json` print it."""
        out: dict[str, Any] = {"min_clearance_m": self.min_m}
        if self.min_at:
            out["min_clearance_at"] = self.min_at
        return out


class Engine:
    """bt_pour as a Python object: resolve, plan, run and stop tasks on one scene and one backend."""

    def __init__(
        self,
        scene: str | Path | PlanningScene | SceneDescription = "default",
        *,
        backend: str | Backend = "kinematic",
        backend_options: dict[str, Any] | None = None,
        resolver: str | Any = "offline",
        model: str | None = None,
        sequencer: str | Any = None,
        sequencer_model: str | None = None,
        model_options: dict[str, Any] | None = None,
        viewpoint: str = "robot",
        audit_log: str | Path | bool | None = True,
        seed: int = 0,
        faults: dict[str, int] | None = None,
        skill_dirs: list[Path] | None = None,
        preflight: bool = False,
        velocity_scaling: float = 0.5,
        max_questions: int = 2,
        tick_period_s: float = 0.01,
        run_timeout_s: float = 600.0,
        feasibility_check: bool = True,
        planner_profile: str = "exhaustive",
        perception_corrections: bool = False,
    ) -> None:
        self.scene_file, scene_obj = self._load_scene(scene)
        # Every look takes out the biases perception measures of itself (the depth tared against the table, a
        # detector's edge loss, reshaped proxies cleared of their neighbours, the robot's own image and body told
        # from things): `bt_pour.perception.pipeline`.
        self.perception_corrections = perception_corrections
        self._listeners: list[Listener] = []
        self._lock = threading.Lock()
        self._active: TreeRun | InProcessExecutor | None = None
        self.max_questions = max_questions
        self.tick_period_s, self.run_timeout_s = tick_period_s, run_timeout_s
        self.feasibility_check = feasibility_check
        self.seed = seed
        self._motion_before = 0.0
        self._judging: tuple[Any, ...] = (None, None, None, 0)
        self._looks = 0  # how many times the camera looked since the scene was perceived
        self._camera: tuple[str, str | None, Any, Any] | None = None  # what `perceive` looked with, for a look again
        self._tally: dict[str, Any] = {"recovery": {}, "reobserved": []}  # of the run under way
        self._ahead_s = 0.0  # planning time of the task's plan made ahead, in the run under way
        self._seen: dict[str, tuple[float | None, list[str]]] = {}  # objects the image border cuts: share in view
        if audit_log is True or audit_log is None:
            self.audit_path: Path | None = default_audit_path("run")
        elif audit_log is False:
            self.audit_path = None
        else:
            self.audit_path = Path(audit_log)
        audit = AuditLog(self.audit_path) if self.audit_path is not None else None
        self.backend = backend if isinstance(backend, Backend) else make_backend(backend, **(backend_options or {}))
        self.backend.connect()  # a real device: fail now (FailureError), before anything is resolved or planned
        robot = default_robot()
        limits = TimingLimits.for_robot(robot.velocity_limit, velocity_scaling=velocity_scaling)
        self.faults = FaultInjector(dict(faults)) if faults else None
        self.runtime = ToolRuntime(
            scene_obj,
            self.backend,
            robot=robot,
            skill_dirs=skill_dirs,
            planner=MotionPlanner(robot, limits=limits, profile=planner_profile),
            audit=audit,
            preflight=preflight,
            faults=self.faults,
            seed=seed,
        )
        install_resolve_instruction(self.runtime)
        self.resolver_name = resolver if isinstance(resolver, str) else type(resolver).__name__
        self._sequencer, self._sequencer_model_name = sequencer, sequencer_model
        # base_url (an OpenAI-compatible server), model_path (a GGUF file), exchanges (a replay's recorded answers)
        self._model_options = {k: v for k, v in (model_options or {}).items() if v is not None}
        self.model_exchanges: list[dict[str, Any]] = []  # every model exchange, kept with or without an audit log
        record = self._recorder(audit, "resolver", "resolver")
        self._record_model = self._recorder(audit, "model", "sequencer")
        self.resolver = (
            make_resolver(resolver, viewpoint=viewpoint, model=model, record=record, **self._model_options)
            if isinstance(resolver, str)
            else resolver
        )
        if hasattr(self.resolver, "read_only_tools"):
            from bt_pour.semantic.clarification import ReadOnlySession

            session = getattr(self.resolver, "backend", "claude")  # the audit names the model's read-only session
            self.resolver.read_only_tools = ReadOnlySession(self.runtime, session=session).document
        self._inventory = scene_obj.copy()  # the scene as the file states it: names, contents, nominal poses
        if audit is not None:
            try:
                audit.append(self._scene_record())
            except OSError as exc:  # e.g. a full disk: refuse now, before anything is resolved or moved
                raise fail(
                    FailureCode.ExecutionFailed,
                    f"cannot write the audit log {self.audit_path} ({exc}); nothing ran",
                    stage="audit",
                    field="audit_log",
                ) from None

    def _recorder(self, audit: AuditLog | None, kind: str, session: str) -> Callable[[dict[str, Any]], None]:
        """Where a model loop's records go: the engine's list of exchanges, and the audit log when there is one."""

        def record(rec: dict[str, Any]) -> None:
            if rec.get("exchange"):
                self.model_exchanges.append(rec)
            if audit is not None:
                audit.append({"type": kind, "session": session, **rec})

        return record

    # -- set-up -----------------------------------------------------------------------------------
    @staticmethod
    def _load_scene(scene: str | Path | PlanningScene | SceneDescription) -> tuple[Path | None, PlanningScene]:
        """A scene by shipped name, file path, description or live scene; SceneError if it is bad."""
        if isinstance(scene, PlanningScene):
            return (Path(scene.source) if scene.source else None), scene
        if isinstance(scene, SceneDescription):
            return None, PlanningScene.from_description(scene)
        path = scene_path(scene)
        return path, PlanningScene.load(path)

    def _scene_record(self) -> dict[str, Any]:
        desc = self.scene.description.model_dump(mode="json", by_alias=True)
        digest = hashlib.sha256(yaml.safe_dump(desc, sort_keys=True).encode()).hexdigest()[:16]
        return {
            "type": "scene",
            "session": "engine",
            "tool": "scene",
            "scene_file": str(self.scene_file) if self.scene_file else None,
            "scene_digest": digest,
            "seed": self.seed,
            "backend": self.backend.name,
            "scene": desc,
        }

    @property
    def scene(self) -> PlanningScene:
        """The live planning scene (it changes as tasks run)."""
        return self.runtime.scene

    def subscribe(self, listener: Listener) -> Callable[[], None]:
        """Receive every event; returns a function that unsubscribes. A listener that raises is unsubscribed (with a
        warning in the log): a viewer or a printer that fails never changes or halts a run."""
        self._listeners.append(listener)
        return lambda: self._listeners.remove(listener) if listener in self._listeners else None

    def _emit(self, kind: str, **data: Any) -> None:
        event = EngineEvent(kind, data)
        for fn in list(self._listeners):
            try:
                fn(event)
            except Exception as exc:  # noqa: BLE001 - an observer never changes a run (nor stops it halfway)
                _log.warning("event listener %r failed on %s (%s: %s); it is unsubscribed", fn, kind,
                             type(exc).__name__, exc)  # fmt: skip
                if fn in self._listeners:
                    self._listeners.remove(fn)

    # -- tasks ------------------------------------------------------------------------------------
    def task(
        self,
        source: str | list[str] | None = None,
        target: str | None = None,
        pour: bool = True,
        tilt_deg: float | None = None,
        duration_s: float | None = None,
    ) -> TaskState:
        """A typed task for this scene (FailureError if a slot is ill-typed or names no object)."""
        sources = [source] if isinstance(source, str) else list(source or [])
        self._check_pour_slots(tilt_deg, duration_s)
        values: dict[str, Any] = {"target": target, "pour": pour, "tilt_deg": tilt_deg, "duration_s": duration_s}
        if sources:
            values.update(source=sources[0], sources=sources)
        board = TaskBlackboard(lambda: set(self.scene.objects))
        try:
            for slot, value in values.items():
                if value is not None:
                    board.write(slot, value)
            return board.read()
        finally:
            board.clear()

    def _check_pour_slots(self, tilt_deg: float | None, duration_s: float | None) -> None:
        """Pour parameters given directly are checked like the pour tool's arguments (one validation path)."""
        fields = {k: v for k, v in (("tilt_deg", tilt_deg), ("duration_s", duration_s)) if v is not None}
        if fields and "pour" in self.runtime.registry:
            self.runtime.validator.check_fields("pour", fields)

    def resolve(self, text: str, answers: list[str] | None = None, ask: AskUser | None = None) -> Resolution:
        """What an instruction means here: the task, or the question left open, or why not. Moves nothing."""
        pending = list(answers or [])

        def answer(question: str, candidates: list[str]) -> str | None:
            reply = pending.pop(0) if pending else (ask(question, candidates) if ask is not None else None)
            self._emit("question", question=question, candidates=candidates, answer=reply)
            return reply

        can_ask = bool(pending) or ask is not None
        res = resolve_task(
            self.resolver, self.runtime, text, answer if can_ask else None, self.max_questions, self.resolver_name
        )
        self._emit("resolved", **res.as_dict())
        return res

    def _resolve_looking(self, text: str, answers: list[str] | None, ask: AskUser | None) -> Resolution:
        """Resolve; when the resolver refuses a scene the camera made, look again before refusing.

        Nothing has moved yet, so each look replaces the whole belief (an audited setup_scene from a fresh frame
        with its own noise) and the instruction is resolved on it, up to `LOOKS_BEFORE_REFUSING` looks: one noisy
        frame that missed or misread an object the person names is no reason to tell them it is not there. A
        refusal on a scene file's scene, a question and a resolver's own failure are final at once.
        """
        resolution = self.resolve(text, answers, ask)
        for look in range(1, LOOKS_BEFORE_REFUSING + 1):
            if resolution.ok or self._camera is None or resolution.decision.get("kind") != "unsupported":
                break
            why = str(resolution.decision.get("reason", ""))
            report = self._perceive_from(*self._camera, seed=self.seed * 1000 + FRESH_LOOK_SEEDS + look)
            entry: dict[str, Any] = {"tool": "resolve", "by": "camera", "look": look, "refused": why}
            if isinstance(report, Failure):  # this look failed: the refusal stands, on the belief it had
                self._tally["reobserved"].append({**entry, "failure": report.document()})
                break
            resolution = self.resolve(text, answers, ask)
            self._tally["reobserved"].append({**entry, "inventory": report["inventory"], "resolved": resolution.ok})
        return resolution

    def load_tree(self, path: str | Path, board: TaskBlackboard | None = None, **options: Any) -> LoadedTree:
        """Load a tree against this engine's skills (TreeError lists every problem in the file)."""
        executor = options.pop("executor", None)
        return TreeLoader(self.runtime.registry, executor, BuildOptions(**options), board=board).load(path)

    def tree_for(self, task: TaskState, tree: str | Path | None = None) -> Path:
        """The tree a task runs: the one asked for, or the canonical one."""
        if tree is not None:
            return Path(tree)
        if not task.pour:
            return data_file("trees", "pick_place.yaml")
        return data_file("trees", "multi_pour.yaml" if len(task.sources) > 1 else "pour.yaml")

    def steps(self, task: TaskState, tree: str | Path | None = None, safe_pose: bool = True) -> list[Step]:
        """The calls the task's tree makes when nothing fails (the one definition of the canonical task)."""
        return tree_steps(self.load_tree(self.tree_for(task, tree)), task, safe_pose=safe_pose)

    def template_steps(
        self, task: TaskState, tree: str | Path | None = None, safe_pose: bool = True
    ) -> list[tuple[str, dict[str, Any]]]:
        """The task's calls as (stage template, validated arguments), for the planner.

        Every step is validated like a tool call (schema, range, references), so no entry point can
        plan what the manifests forbid; FailureError names the step's field otherwise.
        """
        rt = self.runtime
        q = rt.backend.joint_state()
        out: list[tuple[str, dict[str, Any]]] = []
        steps = self.steps(task, tree, safe_pose)
        self._check_steps(task, steps, tree)
        for name, args in steps:
            call = rt.validator.validate(name, args, rt.scene, q, state_checks=False)
            if call.manifest.template is None:
                raise fail(FailureCode.PreconditionFailed, f"{name} is not a motion", field="steps")
            out.append((call.manifest.template, call.arguments))
        return out

    def _check_steps(self, task: TaskState, steps: list[Step], tree: str | Path | None = None) -> None:
        """Refuse a call list that leaves a source of the task unpicked, or puts an object where it does not fit."""
        missing = uncovered_sources(task, steps)
        if missing:
            name = Path(self.tree_for(task, tree)).name
            raise fail(
                FailureCode.PreconditionFailed,
                f"{name} never picks {', '.join(missing)}: the task names {', '.join(task.sources)}, "
                "and nothing is planned that the tree would not do",
                field="task.sources",
            )
        check_sequence(steps, self.runtime.registry, self.scene)

    def plan(self, task: TaskState, tree: str | Path | None = None, safe_pose: bool = True) -> PlanOutcome:
        """Plan and verify the task's whole call list from here as one motion, moving nothing."""
        rt = self.runtime
        t0 = time.perf_counter()
        try:
            steps = self.template_steps(task, tree, safe_pose)
        except FailureError as exc:
            return PlanOutcome(False, None, exc.failure, [], time.perf_counter() - t0)
        return rt.planner.plan_sequence(steps, rt.scene, rt.backend.joint_state(), seed=self.seed)

    def check_faults(self, task: TaskState, tree: str | Path | None = None) -> None:
        """Refuse fault-injection patterns that match no stage of this task (ValueError listing the valid names)."""
        if self.faults is None:
            return
        names = self.stage_names(task, tree)
        bad = [p for p in self.faults.remaining if not any(stage_matches(p, n) for n in names)]
        if bad:
            raise ValueError(f"--inject-fault {bad[0]!r} matches no stage of this task; stages: {', '.join(names)}")

    def stage_names(self, task: TaskState, tree: str | Path | None = None) -> list[str]:
        """Every stage name the task's steps build (what fault patterns and reports refer to)."""
        from bt_pour.motion.templates import build

        rt, out = self.runtime, []
        for name, args in self.steps(task, tree):
            call = rt.validator.validate(name, args, rt.scene, None, state_checks=False)
            assert call.manifest.template is not None  # a tree's steps are actuating tools, each bound to a template
            stage = build(call.manifest.template, rt.scene, rt.planner.settings, **call.arguments)
            out += [s.name for s in stage.iterate()]
        return list(dict.fromkeys(out))

    # -- running ----------------------------------------------------------------------------------
    def run(
        self,
        task: TaskState | str,
        mode: RunMode | None = None,
        *,
        answers: list[str] | None = None,
        ask: AskUser | None = None,
        tilt_deg: float | None = None,
        duration_s: float | None = None,
        goals: Goals | None = None,
        thresholds: OutcomeThresholds | None = None,
    ) -> RunResult:
        """Run a task (or an instruction, resolved first) to the end; every outcome comes back as data.

        `mode` says which engine runs it with which options (bt_pour.run_mode; default: the canonical tree with
        retry and safe pose). `tilt_deg` / `duration_s` override the task's pour parameters (checked like any
        slot). A state machine (FsmMode) binds its references by its fixed rules; the task and the resolver are
        not used.
        Once anything ran, the backend measures the world: the run succeeds only if every call it
        needed succeeded (`run_ok`) and the measured outcome holds (`outcome`; `goals` default to the
        task's own, `thresholds` to the seed's definition); otherwise the failure is the run's own, or
        `OutcomeFailed` naming the broken rules.
        """
        t0 = time.perf_counter()
        self._motion_before = self.runtime.history.motion_duration_s
        self._judging = (goals, thresholds, self.scene.copy(), len(self.runtime.history.feedback))
        self._tally = {"recovery": {}, "reobserved": []}
        mode = mode if mode is not None else TreeMode()
        labels: dict[str, str] = {}
        resolution = None
        if isinstance(mode, FsmMode):
            return self._run_fsm(mode, t0)
        label, tree, safe_pose = mode.label, mode.tree, mode.safe_pose
        if isinstance(task, str):
            resolution = self._resolve_looking(task, answers, ask)
            labels["resolver"] = self._resolver_label()
            if not resolution.ok:
                return self._finish(
                    RunResult(
                        False,
                        resolution.failure,
                        None,
                        label,
                        resolution=resolution.decision,
                        questions=resolution.questions,
                        labels=labels,
                    ),
                    t0,
                )
            assert resolution.task is not None  # a resolution that is ok has bound a task
            task = resolution.task
        overrides = {k: v for k, v in (("tilt_deg", tilt_deg), ("duration_s", duration_s)) if v is not None}
        if overrides:
            try:
                self._check_pour_slots(tilt_deg, duration_s)
                task = TaskState.model_validate({**task.model_dump(), **overrides})
            except FailureError as exc:
                return self._finish(RunResult(False, exc.failure.written_whole(), task, label, labels=labels), t0)
            except ValidationError as exc:
                e = exc.errors()[0]
                where = ".".join(str(x) for x in e["loc"])
                failure = Failure(code=FailureCode.OutOfRange, field=f"task.{where}", message=f"{where}: {e['msg']}")
                return self._finish(RunResult(False, failure, task, label, labels=labels), t0)
        unseen = self._out_of_view(task)
        if unseen is not None:
            return self._finish(RunResult(False, unseen, task, label, labels=labels), t0, resolution)
        try:
            tree_path = self.tree_for(task, tree)
            loaded = self.load_tree(tree_path)  # checks the file before anything moves
            steps = tree_steps(loaded, task, safe_pose=safe_pose)
            self._check_steps(task, steps, tree)
            self.check_faults(task, tree_path)  # a resolved instruction too: a pattern naming no stage is refused
        except TreeError as exc:
            failure = Failure(code=FailureCode.SchemaInvalid, stage="tree loader", message=str(exc))
            return self._finish(RunResult(False, failure, task, label, labels=labels), t0)
        except FailureError as exc:
            return self._finish(RunResult(False, exc.failure.written_whole(), task, label, labels=labels), t0)
        except ValueError as exc:  # check_faults
            failure = Failure(code=FailureCode.SchemaInvalid, field="faults", message=str(exc))
            return self._finish(RunResult(False, failure, task, label, labels=labels), t0)
        early = self._plan_ahead(task, tree_path, mode) if self.feasibility_check else None
        if early is not None:
            return self._finish(RunResult(False, early, task, label, tree=loaded.name, labels=labels), t0)
        if isinstance(mode, SequencedMode):
            return self._run_sequenced(task, tree_path, steps, mode, labels, resolution, t0)
        return self._run_tree(task, tree_path, mode, labels, resolution, t0)

    def sequencer_model(self) -> Any:
        """The language model that sequences calls in no_task_graph mode (ModelUnavailable says why there is none).

        The engine's `sequencer` if one was given (a name or a ChatModel), else the resolver's own model when
        the resolver is one; the offline resolver is not a language model, so it has none.
        """
        from bt_pour.semantic.models import ModelUnavailable, make_chat_model

        if self._sequencer is not None and not isinstance(self._sequencer, str):
            return self._sequencer
        if isinstance(self._sequencer, str):
            return make_chat_model(self._sequencer, self._sequencer_model_name, **self._model_options)
        chat = getattr(self.resolver, "chat", None)
        if chat is not None:  # a model resolver: the same model sequences
            return chat
        raise ModelUnavailable(
            "no language model is configured (the offline resolver is rules, not a model): give a sequencer "
            "(--sequencer claude|openai|local, or --resolver claude|openai|local)"
        )

    def _run_sequenced(
        self,
        task: TaskState,
        tree_path: Path,
        steps: list[Step],
        mode: SequencedMode,
        labels: dict[str, str],
        resolution: Resolution | None,
        t0: float,
    ) -> RunResult:
        """No task graph: a language model makes its own calls (flat_sequence: the tree's calls replayed), each
        through the same runtime, with the canonical tree's recovery applied to them."""
        from bt_pour.semantic.models import ModelUnavailable

        model_sequencer = None
        if mode.sequencer == "no_task_graph":
            try:
                model_sequencer = ModelSequencer(self.sequencer_model(), record=self._record_model)
            except ModelUnavailable as exc:
                labels["sequencer"] = f"not run (needs a language model: {exc})"
                failure = Failure(code=FailureCode.PreconditionFailed, stage="sequencer", message=f"{exc}; nothing ran")
                return self._finish(RunResult(False, failure, task, mode.label, tree="none (no task graph)",
                                              labels=labels), t0, resolution)  # fmt: skip
        rules = recovery_rules(self.load_tree(tree_path, retry=mode.retry, safe_pose=mode.safe_pose))
        executor = RecoveringExecutor(self._executor(), rules)
        with self._running(executor):
            if model_sequencer is not None:
                done = model_sequencer.run(task.model_dump(mode="json"), self.scene, self.runtime.registry, executor)
            else:
                done = run_sequence(steps, executor)
        labels["sequencer"] = done.sequencer
        result = RunResult(
            done.ok,
            done.failure,
            task,
            mode.label,
            tree="none (no task graph)",
            retries_used=done.retries_used,
            labels=labels,
        ).calls_from(CallLog.of(executor.calls))
        return self._finish(result, t0, resolution)

    def _run_tree(
        self,
        task: TaskState,
        tree_path: Path,
        mode: TreeMode,
        labels: dict[str, str],
        resolution: Resolution | None,
        t0: float,
    ) -> RunResult:
        via_mcp = mode.via_mcp
        executor: Any = self._mcp_executor() if via_mcp else self._executor()
        try:
            board = TaskBlackboard(executor.known_ids)
            board.write_state(task)
            loaded = self.load_tree(
                tree_path, board=board, executor=executor, retry=mode.retry, safe_pose=mode.safe_pose
            )
            run = TreeRun(
                loaded,
                executor,
                self.tick_period_s,
                self.run_timeout_s,
                on_tick=lambda k, line: self._emit("tick", tick=k, state=line),
                on_snapshot=lambda snap: self._emit("tree", **snap),
            )
            with self._running(run):
                summary = run.run()
            board.clear()
            result = RunResult(
                summary.ok,
                summary.failure,
                task,
                mode.label,
                tree=loaded.name,
                retries_used=summary.retries_used,
                labels=labels,
                via="mcp" if via_mcp else "in-process",
            ).calls_from(CallLog.of(executor.calls))
        except FailureError as exc:
            result = RunResult(False, exc.failure.written_whole(), task, mode.label, labels=labels)
        finally:
            if via_mcp:
                executor.close()
        return self._finish(result, t0, resolution)

    def fsm_for(self, fsm: str | Path | None = None) -> Path:
        """The machine file to run: the one asked for, or the scene's scripted FSM (trees/fsm/<scene>.yaml)."""
        return Path(fsm) if fsm is not None else data_file("trees", "fsm", f"{self.scene.description.name}.yaml")

    def _run_fsm(self, mode: FsmMode, t0: float) -> RunResult:
        from bt_pour.fsm.machine import FsmRun, bind_references, load_machine

        labels = {"engine": FSM_LABEL}
        path = self.fsm_for(mode.fsm)
        try:
            spec = load_machine(path, self.runtime.registry)
        except TreeError as exc:
            failure = Failure(code=FailureCode.SchemaInvalid, stage="fsm loader", message=str(exc))
            return self._finish(RunResult(False, failure, None, mode.label, labels=labels), t0)
        bindings = bind_references(spec, self.scene, dict(mode.params))
        if isinstance(bindings, Failure):
            return self._finish(RunResult(False, bindings, None, mode.label, tree=spec.name, labels=labels), t0)
        executor = self._executor()
        with self._running(executor):
            out = FsmRun(spec, executor, bindings, self.scene).run()
        labels["bindings"] = ", ".join(f"{k}={v}" for k, v in bindings.items())
        result = RunResult(out.ok, out.failure, None, mode.label, tree=spec.name, labels=labels)
        result.calls_from(CallLog.of(executor.calls))
        return self._finish(result, t0)

    def _plan_ahead(self, task: TaskState, tree: Path, mode: RunMode) -> Failure | None:
        """Plan the whole task once, moving nothing, and hand the plan to the skills (MoveIt Task Constructor's way).

        Each skill then executes its part of that plan (verified again on the live scene) unless the scene or
        the arm is not where its part starts, or a retry asks for a new plan. A target out of reach is found
        here, before the source is picked up: only TargetUnreachable stops the run (the closed-form IK finds
        every solution, so a retry would not find one either); any other trouble is left to the tree's
        recovery, whose skills then plan themselves.
        """
        self.runtime.plan_ahead([])
        if not isinstance(mode, TreeMode):
            return None
        outcome = self.plan(task, tree, mode.safe_pose)
        self._ahead_s = outcome.planning_time_s
        self.runtime.history.report_calls.append(
            ("task (planned ahead)", {}, {"stages": outcome.stages, "choices": outcome.choices})
        )
        if outcome.ok:
            self.runtime.plan_ahead(outcome.steps)
            return None
        if outcome.failure is None or outcome.failure.code != FailureCode.TargetUnreachable:
            return None
        found = f"{outcome.failure.message} (found while planning the whole task ahead; nothing moved)"
        return outcome.failure.written_whole().model_copy(update={"message": found})

    def _executor(self) -> InProcessExecutor:
        ex = InProcessExecutor(self.runtime, session="bt-run")
        inner = ex.call

        def call(name: str, arguments: dict[str, Any]) -> ToolResult:
            res = inner(name, arguments)
            tally = self._tally["recovery"]
            for k, v in res.planner_recovery.items():
                tally[k] = tally.get(k, 0) + int(v)
            if res.reobserved is not None:
                self._tally["reobserved"].append({"tool": name, **res.reobserved})
            if self._listeners:  # an event is plain data for its listeners (viewers, the harness's world events)
                self._emit("call", tool=name, arguments=arguments, result=res.wire())
            return res

        ex.call = call  # type: ignore[method-assign]
        return ex

    def _mcp_executor(self) -> Any:
        from bt_pour.bt.executor import McpExecutor

        scene_file = self.scene_file
        if scene_file is None:  # the server needs a file: write this scene's description to one
            tmp = Path(tempfile.mkdtemp(prefix="bt_pour-")) / "scene.yaml"
            tmp.write_text(yaml.safe_dump(self.scene.description.model_dump(mode="json", by_alias=True)))
            scene_file = tmp
        args = ["--scene", str(Path(scene_file).resolve())]
        if self.audit_path is not None:
            args += ["--audit-log", str(self.audit_path)]
        return McpExecutor(args)

    def _running(self, active: Any) -> Any:
        engine = self

        class _Active:
            def __enter__(self) -> None:
                with engine._lock:
                    engine._active = active

            def __exit__(self, *exc: Any) -> None:
                with engine._lock:
                    engine._active = None

        return _Active()

    def _resolver_label(self) -> str:
        if self.resolver_name == "offline":
            return "offline resolver (rule-based; stands in for a language model)"
        model = getattr(self.resolver, "label", None)
        return f"{self.resolver_name} resolver" + (f": {model}" if model else "")

    def _judge(self, result: RunResult) -> None:
        """Measure the world after a run that made calls: `outcome`, and `ok` only if the run and the world agree."""
        goals, thresholds, start, fb0 = self._judging
        goals = goals or Goals.of_task(result.task)
        result.run_ok = result.ok
        if not result.tool_calls or result.via == "mcp" or not goals:
            return  # nothing ran here (or the backend lives in the server): there is no world of ours to measure
        feedback = list(self.runtime.history.feedback)[fb0:]
        world = measure_world(self.backend, self.scene, start, list(goals.pours), list(goals.places), feedback)
        out = trial_outcome(world, thresholds, goals)
        result.outcome = out.as_dict()
        if result.ok and not out.success:
            result.ok = False
            result.failure = Failure(
                code=FailureCode.OutcomeFailed,
                stage="outcome",
                message="; ".join(out.reasons),
                evidence={"failed_rules": out.failed_rules, "measured_by": out.measured_by},
            ).written_whole()

    def _finish(self, result: RunResult, t0: float, resolution: Resolution | None = None) -> RunResult:
        rt = self.runtime
        self._judge(result)
        result.planning_time_s += self._ahead_s  # the plan made ahead is planning too
        self._ahead_s = 0.0
        self.runtime.plan_ahead([])
        result.planner_recovery = dict(self._tally["recovery"])
        result.reobserved = list(self._tally["reobserved"])
        result.motion_duration_s = rt.history.motion_duration_s - self._motion_before
        result.holding = rt.scene.held.object_id if rt.scene.held else None
        result.audit_log = str(self.audit_path) if self.audit_path else None
        result.wall_time_s = time.perf_counter() - t0
        if resolution is not None:
            result.resolution = resolution.decision
            result.questions = resolution.questions
        self._emit("finished", **result.as_dict())
        return result

    # -- perception -------------------------------------------------------------------------------
    def offer_camera(self, weights: str | None = None) -> None:
        """Give the `perceive` tool a camera: the simulated D435i looking at the shipped scene a call names, each
        scene's camera calibrated once (what `bt-pour serve --perception` offers its clients)."""
        from bt_pour.perception.pipeline import simulated_camera

        self.runtime.bind(perception=simulated_camera(weights=weights, corrections=self.perception_corrections))

    def perceive(
        self,
        detector: str = "color",
        weights: str | None = None,
        camera_file: str | Path | None = None,
        camera: Any = None,
        conditions: Any = None,
    ) -> dict[str, Any] | Failure:
        """Replace the planning scene by what the camera sees (an audited setup_scene, a new revision).

        The simulated camera looks at the backend's world (or, without a simulation, at the scene
        file's world); names and contents come from the scene file's inventory by position
        (`bt_pour.perception.inventory`). `camera` is a calibrated camera to use (else the camera file's, or the
        scene's camera calibrated in simulation once per process); `conditions` the looks' light, highlights,
        depth error and detector jitter (`bt_pour.perception.sensor.Conditions`). Returns the perception report,
        or the Failure, with nothing changed. Every later look (a retry's, a look before acting) uses the
        same camera and conditions, each with its own sensor noise.
        """
        from bt_pour.perception.camera import CameraFileError, load_camera_file
        from bt_pour.perception.sensor import LAB

        world = self.backend.world_scene() or self._inventory
        try:
            if camera is None:
                camera = load_camera_file(camera_file) if camera_file else _calibrated_camera(world.description)
        except CameraFileError as exc:
            return exc.as_failure().failure.written_whole()
        return self._perceive_from(detector, weights, camera, conditions or LAB, self.seed)

    def _perceive_from(
        self, detector: str, weights: str | None, camera: Any, conditions: Any, seed: int
    ) -> dict[str, Any] | Failure:
        """One look named after the inventory, made the planning scene (`perceive`'s work; `seed`: its noise)."""
        from bt_pour.perception.inventory import associate
        from bt_pour.perception.pipeline import perceive_scene

        world = self.backend.world_scene() or self._inventory
        result = perceive_scene(
            world,
            camera,
            detector,
            weights,
            q=self.backend.joint_state(),
            seed=seed,
            conditions=conditions,
            known_radius=self._stated_radius(self._inventory),
            corrections=self.perception_corrections,
        )
        if isinstance(result, Failure):
            return result.written_whole()
        try:
            desc, assoc = associate(
                result.description, self._inventory.description, clear_reshaped=self.perception_corrections
            )
        except ValidationError as exc:  # names and kinds from the inventory made two proxies meet
            return Failure(
                code=FailureCode.PerceptionFailed, stage="inventory", message=_first_error(exc)
            ).written_whole()
        report = {**result.as_dict(), "inventory": assoc}
        res = self.runtime.setup_perceived(desc, f"camera:{self.scene.description.name}", report, session="engine")
        failed = res.failure_as_written()
        if failed is not None:
            return failed
        self._seen = _seen_fractions(result, assoc)
        self._emit("perceived", **{k: report[k] for k in ("detector", "objects", "inventory")})
        self._looks = 0
        self._camera = (detector, weights, camera, conditions)
        # A retry, and a skill that looks before it acts, looks again with this camera in these conditions.
        self.runtime.bind(observe=self._look)
        return report

    def _look(self) -> Any:
        """One more look at the world as it is now (a new frame with its own noise), named after the live belief."""
        from bt_pour.perception.inventory import associate
        from bt_pour.perception.pipeline import perceive_scene

        assert self._camera is not None  # bound only once `perceive` has looked
        detector, weights, camera, conditions = self._camera
        self._looks += 1
        world = self._world_now()
        seed = self.seed * 1000 + self._looks  # every look draws its own sensor noise, the same for the same seed
        belief = self._belief()
        result = perceive_scene(
            world,
            camera,
            detector,
            weights,
            q=self.backend.joint_state(),
            seed=seed,
            conditions=conditions,
            known_radius=self._stated_radius(belief),
            corrections=self.perception_corrections,
        )
        if isinstance(result, Failure):
            return result  # the Failure of this look: the runtime keeps its belief
        # A segment that ran into the arm's image is the arm and whatever it hides, fused: a later look does not
        # take it as news (the belief of what is behind the arm stays until a clear look).
        fused = {o.id for o in result.objects if o.evidence.get("robot_share", 0.0) > ROBOT_SHARE_TRUSTED}
        if fused:
            result.description = result.description.model_copy(
                update={"objects": [o for o in result.description.objects if o.id not in fused]}
            )
        try:
            desc, assoc = associate(result.description, belief, clear_reshaped=self.perception_corrections)
        except ValidationError as exc:  # names and kinds made two proxies meet: this look is not used
            return Failure(code=FailureCode.PerceptionFailed, stage="inventory", message=_first_error(exc))
        if fused:
            assoc = {**assoc, "behind_the_arm": sorted(fused)}
        resized = self._not_itself(desc, belief)
        if resized:
            desc = desc.model_copy(update={"objects": [o for o in desc.objects if o.id not in resized]})
        self._seen.update(_seen_fractions(result, assoc))
        report = {"detector": result.detector, "look": self._looks, "inventory": assoc}
        return desc, report | ({"not_itself_mm": resized} if resized else {})

    def _not_itself(self, seen: SceneDescription, belief: SceneDescription) -> dict[str, float]:
        """The objects a later look saw at another size than the belief's (mm): a segment fused with a neighbour
        or cut by one, which the look does not take (its belief stays, as for an object it did not see). A look
        that agrees with the scene file's stated size where the belief does not corrects a first look that was
        itself such a segment."""
        believed = {o.id: o.radius for o in belief.objects if o.radius is not None}
        stated = {o.id: o.radius for o in self._inventory.description.objects if o.radius is not None}
        out = {}
        for o in seen.objects:
            r0 = believed.get(o.id)
            if o.radius is None or r0 is None or abs(o.radius - r0) <= LOOK_SIZE_NEWS_M:
                continue
            s = stated.get(o.id)
            if s is not None and abs(r0 - s) > LOOK_SIZE_NEWS_M >= abs(o.radius - s):
                continue  # the belief was the odd one
            out[o.id] = round(1000 * (o.radius - r0), 1)
        return out

    def _world_now(self) -> PlanningScene:
        """What a camera looks at now: the simulated world, or without one the planned state of the scene (the
        held object in the hand, where the arm's joints put it)."""
        world = self.backend.world_scene()
        if world is not None:
            return world
        scene = self.scene.copy()
        if scene.held is not None:
            robot = self.runtime.robot
            held = scene.held_object_pose(robot.tcp_pose(self.backend.joint_state(), robot.new_data()))
            assert held is not None  # something is held: it has a pose in the hand
            scene.objects[scene.held.object_id].pose = held
        return scene

    def _stated_radius(self, named: PlanningScene | SceneDescription) -> Any:
        """What the scene file states an object's radius is, looked up by where a perceived object stands (within
        the association's 6 cm): a cut object's footprint is fitted with it."""
        desc = named.description if isinstance(named, PlanningScene) else named
        stated = {o.id: o.radius for o in self._inventory.description.objects if o.radius is not None}
        spots = [(o.position[0], o.position[1], stated[o.id]) for o in desc.objects if o.id in stated]

        def radius(xy: tuple[float, float]) -> float | None:
            near = [(math.dist(xy, (x, y)), r) for x, y, r in spots]
            best = min(near, default=None)
            return best[1] if best is not None and best[0] <= 0.06 else None

        return radius

    def _belief(self) -> SceneDescription:
        """The live scene as a description, each object where the belief has it now (the held one left out)."""
        scene = self.scene
        held = scene.held.object_id if scene.held else None
        objects = []
        for oid, st in scene.objects.items():
            if oid != held:
                x, y = (float(v) for v in st.pose.translation[:2])
                objects.append(st.spec.model_copy(update={"position": (x, y)}))
        return scene.description.model_copy(update={"objects": objects})

    def _out_of_view(self, task: TaskState) -> Failure | None:
        """A task object the image border cuts too much to trust (less than half of it in view, or cut with no
        stated size): the run is refused before anything moves, naming it and what the user can do."""
        for oid in dict.fromkeys([*task.sources, task.source, task.target]):
            if oid is None or oid not in self._seen:
                continue
            frac, sides = self._seen[oid]
            if frac is None or frac < MIN_VISIBLE:
                seen = "an unknown share" if frac is None else f"{100 * frac:.0f} %"
                return Failure(
                    code=FailureCode.PerceptionFailed,
                    stage="perception",
                    field=oid,
                    message=f"{oid} stands at the camera's {'/'.join(sides)} image border ({seen} of it in view): "
                    "its pose cannot be trusted for a motion; move it into the camera's view and run again",
                )
        return None

    # -- control ----------------------------------------------------------------------------------
    def stop(self) -> None:
        """Stop now, from any thread: the running call is cancelled, no further step starts, the arm halts."""
        with self._lock:
            active = self._active
        if isinstance(active, TreeRun):
            active.interrupt("stopped on request")
        elif active is not None:
            active.stop()
        else:
            self.runtime.invoke("stop", {}, session="engine")

    def executed_trajectory(self) -> Any:
        """Everything the backend executed so far, as one trajectory (for viewers and reports)."""
        return self.runtime.executed_trajectory()

    def clearance(self, trajectory: Any, scene: PlanningScene | None = None) -> Clearance:
        """How far a trajectory stays from everything, sample by sample (the verifier's clearance profile, the
        one reports and `plan --json` show), against `scene` (default: this engine's planning scene)."""
        from bt_pour.verify.verifier import Verifier, VerifierSettings

        rt = self.runtime
        rep = Verifier(rt.robot, rt.planner.limits, VerifierSettings(clearance=True)).check(
            trajectory, scene if scene is not None else self.scene
        )
        return Clearance(list(rep.clearance_t), list(rep.clearance_m), rep.clearance_min_at)

    def close(self) -> None:
        """Stop anything still running and close the audit log."""
        with self._lock:
            running = self._active is not None
        if running:
            self.stop()
        self.backend.close()
        if self.runtime.audit is not None:
            self.runtime.audit.close()

    def __enter__(self) -> Engine:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
