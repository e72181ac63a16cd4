"""``bench_perception.py --learned``: the recognition rate of types learned from named objects.

Protocol (fixed before the first run):

1. ``--types`` unknown solids are drawn (``random_unknown``: boxes, cylinders, spheres,
   hexagonal prisms whose size differs by at least 30 % from every part model, and from every
   solid drawn before), each with a colour.
2. Each is *named once*: it is put at a random pose in a seeded cell beside 3 random parts,
   perceived from a clean frame, and what the camera measured of it becomes its type's
   recognition signature, as ``semmem run`` learns it when the operator says what it is
   (``perception.learned.measure``: the measured view and the estimated shape).
   Condition ``record``: the signature holds only the dimensions and shape a scene record
   gives (learning without the simulator). Condition ``3 views``: three namings, at three
   poses, refine it.
3. One perceiver knows all the learned types at once. Each learned solid is then shown in
   ``--trials`` new seeded cells at new random poses, beside 3-6 random parts and one more
   unknown solid that was never named; each cell is perceived from a clean and from a noisy
   frame (``CameraNoise``).

Reported per condition and frame kind: learned solids recognised as their own type (the
rate), as another learned type (confused), left unrecognised; parts given a learned type; the
never-named solids given a learned type; the shape estimated right at naming.
"""

from __future__ import annotations

import math
import sys
import time
from collections import Counter
from dataclasses import dataclass, field, replace

import numpy as np
from perception_scenes import benchmark_scene

from semmem.memory.files import packaged_ontology
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.learned import learned_templates, measure, merge_templates
from semmem.perception.noise import CameraNoise
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.scoring import pair
from semmem.perception.synthetic import model_features, random_unknown
from semmem.records import PerceivedObject, SceneSpec, Signature
from semmem.sim.cell import SimCell
from semmem.sim.parts import PART_TYPES
from semmem.sim.scenes import SCENE_COLORS, WORK_AREA_X, WORK_AREA_Y

CONDITIONS = ("1 view", "record", "3 views")


@dataclass
class Solid:
    """One unknown solid drawn for the benchmark and the type it is learned as."""

    type: str
    shape: str
    dims: tuple[float, float, float]
    color: str
    signatures: dict[str, list[Signature]] = field(default_factory=dict)


@dataclass
class Score:
    """Counts of one condition and frame kind."""

    shown: int = 0
    own: int = 0
    confused: int = 0
    missed_detection: int = 0
    parts: int = 0
    parts_as_learned: int = 0
    others: int = 0
    others_as_learned: int = 0


def run_learned(*, types: int, trials: int, seed: int, fusion: str) -> None:
    """Run the protocol of the module's docstring and print the table."""
    rng = np.random.default_rng(seed)
    knowledge = PerceptionKnowledge.from_ontology_file(packaged_ontology())
    base = Perceiver.load(knowledge, config=PerceptionConfig(fusion=fusion, seed=seed))  # type: ignore[arg-type]
    known = model_features(PART_TYPES)
    solids = _draw(rng, types, known)
    started = time.perf_counter()
    shapes_right = Counter[str]()
    for solid in solids:
        views = [_name(base, solid, rng) for _ in range(3)]
        shapes_right["right" if views[0].shape == solid.shape else "wrong"] += 1
        solid.signatures["1 view"] = [views[0]]
        solid.signatures["3 views"] = views
        solid.signatures["record"] = [replace(views[0], view=None, shape=solid.shape,
                                              long_side=max(solid.dims[:2]),
                                              short_side=min(solid.dims[:2]),
                                              height=solid.dims[2])]
    print(f"named {len(solids)} solids in {time.perf_counter() - started:.0f} s; shape "
          f"estimated right {shapes_right['right']}/{len(solids)}", file=sys.stderr)
    drawn = [np.array([max(s.dims[:2]), min(s.dims[:2]), s.dims[2]]) for s in solids]
    cells = [(solid, _test_scene(rng, solid, known + drawn)) for solid in solids
             for _ in range(trials)]
    noise = CameraNoise()
    scores = {}
    for condition in CONDITIONS:
        perceiver = _knowing(base, knowledge, [s for solid in solids
                                               for s in solid.signatures[condition]])
        for kind in ("clean", "noisy"):
            scores[(condition, kind)] = Score()
        for index, (solid, spec) in enumerate(cells):
            with SimCell.from_scene(spec, seed=seed + index) as cell:
                for kind in ("clean", "noisy"):
                    frame = perceiver.camera.render(cell.client_id, light_direction=(
                        noise.light_direction(rng) if kind == "noisy" else None))
                    if kind == "noisy":
                        frame = noise.apply(frame, rng)
                    _score(scores[(condition, kind)], spec, perceiver.perceive_frame(frame),
                           solid, {s.type for s in solids})
        print(f"{condition}: {len(cells)} cells, {time.perf_counter() - started:.0f} s",
              file=sys.stderr)
    _report(types, trials, seed, fusion, scores, shapes_right, len(solids))


def _draw(rng: np.random.Generator, count: int, known: list[np.ndarray]) -> list[Solid]:
    solids: list[Solid] = []
    for k in range(count):
        features = known + [np.array([max(s.dims[:2]), min(s.dims[:2]), s.dims[2]])
                            for s in solids]
        shape, dims = random_unknown(rng, features)
        solids.append(Solid(type=f"Learned{k + 1}", shape=shape, dims=dims,
                            color=str(SCENE_COLORS[int(rng.integers(len(SCENE_COLORS)))])))
    return solids


