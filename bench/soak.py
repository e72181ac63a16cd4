"""Soak: thousands of operations on one memory — picks, places, scene changes, learning and
forgetting — each checked against a model of what should happen.

    .venv/bin/python bench/soak.py                       # 2,000 operations, history 10 and 1000
    .venv/bin/python bench/soak.py --ops 300 --limits 10 --seed 3

The cell is a world of parts kept here (no physics): a pick takes the part to the output bin,
a place puts it where the relation says; the robot's memory sees it through perception (the
world's records, loaded as a camera's would be). Each operation is drawn at random (seeded):

- pick or place a part named by a unique colour and type: the plan must act on that part (and
  that destination), else it is a *wrong action*;
- name a type several parts have: the robot must ask and act on nothing;
- change the scene (parts added, moved, taken away): memory must hold what the world shows;
- learn a word for a type in dialogue ("pick the red capscrew", answered "screw") or a chain of
  new types (Sprocket <- Cog <- Flange, by the learner);
- forget a word or a type (with --cascade for a chain): what it undid must be undone at once
  and stay undone — the word unknown to the lexicon, and the learning steps still active
  exactly those the model has learned (so no step is left for forgetting it again to undo) —
  *at every later operation*, whatever the history summarises.

After every operation the history must be bounded: at most the limit of instruction and
forgetting episodes, at most 10 summaries, and no more learning episodes than the steps still
learned plus those a held forgetting undid. Anything else that goes wrong (an exception, a
status the model does not expect) is an *error*. The command prints a table per history limit
and exits 1 unless there were no wrong actions and no errors.
"""

from __future__ import annotations

import argparse
import random
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from semmem import history
from semmem.actions.base import SkillOutcome
from semmem.dialogue.channels import NoInput, Scripted
from semmem.errors import BadInputError
from semmem.grounding import geometry
from semmem.grounding.model import PlannedStep
from semmem.learning.forgetting import forget
from semmem.learning.learner import Learner, new_type
from semmem.memory.changes import Learning
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec
from semmem.session import Session

PARTS = {"Nut": (0.015, 0.013, 0.0065), "Screw": (0.0267, 0.010, 0.0105),
         "Washer": (0.017, 0.017, 0.0016), "Bolt": (0.035, 0.013, 0.013),
         "Clip": (0.025, 0.010, 0.008)}
CONTAINERS = {"Box": (0.12, 0.09, 0.05), "Tray": (0.16, 0.12, 0.01)}
COLORS = ("red", "green", "blue", "yellow", "black", "white", "orange", "purple")
WORDS = {"capscrew": "Screw", "hexnut": "Nut", "shim": "Washer", "studbolt": "Bolt",
         "fastclip": "Clip"}
CHAIN = (("sprocket", "Sprocket", "Part"), ("cog", "Cog", "Sprocket"),
         ("flange", "Flange", "Cog"))
LABELS = {"Nut": "nut", "Screw": "screw", "Washer": "washer", "Bolt": "bolt", "Clip": "clip",
          "Box": "box", "Tray": "tray"}
SPACING = 0.05   # metres between parts on the table (memory takes 3 cm for the same one)
MAX_SUMMARIES = 10


# ---------------------------------------------------------------------- the world
class World:
    """The cell as it is: the objects by the name memory gave them; an executor for the
    session (a pick takes the part away, a place puts it where the relation says)."""

    description = "the soak's world"

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng
        self.objects: dict[str, PerceivedObject] = {}
        self.fresh: list[PerceivedObject] = []  # added, not yet named by memory

    def execute(self, step: PlannedStep) -> SkillOutcome:
        target = self.objects.get(step.target.name)
        if target is None:
            return SkillOutcome(success=False, message="no such part", cause="no_grasp")
        if step.skill == "pick" and not step.keep_holding:
            del self.objects[step.target.name]
        elif step.skill == "place" and step.destination is not None:
            dest = self.objects[step.destination.name]
            relation = step.relation or "in"
            at = geometry.placed_position(step.target, step.destination, relation)
            self.objects[step.target.name] = replace(target, position=at)
            del dest  # the destination stays as it is
        return SkillOutcome(success=True, message="done in the soak's world")

    def observe(self, expected: Mapping[str, PerceivedObject] | None = None) -> SceneSpec:
        return SceneSpec(objects=(*self.objects.values(), *self.fresh), origin="soak")

    def free_spot(self) -> tuple[float, float] | None:
        for _ in range(200):
            x, y = self.rng.uniform(0.28, 0.52), self.rng.uniform(-0.25, 0.25)
            if all(max(abs(x - o.position[0]), abs(y - o.position[1])) > SPACING + 0.07
                   if o.type in CONTAINERS else
                   ((x - o.position[0]) ** 2 + (y - o.position[1]) ** 2) ** 0.5 > SPACING
                   for o in (*self.objects.values(), *self.fresh)):
                return x, y
        return None

    def add(self, kind: str) -> None:
        spot = self.free_spot()
        if spot is None:
            return
        dims = PARTS.get(kind) or CONTAINERS[kind]
        self.fresh.append(PerceivedObject(position=(*spot, dims[2] / 2), type=kind,
                                          color=self.rng.choice(COLORS), dimensions=dims))

    def named(self, names: Mapping[str, PerceivedObject]) -> None:
        """Memory's names for what it now holds (the fresh parts get theirs)."""
        self.objects = dict(names)
        self.fresh = []


