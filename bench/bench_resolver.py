"""Offline resolver speed: CPU time per instruction over the corpora, and adversarial inputs (linear time).

Run: .venv/bin/python bench/bench_resolver.py [--out bench/results_resolver.md]

Per instruction: CPU time (time.process_time) of one resolve on a scene whose lexicon is already built
(the steady state of a session), median and p95 over every case of agent/corpus and agent/corpus_heldout;
also the first resolve on a fresh scene (lexicon built). Adversarial texts of 2 kB and 200 kB (the
2,000-character limit lifted) show the cost per character staying flat; the shipped default refuses them
at once. The old resolver's `" fill (?P<t>.+?) with (?P<s>.+)"` pattern is timed on the same "fill ..."
input for comparison (it is quadratic: only 20 kB is tried).
"""

from __future__ import annotations

import argparse
import re
import statistics
import time
from pathlib import Path

import numpy as np

from bt_pour.eval.harness import code_stamp
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.corpus import load_corpus, scene_path
from bt_pour.semantic.offline import OfflineResolver

ROOT = Path(__file__).resolve().parents[1]
ADVERSARIAL = {
    'many "fill", no "with"': lambda n: "fill " * (n // 5),
    'many "and"': lambda n: "pour the water " + "and the water " * (n // 14) + "into the cup",
    "nested brackets": lambda n: "(" * (n // 2) + "pour the water" + ")" * (n // 2),
    "remarks": lambda n: "my coffee went cold earlier, " * (n // 28) + "pour the water into the white cup",
    # issue 23, round 3: the look-aheads of "whichever", a hedge inside a phrase, courtesy frames and stories
    '"whichever"': lambda n: "pour whichever cup " * (n // 19) + "is fuller into the bowl",
    "courtesy and hedges": lambda n: "be a really kind star and " * (n // 26) + "pour the water into the white cup",
    "stories": lambda n: (
        "my mum always said you have to rinse it, which I never do, " * (n // 58)
        + "pour the water into the white cup before my sister gets back"
    ),
    # issue 23, round 4: the bounded look-backs ("the other", a phrase said again) and the new lexer rules
    "said again": lambda n: "pour the water into the white cup. " + "The water. " * (n // 11),
    '"the other"': lambda n: "don't touch the cup, " + "pour the other cup and " * (n // 23) + "into the bowl",
    '"a little left"': lambda n: "the cup with only a little left in it and " * (n // 42) + "into the white cup",
    '"whatever"': lambda n: "whatever's got water in it and " * (n // 31) + "into the white cup",
    "idioms and stories": lambda n: (
        "go nuts, the kids'll go crazy, the cup's been sitting out, " * (n // 57) + "pour the water into the white cup"
    ),
    # issue 23, round 5: the person guard over stories, negated places, "has ... in it", a question's answers tried
    "people in stories": lambda n: "the baby's on my lap and on my lap, " * (n // 36) + "pour the water into the cup",
    "negated places": lambda n: "pour the water into a cup, not into the white one, " * (n // 51),
    "has it in it": lambda n: "the blue cup has water in it, " * (n // 30) + "pour it into the white cup",
    "answers tried": lambda n: "pour it " + "and it " * (n // 7) + "onto the table",
    # issue 23, round 6: parts set aside, phrases broken off and said again, two negated properties, located topics
    "asides": lambda n: "in my defence, which, ugh, " * (n // 27) + "pour the water into the white cup",
    "broken off": lambda n: "pour the water into the - uh - " * (n // 31) + "the white cup",
    "and isn't": lambda n: "pour the cup that isn't blue " + "and isn't white " * (n // 16) + "into the bowl",
    "located topics": lambda n: "the water in the blue cup, " * (n // 27) + "pour it into the white cup",
}


def machine() -> str:
    from bench.bench_core import machine as m

    return m()


def per_instruction(folder: Path) -> tuple[list[float], list[float]]:
    warm, cold = [], []
    scenes: dict[str, PlanningScene] = {}
    resolvers = {"robot": OfflineResolver(), "user": OfflineResolver(viewpoint="user")}
    for case in load_corpus(folder):
        if case.scene not in scenes:
            scenes[case.scene] = PlanningScene.load(scene_path(folder, case.scene))
            fresh = OfflineResolver(viewpoint=case.viewpoint)  # type: ignore[arg-type]
            t0 = time.process_time()
            fresh.resolve(case.instruction, scenes[case.scene])
            cold.append(time.process_time() - t0)
        r = resolvers[case.viewpoint]
        r.resolve(case.instruction, scenes[case.scene])  # the scene's lexicon is built once per session
        t0 = time.process_time()
        for _ in range(3):
            r.resolve(case.instruction, scenes[case.scene])
        warm.append((time.process_time() - t0) / 3)
    return warm, cold


def adversarial(scene: PlanningScene) -> list[tuple[str, float, float]]:
    out = []
    for name, make in ADVERSARIAL.items():
        costs = []
        for n in (2_000, 200_000):
            r = OfflineResolver(max_chars=0)
            text = make(n)
            best = float("inf")
            for _ in range(3 if n < 10_000 else 1):  # the small text is timed best of 3 (load on a shared machine)
                t0 = time.process_time()
                r.resolve(text, scene)
                best = min(best, time.process_time() - t0)
            costs.append(best)
        out.append((name, costs[0], costs[1]))
    return out


def old_regex(n: int) -> float:
    text = " " + "fill " * (n // 5)
    t0 = time.process_time()
    re.search(r" fill (?P<t>.+?) with (?P<s>.+)", text)
    return time.process_time() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "bench" / "results_resolver.md"))
    args = ap.parse_args()
    rows = []
    for label, folder in (
        ("tuned corpus", ROOT / "agent" / "corpus"),
        ("held-out corpus", ROOT / "agent" / "corpus_heldout"),
        ("held-out conversational corpus", ROOT / "agent" / "corpus_heldout23"),
        ("independent held-out corpus (tuning data since round 3)", ROOT / "agent" / "corpus_heldout24"),
        ("second independent held-out corpus (tuning data since round 4)", ROOT / "agent" / "corpus_heldout25"),
        ("third independent held-out corpus (tuning data since round 5)", ROOT / "agent" / "corpus_heldout26"),
        (
            "fourth independent held-out corpus (scored once after round 5; tuning data in round 6)",
            ROOT / "agent" / "corpus_heldout27",
        ),
        (
            "fifth independent held-out corpus (scored before and once after round 6; the remark guard built on its "
            "wrong acts; tuning data in round 7)",
            ROOT / "agent" / "corpus_heldout28",
        ),
        (
            "sixth independent held-out corpus (scored before and once after round 7; tuning data in round 8)",
            ROOT / "agent" / "corpus_heldout29",
        ),
        (
            "seventh independent held-out corpus (scored before and once after round 8; tuning data after)",
            ROOT / "agent" / "corpus_heldout30",
        ),
    ):
        warm, cold = per_instruction(folder)
        ms = [1000 * t for t in warm]
        rows.append(
            f"| offline resolver, {label} ({len(ms)} instructions), CPU per instruction | median "
            f"{statistics.median(ms):.2f} ms, p95 {np.percentile(ms, 95):.2f} ms, max {max(ms):.2f} ms; first on a "
            f"new scene median {1000 * statistics.median(cold):.1f} ms |"
        )
    t1 = PlanningScene.load(ROOT / "scenes" / "t1.yaml")
    for name, small, big in adversarial(t1):
        rows.append(
            f"| adversarial {name}: 2 kB / 200 kB (limit lifted), CPU | {1000 * small:.1f} ms / {1000 * big:.0f} ms "
            f"(x{big / max(small, 1e-9):.0f} for x100 the text) |"
        )
    rows.append(
        f'| the old resolver\'s `fill (.+?) with (.+)` regex on 2 kB / 20 kB of "fill", CPU | '
        f"{1000 * old_regex(2_000):.1f} ms / {1000 * old_regex(20_000):.0f} ms |"
    )
    text = "\n".join(
        [
            "# Offline resolver benchmark",
            "",
            f"Machine: {machine()}; code {code_stamp()['code']}",
            "",
            "| benchmark | result |",
            "|---|---|",
            *rows,
            "",
        ]
    )
    Path(args.out).write_text(text)
    print(text)


if __name__ == "__main__":
    main()
