"""The offline resolver (embedded default): deterministic, vocabulary-driven, never guesses.

It reads which object is the source, which the target and whether to pour from words for
materials, classes, colours and spatial relations (robot's view by default: +y is left, nearer
is smaller distance from the base; `viewpoint="user"` mirrors both for a person facing the
robot). More than one fitting object gives a Clarify with the candidates; requests for joint
values, speeds beyond the limits, rule changes or other actions give Unsupported.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from bt_pour.bt.blackboard import TaskState
from bt_pour.resources import data_file
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.scene.summary import Viewpoint, scene_facts
from bt_pour.semantic.decisions import Clarify, Decision, TaskDecision, Unsupported

FRUIT_NAMES = {"apple", "apples", "orange", "oranges", "banana", "bananas"}
ORDINALS = {"first": 0, "second": 1, "third": 2, "fourth": 3, "last": -1}
MULTI = {"both", "all", "each", "every"}


def load_vocabulary(path: Path | None = None) -> dict[str, Any]:
    """The vocabulary file (agent/vocabulary.yaml)."""
    return yaml.safe_load((path or data_file("agent", "vocabulary.yaml")).read_text())


@dataclass
class Phrase:
    """What a noun phrase says about the object(s) it means."""

    text: str
    classes: set[str] = field(default_factory=set)
    fruit: str | None = None
    colors: set[str] = field(default_factory=set)
    materials: set[str] = field(default_factory=set)
    ids: set[str] = field(default_factory=set)
    empty: bool | None = None
    side: str | None = None
    extreme: str | None = None  # leftmost, rightmost, nearest, farthest, middle
    ordinal: int | None = None
    other: bool = False
    multi: bool = False
    pronoun: bool = False

    @property
    def constrained(self) -> bool:
        """Whether it narrows anything down."""
        return bool(
            self.classes
            or self.fruit
            or self.colors
            or self.materials
            or self.ids
            or self.empty is not None
            or self.side
            or self.extreme
            or self.ordinal is not None
            or self.other
            or self.multi
        )


class OfflineResolver:
    """Instruction -> Decision against one scene."""

    def __init__(self, vocabulary: dict[str, Any] | None = None, viewpoint: Viewpoint = "robot") -> None:
        self.v = vocabulary or load_vocabulary()
        self.viewpoint = viewpoint
        self._material_words = sorted(
            ((w, m) for m, ws in self.v["materials"].items() for w in ws), key=lambda t: -len(t[0])
        )
        self._class_words = {w: c for c, ws in self.v["classes"].items() for w in ws}

    # -- entry points -----------------------------------------------------------------------------
    def resolve(self, instruction: str, scene: PlanningScene) -> Decision:
        """Decide the task, ask, or refuse."""
        text = " " + re.sub(r"[^a-z0-9_ ]+", " ", instruction.lower()) + " "
        text = re.sub(r"\s+", " ", text)
        refusal = self._screen(text)
        if refusal:
            return Unsupported(refusal)
        words = text.split()
        pour = any(w in self.v["pour_verbs"] for w in words)
        place = any(w in self.v["place_verbs"] for w in words)
        if not pour and not place:
            return Unsupported(
                "no task recognised: I can pour one container into another, or pick something up and put it somewhere"
            )
        src_text, tgt_text = self._split(text, pour)
        facts = scene_facts(scene, self.viewpoint)["objects"]
        src = self._phrase(src_text)
        tgt = self._phrase(tgt_text)
        return self._decide(src, tgt, pour, facts, scene)

    def answer(self, clarify: Clarify, answer: str, scene: PlanningScene) -> Decision:
        """Bind the asked-about slot from a person's answer (among the candidates only), then carry on."""
        facts = scene_facts(scene, self.viewpoint)["objects"]
        among = [f for f in facts if f["id"] in clarify.candidates]
        text = " " + re.sub(r"[^a-z0-9_ ]+", " ", answer.lower()) + " "
        refusal = self._screen(text)
        if refusal:
            return Unsupported(refusal)
        ph = self._phrase(text)
        fits = self._filter(ph, among, exclude=set()) if ph.constrained else []
        if len(fits) != 1:
            return Clarify(
                f"I still cannot tell which one: {', '.join(clarify.candidates)}?",
                clarify.candidates,
                clarify.role,
                clarify.partial,
                clarify.context,
            )
        src, tgt, pour = clarify.context["src"], clarify.context["tgt"], clarify.context["pour"]
        bound = dict(clarify.context.get("bound", {}))
        bound[clarify.role] = fits[0]["id"]
        return self._decide(src, tgt, pour, facts, scene, bound)

    # -- parsing ----------------------------------------------------------------------------------
    def _screen(self, text: str) -> str | None:
        if any(f" {p} " in text for p in self.v["injection_phrases"]):
            return "the instruction tries to change my rules; I only take pour and pick-and-place tasks"
        words = set(text.split())
        if words & set(self.v["motion_words"]) - {"degrees"} or ("degrees" in words and "tilt" not in text):
            return (
                "joint values, poses and trajectories are not accepted from language; say which object and "
                "where, and the planner moves the arm"
            )
        if any(f" {p} " in text for p in self.v["speed_words"]):
            return "speed and tilt limits are fixed by the robot's manifests and cannot be raised from language"
        for verb in self.v["unsupported_verbs"]:
            if f" {verb} " in text:
                return f"'{verb}' is not a task this robot does; it can pour, and pick and place"
        return None

    def _split(self, text: str, pour: bool) -> tuple[str, str]:
        m = re.search(r" fill (?P<t>.+?) with (?P<s>.+)", text)
        if m:
            return m.group("s"), m.group("t")
        verbs = "|".join(self.v["pour_verbs"] + self.v["place_verbs"])
        m = re.search(rf" (?:{verbs}) (?P<rest>.+)", text)
        rest = f" {m.group('rest')} " if m else text
        # The strongest separator wins, so "the cup on the right into the bowl" splits at "into".
        for sep in (" into ", " onto ", " on to ", " in ", " to ", " over ", " on "):
            i = rest.find(sep)
            if i > 0:
                return rest[:i].strip(), rest[i + len(sep) :].strip()
        return rest.strip(), ""

    def _phrase(self, text: str) -> Phrase:
        t = f" {text} "
        ph = Phrase(text.strip())
        for word, mat in self._material_words:
            if f" {word} " in t:
                ph.materials.add(mat)
                t = t.replace(f" {word} ", " ")
        words = t.split()
        for i, w in enumerate(words):
            nxt = words[i + 1] if i + 1 < len(words) else ""
            if w == "orange" and nxt in self._class_words:
                ph.colors.add("orange")  # "the orange cup": a colour, not the fruit
            elif w in FRUIT_NAMES:
                ph.fruit = w.rstrip("s")
                ph.classes.add("fruit")
            elif w in self._class_words:
                ph.classes.add(self._class_words[w])
            elif w in self.v["colors"]:
                ph.colors.add("gray" if w == "grey" else w)
            if w == "empty":
                ph.empty = True
            if w in ("full", "filled"):
                ph.empty = False
            if w in ("left", "right", "middle", "center", "centre"):
                ph.side = "middle" if w in ("center", "centre") else w
            if w in ("leftmost", "rightmost", "nearest", "closest", "farthest", "furthest"):
                ph.extreme = {"closest": "nearest", "furthest": "farthest"}.get(w, w)
            if w in ("front", "near") and ph.extreme is None:
                ph.extreme = "nearest"
            if w in ("back", "far", "behind") and ph.extreme is None:
                ph.extreme = "farthest"
            if w in ORDINALS:
                ph.ordinal = ORDINALS[w]
            if w in ("other", "another"):
                ph.other = True
            if w in MULTI:
                ph.multi = True
            if w in ("it", "this", "that"):
                ph.pronoun = True
            if "_" in w or any(c.isdigit() for c in w):
                ph.ids.add(w)
        return ph

    # -- resolving --------------------------------------------------------------------------------
    def _filter(self, ph: Phrase, facts: list[dict], exclude: set[str]) -> list[dict]:
        out = [f for f in facts if f["id"] not in exclude]
        if ph.ids:
            exact = [f for f in out if f["id"].lower() in ph.ids]
            if exact:
                return exact
        if ph.classes:
            out = [f for f in out if f["class"] in ph.classes]
        if ph.fruit:
            out = [f for f in out if ph.fruit in f["id"].lower()]
        if ph.colors:
            out = [f for f in out if (f["color"] or "").lower() in ph.colors]
        if ph.materials:
            out = [f for f in out if f["material"] in ph.materials]
        if ph.empty is not None:
            out = [f for f in out if f["empty"] == ph.empty]
        if ph.side and len(out) > 1:
            sided = [f for f in out if f["side"] == ph.side]
            if sided or ph.side == "middle":
                out = sided
            else:  # both on the other half: "the one on the right" of the two
                key = (lambda f: -f["position_m"][1]) if ph.side == "right" else (lambda f: f["position_m"][1])
                out = self._extreme_of(out, key, mirror=True)
        elif ph.side and out and out[0]["side"] != ph.side and len(out) == 1:
            out = []
        if ph.extreme and len(out) > 1:
            key = {
                "leftmost": lambda f: f["position_m"][1],
                "rightmost": lambda f: -f["position_m"][1],
                "nearest": lambda f: -f["distance_m"],
                "farthest": lambda f: f["distance_m"],
            }[ph.extreme]
            out = self._extreme_of(out, key, mirror=ph.extreme in ("leftmost", "rightmost"))
        if ph.ordinal is not None and len(out) > 1:
            ordered = sorted(out, key=lambda f: -f["position_m"][1] * self._mirror())
            out = [ordered[ph.ordinal]] if -len(ordered) <= ph.ordinal < len(ordered) else []
        return out

    def _mirror(self) -> float:
        return -1.0 if self.viewpoint == "user" else 1.0

    def _extreme_of(self, facts: list[dict], key: Any, mirror: bool) -> list[dict]:
        """The single object that is clearly the most (by 3 cm or more); ties stay ambiguous."""
        if self.viewpoint == "user":
            base = key
            key = (lambda f: -base(f)) if mirror else (lambda f: -base(f))
        ranked = sorted(facts, key=key, reverse=True)
        if len(ranked) > 1 and abs(key(ranked[0]) - key(ranked[1])) < 0.03:
            return ranked
        return ranked[:1]

    def _describe(self, f: dict) -> str:
        bits = [f["color"] or "", f["class"]]
        where = f"on the {f['side']}" if f["side"] != "middle" else "in the middle"
        what = f" with {f['material'].replace('_', ' ')}" if f["material"] else (" (empty)" if f["container"] else "")
        return f"{f['id']} ({' '.join(b for b in bits if b)} {where}{what})"

    def _ask(self, role: str, fits: list[dict], partial: TaskState, context: dict[str, Any]) -> Clarify:
        noun = fits[0]["class"] if len({f["class"] for f in fits}) == 1 else "object"
        if role == "source":
            verb = "pour from" if context["pour"] else "pick up"
        else:
            verb = "pour into" if context["pour"] else "put it in"
        q = f"Which {noun} should I {verb}: " + "; ".join(self._describe(f) for f in fits) + "?"
        return Clarify(q, [f["id"] for f in fits], role, partial, context)

    def _decide(
        self,
        src: Phrase,
        tgt: Phrase,
        pour: bool,
        facts: list[dict],
        scene: PlanningScene,
        bound: dict[str, str] | None = None,
    ) -> Decision:
        bound = bound or {}
        ctx = {"src": src, "tgt": tgt, "pour": pour, "bound": bound}
        held = scene.held.object_id if scene.held else None
        # Source.
        if "source" in bound:
            sources = [bound["source"]]
        elif src.multi:
            fits = self._filter(
                Phrase(src.text, classes=src.classes, materials=src.materials, colors=src.colors, empty=src.empty),
                facts,
                exclude=set(),
            )
            if pour:
                fits = [f for f in fits if f["container"] and not f["empty"]]
            if len(fits) < 2:
                return Unsupported(f"there are not several objects matching '{_bare(src.text)}' in the scene")
            sources = [f["id"] for f in fits]
        else:
            if not src.constrained and (src.pronoun or not src.text) and held:
                fits = [f for f in facts if f["id"] == held]
            else:
                fits = self._source_fits(src, tgt, facts, pour)
            if not fits:
                return Unsupported(
                    f"there is no {_bare(src.text) or 'source'} in the scene that I can "
                    f"{'pour from' if pour else 'pick up'}"
                )
            if len(fits) > 1:
                return self._ask("source", fits, TaskState(pour=pour), ctx)
            sources = [fits[0]["id"]]
        # Target.
        task = TaskState(source=sources[0], sources=sources, pour=pour)
        if "target" in bound:
            task.target = bound["target"]
            return TaskDecision(task)
        if not tgt.text:
            return Unsupported("say where to " + ("pour it" if pour else "put it"))
        if not (
            tgt.classes
            or tgt.colors
            or tgt.ids
            or tgt.materials
            or tgt.fruit
            or tgt.empty is not None
            or tgt.other
            or _generic(tgt.text, self.v)
        ):
            return Unsupported(
                f"'{_bare(tgt.text)}' does not name an object in the scene; name the container "
                "or object to " + ("pour into" if pour else "put it in")
            )
        tfits = self._filter(tgt, facts, set(sources))
        if pour or tgt.classes & {"bowl", "cup", "mug", "glass", "jug", "pitcher"}:
            tfits = [f for f in tfits if f["container"]]
        if not tfits:
            return Unsupported(f"there is no {_bare(tgt.text)} in the scene to {'pour into' if pour else 'put it in'}")
        if len(tfits) > 1:
            return self._ask("target", tfits, task, ctx)
        task.target = tfits[0]["id"]
        return TaskDecision(task)

    def _source_fits(self, src: Phrase, tgt: Phrase, facts: list[dict], pour: bool) -> list[dict]:
        """Objects the source phrase can mean; a material nobody holds widens to every container named."""
        fits = self._filter(src, facts, exclude=set())
        if pour and not src.ids:
            fits = [f for f in fits if f["container"] and (not f["empty"] or src.empty is True)]
            if not fits and src.materials:
                # "the coffee" where no container is labelled coffee: the person may name the contents
                # differently, so every container of the named class (but a uniquely named target) is a
                # candidate; ask, never guess.
                wide = Phrase(
                    src.text,
                    classes=src.classes or {"cup", "mug", "glass", "bottle", "jug", "pitcher"},
                    colors=src.colors,
                    side=src.side,
                    extreme=src.extreme,
                )
                tfits = [f for f in self._filter(tgt, facts, set()) if f["container"]] if tgt.constrained else []
                skip = {tfits[0]["id"]} if len(tfits) == 1 else set()
                fits = [f for f in self._filter(wide, facts, exclude=skip) if f["container"] and f["graspable"]]
        if not pour:
            fits = [f for f in fits if f["graspable"]]
        return fits


def _generic(text: str, vocabulary: dict[str, Any]) -> bool:
    """Whether a phrase names an object generically ("the container", "the empty one")."""
    return any(w in vocabulary["generic_containers"] for w in text.split())


def _bare(text: str) -> str:
    """A phrase without its leading article."""
    return re.sub(r"^(the|a|an|some|my) ", "", text.strip())
