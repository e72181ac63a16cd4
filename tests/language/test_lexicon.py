"""The lexicon comes from the ontology; words learned later are understood at once."""

from __future__ import annotations

from semmem.language.lexicon import DEFAULT_PLACING, Lexicon
from semmem.language.parser import parse


def test_lexicon_from_ontology_has_the_interface_words(lexicon: Lexicon) -> None:
    assert lexicon.types["nut"] == "Nut"
    assert lexicon.types["object"] == "PhysicalObject"
    assert lexicon.types["thing"] == "PhysicalObject"
    assert lexicon.types["item"] == "PhysicalObject"
    assert lexicon.types["part"] == "Part"
    assert lexicon.types["piece"] == "Part"
    assert lexicon.colors["grey"] == "gray"
    assert lexicon.sizes["large"] == "big"
    assert lexicon.robots["yumi"] == "YuMi"
    for verb in ("grab", "take", "grasp", "lift", "get", "fetch", "pick up"):
        assert lexicon.actions[verb] == "pick", verb
    for verb in (
        "put",
        "place",
        "drop",
        "set",
        "put down",
        "insert",
        "move",
        "bring",
        "hand",
        "give",
    ):
        assert lexicon.actions[verb] == "place", verb
    assert lexicon.placing == DEFAULT_PLACING


def test_a_learned_type_is_understood_at_once(lexicon: Lexicon) -> None:
    before = parse("pick the sprocket", lexicon)
    assert before.unknown == ["sprocket"]
    learned = lexicon.extended(
        [("type", "Sprocket", "sprocket"), ("type", "Sprocket", "chain wheel")]
    )
    after = parse("pick the red sprockets next to the chain wheel", learned).to_json()
    assert after["unknown"] == []
    assert after["steps"][0]["object"] == {
        "type": "Sprocket",
        "color": "red",
        "quantity": "all",
        "relation": {"relation": "next_to", "object": {"type": "Sprocket", "quantity": 1}},
    }
    # the original lexicon is unchanged and still parsed as before
    assert parse("pick the sprocket", lexicon).unknown == ["sprocket"]


def test_a_learned_verb_colour_and_size_synonym(lexicon: Lexicon) -> None:
    assert not parse("snatch the nut", lexicon).ok
    learned = lexicon.extended(
        [("action", "Pick", "snatch"), ("color", "green", "olive"), ("size", "big", "chunky")]
    )
    frame = parse("snatch the chunky olive nut", learned).to_json()
    assert frame["ok"] and frame["unknown"] == []
    assert frame["steps"][0] == {
        "action": "pick",
        "destination": None,
        "object": {"type": "Nut", "color": "green", "size": "big", "quantity": 1},
    }
    assert (
        parse("snatch the chunkiest nut", learned).to_json()["steps"][0]["object"]["superlative"]
        == "biggest"
    )
    assert parse("would you mind snatching the nut", learned).ok


def test_a_lexicon_changed_in_place_is_read_again() -> None:
    types = {"nut": "Nut"}
    lex = Lexicon(types=types, actions={"pick": "pick"})
    assert parse("pick the gadget", lex).unknown == ["gadget"]
    types["gadget"] = "Gadget"
    frame = parse("pick the gadget", lex)
    assert frame.unknown == []
    assert frame.steps[0].object is not None and frame.steps[0].object.type == "Gadget"


def test_irregular_plurals_come_from_the_lexicon() -> None:
    rows = [
        ("type", "Mouse", "mouse"),
        ("action", "Pick", "pick"),
        ("plural", "mouse", "mice"),
        ("plural", "Mouse", "meece"),
        ("type", "Die", "die"),
        ("plural", "Die", "dice"),
        ("plural", "Nothing", "nix"),
    ]
    lex = Lexicon.from_rows(rows)
    assert lex.plurals == {"mice": "mouse", "meece": "mouse", "dice": "die"}
    assert parse("pick two dice", lex).to_json()["steps"][0]["object"] == {
        "type": "Die",
        "quantity": 2,
    }
    obj = parse("pick the mice", lex).to_json()["steps"][0]["object"]
    assert obj == {"type": "Mouse", "quantity": "all"}


def test_placing_actions_come_from_rows() -> None:
    rows = [
        ("type", "Nut", "nut"),
        ("type", "Box", "box"),
        ("action", "Stow", "stow"),
        ("action", "Place", "put"),
        ("placing", "Stow", ""),
    ]
    lex = Lexicon.from_rows(rows)
    assert lex.placing == frozenset({"stow"})
    steps = parse("stow the nut in the box", lex).to_json()["steps"]
    assert steps[0]["action"] == "stow"
    assert steps[0]["destination"] == {"relation": "in", "object": {"type": "Box", "quantity": 1}}
    # "put" is not a placing action in this lexicon: "in the box" stays on the object
    steps = parse("put the nut in the box", lex).to_json()["steps"]
    assert steps[0]["destination"] is None
    assert steps[0]["object"]["relation"]["relation"] == "in"


def test_regular_plurals_in_code(lexicon: Lexicon) -> None:
    for text, cls in (
        ("nuts", "Nut"),
        ("boxes", "Box"),
        ("washers", "Washer"),
        ("clips", "Clip"),
        ("screws", "Screw"),
        ("hex nuts", "Nut"),
        ("trays", "Tray"),
        ("pieces", "Part"),
    ):
        obj = parse(f"pick the {text}", lexicon).to_json()["steps"][0]["object"]
        assert obj == {"type": cls, "quantity": "all"}, text


def test_labels_with_capitals_and_punctuation_match_as_typed() -> None:
    lex = Lexicon(
        types={"O'Ring": "ORing", "M8 nut (hex)": "Nut", "T-Bracket": "Bracket"},
        actions={"pick": "pick"},
    )
    for text, cls in (
        ("pick the O'Ring", "ORing"),
        ("pick the oring", "ORing"),
        ("pick the m8 nut hex", "Nut"),
        ("pick the t-bracket", "Bracket"),
    ):
        frame = parse(text, lex)
        assert frame.unknown == [], text
        assert frame.steps[0].object is not None and frame.steps[0].object.type == cls, text
