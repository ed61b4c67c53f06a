"""Which scene objects a mention means: every constraint of the phrase, checked against every object.

Constraints come in two kinds. Exact ones (the id, the noun, the colour, the contents, empty or full) keep the
objects they describe. Graded ones (sides, distances, relations to a landmark, sizes, ordinals) keep the object
that is clearly the most so, by a margin; when two are too close to call, both stay and the resolver asks. A
landmark is never a candidate of its own relation. Every way a mention can come up empty has its own reason,
naming the part of the phrase that matched nothing.

Frames: the robot's frame is its base (+x forward, +y to its left); the user stands across the table facing
the robot, so the user's left is the robot's right and "closest to me" is the far side of the table. The
viewpoint sets the frame of plain "left"/"right"/"front"; "your ..." and "... to you"/"the arm" are always the
robot's frame, "my ..." and "... to me" always the user's.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from bt_pour.materials import MATERIAL_KINDS
from bt_pour.scene.description import GRASP_MAX_WIDTH, MOVABLE_CLASSES
from bt_pour.scene.summary import SIDE_BAND
from bt_pour.semantic.lexicon import color_name
from bt_pour.semantic.parse import Mention, Relation

if TYPE_CHECKING:
    from bt_pour.scene.planning_scene import PlanningScene

NEXT_TO_GAP = 0.20  # m: the widest gap between two objects that still counts as "next to"
DIST_MARGIN = 0.03  # m: a nearest/farthest object must win by this much
SIDE_MARGIN = 0.08  # m: "the one on the left" of two that both stand on the right must be this much further left
LATERAL_GAP = 0.03  # m: neighbours in a row closer than this cannot be counted apart
LENGTH_MARGIN = 0.08  # relative: a taller (wider) object must be this much taller; 1 cm in 12 cm is seen at a glance
SIZE_MARGIN = 0.15  # relative: a bigger object (by volume, which hides a small difference of shape) this much bigger
FILL_MARGIN = 0.08  # fraction of the container: fuller by this much
# how full a fraction says (round 9), and how far from it a container may be to be said so ("about a third full")
FRACTIONS = {"half": 0.5, "quarter": 0.25, "third": 1 / 3, "two_thirds": 2 / 3, "three_quarters": 0.75}
FRACTION_REACH = 0.15
NEARLY_FULL = 0.65  # fraction: "nearly full" holds at least this much
NEARLY_EMPTY = 0.35  # fraction: "nearly empty" holds something, and at most this much
# British and American words for one kind of vessel: a jug is a pitcher. Said only where no object is the word's own
# class, so a scene with both tells them apart.
CLASS_SYNONYMS = {"jug": ("pitcher",), "pitcher": ("jug",)}
# Contents the scene model records: a word before a vessel word that is one of these says what it holds.
MATERIAL_WORDS = frozenset(
    {"water", "juice", "milk", "coffee", "tea", "bean", "rice", "sugar", "lentil", "egg", "candy"}
)
BETWEEN_WIDTH = 0.35  # an object is between two others if this close to the line joining them (x their distance)


@dataclass
class Obj:
    """A scene object as the resolver sees it."""

    id: str
    cls: str
    label: str | None
    color: str | None
    material: str | None
    fill: float
    empty: bool
    container: bool
    movable: bool
    width: float  # the gripper's closing width on it (m)
    radius: float  # footprint radius (m)
    height: float
    x: float
    y: float
    held: bool
    stems: frozenset[str]
    words: frozenset[str]  # label and description words
    nouns: frozenset[str]  # the head nouns of its label and description ("jar" of "wide glass sugar jar")

    @property
    def graspable(self) -> bool:
        """Whether the gripper can pick it."""
        return self.movable and self.width <= GRASP_MAX_WIDTH

    @property
    def size(self) -> float:
        """A volume-like size: footprint and height."""
        return self.radius * self.radius * self.height

    def describe(self) -> str:
        """ "cup_A (blue cup on the left, with water)"."""
        name = self.label or self.cls
        what = f" with {self.material.replace('_', ' ')}" if self.material else (" (empty)" if self.container else "")
        bits = " ".join(b for b in (self.color, name) if b)
        return f"{self.id} ({bits}{what})"


def objects(scene: PlanningScene) -> list[Obj]:
    """Every object of the scene as the resolver sees it."""
    held = scene.held.object_id if scene.held else None
    out = []
    for st in scene.objects.values():
        s = st.spec
        x, y = float(st.pose.translation[0]), float(st.pose.translation[1])
        words = set((s.label or "").lower().split()) | set((s.description or "").lower().replace(",", " ").split())
        stems = frozenset(p.lower() for p in s.id.replace("-", "_").split("_") if p.isalpha())
        nouns = frozenset(text.lower().split()[-1] for text in (s.label, s.description) if text and text.split())
        out.append(
            Obj(
                s.id,
                s.object_class,
                s.label.lower() if s.label else None,
                color_name(s.color) if s.color else None,
                None if s.is_empty else s.material,
                float(s.fill),
                s.is_empty,
                s.is_container,
                s.object_class in MOVABLE_CLASSES,
                float(s.grasp_width),
                float(s.footprint_radius),
                float(s.proxy_height),
                x,
                y,
                s.id == held,
                stems,
                frozenset(words),
                nouns,
            )
        )
    return out


def _relative_to_landmark(m: Mention) -> Mention | None:
    """ "the bowl beside the jug that's got milk in it": contents said after a relation's landmark may say what the
    landmark holds (the nearest noun) rather than the head; the phrase with them moved to the landmark, or None when
    they were said before it or the landmark says contents of its own."""
    if not m.content or len(m.relations) != 1 or len(m.relations[0].landmarks) != 1:
        return None
    rel = m.relations[0]
    lm = rel.landmarks[0]
    if lm.content or lm.pronoun or any(c.start < lm.end for c in m.content):
        return None
    moved = replace(lm, content=list(m.content))
    return replace(m, content=[], relations=[replace(rel, landmarks=[moved])])


def _named_in_tie(m: Mention, tied: Found) -> Found:
    """ "the little bowl" when two bowls are too close in size to tell apart and one of them is bowl_little: the
    phrase's word that is the id's own word (a stem of one of the tied ids, and of no other) names it (issue 23, round
    8). Otherwise the tie stands (and is asked about)."""
    words = set(m.text.lower().split())
    stems = {o.id: set(o.id.lower().split("_")[1:]) for o in tied.objs}
    named = [o for o in tied.objs if stems[o.id] & words]
    return Found(named) if len(named) == 1 else tied


@dataclass
class Found:
    """What a mention picked out: the objects (one, or several when it cannot tell or means a set), or why none."""

    objs: list[Obj]
    reason: str | None = None
    tied: bool = False  # several objects because a graded constraint could not tell them apart
    near: bool = False  # the ids an id written with a slip is equally close to (always asked about)

    @property
    def ids(self) -> list[str]:
        """The objects' ids."""
        return [o.id for o in self.objs]