def unique(world: World, kinds: Mapping[str, object]) -> dict[tuple[str, str], str]:
    """(colour, type) -> name, for the objects of ``kinds`` that no other shares."""
    seen = Counter((o.color, o.type) for o in world.objects.values())
    return {(str(o.color), str(o.type)): n for n, o in world.objects.items()
            if o.type in kinds and seen[(o.color, o.type)] == 1 and geometry.on_table(
                _as_object(n, o))}


def _as_object(name: str, record: PerceivedObject):  # type: ignore[no-untyped-def]
    from semmem.records import SceneObject

    return SceneObject(name=name, type=str(record.type), position=record.position,
                       dimensions=record.dimensions)


# ---------------------------------------------------------------------- the soak
@dataclass
class Tally:
    """What one soak counted."""

    limit: int
    ops: Counter[str] = field(default_factory=Counter)
    wrong: list[str] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    forget_checks: int = 0
    max_episodes: int = 0
    max_summaries: int = 0
    max_learning: int = 0
    seconds: float = 0.0


class Soak:
    """One memory, one world, a model of what is learned."""

    def __init__(self, folder: Path, limit: int, seed: int) -> None:
        self.rng = random.Random(seed)
        self.store = EmbeddedStore(folder / "memory.sqlite3", skill_names={"pick", "place"})
        self.validator = Validator(packaged_shapes())
        self.learner = Learner(self.store, self.validator)
        self.world = World(self.rng)
        self.learned: dict[str, str] = {}     # word -> type, as the model has it
        self.chain = 0                         # how many of CHAIN are learned
        self.forgotten: set[str] = set()
        self.tally = Tally(limit)
        history.set_settings(self.store, max_episodes=limit)
        for kind in ("Box", "Tray", "Box"):
            self.world.add(kind)
        for _ in range(12):
            self.world.add(self.rng.choice(list(PARTS)))
        self.perceive()

    # ------------------------------------------------------------------ operations
    def step(self) -> None:
        kind = self.rng.choices(
            ["pick", "place", "ambiguous", "scene", "learn", "forget"],
            weights=[30, 20, 10, 15, 12, 13])[0]
        if kind == "learn" and not self._can_learn():
            kind = "pick"
        if kind == "forget" and not (self.learned or self.chain):
            kind = "scene"
        self.tally.ops[kind] += 1
        getattr(self, f"_{kind}")()
        self.check()

    def _pick(self) -> None:
        choices = unique(self.world, PARTS)
        if not choices:
            return self._scene()
        (color, kind), name = self.rng.choice(sorted(choices.items()))
        word = self._word_for(kind)
        self.expect(f"pick the {color} {word}", [(name, None)])

    def _place(self) -> None:
        parts, places = unique(self.world, PARTS), unique(self.world, CONTAINERS)
        if not parts or not places:
            return self._pick()
        (color, kind), name = self.rng.choice(sorted(parts.items()))
        (dcolor, dkind), dest = self.rng.choice(sorted(places.items()))
        word = self._word_for(kind)
        self.expect(f"put the {color} {word} in the {dcolor} {LABELS[dkind]}", [(name, dest)])

    def _ambiguous(self) -> None:
        counts = Counter(o.type for o in self.world.objects.values() if o.type in PARTS)
        several = sorted(k for k, n in counts.items() if n > 1)
        if not several:
            return self._scene()
        kind = self.rng.choice(several)
        result = self.run(f"pick the {LABELS[kind]}")
        if any(s.executed for s in result.steps):
            self.tally.wrong.append(f"acted on an ambiguous 'pick the {LABELS[kind]}': "
                                    f"{[s.step.target.name for s in result.steps]}")
        elif result.status != "needs_answer":
            self.tally.errors.append(f"'pick the {LABELS[kind]}': {result.status}")

    def _scene(self) -> None:
        move = self.rng.random()
        parts = [n for n, o in self.world.objects.items() if o.type in PARTS]
        if move < 0.3 and parts:
            name = self.rng.choice(sorted(parts))
            spot = self.world.free_spot()
            if spot is not None:
                old = self.world.objects[name]
                self.world.objects[name] = replace(old, position=(*spot, old.position[2]))
        elif move < 0.45 and parts:
            del self.world.objects[self.rng.choice(sorted(parts))]
        for _ in range(self.rng.randint(1, 3) if len(parts) < 16 else 0):
            self.world.add(self.rng.choice(list(PARTS)))
        self.perceive()

    def _can_learn(self) -> bool:
        return bool(set(WORDS) - set(self.learned)) or self.chain < len(CHAIN)

    def _learn(self) -> None:
        free = sorted(set(WORDS) - set(self.learned))
        if free and (self.chain == len(CHAIN) or self.rng.random() < 0.7):
            word = self.rng.choice(free)
            kind = WORDS[word]
            choices = {k: n for k, n in unique(self.world, PARTS).items() if k[1] == kind}
            if not choices:
                self.world.add(kind)
                self.perceive()
                choices = {k: n for k, n in unique(self.world, PARTS).items() if k[1] == kind}
            if not choices:
                return
            (color, _), name = self.rng.choice(sorted(choices.items()))
            result = self.run(f"pick the {color} {word}", answers=[LABELS[kind]])
            if result.learned != [f"'{word}' now means {kind}"]:
                self.tally.errors.append(f"learning '{word}': {result.learned}")
                return
            self.learned[word] = kind
            self.forgotten.discard(word)
            self._judge(f"pick the {color} {word}", result, [(name, None)])
        else:
            label, name, parent = CHAIN[self.chain]
            self.learner.commit(Learning(classes=(new_type(label, name, parent),)))
            self.chain += 1
            self.forgotten.discard(label)

    def _forget(self) -> None:
        if self.chain and (not self.learned or self.rng.random() < 0.3):
            k = self.rng.randrange(self.chain)
            label = CHAIN[k][0]
            try:
                done = forget(self.store, self.validator, label, cascade=True)
            except BadInputError as exc:
                self.tally.errors.append(f"forget {label}: {exc.message}")
                return
            gone = {c for _, c, _ in CHAIN[k:self.chain]}
            if set(done.unlearning.classes) != gone:
                self.tally.errors.append(f"forget {label} --cascade undid "
                                         f"{done.unlearning.classes}, expected {sorted(gone)}")
            self.forgotten |= {w for w, _, _ in CHAIN[k:self.chain]}
            self.chain = k
        else:
            word = self.rng.choice(sorted(self.learned))
            try:
                done = forget(self.store, self.validator, word)
            except BadInputError as exc:
                self.tally.errors.append(f"forget {word}: {exc.message}")
                return
            if done.facts != (f"'{word}' no longer means {self.learned[word]}",):
                self.tally.errors.append(f"forget {word}: {done.facts}")
            del self.learned[word]
            self.forgotten.add(word)

    # ------------------------------------------------------------------ checks
    def run(self, text: str, answers: list[str] | None = None):  # type: ignore[no-untyped-def]
        dialogue = Scripted(answers) if answers else NoInput()
        session = Session(self.store, self.validator, dialogue, executor=self.world,
                          learner=self.learner)
        result = session.run(text)
        self.world.named({o.name: o.to_perceived() for o in self.store.scene_objects()})
        return result

    def expect(self, text: str, plan: list[tuple[str, str | None]]) -> None:
        self._judge(text, self.run(text), plan)

    def _judge(self, text: str, result, plan: list[tuple[str, str | None]]) -> None:  # type: ignore[no-untyped-def]
        got = [(s.step.target.name, s.step.destination.name if s.step.destination else None)
               for s in result.steps if s.executed]
        if got and got != plan:
            self.tally.wrong.append(f"'{text}': acted on {got}, expected {plan}")
        elif result.status != "done":
            self.tally.errors.append(f"'{text}': {result.status} "
                                     f"({result.question.text if result.question else ''})")

    def perceive(self) -> None:
        load_scene(self.store, self.world.observe(), self.validator)
        self.world.named({o.name: o.to_perceived() for o in self.store.scene_objects()})

    def _word_for(self, kind: str) -> str:
        words = [w for w, k in self.learned.items() if k == kind]
        return self.rng.choice(words) if words and self.rng.random() < 0.5 else LABELS[kind]

    def check(self) -> None:
        """Forgetting holds, memory holds the world, the history is bounded."""
        lexicon = self.store.lexicon()
        for word in self.forgotten:
            if word in lexicon.types:
                self.tally.errors.append(f"'{word}' was forgotten but is known again")
        for word, kind in self.learned.items():
            if lexicon.types.get(word) != kind:
                self.tally.errors.append(f"'{word}' was learned but memory reads "
                                         f"{lexicon.types.get(word)}")
        held = history.episodes(self.store)
        active = {t for e in held if e.kind == "learning" and e.undone_by is None
                  for t in _terms(e)}
        wanted = set(self.learned) | {c for _, c, _ in CHAIN[:self.chain]}
        if active != wanted:
            self.tally.errors.append(f"learning steps active: {sorted(active)}, "
                                     f"expected {sorted(wanted)}")
        self.tally.forget_checks += 1
        counted = [e for e in held if e.kind != "learning"]
        learning = [e for e in held if e.kind == "learning"]
        ids = {e.id for e in counted}
        summaries = history.summarised(self.store)["summaries"]
        self.tally.max_episodes = max(self.tally.max_episodes, len(counted))
        self.tally.max_summaries = max(self.tally.max_summaries, summaries)
        self.tally.max_learning = max(self.tally.max_learning, len(learning))
        if len(counted) > self.tally.limit or summaries > MAX_SUMMARIES or any(
                e.undone_by is not None and e.undone_by not in ids for e in learning):
            self.tally.errors.append(f"history unbounded: {len(counted)} episodes, "
                                     f"{summaries} summaries, {len(learning)} learning")
        remembered = sorted((o.name, o.type, o.position) for o in self.store.scene_objects())
        world = sorted((n, o.type, o.position) for n, o in self.world.objects.items())
        if remembered != world:
            self.tally.errors.append("memory does not hold what the world shows")


