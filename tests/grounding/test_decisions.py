"""Every decision grounding makes about what the robot acts on, each on a small table where the
wrong choice exists: negated relations (in, on, next to, left of, right of, behind, in front of,
above, under, between; from the robot's and the operator's view), ties in ordinals, proximity
and superlatives on both sides of their tolerance, every pronoun and destination refusal with
and without an earlier referent, and quantities at their boundaries. Each test asserts the
individual chosen (or that nothing was), not only the status.

The tolerances are written here as numbers (5 mm for a row or a distance, 5 % for a volume),
not read from the code, so that moving one is a failing test.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from semmem.grounding.model import Grounding
from semmem.grounding.planner import PlanContext, ground
from semmem.language.parser import parse
from semmem.memory.changes import SceneChange
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec

NUT = (0.015, 0.013, 0.0065)
SCREW = (0.0267, 0.010, 0.0105)
BOX = (0.12, 0.09, 0.05)
TRAY = (0.16, 0.12, 0.01)


def nut(x: float, y: float, color: str, z: float = NUT[2] / 2,
        dims: tuple[float, float, float] = NUT) -> PerceivedObject:
    return PerceivedObject(position=(x, y, z), type="Nut", color=color, dimensions=dims)


def thing(kind: str, x: float, y: float, z: float, dims: tuple[float, float, float],
          color: str = "gray") -> PerceivedObject:
    return PerceivedObject(position=(x, y, z), type=kind, color=color, dimensions=dims)


class Table:
    """One small scene in the memory, and plans on it."""

    def __init__(self, store: EmbeddedStore, validator: Validator,
                 *objects: PerceivedObject) -> None:
        store.apply_scene_change(SceneChange(clear=True))
        load_scene(store, SceneSpec(objects=tuple(objects)), validator)
        self.store = store
        self.names = {(o.type, o.color): o.name for o in store.scene_objects()}

    def plan(self, text: str, *previous: str) -> Grounding:
        frame = parse(text, self.store.lexicon())
        assert frame.ok, frame.error
        return ground(frame, self.store, PlanContext(last_referents=list(previous)))

    def targets(self, text: str, *previous: str) -> list[str]:
        g = self.plan(text, *previous)
        assert g.question is None, g.question.text
        return sorted({s.target.name for s in g.steps})

    def asks(self, text: str, *previous: str) -> tuple[str, str, list[str]]:
        """The question's kind, status and the objects it offers; the plan acts on nothing."""
        g = self.plan(text, *previous)
        assert g.question is not None, [s.target.name for s in g.steps]
        assert g.steps == [], "a plan with an open question would act on a guess"
        offered = sorted(t for p in g.question.proposals for t in p.targets)
        return g.question.kind, g.question.status, offered

    def __getitem__(self, key: tuple[str, str]) -> str:
        return self.names[key]


def table(memory: EmbeddedStore, validator: Validator, *objects: PerceivedObject) -> Table:
    return Table(memory, validator, *objects)


# ---------------------------------------------------------------------- negated relations
def test_not_in_the_box_is_the_nut_outside_it(memory: EmbeddedStore,
                                              validator: Validator) -> None:
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              nut(0.45, -0.15, "red"), nut(0.35, 0.15, "green"))
    assert t.targets("pick the nut not in the box") == [t["Nut", "green"]]
    assert t.targets("pick the nut that is not in the box") == [t["Nut", "green"]]
    assert t.targets("pick the nut in the box") == [t["Nut", "red"]]


def test_not_on_the_tray_is_the_nut_beside_it(memory: EmbeddedStore,
                                              validator: Validator) -> None:
    t = table(memory, validator, thing("Tray", 0.48, 0.12, 0.005, TRAY, "black"),
              nut(0.48, 0.12, "red", z=0.01 + NUT[2] / 2), nut(0.30, -0.10, "green"))
    assert t.targets("pick the nut that is not on the tray") == [t["Nut", "green"]]
    assert t.targets("pick the nut on the tray") == [t["Nut", "red"]]


def test_not_next_to_the_box_is_the_far_nut(memory: EmbeddedStore,
                                            validator: Validator) -> None:
    # the box's footprint ends at y = -0.105; 0.03 from it is next to it, 0.25 is not
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              nut(0.45, -0.07, "red"), nut(0.45, 0.15, "green"))
    assert t.targets("pick the nut not next to the box") == [t["Nut", "green"]]
    assert t.targets("pick the nut next to the box") == [t["Nut", "red"]]


