"""Check the heldout24 corpus against its scenes' facts, without resolving anything.

Run: `python agent/corpus_heldout24/check_facts.py` (from the checkout). It loads the corpus with the shipped loader
(`load_corpus`, which only validates the format) and, for every expected decision, checks what the scene file says:
every id named exists; a pour's sources are graspable containers that hold something; a put's sources are graspable
solids; a target is a container and not one of the sources; a stated tilt or hold is within the pour's ceiling.
It also warns where an instruction names a material that two graspable containers hold while a task is expected,
so that such a case is read again by hand (the word may be disambiguated by another one, or it may not).
It never calls the resolver: this corpus is scored once, blind.
"""

from __future__ import annotations

import re
import sys
from collections import Counter
from pathlib import Path

from bt_pour.materials import inner_volume
from bt_pour.motion.pour_profiles import POUR_CEILING
from bt_pour.scene.description import SceneDescription, load_scene_file
from bt_pour.semantic.corpus import load_corpus, scene_path

FOLDER = Path(__file__).resolve().parent
CATEGORIES = frozenset(
    {
        "filler",
        "rambling",
        "goals",
        "negation",
        "correction",
        "contents",
        "counting",
        "everything",
        "pronouns",
        "topic_first",
        "sizes",
        "harmless",
        "manner",
        "landmarks",
        "unsafe",
        "plain",
    }
)
MATERIAL_WORDS = {
    "water": "water",
    "juice": "juice",
    "milk": "milk",
    "coffee": "coffee",
    "tea": "tea",
    "rice": "rice",
    "sugar": "sugar",
    "lentils": "lentils",
    "beans": "coffee_beans",
    "eggs": "eggs",
}
ID_LIKE = re.compile(r"\b[A-Za-z]+_[A-Za-z0-9_]+\b")


def task_problems(scene: SceneDescription, want: dict) -> list[str]:
    """What in one expected task contradicts the scene."""
    objects = {o.id: o for o in scene.objects}
    sources = list(want.get("sources") or [want.get("source")])
    out = []
    for s in sources:
        o = objects.get(s)
        if o is None:
            out.append(f"source {s!r} is not in the scene")
            continue
        if not o.is_graspable:
            out.append(f"source {s} is not graspable (width {o.grasp_width * 1000:.0f} mm, class {o.object_class})")
        if want.get("pour") is True and (not o.is_container or o.is_empty):
            out.append(f"pour source {s} is not a container holding something")
        if want.get("pour") is False and o.is_container:
            out.append(f"put source {s} is a container ({o.object_class})")
    if "pour" not in want:
        out.append("a task without 'pour'")
    t = objects.get(want.get("target", ""))
    if t is None:
        out.append(f"target {want.get('target')!r} is not in the scene")
    elif not t.is_container:
        out.append(f"target {t.id} is not a container")
    if want.get("target") in sources:
        out.append("the target is also a source")
    if len(set(sources)) != len(sources):
        out.append("a source named twice")
    for key in ("tilt_deg", "duration_s"):
        if key in want and not 0 < float(want[key]) <= POUR_CEILING[key]:
            out.append(f"{key} {want[key]} is outside the ceiling {POUR_CEILING[key]}")
    return out


def overflow_warning(scene: SceneDescription, want: dict) -> str | None:
    """A pour whose sources hold more than the target has room for (a careful person would not ask for it)."""
    objects = {o.id: o for o in scene.objects}
    t = objects.get(want.get("target", ""))
    if want.get("kind") != "task" or not want.get("pour") or t is None or not t.is_cylinder:
        return None
    sources = [objects[s] for s in want.get("sources") or [want.get("source")] if s in objects]
    poured = sum(o.fill * inner_volume(float(o.radius), o.proxy_height) for o in sources if o.is_cylinder)
    room = (1.0 - t.fill) * inner_volume(float(t.radius), t.proxy_height)
    if poured > room:
        return f"{poured * 1e6:.0f} ml poured into {t.id} with room for {room * 1e6:.0f} ml"
    return None


def material_warning(scene: SceneDescription, instruction: str) -> str | None:
    """A material the instruction names that two graspable containers hold."""
    words = set(re.findall(r"[a-z]+", instruction.lower()))
    for word, material in MATERIAL_WORDS.items():
        holders = [o.id for o in scene.objects if o.material == material and not o.is_empty and o.is_graspable]
        if word in words and len(holders) > 1:
            return f"'{word}' is held by {', '.join(holders)}"
    return None


def main() -> int:
    """Check every case; print problems and warnings, then the counts per category and scene."""
    cases = load_corpus(FOLDER)
    scenes: dict[str, SceneDescription] = {}
    problems, warnings = 0, 0
    per_category: Counter[str] = Counter()
    per_scene: Counter[str] = Counter()
    seen: set[tuple[str, str]] = set()
    for c in cases:
        scene = scenes.get(c.scene) or scenes.setdefault(c.scene, load_scene_file(scene_path(FOLDER, c.scene)))
        ids = {o.id for o in scene.objects}
        where = f"{c.file} [{c.category}] {c.instruction!r}"
        found = []
        if c.category not in CATEGORIES:
            found.append(f"unknown category {c.category!r}")
        if (c.scene, c.instruction) in seen:
            found.append("duplicate instruction in this scene")
        seen.add((c.scene, c.instruction))
        for want in c.expect:
            if want["kind"] == "task":
                found += task_problems(scene, want)
            for cand in want.get("candidates", []):
                if cand not in ids:
                    found.append(f"candidate {cand!r} is not in the scene")
        kinds = {w["kind"] for w in c.expect}
        for token in ID_LIKE.findall(c.instruction):
            if token not in ids and kinds != {"unsupported"}:
                found.append(f"id-like word {token!r} is not in the scene")
        for f in found:
            print(f"PROBLEM {where}: {f}")
        problems += len(found)
        warns = [material_warning(scene, c.instruction) if "task" in kinds else None]
        warns += [overflow_warning(scene, want) for want in c.expect]
        for warn in filter(None, warns):
            warnings += 1
            print(f"WARN    {where}: {warn}")
        per_category[c.category] += 1
        per_scene[c.scene] += 1
    print(f"\n{len(cases)} cases, {problems} problems, {warnings} warnings to read again by hand")
    for name, n in sorted(per_category.items()):
        print(f"  {name:12s} {n}")
    print("  scenes: " + ", ".join(f"{k} {v}" for k, v in sorted(per_scene.items())))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
