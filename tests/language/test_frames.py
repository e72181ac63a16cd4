"""The JSON of frames (docs/interfaces.md, ``semmem parse --json``), field by field: what is
written, what is left out when unset, and the pronoun form."""

from __future__ import annotations

from semmem.language.frames import Frame, NounPhrase, Ordinal, Relation, Step

BOX = NounPhrase(type="Box")


def test_a_plain_noun_phrase_has_its_type_and_quantity_only() -> None:
    assert NounPhrase(type="Nut").to_json() == {"type": "Nut", "quantity": 1}
    assert NounPhrase().to_json() == {"type": None, "quantity": 1}
    assert NounPhrase(type="Nut", quantity="all").to_json() == {"type": "Nut", "quantity": "all"}


def test_every_set_field_of_a_noun_phrase_is_written() -> None:
    phrase = NounPhrase(type="Nut", color="red", size="big", shape="hexagonal", quantity=2,
                        superlative="biggest", ordinal=Ordinal(2, "left", "operator"),
                        relation=Relation("left_of", BOX, frame="operator"),
                        relations=[Relation("in", NounPhrase(type="Tray"))],
                        negated={"color": "blue"})
    assert phrase.to_json() == {
        "type": "Nut", "color": "red", "size": "big", "shape": "hexagonal", "quantity": 2,
        "superlative": "biggest", "ordinal": {"rank": 2, "from": "left", "frame": "operator"},
        "relation": {"relation": "left_of", "object": {"type": "Box", "quantity": 1},
                     "frame": "operator"},
        "relations": [{"relation": "in", "object": {"type": "Tray", "quantity": 1}}],
        "negated": {"color": "blue"},
    }
    assert list(phrase.to_json()) == ["type", "color", "size", "shape", "quantity",
                                      "superlative", "ordinal", "relation", "relations",
                                      "negated"]


def test_several_colours_are_a_list_and_empty_ones_are_left_out() -> None:
    assert NounPhrase(type="Nut", colors=["red", "blue"]).to_json() == {
        "type": "Nut", "colors": ["red", "blue"], "quantity": 1}
    assert NounPhrase(type="Nut", colors=[], relations=[], negated={}).to_json() == {
        "type": "Nut", "quantity": 1}


def test_an_ordinal_without_a_side_is_its_rank() -> None:
    assert Ordinal(3).to_json() == {"rank": 3}
    assert Ordinal(1, "top").to_json() == {"rank": 1, "from": "top"}


def test_a_relation_between_two_anchors_writes_the_second() -> None:
    between = Relation("between", BOX, second=NounPhrase(type="Tray"))
    assert between.to_json() == {"relation": "between", "object": {"type": "Box", "quantity": 1},
                                 "second": {"type": "Tray", "quantity": 1}}
    assert list(Relation("between", BOX, "operator", BOX).to_json()) == [
        "relation", "object", "second", "frame"]


def test_negations_write_relations_and_lists_as_json() -> None:
    phrase = NounPhrase(type="Nut", negated={"relation": Relation("in", BOX),
                                             "colors": ["red", "blue"], "type": "Screw"})
    assert phrase.to_json()["negated"] == {
        "relation": {"relation": "in", "object": {"type": "Box", "quantity": 1}},
        "colors": ["red", "blue"], "type": "Screw"}
    # the JSON is a copy: changing it leaves the frame as it was
    assert phrase.to_json()["negated"]["colors"] is not phrase.negated["colors"]  # type: ignore[index]
    several = NounPhrase(colors=["red", "blue"])
    assert several.to_json()["colors"] is not several.colors


def test_a_pronoun_phrase_is_the_pronoun_and_what_is_said_of_it() -> None:
    assert NounPhrase(pronoun="it", type="Nut", quantity=None).to_json() == {
        "pronoun": "it", "type": "Nut"}
    assert NounPhrase(pronoun="that one", color="red", size="small", shape="ring",
                      negated={"color": "green"}).to_json() == {
        "pronoun": "that one", "negated": {"color": "green"}, "color": "red", "size": "small",
        "shape": "ring"}
    assert NounPhrase(pronoun="them").to_json() == {"pronoun": "them"}


def test_all_relations_are_the_first_then_the_others() -> None:
    first, second = Relation("left_of", BOX), Relation("in", NounPhrase(type="Tray"))
    assert NounPhrase(relation=first, relations=[second]).all_relations() == [first, second]
    assert NounPhrase(relations=[second]).all_relations() == [second]
    assert NounPhrase(relation=first).all_relations() == [first]
    assert NounPhrase().all_relations() == []


def test_a_step_writes_its_action_object_and_destination() -> None:
    step = Step("place", NounPhrase(type="Nut"), Relation("in", BOX))
    assert step.to_json() == {"action": "place", "object": {"type": "Nut", "quantity": 1},
                              "destination": {"relation": "in",
                                              "object": {"type": "Box", "quantity": 1}}}
    assert Step(None, None).to_json() == {"action": None, "object": None, "destination": None}


def test_a_frame_writes_the_optional_fields_only_when_set() -> None:
    plain = Frame("pick the nut", True, "YuMi", [Step("pick", NounPhrase(type="Nut"))])
    assert plain.to_json() == {
        "instruction": "pick the nut", "ok": True, "actor": "YuMi",
        "steps": [{"action": "pick", "object": {"type": "Nut", "quantity": 1},
                   "destination": None}],
        "unknown": []}
    full = Frame("no, the red nutt", False, None, [], unknown=["sprocket"], error="no action",
                 correction=True, corrections=[("nutt", "nut")], suggestions={"slide": "side"})
    assert full.to_json() == {
        "instruction": "no, the red nutt", "ok": False, "actor": None, "steps": [],
        "unknown": ["sprocket"], "correction": True,
        "corrections": [{"word": "nutt", "read": "nut"}], "suggestions": {"slide": "side"},
        "error": "no action"}