def _compass(memory: EmbeddedStore, validator: Validator) -> Table:
    """A screw in the middle, a nut on each side of it (the robot's view: y is left)."""
    return table(memory, validator, thing("Screw", 0.40, 0.0, SCREW[2] / 2, SCREW, "blue"),
                 nut(0.40, 0.10, "green"), nut(0.40, -0.10, "red"),
                 nut(0.50, 0.0, "blue"), nut(0.30, 0.0, "yellow"))


def test_on_the_table_is_not_in_a_box_nor_on_a_tray(memory: EmbeddedStore,
                                                   validator: Validator) -> None:
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              thing("Tray", 0.48, 0.12, 0.005, TRAY, "black"),
              nut(0.45, -0.15, "red"), nut(0.48, 0.12, "blue", z=0.01 + NUT[2] / 2),
              nut(0.30, -0.02, "green"))
    # the box's floor lies on the table: the red nut's bottom is at z = 0, yet it is in the box
    assert t.targets("pick the nut on the table") == [t["Nut", "green"]]
    assert t.targets("pick the nuts on the table") == [t["Nut", "green"]]
    assert t.targets("pick the nuts that are not on the table") == sorted(
        [t["Nut", "red"], t["Nut", "blue"]])


@pytest.mark.parametrize(("relation", "color"), [
    ("left of", "green"), ("right of", "red"), ("behind", "blue"), ("in front of", "yellow")])
def test_a_negated_direction_keeps_the_other_three(memory: EmbeddedStore, validator: Validator,
                                                   relation: str, color: str) -> None:
    t = _compass(memory, validator)
    others = sorted(t["Nut", c] for c in ("green", "red", "blue", "yellow") if c != color)
    assert t.targets(f"pick the nuts that are not {relation} the screw") == others
    assert t.targets(f"pick the nut {relation} the screw") == [t["Nut", color]]


@pytest.mark.parametrize(("relation", "robot_side"), [
    ("left of", "red"), ("right of", "green"), ("behind", "yellow"), ("in front of", "blue")])
def test_a_negated_direction_from_the_operators_view_is_turned_round(
        memory: EmbeddedStore, validator: Validator, relation: str, robot_side: str) -> None:
    """The operator faces the robot: their left is the robot's right."""
    t = _compass(memory, validator)
    others = sorted(t["Nut", c] for c in ("green", "red", "blue", "yellow") if c != robot_side)
    assert t.targets(f"pick the nuts that are not {relation} the screw from my point of "
                     "view") == others
    assert t.targets(f"pick the nut {relation} the screw from my point of view") == \
        [t["Nut", robot_side]]


@pytest.mark.parametrize(("text", "color"), [
    ("pick the leftmost nut from my point of view", "red"),
    ("pick the frontmost nut from my point of view", "blue"),
    ("pick the second nut from the right from my point of view", "blue"),
    ("pick the leftmost nut", "green"), ("pick the second nut from the right", "yellow")])
def test_a_row_counted_from_the_operators_side_is_turned_round(
        memory: EmbeddedStore, validator: Validator, text: str, color: str) -> None:
    """Regression: "from my point of view" was dropped from rows and negated relations.
    From the robot's left: green 0.10, blue 0.03, yellow -0.04, red -0.10."""
    t = table(memory, validator, nut(0.40, 0.10, "green"), nut(0.40, -0.10, "red"),
              nut(0.50, 0.03, "blue"), nut(0.30, -0.04, "yellow"))
    assert t.targets(text) == [t["Nut", color]]


def test_not_above_and_not_under_tell_a_stack_apart(memory: EmbeddedStore,
                                                    validator: Validator) -> None:
    # a box raised on its stand (bottom at 0.035): a nut under it, a nut on its top
    raised = 0.035 + BOX[2] / 2
    t = table(memory, validator, thing("Box", 0.45, 0.0, raised, BOX),
              nut(0.45, 0.0, "red"), nut(0.45, 0.01, "green", z=0.085 + NUT[2] / 2),
              nut(0.30, 0.15, "blue"))
    assert t.targets("pick the nut under the box") == [t["Nut", "red"]]
    assert t.targets("pick the nuts that are not under the box") == sorted(
        [t["Nut", "green"], t["Nut", "blue"]])
    assert t.targets("pick the nut above the box") == [t["Nut", "green"]]
    assert t.targets("pick the nuts that are not above the box") == sorted(
        [t["Nut", "red"], t["Nut", "blue"]])