def _placed(rng: np.random.Generator, spec: SceneSpec, record: PerceivedObject) -> SceneSpec:
    """``spec`` with ``record`` put where it touches nothing (1.5 cm clearance)."""
    from semmem.sim.parts import part_model

    dims = record.dimensions or (0.03, 0.03, 0.03)
    radius = 0.5 * math.hypot(dims[0], dims[1])
    taken = []
    for r in spec.objects:
        ext = r.dimensions or part_model(r.type, r.size).extents
        taken.append((r.position[0], r.position[1], 0.5 * math.hypot(ext[0], ext[1])))
    for _ in range(300):
        x = float(rng.uniform(WORK_AREA_X[0] - 0.02 + radius, WORK_AREA_X[1] + 0.1 - radius))
        y = float(rng.uniform(WORK_AREA_Y[0] + radius, WORK_AREA_Y[1] - radius))
        if all(math.hypot(x - px, y - py) > radius + pr + 0.015 for px, py, pr in taken):
            moved = replace(record, position=(x, y, dims[2] / 2),
                            orientation=(0.0, 0.0, float(rng.uniform(-math.pi, math.pi))))
            return replace(spec, objects=(*spec.objects, moved))
    return spec


def _solid_record(solid: Solid) -> PerceivedObject:
    return PerceivedObject(position=(0.4, 0.0, solid.dims[2] / 2), shape=solid.shape,
                           dimensions=solid.dims, color=solid.color)


def _name(perceiver: Perceiver, solid: Solid, rng: np.random.Generator) -> Signature:
    """What the camera measures of the solid in one seeded cell: its signature."""
    while True:
        spec = _placed(rng, benchmark_scene(rng, 3, 0), _solid_record(solid))
        if len(spec.objects) == 4:
            break
    where = spec.objects[-1].position
    with SimCell.from_scene(spec) as cell:
        result = perceiver.perceive(perceiver.camera.render(cell.client_id))
    seen = measure(perceiver, result, where, radius=0.02)
    if seen is None:  # not seen (merged, out of view): the record's numbers
        return Signature(name=f"sig_{solid.type}", type=solid.type,
                         long_side=max(solid.dims[:2]), short_side=min(solid.dims[:2]),
                         height=solid.dims[2], shape=solid.shape)
    long_side, short_side = sorted(seen.extents[:2], reverse=True)
    return Signature(name=f"sig_{solid.type}", type=solid.type, long_side=long_side,
                     short_side=short_side, height=seen.extents[2], color=solid.color,
                     shape=seen.shape, view=seen.view.to_json())


def _test_scene(rng: np.random.Generator, solid: Solid, features: list[np.ndarray]
                ) -> SceneSpec:
    other_shape, other_dims = random_unknown(rng, features)
    other = PerceivedObject(position=(0.4, 0.0, other_dims[2] / 2), shape=other_shape,
                            dimensions=other_dims, color="blue", label="never named")
    spec = benchmark_scene(rng, int(rng.integers(3, 7)), 0)
    spec = _placed(rng, spec, replace(_solid_record(solid), label=solid.type))
    return _placed(rng, spec, other)


def _knowing(base: Perceiver, knowledge: PerceptionKnowledge,
             signatures: list[Signature]) -> Perceiver:
    extra = learned_templates(signatures, base.camera)
    return Perceiver(replace(knowledge, signatures=tuple(signatures)),
                     merge_templates(base.templates, extra), base.classifier, base.config,
                     base.camera)


def _score(score: Score, spec: SceneSpec, seen: list[PerceivedObject], solid: Solid,
           learned: set[str]) -> None:
    pairs, _ = pair(list(spec.objects), seen)
    for p in pairs:
        got = p.perceived.type if p.perceived is not None else None
        if p.truth.label == solid.type:
            score.shown += 1
            if p.perceived is None:
                score.missed_detection += 1
            elif got == solid.type:
                score.own += 1
            elif got in learned:
                score.confused += 1
        elif p.truth.label == "never named":
            score.others += 1
            score.others_as_learned += got in learned
        else:
            score.parts += 1
            score.parts_as_learned += got in learned


def _report(types: int, trials: int, seed: int, fusion: str, scores: dict[tuple[str, str],
            Score], shapes: Counter[str], named: int) -> None:
    print(f"# learned-type recognition: {types} solids named, {trials} new cells each, seed "
          f"{seed}, fusion {fusion}; shape estimated right at naming: "
          f"{shapes['right']}/{named}")
    print("| condition | frames |   n | own type | rate  | confused | unrecognised | "
          "not detected | parts -> learned | never named -> learned |")
    for (condition, kind), s in scores.items():
        unrecognised = s.shown - s.own - s.confused - s.missed_detection
        print(f"| {condition:9} | {kind:6} | {s.shown:3} | {s.own:8} | "
              f"{s.own / max(s.shown, 1):.3f} | {s.confused:8} | {unrecognised:12} | "
              f"{s.missed_detection:12} | {s.parts_as_learned:5} of {s.parts:4}    | "
              f"{s.others_as_learned:5} of {s.others:4}          |")