def mm(width: float) -> int:
    """Metres to whole millimetres."""
    return round(width * 1000)


def too_wide(o: Obj) -> str:
    """The honest reason an object cannot be grasped for its width."""
    return f"{o.id} is too wide to grasp ({mm(o.width)} mm > {mm(GRASP_MAX_WIDTH)} mm)"


class References:
    """Resolve mentions against one scene under one viewpoint."""

    def __init__(
        self,
        objs: list[Obj],
        viewpoint: str,
        user_x: float,
        antecedent: Callable[[Mention], Found | None],
    ) -> None:
        self.objs = objs
        self.viewpoint = viewpoint
        self.user = (user_x, 0.0)
        self.antecedent = antecedent
        # id(phrase) -> (the phrase, the phrase as read): the phrase is kept so its id stays its own
        self._readings: dict[int, tuple[Mention, Mention]] = {}

    # -- frames ---------------------------------------------------------------------------------------------------
    def frame(self, frame: str | None) -> str:
        """The frame a side word is in: its own ("your", "my") or the viewpoint's."""
        return frame or self.viewpoint

    def lateral(self, o: Obj, frame: str) -> float:
        """How far to the left (in that frame) an object stands."""
        return o.y if frame == "robot" else -o.y

    def nearness(self, o: Obj, frame: str) -> float:
        """Distance from the viewer of a frame (the robot's base, or the user across the table)."""
        if frame == "robot":
            return math.hypot(o.x, o.y)
        return math.hypot(o.x - self.user[0], o.y - self.user[1])

    def depth(self, o: Obj, frame: str) -> float:
        """How far from the viewer, along the viewer's line of sight."""
        return o.x if frame == "robot" else -o.x

    def side(self, o: Obj, frame: str) -> str:
        """left / right / middle in a frame."""
        lat = self.lateral(o, frame)
        if abs(lat) <= SIDE_BAND:
            return "middle"
        return "left" if lat > 0 else "right"

    # -- the mention ----------------------------------------------------------------------------------------------
    def resolve(self, m: Mention, pool: list[Obj] | None = None) -> Found:
        """The objects a mention picks out by its exact constraints and its positions in a row (not yet by role)."""
        if m.pronoun:
            return self.pronoun(m)
        if m.partitive is not None:
            inner = self.resolve(m.partitive, pool)
            if not inner.objs:
                return inner
            pool = inner.objs
        m = self.read(m)
        found = self.exact(m, list(self.objs if pool is None else pool))
        if not found.objs or found.near:
            return found
        found = self.placed(m, found.objs)
        return found

    def read(self, m: Mention) -> Mention:
        """The phrase as it is read: itself, or, when contents said after a relation's landmark fit no object of the
        phrase's kind but fit the landmark ("the bowl beside the jug that's got milk in it": no bowl has milk; the jug
        does), the phrase with them moved to the landmark, which is then exactly the objects that hold them (by id).
        Worked out from the phrase alone, once, and never written into it: whatever reads the phrase first, the
        relation's grading and the role checks read the same (issue 23, round 8: the phrase was rewritten)."""
        if m.pronoun or m.partitive is not None:
            return m
        got = self._readings.get(id(m))
        if got is not None and got[0] is m:
            return got[1]
        reading = m
        nearer = _relative_to_landmark(m)
        if nearer is not None and not self.exact(m, list(self.objs)).objs:
            marks = self.exact(nearer.relations[0].landmarks[0], list(self.objs)).objs
            if marks:
                rel = nearer.relations[0]
                lm = replace(rel.landmarks[0], ids=[(o.id, o.id) for o in marks])
                moved = replace(nearer, relations=[replace(rel, landmarks=[lm])])
                if self.resolve(moved).objs:
                    reading = moved
        self._readings[id(m)] = (m, reading)
        return reading

    def pronoun(self, m: Mention) -> Found:
        """ "it", "them", "you", "me": the antecedent, or the robot / the user as a landmark."""
        if m.pronoun in ("you", "me"):
            return Found([], f"'{m.text}' is a person or the robot, not an object on the table")
        got = self.antecedent(m)
        if got is None:
            return Found([], f"I cannot tell what '{m.text}' refers to")
        return got

    def exact(self, m: Mention, objs: list[Obj]) -> Found:
        """Filter by id, noun, colour, contents and fill state; each failure names what matched nothing."""
        if m.ids:
            out = []
            for oid, written in m.ids:
                if oid is None and m.near.get(written):
                    close = [o for o in objs if o.id in m.near[written]]
                    return Found(close, f"there is no object '{written}' in the scene", near=True)
                if oid is None:
                    known = ", ".join(o.id for o in self.objs)
                    return Found([], f"there is no object '{written}' in the scene (objects: {known})")
                out.extend(o for o in objs if o.id == oid)
            if not out:
                return Found([], f"'{m.ids[0][1]}' is not one of the objects that fit here")
            objs = out
        if m.possessor is not None:
            owner = self.resolve(m.possessor)
            if not owner.objs:
                return owner
            objs = [o for o in objs if o.id in owner.ids]
        if m.heads:
            kind, name, word = m.heads[-1]
            senses = m.head_senses or [(kind, name)]
            keep: dict[str, Obj] = {}
            why = None
            for k, n in senses:  # a word may be a class, a label and an id stem at once: any of them names it
                got, why_k = self.by_head(objs, k, n, word, m)
                keep.update((o.id, o) for o in got)
                why = why or why_k
            if not keep:
                return Found([], why)
            objs = [o for o in objs if o.id in keep]
            for kind, name, word in m.heads[:-1]:
                keep = [o for o in objs if self.noun_modifier(o, kind, name, word)]
                if not keep:
                    return Found([], f"there is no {m.text.strip()} in the scene{self.listing(objs)}")
                objs = keep
        for color in m.colors:
            keep = [o for o in objs if o.color == color]
            if not keep:
                return Found([], f"there is no {self.noun_words(m, color)} in the scene{self.colours(objs)}")
            objs = keep
        mats = list(m.materials) + [mat for c in m.content for mat in c.materials]
        for mat, word in mats:
            keep = [o for o in objs if _holds(o, mat)]
            if not keep:
                return Found([], self.no_material(mat, word, objs))
            objs = keep
        for c in m.content:
            if not c.materials and c.pronoun is None and not c.heads:
                continue
            if c.heads and not c.materials:
                return Found([], f"I cannot tell what '{c.text}' in '{m.text}' means as contents")
        for w in m.without:
            objs = [o for o in objs if not any(_holds(o, mat) for mat, _ in w.materials)] if w.materials else objs
        for neg in m.nots:  # "that isn't empty", "that's not the small one"
            if m.heads and (not neg.heads or neg.heads[-1][0] == "generic"):
                neg = _headed(neg, m)
            named = self.resolve(neg, pool=objs)
            if named.objs and not named.tied:
                named = self.graded(neg, named.objs)
            drop = {o.id for o in named.objs}
            objs = [o for o in objs if o.id not in drop]
            if not objs:
                return Found([], f"no {self.noun_words(m, '')} is left once those that are {neg.text} are set aside")
        for state, degree in m.fills:
            if degree != "pos":
                continue
            keep = [o for o in objs if _fill_is(o, state)]
            if state in FRACTIONS:  # "half full", "about a quarter full": the one whose fill is nearest
                f = FRACTIONS[state]
                keep = _closest(keep, lambda o, f=f: abs(o.fill - f), FILL_MARGIN) if keep else keep
            elif state == "nearly_full":
                keep = _closest(keep, lambda o: -o.fill, FILL_MARGIN) if keep else keep
            elif state == "nearly_empty":
                keep = _closest(keep, lambda o: o.fill, FILL_MARGIN) if keep else keep
            elif state == "full" and len(keep) > 1 and not (m.plural or m.quant or m.number):
                # "the full glass" of one glass nearly full and one nearly empty: the nearly full one (issue 23,
                # round 8); with none or every one nearly full, "full" only says it holds something, as before
                nearly = [o for o in keep if o.fill >= NEARLY_FULL]
                if nearly and all(o.fill <= 0.5 for o in keep if o not in nearly):  # the others half full at most
                    keep = _closest(nearly, lambda o: -o.fill, FILL_MARGIN)
            if not keep:
                return Found(
                    [], f"there is no {self.noun_words(m, '')} that is {_fill_word(state)}{self.listing(objs)}"
                )
            objs = keep
        return Found(objs)

    def by_head(self, objs: list[Obj], kind: str, name: str, word: str, m: Mention) -> tuple[list[Obj], str | None]:
        """Objects a head noun names: a class, a label, an id stem, a description word or an open-vocabulary word."""
        w = word.lower()
        if kind == "class":
            # The class word names its class, and anything whose id or description says it ("tall_box", a
            # "tall cereal box" obstacle); an object labelled otherwise ("jar" on a cup proxy) only if nothing else.
            strong = [o for o in objs if self.class_word(o, name)]
            keep = strong or [o for o in objs if o.cls == name] or self.synonyms(objs, name)
        elif kind == "label":
            keep = [o for o in objs if o.label == name or (o.label and _singular(w) == o.label)]
        elif kind == "stem":
            keep = [o for o in objs if name in o.stems]
        elif kind == "desc":
            keep = [o for o in objs if name in o.words]
        elif kind == "generic":
            keep = [o for o in objs if o.container] if name == "container" else list(objs)
        elif kind == "robot":
            return [], "the robot itself is not an object I can pour from or into"
        elif kind == "surface":
            return [], f"I can only pour or put things into a container, not onto the {w.removeprefix('the ')}"
        else:  # an open-vocabulary word: a label, an id stem or a description word
            keep = [o for o in objs if self.open_word(o, w)] or self.unseen_use(objs, w)
        if not keep:
            noun = " ".join(x for x in (_singular(w),) if x)
            return [], f"there is no {noun} in the scene{self.listing(self.objs)}"
        return keep, None

    def synonyms(self, objs: list[Obj], name: str) -> list[Obj]:
        """Objects of a class that is another word for this one ("jug" for a pitcher), when no object in the scene
        is of the class itself."""
        if any(o.cls == name or self.class_word(o, name) for o in self.objs):
            return []
        return [o for o in objs if any(self.class_word(o, other) for other in CLASS_SYNONYMS.get(name, ()))]

    def class_word(self, o: Obj, name: str) -> bool:
        """Whether a class word plainly names an object (not only through its collision proxy)."""
        words = o.label.split() if o.label else []
        if name in words[:-1] and words[-1] != name:
            return False  # "fruit" of the "fruit bowl" (bowl_fruit) says what the bowl is for; the fruits are fruit
        if name in o.stems or name in o.nouns:
            return True
        return o.cls == name and (o.label is None or o.label.endswith(name))

    def open_word(self, o: Obj, w: str) -> bool:
        """Whether an open-vocabulary noun names an object (by label, id stem or description)."""
        parts = w.split()
        sing = [_singular(p) for p in parts]
        if o.label and (o.label == w or o.label == " ".join(sing)):
            return True
        if len(parts) == 1:
            return sing[0] in o.stems or sing[0] in o.words or (o.label is not None and sing[0] in o.label.split())
        if all(p in o.words or p in o.stems for p in sing):
            return True
        # "the milk jug", "the water glass": a vessel word named by what it is or holds
        head, mods = sing[-1], sing[:-1]
        return self.vessel(o, head) and all(self.noun_modifier(o, "word", "", p) for p in mods)

    def vessel(self, o: Obj, head: str) -> bool:
        """Whether a vessel word ("jug", "bowl") names an object: its class, or another word for it."""
        return self.class_word(o, head) or (
            any(self.class_word(o, other) for other in CLASS_SYNONYMS.get(head, ()))
            and not any(self.class_word(x, head) for x in self.objs)
        )

    def unseen_use(self, objs: list[Obj], w: str) -> list[Obj]:
        """ "the fruit bowl" where no bowl is called that: a word before a vessel word that says what it is for
        (not contents the scene records: "the milk jug" is no water jug) is a property the scene does not have;
        the vessel word alone names the objects (it can only narrow, as an unseen property does)."""
        sing = [_singular(p) for p in w.split()]
        if len(sing) < 2 or any(p in MATERIAL_WORDS for p in sing[:-1]):
            return []
        return [o for o in objs if self.vessel(o, sing[-1])]

    def noun_modifier(self, o: Obj, kind: str, name: str, word: str) -> bool:
        """A noun before the head noun ("glass jar", "tea box"): something the object is, holds or is called."""
        w = _singular(word.lower())
        return (
            (kind == "class" and o.cls == name)
            or w in o.words
            or w in o.stems
            or (o.material is not None and w in o.material.split("_"))
            or (o.label is not None and w in o.label.split())
        )

    def placed(self, m: Mention, objs: list[Obj]) -> Found:
        """Sides, the middle and ordinals: where an object stands in the row of those the phrase describes."""
        if not (m.heads or m.ids) and (m.ordinal is not None or any(s == "middle" for s, _ in m.sides)):
            objs = _row(objs)  # "the third from the right": of the row of like objects, not of everything
        for side, frame in _sides(m.sides):
            found = self.by_side(objs, side, self.frame(frame), m)
            if not found.objs or found.tied:
                return found
            objs = found.objs
        if m.ordinal is not None:
            return self.by_ordinal(objs, m)
        return Found(objs)

    def by_side(self, objs: list[Obj], side: str, frame: str, m: Mention) -> Found:
        """Keep those on one side (by the band around the centre line); the most so for "far left"."""
        if side in ("left", "right"):
            keep = [o for o in objs if self.side(o, frame) == side]
            if keep:
                return Found(keep)
            if len(objs) >= 2:
                sign = 1 if side == "left" else -1
                best = _clearly(objs, lambda o: sign * self.lateral(o, frame), SIDE_MARGIN)
                if best is not None:
                    return Found([best])
            return Found(
                [], f"there is no {self.noun_words(m, '')} on the {self.whose(frame)}{side}{self.listing(objs)}"
            )
        if side in ("leftmost", "rightmost"):
            sign = 1 if side == "leftmost" else -1
            return self.extreme(objs, lambda o: sign * self.lateral(o, frame))
        if side == "middle":
            band = [o for o in objs if self.side(o, frame) == "middle"]
            if len(band) == 1:
                return Found(band)
            row = sorted(band or objs, key=lambda o: -self.lateral(o, frame))
            if len(row) >= 3 and len(row) % 2 == 1:
                return Found([row[len(row) // 2]])
            if len(row) >= 2 and len(row) % 2 == 0:
                return Found(row[len(row) // 2 - 1 : len(row) // 2 + 1], tied=True)
            return Found(row)
        if side in ("front", "near", "frontmost", "back", "far", "backmost"):
            sign = -1 if side in ("front", "near", "frontmost") else 1
            if (m.number or 0) > 1 or (m.plural and m.number is None):
                return self.rank_band(objs, lambda o: sign * self.nearness(o, frame), m.number)
            return self.extreme(objs, lambda o: sign * self.nearness(o, frame))
        return Found(objs)

    def rank_band(self, objs: list[Obj], score: Callable[[Obj], float], count: int | None) -> Found:
        """ "the two mugs at the back", "the cups at the front": the `count` objects furthest that way (or, with no
        count, those before the widest gap), when a clear gap (DIST_MARGIN) parts them from the rest."""
        ranked = sorted(objs, key=score, reverse=True)
        if count is not None and count >= len(ranked):
            return Found(ranked)
        if count is None:  # a plural: a group of two or more before the widest gap, or a question
            gaps = [(score(ranked[k]) - score(ranked[k + 1]), k + 1) for k in range(1, len(ranked) - 1)]
            if not gaps:
                return Found(ranked, tied=len(ranked) > 1)
            count = max(gaps)[1]
        if score(ranked[count - 1]) - score(ranked[count]) < DIST_MARGIN:
            return Found(ranked, tied=True)
        return Found(ranked[:count])

    def by_ordinal(self, objs: list[Obj], m: Mention) -> Found:
        """ "the second from the right": count along the row from one end (from the left by default)."""
        n, side, frame_word = m.ordinal  # type: ignore[misc]
        frame = self.frame(frame_word)
        if side in ("front", "back", "near", "far"):
            key = (
                (lambda o: self.nearness(o, frame))
                if side in ("front", "near")
                else (lambda o: -self.nearness(o, frame))
            )
        else:
            sign = -1 if side == "right" else 1  # from the left: most-left first
            key = lambda o: -sign * self.lateral(o, frame)  # noqa: E731
        row = sorted(objs, key=key)
        index = n - 1 if n > 0 else len(row) + n
        if not 0 <= index < len(row):
            noun = self.noun_words(m, "")
            return Found(
                [],
                f"there are only {len(row)} {noun}{'s' if len(row) != 1 and not noun.endswith('s') else ''}"
                f" to count, so there is no {_ordinal_word(n)}",
            )
        pick = row[index]
        tied = [o for o in row if abs(key(o) - key(pick)) < LATERAL_GAP]
        return Found(tied, tied=len(tied) > 1)

    def extreme(self, objs: list[Obj], score: Callable[[Obj], float], margin: float = DIST_MARGIN) -> Found:
        """The object with the highest score if it wins by the margin; otherwise every one that ties with it."""
        if len(objs) <= 1:
            return Found(objs)
        ranked = sorted(objs, key=score, reverse=True)
        top = score(ranked[0])
        tied = [o for o in ranked if top - score(o) < margin]
        return Found(tied, tied=len(tied) > 1)

    # -- graded constraints on the candidates that fit the role ---------------------------------------------------
    def sized(self, m: Mention, objs: list[Obj]) -> Found:
        """Size words, among every object the phrase names (empty ones included): the clear winner, or the tie."""
        for dim, sign, _degree in m.sizes:
            found = self.by_size(objs, dim, sign)
            if found.tied:
                found = _named_in_tie(m, found)
            if found.tied or not found.objs:
                return found
            objs = found.objs
        return Found(objs)

    def graded(self, m: Mention, objs: list[Obj], sizes: bool = True) -> Found:
        """Relations, distance superlatives, sizes (unless already applied) and comparative fill, each keeping the
        clear winner."""
        m = self.read(m)
        for rel in m.relations:
            found = self.related(m, objs, rel)
            if not found.objs or found.tied:
                return found
            objs = found.objs
        for sup in m.superlatives:
            frame = self.viewpoint
            sign = 1 if sup == "far" else -1
            found = self.extreme(objs, lambda o, s=sign, f=frame: s * self.nearness(o, f))
            if found.tied:
                return found
            objs = found.objs
        for dim, sign, _degree in m.sizes if sizes else []:
            found = self.by_size(objs, dim, sign)
            if found.tied:
                return found
            objs = found.objs
        for state, degree in m.fills:
            if degree == "pos":
                continue
            objs = [o for o in objs if not o.empty] or objs  # "the emptier mug" of two: the one with less in it
            sign = 1 if state == "full" else -1
            found = self.extreme(objs, lambda o, s=sign: s * o.fill, FILL_MARGIN)
            if found.tied:
                return found
            objs = found.objs
        return Found(objs)

    def by_size(self, objs: list[Obj], dim: str, sign: int) -> Found:
        """The biggest (+1), the smallest (-1) or the middle-sized (0) by one dimension, if it is clearly so."""
        key = _size_key(dim)
        margin = SIZE_MARGIN if dim == "size" else LENGTH_MARGIN
        if sign:
            return self.relative_extreme(objs, lambda o: sign * key(o), margin)
        ranked = sorted(objs, key=key)
        if len(ranked) % 2 == 0:  # "the medium-sized bowl" of two or four: no one middle
            return Found(ranked, tied=True) if ranked else Found([])
        mid = ranked[len(ranked) // 2]
        tied = [o for o in ranked if abs(key(o) - key(mid)) < margin * abs(key(mid))]
        return Found(tied, tied=len(tied) > 1)

    def relative_extreme(self, objs: list[Obj], score: Callable[[Obj], float], margin: float) -> Found:
        """The biggest (or smallest) if it is clearly so (by margin of its size)."""
        if len(objs) <= 1:
            return Found(objs)
        ranked = sorted(objs, key=score, reverse=True)
        top = score(ranked[0])
        tied = [o for o in ranked if top - score(o) < margin * abs(top)]
        return Found(tied, tied=len(tied) > 1)

    def related(self, m: Mention, objs: list[Obj], rel: Relation) -> Found:
        """The candidates in a relation to landmark(s); a landmark is never one of its own candidates."""
        if rel.kind == "between":
            return self.between(m, objs, rel)
        lm = rel.landmarks[0]
        point = self.point(lm)
        if point is not None:  # the robot or the user
            frame = "robot" if point == (0.0, 0.0) else "user"
            if rel.kind in ("left", "right"):  # "to the left of you": on your left
                return self.by_side(objs, rel.kind, frame, m)
            if rel.kind == "behind":
                who = "you" if frame == "robot" else "me"
                return Found([], f"nothing on the table is behind {who}; say which one by where it stands")
            sign = -1 if rel.kind in ("near", "front") else 1  # "right in front of you" is the nearest to you
            return self.extreme(objs, lambda o: sign * self.nearness(o, frame))
        marks = self.landmark(lm)
        if not marks.objs:
            return Found([], marks.reason)
        winners: dict[str, Obj] = {}
        last: Found | None = None
        for mark in marks.objs:
            cands = [o for o in objs if o.id != mark.id]
            last = self.relative_to(cands, mark, rel)
            for o in last.objs:
                winners[o.id] = o
        if not winners:
            return Found(
                [], (last.reason if last else None) or f"there is no {self.noun_words(m, '')} {rel.text} {lm.text}"
            )
        out = list(winners.values())
        return Found(out, tied=len(out) > 1 or (last is not None and last.tied))

    def relative_to(self, cands: list[Obj], mark: Obj, rel: Relation) -> Found:
        """Candidates by one relation to one landmark object."""
        frame = self.viewpoint
        if not cands:
            return Found([])
        if rel.kind == "near":
            if rel.degree == "pos":
                cands = [o for o in cands if _gap(o, mark) <= NEXT_TO_GAP]
            found = self.extreme(cands, lambda o: -_gap(o, mark))
            if not found.tied:
                return found
            # Rims nearly as close: the one that is nearer by its rim and clearly nearer by its middle is nearest
            # (a big bowl's rim reaches out; a person sees where it stands).
            closest = min(found.objs, key=lambda o: _gap(o, mark))
            by_middle = self.extreme(found.objs, lambda o: -math.hypot(o.x - mark.x, o.y - mark.y))
            return by_middle if not by_middle.tied and by_middle.objs == [closest] else found
        if rel.kind == "far":
            return self.extreme(cands, lambda o: _gap(o, mark))
        # behind / in front of: along the viewer's line of sight; left / right of: across it.
        axes = {
            "behind": (self.depth, self.lateral, 1, 0.15),
            "front": (self.depth, self.lateral, -1, 0.15),
            "left": (self.lateral, self.depth, 1, 0.2),
            "right": (self.lateral, self.depth, -1, 0.2),
        }
        if rel.kind in axes:
            along, across, sign, width = axes[rel.kind]
            keep = [
                o
                for o in cands
                if sign * (along(o, frame) - along(mark, frame)) > 0.04
                and abs(across(o, frame) - across(mark, frame)) <= width
            ]
            return self.extreme(keep, lambda o: -_gap(o, mark))
        return Found(cands)

    def between(self, m: Mention, objs: list[Obj], rel: Relation) -> Found:
        """Candidates near the line joining two landmarks (or two others of the same kind)."""
        pairs: list[tuple[Obj, Obj]] = []
        if len(rel.landmarks) == 2:
            a, b = self.landmark(rel.landmarks[0]), self.landmark(rel.landmarks[1])
            for f in (a, b):
                if not f.objs:
                    return Found([], f.reason)
            pairs = [(x, y) for x in a.objs for y in b.objs if x.id != y.id]
        else:
            lm = rel.landmarks[0]
            if any(k == "generic" and n == "others" for k, n, _ in lm.heads) or lm.other:
                keep = []
                for c in objs:
                    others = [o for o in self.resolve(_unplaced(m)).objs if o.id != c.id]
                    if len(others) == 2 and _between(c, others[0], others[1]):
                        keep.append(c)
                return Found(keep, tied=len(keep) > 1) if keep else Found([], f"nothing is {rel.text} {lm.text}")
            group = self.landmark(lm)
            if len(group.objs) != 2:
                return Found([], f"'{rel.text} {lm.text}' needs two objects to be between")
            pairs = [(group.objs[0], group.objs[1])]
        keep = {c.id: c for a, b in pairs for c in objs if c.id not in (a.id, b.id) and _between(c, a, b)}
        if not keep:
            return Found(
                [], f"there is no {self.noun_words(m, '')} {rel.text} {' and '.join(x.text for x in rel.landmarks)}"
            )
        best = self.extreme(list(keep.values()), lambda o: -min(_off_line(o, a, b) for a, b in pairs))
        return best

    def point(self, lm: Mention) -> tuple[float, float] | None:
        """The robot's base or the user's place, for "closest to you", "nearest the arm", "closest to me"."""
        if lm.pronoun == "you" or any(k == "robot" for k, _, _ in lm.heads):
            return (0.0, 0.0)
        if lm.pronoun == "me":
            return self.user
        return None

    def landmark(self, lm: Mention) -> Found:
        """A landmark's objects (it must name something; several are each tried)."""
        found = self.resolve(lm)
        if found.objs and not found.tied:
            found = self.graded(lm, found.objs)
        if not found.objs:
            return Found([], found.reason or f"there is no {lm.text} in the scene")
        return found

    # -- words for reasons ----------------------------------------------------------------------------------------
    def whose(self, frame: str) -> str:
        """ "your " / "my " before a side, when the frame is not the viewpoint's."""
        if frame == self.viewpoint:
            return ""
        return "robot's " if frame == "robot" else "user's "

    def noun_words(self, m: Mention, extra: str) -> str:
        """The head noun of a mention, with one adjective, for a reason ("red cup")."""
        noun = m.heads[-1][2].lower() if m.heads else ("container" if m.materials else "object")
        return f"{extra} {noun}".strip()

    def listing(self, objs: list[Obj]) -> str:
        """ " (there are: cup_A (blue cup, with water), ...)"."""
        if not objs:
            return ""
        return " (there are: " + "; ".join(o.describe() for o in objs[:6]) + ")"

    def colours(self, objs: list[Obj]) -> str:
        """ " (the cups are blue and white)"."""
        cols = sorted({o.color for o in objs if o.color})
        if not cols:
            return ""
        noun = "ones" if len({o.cls for o in objs}) > 1 else objs[0].cls + ("s" if len(objs) > 1 else "")
        return f" (the {noun} {'are' if len(objs) > 1 else 'is'} {' and '.join(cols)})"

    def no_material(self, mat: str, word: str, objs: list[Obj]) -> str:
        """ "there is no lemonade in the scene (cup_A holds water)"."""
        held = [o for o in self.objs if o.material]
        what = "; ".join(f"{o.id} holds {o.material.replace('_', ' ')}" for o in held[:6])  # type: ignore[union-attr]
        if mat == "any":
            return f"none of those holds anything{self.listing(objs)}"
        if mat == "liquid":
            return f"none of those holds a drink{self.listing(objs)}"
        if mat == "solid":
            return f"none of those holds anything dry{self.listing(objs)}"
        where = "" if len(objs) == len(self.objs) else " in any of the objects that fit"
        return f"there is no {word.lower()}{where} in the scene" + (f" ({what})" if what else " (everything is empty)")


def _holds(o: Obj, mat: str) -> bool:
    if mat == "any":
        return not o.empty
    if mat == "liquid":  # "the drinks": what holds a liquid, not the rice or the eggs
        return not o.empty and MATERIAL_KINDS.get(o.material or "none") == "liquid"
    if mat == "solid":  # "the dry stuff": what holds something that is not a liquid
        return not o.empty and MATERIAL_KINDS.get(o.material or "none") in ("granular", "discrete")
    if mat == "other":
        return False
    return o.material == mat


def _fill_is(o: Obj, state: str) -> bool:
    if state == "empty":
        return o.empty
    if state == "full":
        return not o.empty
    if state == "nearly_full":
        return not o.empty and o.fill >= NEARLY_FULL
    if state == "nearly_empty":
        return not o.empty and o.fill <= NEARLY_EMPTY
    if state == "half":
        return (not o.empty) and 0.25 <= o.fill <= 0.75
    return (not o.empty) and abs(o.fill - FRACTIONS.get(state, 0.5)) <= FRACTION_REACH


def _fill_word(state: str) -> str:
    words = {"half": "half full", "nearly_full": "nearly full", "nearly_empty": "nearly empty"}
    words |= {"quarter": "about a quarter full", "third": "about a third full", "two_thirds": "about two thirds full"}
    return words.get(state, "about three quarters full" if state == "three_quarters" else state)


def _headed(neg: Mention, m: Mention) -> Mention:
    """ "a bowl that's not the small one": the negated "one" is a bowl."""
    from dataclasses import replace

    return replace(neg, heads=list(m.heads), head_senses=list(m.head_senses))


def _closest(objs: list[Obj], cost: Callable[[Obj], float], margin: float) -> list[Obj]:
    ranked = sorted(objs, key=cost)
    return [o for o in ranked if cost(o) - cost(ranked[0]) < margin]


def _clearly(objs: list[Obj], score: Callable[[Obj], float], margin: float) -> Obj | None:
    ranked = sorted(objs, key=score, reverse=True)
    if len(ranked) >= 2 and score(ranked[0]) - score(ranked[1]) >= margin:
        return ranked[0]
    return None


def _sides(sides: list[tuple[str, str | None]]) -> list[tuple[str, str | None]]:
    """ "far left" is the leftmost; "far" alone is the back; other pairs apply one after the other."""
    out: list[tuple[str, str | None]] = []
    words = [s for s, _ in sides]
    for side, frame in sides:
        if side == "far" and any(w in ("left", "right") for w in words):
            continue
        if side in ("left", "right") and "far" in words:
            out.append((side + "most", frame))
            continue
        out.append((side, frame))
    return out


def _size_key(dim: str) -> Callable[[Obj], float]:
    if dim == "height":
        return lambda o: o.height
    if dim == "width":
        return lambda o: o.radius
    return lambda o: o.size


def _gap(a: Obj, b: Obj) -> float:
    """Edge-to-edge distance between two footprints."""
    return math.hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius


def _off_line(c: Obj, a: Obj, b: Obj) -> float:
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy or 1e-9
    t = ((c.x - ax) * dx + (c.y - ay) * dy) / length2
    px, py = ax + t * dx, ay + t * dy
    return math.hypot(c.x - px, c.y - py)


def _between(c: Obj, a: Obj, b: Obj) -> bool:
    dx, dy = b.x - a.x, b.y - a.y
    length = math.hypot(dx, dy) or 1e-9
    t = ((c.x - a.x) * dx + (c.y - a.y) * dy) / (length * length)
    return 0.1 < t < 0.9 and _off_line(c, a, b) <= max(0.06, BETWEEN_WIDTH * length)


def _row(objs: list[Obj]) -> list[Obj]:
    """The objects of the most common class, when one class clearly forms the row."""
    counts: dict[str, int] = {}
    for o in objs:
        counts[o.cls] = counts.get(o.cls, 0) + 1
    ranked = sorted(counts.items(), key=lambda kv: -kv[1])
    if len(ranked) > 1 and ranked[0][1] >= 2 and ranked[0][1] > ranked[1][1]:
        return [o for o in objs if o.cls == ranked[0][0]]
    return objs


def _unplaced(m: Mention) -> Mention:
    """The same description without its relations (the group "the others" are others of)."""
    return Mention(
        m.text, m.start, m.end, ids=m.ids, heads=m.heads, colors=m.colors, materials=m.materials, fills=m.fills
    )


def _singular(w: str) -> str:
    if w.endswith("ies") and len(w) > 4:
        return w[:-3] + "y"
    if w.endswith(("ches", "shes", "xes", "sses")):
        return w[:-2]
    if w.endswith("s") and not w.endswith("ss") and len(w) > 3:
        return w[:-1]
    return w


def _ordinal_word(n: int) -> str:
    names = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth", 6: "sixth", 7: "seventh", 8: "eighth"}
    if n < 0:
        return "last" if n == -1 else "second to last"
    return names.get(n, f"{n}th")


@dataclass
class RoleCheck:
    """Which objects can fill a role, and the honest reason for each one that cannot."""

    ok: list[Obj] = field(default_factory=list)
    refused: dict[str, str] = field(default_factory=dict)


def check_role(objs: list[Obj], role: str) -> RoleCheck:
    """Sort objects into those that can be a pour source / pick object / pour or place target, and why not."""
    out = RoleCheck()
    for o in objs:
        why = role_problem(o, role)
        if why is None:
            out.ok.append(o)
        else:
            out.refused[o.id] = why
    return out


def role_problem(o: Obj, role: str) -> str | None:
    """Why one object cannot fill a role (None if it can)."""
    if role in ("pour_source", "pick"):
        if role == "pour_source" and not o.container:
            return f"{o.id} ({o.label or o.cls}) is not a container, so there is nothing to pour from it"
        if role == "pour_source" and o.empty:
            return f"{o.id} is empty: there is nothing to pour from it"
        if o.width > GRASP_MAX_WIDTH and (o.movable or o.container):
            return too_wide(o)
        if not o.movable:
            what = "an obstacle" if o.cls == "obstacle" else f"a {o.cls}"
            return f"{o.id} is {what}, which I do not pick up"
        return None
    if role in ("pour_target", "place_target"):
        if not o.container:
            verb = "pour" if role == "pour_target" else "put things"
            return f"I can only {verb} into a container, and {o.id} ({o.label or o.cls}) is not one"
        if o.held:
            return f"{o.id} is in the gripper"
        return None
    return None