def test_not_between_the_screws_is_the_nut_outside_them(memory: EmbeddedStore,
                                                        validator: Validator) -> None:
    t = table(memory, validator, thing("Screw", 0.40, 0.10, SCREW[2] / 2, SCREW, "blue"),
              thing("Screw", 0.40, -0.10, SCREW[2] / 2, SCREW, "black"),
              nut(0.40, 0.0, "red"), nut(0.30, 0.25, "green"))
    assert t.targets("pick the nut between the screws") == [t["Nut", "red"]]
    assert t.targets("pick the nut not between the screws") == [t["Nut", "green"]]
    assert t.targets("pick the nut that is not between the blue screw and the black "
                     "screw") == [t["Nut", "green"]]


def test_a_negated_relation_that_leaves_nothing_is_asked_about(memory: EmbeddedStore,
                                                              validator: Validator) -> None:
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              nut(0.45, -0.15, "red"))
    kind, _, _ = t.asks("pick the nut not in the box")
    assert kind == "closest_match"


def test_a_negated_relation_to_a_type_of_anchor_excludes_what_is_in_any_of_them(
        memory: EmbeddedStore, validator: Validator) -> None:
    """An anchor may stand for several objects: "not in the box" with two boxes is in none."""
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              thing("Box", 0.45, 0.15, 0.025, BOX, "black"),
              nut(0.45, -0.15, "red"), nut(0.45, 0.15, "blue"), nut(0.30, 0.0, "green"))
    assert t.targets("pick the nut not in the box") == [t["Nut", "green"]]
    kind, _, offered = t.asks("pick the nut not in the gray box")
    assert kind == "ambiguous" and offered == sorted([t["Nut", "blue"], t["Nut", "green"]])
    assert t.targets("pick the nut in the black box") == [t["Nut", "blue"]]


# ---------------------------------------------------------------------- ties and tolerances
@pytest.mark.parametrize(("gap", "level"), [(0.004, True), (0.006, False)])
def test_a_row_tie_within_5_mm_is_asked_about(memory: EmbeddedStore, validator: Validator,
                                              gap: float, level: bool) -> None:
    t = table(memory, validator, nut(0.30, 0.10, "green"), nut(0.30 + gap, -0.10, "red"),
              nut(0.45, 0.0, "blue"))
    if level:
        kind, _, offered = t.asks("pick the frontmost nut")
        assert kind == "ambiguous"
        assert offered == sorted([t["Nut", "green"], t["Nut", "red"]])
    else:
        assert t.targets("pick the frontmost nut") == [t["Nut", "green"]]


@pytest.mark.parametrize(("gap", "level"), [(0.004, True), (0.006, False)])
def test_a_tie_in_the_second_from_the_left_within_5_mm_is_asked_about(
        memory: EmbeddedStore, validator: Validator, gap: float, level: bool) -> None:
    t = table(memory, validator, nut(0.35, 0.20, "green"), nut(0.30, 0.10, "red"),
              nut(0.45, 0.10 - gap, "blue"), nut(0.35, -0.15, "yellow"))
    if level:
        kind, _, offered = t.asks("pick the second nut from the left")
        assert kind == "ambiguous"
        assert offered == sorted([t["Nut", "red"], t["Nut", "blue"]])
    else:
        assert t.targets("pick the second nut from the left") == [t["Nut", "red"]]
        assert t.targets("pick the third nut from the left") == [t["Nut", "blue"]]


@pytest.mark.parametrize(("gap", "level"), [(0.004, True), (0.006, False)])
def test_a_tie_in_distance_within_5_mm_is_asked_about(memory: EmbeddedStore,
                                                      validator: Validator, gap: float,
                                                      level: bool) -> None:
    # both at y = +-0.1: their distances from the robot's base differ by about the gap in x
    t = table(memory, validator, nut(0.30, 0.10, "green"), nut(0.30 + gap, -0.10, "red"),
              nut(0.50, 0.0, "blue"))
    if level:
        kind, _, offered = t.asks("pick the nut closest to you")
        assert kind == "ambiguous"
        assert offered == sorted([t["Nut", "green"], t["Nut", "red"]])
    else:
        assert t.targets("pick the nut closest to you") == [t["Nut", "green"]]
        assert t.targets("pick the nut furthest from me") == [t["Nut", "green"]]