def _terms(episode: history.Episode) -> set[str]:
    import json

    record = json.loads(episode.undo or "{}")
    return ({w for _, w in record.get("synonyms", [])}
            | {c["name"] for c in record.get("classes", [])})


def soak(ops: int, limit: int, seed: int) -> Tally:
    with tempfile.TemporaryDirectory() as folder:
        s = Soak(Path(folder), limit, seed)
        started = time.perf_counter()
        for _ in range(ops):
            try:
                s.step()
            except Exception as exc:  # anything unexpected is counted, and the soak goes on
                s.tally.errors.append(f"{type(exc).__name__}: {exc}")
        s.tally.seconds = time.perf_counter() - started
        s.store.close()
        return s.tally


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--ops", type=int, default=2000)
    parser.add_argument("--limits", default="10,1000",
                        help="history limits (max_episodes), comma-separated")
    parser.add_argument("--seed", type=int, default=20261224)
    args = parser.parse_args()
    tallies = [soak(args.ops, int(n), args.seed) for n in args.limits.split(",")]
    kinds = ["pick", "place", "ambiguous", "scene", "learn", "forget"]
    print("| history limit | ops | " + " | ".join(kinds) + " | wrong actions | errors | "
          "forget checks | max episodes | max summaries | max learning | s | ms/op |")
    print("| " + " | ".join(["---:"] * (len(kinds) + 10)) + " |")
    for t in tallies:
        print(f"| {t.limit} | {sum(t.ops.values())} | "
              + " | ".join(str(t.ops[k]) for k in kinds)
              + f" | {len(t.wrong)} | {len(t.errors)} | {t.forget_checks} | {t.max_episodes} | "
                f"{t.max_summaries} | {t.max_learning} | {t.seconds:.0f} | "
                f"{1000 * t.seconds / max(1, sum(t.ops.values())):.0f} |")
    for t in tallies:
        kinds_seen = Counter(e.split(":", 1)[0].split("'")[0].strip() for e in t.errors)
        if kinds_seen:
            print(f"limit {t.limit}: errors by kind: {dict(kinds_seen)}")
        for line in (*t.wrong[:10], *t.errors[:10]):
            print(f"limit {t.limit}: {line}")
    return 0 if not any(t.wrong or t.errors for t in tallies) else 1


if __name__ == "__main__":
    sys.exit(main())
