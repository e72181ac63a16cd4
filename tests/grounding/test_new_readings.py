"""What the robot acts on for the readings the parser's mutation run changed (2026-12-25):
"not in the box but in the tray", a correction's "one" that takes the head of what is not
meant, "the biggest one of the clips", and the refusals that replaced silent guesses ("one of
them", "two of the three nuts"). Each asserts the object chosen or that nothing is acted on."""

from __future__ import annotations

import pytest

from semmem.grounding.planner import PlanContext, ground
from semmem.language.parser import parse
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject
from tests.grounding.test_decisions import BOX, NUT, SCREW, TRAY, Table, nut, table, thing


def _box_and_tray(memory: EmbeddedStore, validator: Validator) -> Table:
    """A red nut in the box, a blue one on the tray, a green one on the table."""
    return table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
                 thing("Tray", 0.48, 0.12, 0.005, TRAY, "black"),
                 nut(0.45, -0.15, "red"), nut(0.48, 0.12, "blue", z=0.01 + NUT[2] / 2),
                 nut(0.30, -0.02, "green"))


def test_not_in_the_box_but_on_the_tray_is_the_nut_on_the_tray(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _box_and_tray(memory, validator)
    assert t.targets("pick the nut not in the box but on the tray") == [t["Nut", "blue"]]
    assert t.targets("pick the nut not on the tray but in the box") == [t["Nut", "red"]]


def test_the_it_of_an_anchor_after_a_search_is_what_was_searched_for(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _box_and_tray(memory, validator)
    tray = t["Tray", "black"]  # mentioned before: "it" without the search would be the tray
    assert t.targets("find the box and pick the nut in it", tray) == [t["Nut", "red"]]
    assert t.targets("pick the nut on it", tray) == [t["Nut", "blue"]]


def test_a_corrections_one_is_of_the_type_it_is_set_against(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, nut(0.40, 0.10, "red"), nut(0.30, 0.0, "blue"),
              thing("Screw", 0.25, 0.25, 0.005, (0.0267, 0.010, 0.0105), "blue"))
    frame = parse("not the red nut but the blue one", t.store.lexicon())
    assert frame.ok
    g = ground(frame, t.store, PlanContext(last_referents=[t["Nut", "red"]]))
    assert g.question is None
    assert [s.target.name for s in g.steps] == [t["Nut", "blue"]]  # not the blue screw


def test_a_rank_before_the_head_counts_from_the_side_said_after_it(
        memory: EmbeddedStore, validator: Validator) -> None:
    # three nuts in a row from the robot's left (y 0.10, 0.0, -0.10)
    t = table(memory, validator, nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"),
              nut(0.45, -0.10, "red"))
    assert t.targets("pick the second nut furthest to the left") == [t["Nut", "blue"]]
    assert t.targets("pick the nut furthest to the left") == [t["Nut", "green"]]
    assert t.targets("pick the third nut furthest to the right") == [t["Nut", "green"]]


def test_the_biggest_one_of_the_clips_is_the_biggest_clip(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator,
              thing("Clip", 0.40, 0.10, 0.005, (0.02, 0.01, 0.01), "red"),
              thing("Clip", 0.30, 0.0, 0.008, (0.04, 0.02, 0.016), "blue"),
              thing("Box", 0.45, -0.15, 0.025, BOX))
    assert t.targets("pick the biggest one of the clips") == [t["Clip", "blue"]]


@pytest.mark.parametrize("text", ["pick one of them", "pick the biggest of them",
                                  "pick two of the three nuts", "pick 5 20 nuts",
                                  "pick the nuts except the red one and it",
                                  "pick the nuts except one", "pick everything but the red nut",
                                  "pick all but two nuts",
                                  "pick the nuts not red and not in the box",
                                  "pick the nuts except the red one in the box"])
def test_what_was_guessed_before_is_refused_and_nothing_is_acted_on(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    t = _box_and_tray(memory, validator)
    frame = parse(text, t.store.lexicon())
    assert not frame.ok and frame.error
    g = ground(frame, t.store, PlanContext(last_referents=[t["Nut", "red"], t["Nut", "blue"]]))
    assert g.steps == []


def test_two_negations_in_a_relative_clause_both_hold(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              nut(0.45, -0.15, "green"), nut(0.30, 0.10, "red"), nut(0.35, -0.02, "blue"))
    assert t.targets("pick the nuts that are not red and not in the box") == [t["Nut", "blue"]]
    assert t.targets("pick the nuts except the red one and those in the box") == [
        t["Nut", "blue"]]


def test_a_colon_list_after_the_parts_moves_only_the_parts_listed(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "the parts" was all the parts (then a nut and a washer with no destination): every part
    # on the table went into the box
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              nut(0.30, 0.10, "red"), nut(0.35, 0.0, "blue"),
              thing("Washer", 0.25, 0.20, 0.0015, (0.016, 0.016, 0.003), "gray"),
              thing("Screw", 0.40, 0.20, 0.005, SCREW, "gray"))
    plan = t.plan("put the parts in the box: the red nut and the washer")
    assert plan.question is None
    assert [(s.action, s.target.name) for s in plan.steps] == [
        ("place", t["Nut", "red"]), ("place", t["Washer", "gray"])]
    assert all(s.destination is not None and s.destination.name == t["Box", "gray"]
               for s in plan.steps)


def test_except_inside_a_relative_clause_leaves_out_what_follows(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "that is red except big" chose the big red nut, the one left out
    t = table(memory, validator, nut(0.30, 0.10, "red"),
              PerceivedObject(position=(0.40, -0.10, NUT[2] / 2), type="Nut", color="red",
                              size="big", dimensions=NUT),
              nut(0.35, 0.0, "blue"))
    small_red = next(o.name for o in t.store.scene_objects()
                     if o.color == "red" and o.size != "big")
    assert t.targets("pick the nut that is red except big") == [small_red]
    assert t.targets("pick nut that is red except big one") == [small_red]


def test_a_distance_after_not_in_a_relative_clause_acts_on_nothing(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "that is red and not closest to you" picked the red nut closest to the robot
    t = table(memory, validator, nut(0.30, 0.10, "red"), nut(0.45, -0.10, "red"))
    frame = parse("pick the nut that is red and not closest to you", t.store.lexicon())
    assert not frame.ok and frame.steps == []
    assert frame.error == ("I cannot leave out an object by a distance: say which ones to take "
                           "instead ('the nuts on the tray')")


def test_a_side_said_without_its_article_is_the_same_side(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "on far right" was "on" the rightmost object, "front nut" any nut
    t = table(memory, validator, nut(0.30, 0.10, "green"), nut(0.40, 0.0, "blue"),
              nut(0.50, -0.10, "red"))
    for telegraphic, written in (("pick nut on far right", "pick the nut on the far right"),
                                 ("pick front nut", "pick the front nut"),
                                 ("pick back nut", "pick the back nut"),
                                 ("pick nut on left", "pick the nut on the left"),
                                 ("pick nut farthest to right",
                                  "pick the nut farthest to the right"),
                                 ("pick second nut counting from right",
                                  "pick the second nut counting from the right")):
        chosen = t.targets(telegraphic)
        assert len(chosen) == 1 and chosen == t.targets(written), telegraphic
    assert t.targets("pick nut on far right") == [t["Nut", "red"]]


def test_a_comma_before_and_keeps_what_is_left_out(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "except the red one, and the blue one" picked every nut but the red one, then the blue one
    t = table(memory, validator, nut(0.30, 0.10, "red"), nut(0.40, 0.0, "blue"),
              nut(0.50, -0.10, "green"))
    plan = t.plan("pick all nuts except the red one, and the blue one")
    assert plan.question is None
    assert [s.target.name for s in plan.steps] == [t["Nut", "green"]]


def test_all_but_one_nut_acts_on_nothing(memory: EmbeddedStore, validator: Validator) -> None:
    # it was read as "everything that is not a nut": the screw, leaving both nuts
    t = table(memory, validator, nut(0.30, 0.10, "red"), nut(0.40, 0.0, "blue"),
              thing("Screw", 0.25, 0.25, 0.005, SCREW, "blue"))
    for text in ("pick all but one nut", "pick everything but one nut", "pick all except 1 nut"):
        frame = parse(text, t.store.lexicon())
        assert (frame.ok, frame.steps) == (False, []), text
        assert frame.error is not None and "by a number" in frame.error, text


def test_a_shade_and_in_a_colour_name_the_colour(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "the dark red nut" was a black or red one; "the nut in red" one inside a red object
    t = table(memory, validator, nut(0.30, 0.10, "red"), nut(0.40, 0.0, "black"),
              nut(0.50, -0.10, "blue"))
    assert t.targets("pick the dark red nut") == [t["Nut", "red"]]
    assert t.targets("pick the nut in red") == [t["Nut", "red"]]
    assert t.targets("pick the light blue nut") == [t["Nut", "blue"]]


def test_a_plural_relative_clause_is_said_of_each_object(
        memory: EmbeddedStore, validator: Validator) -> None:
    # "the nut and the screw that are red" picked any nut (here the blue one) and the red screw
    t = table(memory, validator, nut(0.30, 0.10, "blue"), nut(0.40, 0.0, "red"),
              thing("Screw", 0.25, 0.25, 0.005, SCREW, "red"))
    plan = t.plan("pick the nut and the screw that are red")
    assert plan.question is None
    assert [s.target.name for s in plan.steps] == [t["Nut", "red"], t["Screw", "red"]]


def test_a_negated_relation_after_an_anchor_is_said_of_the_object(
        memory: EmbeddedStore, validator: Validator) -> None:
    """Regression: "and not left of the green nut" after "left of the red nut" was read as
    said of the red nut, so the nut left of the red nut and not left of the green nut was
    asked about between two, where only the blue one is both."""
    t = table(memory, validator, nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"),
              nut(0.45, -0.10, "red"))
    assert t.targets("pick the nut that is left of the red nut and not left of the green "
                     "nut") == [t["Nut", "blue"]]
    # only the blue nut is left of the red one and not left of the blue one, and it is the
    # anchor of that negation, which never leaves its own anchor: asked, nothing picked
    kind, _, _ = t.asks("pick the nut left of the red nut but not left of the blue nut")
    assert kind == "closest_match"


def test_two_negated_places_are_refused_not_one_of_them_dropped(
        memory: EmbeddedStore, validator: Validator) -> None:
    """One nut in the box, one next to the screw: "not in the box and not next to the screw"
    fits neither. Read as "not in [the box that is not next to the screw]" it picked the nut
    next to the screw; a frame's negation holds one relation, so the instruction is refused."""
    t = table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              nut(0.45, -0.15, "red"), nut(0.30, 0.20, "blue"),
              thing("Screw", 0.30, 0.23, SCREW[2] / 2, SCREW, "blue"))
    for text in ("pick the nut that is not in the box and not next to the screw",
                 "pick the nuts except the one in the box and the one next to the screw"):
        frame = parse(text, t.store.lexicon())
        assert not frame.ok and frame.error is not None
        assert "two places" in frame.error
        assert ground(frame, t.store).steps == []


def test_a_number_said_of_particular_objects_is_asked_about_when_more_fit(
        memory: EmbeddedStore, validator: Validator) -> None:
    """Regression: "the two nuts" and "both nuts" with three nuts in the cell took the two
    nearest the robot, as for "two nuts": the operator means two particular nuts, so which is
    asked. With exactly that many, they are taken."""
    t = table(memory, validator, nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"),
              nut(0.45, -0.10, "red"))
    nuts = ", ".join(sorted(t["Nut", c] for c in ("green", "blue", "red")))
    for text in ("pick the two nuts", "pick both nuts", "put the 2 nuts in the box"):
        g = t.plan(text)
        assert g.steps == [] and g.question is not None, text
        assert g.question.kind == "quantity" and g.question.proposals == ()
        assert g.question.text == (f"Which 2 nuts do you mean? 3 fit: {nuts}. Say the "
                                   "instruction again naming the ones you mean.")
    # any two: the two nearest the robot
    assert t.targets("pick two nuts") == sorted([t["Nut", "blue"], t["Nut", "green"]])
    assert t.targets("pick all three nuts") == sorted(t["Nut", c]
                                                      for c in ("green", "blue", "red"))
    t = table(memory, validator, nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"))
    assert t.targets("pick both nuts") == sorted([t["Nut", "blue"], t["Nut", "green"]])
    t = table(memory, validator, *(nut(0.30 + 0.05 * i, 0.0, "blue") for i in range(4)))
    g = t.plan("pick all three nuts")
    assert g.steps == [] and g.question is not None and g.question.kind == "quantity"