@pytest.mark.parametrize(("scale", "level"), [(1.04, True), (1.06, False)])
def test_a_superlative_within_5_percent_of_volume_is_asked_about(
        memory: EmbeddedStore, validator: Validator, scale: float, level: bool) -> None:
    bigger = (NUT[0] * scale, NUT[1], NUT[2])
    t = table(memory, validator, nut(0.30, 0.10, "green"),
              nut(0.30, -0.10, "red", dims=bigger), nut(0.40, 0.0, "blue", dims=(
                  NUT[0] * 0.8, NUT[1], NUT[2])))
    if level:
        kind, _, offered = t.asks("pick the biggest nut")
        assert kind == "ambiguous"
        assert offered == sorted([t["Nut", "green"], t["Nut", "red"]])
        # "other than the biggest" leaves out both that are level with the biggest
        assert t.targets("pick a nut other than the biggest") == [t["Nut", "blue"]]
    else:
        assert t.targets("pick the biggest nut") == [t["Nut", "red"]]
        assert t.targets("pick the nuts except the biggest") == sorted(
            [t["Nut", "green"], t["Nut", "blue"]])
    assert t.targets("pick the smallest nut") == [t["Nut", "blue"]]
    # "except the smallest" leaves out the smallest, not the biggest
    assert t.targets("pick all nuts except the smallest one") == sorted(
        [t["Nut", "green"], t["Nut", "red"]])


def test_a_superlative_over_an_object_of_unknown_size_is_asked_about(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, nut(0.30, 0.10, "green"),
              PerceivedObject(position=(0.30, -0.10, 0.003), type="Nut", color="red"))
    kind, _, offered = t.asks("pick the biggest nut")
    assert kind == "ambiguous"
    assert offered == sorted([t["Nut", "green"], t["Nut", "red"]])


# ---------------------------------------------------------------------- pronouns and refusals
def _two_nuts_and_a_box(memory: EmbeddedStore, validator: Validator) -> Table:
    return table(memory, validator, nut(0.33, 0.15, "green"), nut(0.33, -0.05, "red"),
                 thing("Box", 0.46, -0.15, 0.025, BOX))


@pytest.mark.parametrize("text", ["pick it", "pick them", "put it in the box"])
def test_a_pronoun_refers_to_what_was_mentioned_and_only_then(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    t = _two_nuts_and_a_box(memory, validator)
    kind, status, offered = t.asks(text)
    assert (kind, status, offered) == ("ambiguous", "no_match", [])
    assert t.targets(text, t["Nut", "red"]) == [t["Nut", "red"]]


@pytest.mark.parametrize("text", ["put the red nut on the table", "put the red nut on you",
                                  "put it on the table", "put the red nut next to you"])
def test_a_destination_that_is_no_object_is_refused_with_or_without_a_referent(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    t = _two_nuts_and_a_box(memory, validator)
    for previous in ((), (t["Box", "gray"],), (t["Nut", "red"],)):
        _, status, _ = t.asks(text, *previous)
        assert status == "refused", (text, previous)


@pytest.mark.parametrize("text", ["pick yourself", "pick me", "pick the table"])
def test_an_object_that_is_no_part_is_refused_with_or_without_a_referent(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    t = _two_nuts_and_a_box(memory, validator)
    for previous in ((), (t["Nut", "red"],)):
        _, status, _ = t.asks(text, *previous)
        assert status == "refused", (text, previous)


def test_the_other_one_needs_an_earlier_referent(memory: EmbeddedStore,
                                                 validator: Validator) -> None:
    t = _two_nuts_and_a_box(memory, validator)
    _, status, _ = t.asks("pick the other nut")
    assert status == "refused"
    assert t.targets("pick the other nut", t["Nut", "green"]) == [t["Nut", "red"]]
    assert t.targets("pick the other nut", t["Nut", "red"]) == [t["Nut", "green"]]


def test_the_same_box_is_the_box_mentioned_before(memory: EmbeddedStore,
                                                  validator: Validator) -> None:
    t = table(memory, validator, nut(0.33, 0.15, "green"), nut(0.33, -0.05, "red"),
              thing("Box", 0.46, -0.15, 0.025, BOX), thing("Box", 0.46, 0.15, 0.025, BOX,
                                                            "black"))
    _, status, _ = t.asks("put the red nut in the same box")
    assert status == "no_match"
    g = t.plan("put the red nut in the black box, then put the green nut in the same box")
    assert g.question is None
    assert [s.destination.name for s in g.steps if s.destination] == [t["Box", "black"]] * 2


def test_that_one_is_taken_only_when_one_fits(memory: EmbeddedStore,
                                              validator: Validator) -> None:
    t = _two_nuts_and_a_box(memory, validator)
    kind, _, offered = t.asks("pick that nut")
    assert kind == "ambiguous" and offered == sorted([t["Nut", "green"], t["Nut", "red"]])
    assert t.targets("pick that red nut") == [t["Nut", "red"]]


def test_an_earlier_step_is_what_it_refers_to_in_one_instruction(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _two_nuts_and_a_box(memory, validator)
    g = t.plan("pick the green nut and put it in the box", t["Nut", "red"])
    assert [(s.target.name, s.destination.name if s.destination else None)
            for s in g.steps] == [(t["Nut", "green"], None),
                                  (t["Nut", "green"], t["Box", "gray"])]



def test_a_step_never_picks_what_an_earlier_step_took_away(memory: EmbeddedStore,
                                                          validator: Validator) -> None:
    # the parser reads "pick the red nut, then pick it" as one pick; a frame built otherwise
    # (two picks, the second of "it") must not plan a second pick of a part already in the bin
    t = _two_nuts_and_a_box(memory, validator)
    first, second = (parse(text, memory.lexicon()) for text in ("pick the red nut", "pick it"))
    frame = replace(first, steps=[*first.steps, *second.steps])
    g = ground(frame, memory, PlanContext(last_referents=[]))
    assert g.question is not None and g.question.status == "no_match"
    assert g.question.subject == t["Nut", "red"]
    assert "an earlier step takes it away" in g.question.text


# ---------------------------------------------------------------------- quantities
def _three_nuts(memory: EmbeddedStore, validator: Validator) -> Table:
    # by distance from the robot's base: green 0.30, red 0.36, blue 0.50; and a box
    return table(memory, validator, nut(0.30, 0.0, "green"), nut(0.36, 0.0, "red"),
                 nut(0.50, 0.0, "blue"), thing("Box", 0.46, -0.15, 0.025, BOX))


def test_a_quantity_equal_to_what_fits_takes_them_all(memory: EmbeddedStore,
                                                      validator: Validator) -> None:
    t = _three_nuts(memory, validator)
    assert t.targets("pick three nuts") == sorted(t["Nut", c] for c in ("green", "red", "blue"))


def test_a_quantity_below_what_fits_takes_the_nearest(memory: EmbeddedStore,
                                                      validator: Validator) -> None:
    t = _three_nuts(memory, validator)
    assert t.targets("pick two nuts") == sorted([t["Nut", "green"], t["Nut", "red"]])
    # one of several is not taken by distance: which one is asked
    kind, _, offered = t.asks("pick one nut")
    assert kind == "ambiguous" and offered == sorted(t["Nut", c] for c in ("green", "red",
                                                                          "blue"))


def test_a_quantity_one_above_what_fits_is_asked_about(memory: EmbeddedStore,
                                                      validator: Validator) -> None:
    t = _three_nuts(memory, validator)
    kind, status, offered = t.asks("pick four nuts")   # four objects in the cell
    assert (kind, status) == ("quantity", "needs_answer")
    assert offered == sorted(t["Nut", c] for c in ("green", "red", "blue"))


def test_a_quantity_above_every_object_of_the_cell_is_refused(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, nut(0.30, 0.0, "green"), nut(0.36, 0.0, "red"),
              thing("Box", 0.46, -0.15, 0.025, BOX))
    assert t.asks("pick three nuts")[1] != "refused"  # three objects: asked, not refused
    _, status, _ = t.asks("pick four nuts")
    assert status == "refused"
    assert t.asks("pick zero nuts")[1] == "refused"
