"""The lexicon comes from the ontology; words learned later are understood at once."""

from __future__ import annotations

from semmem.language.lexicon import DEFAULT_PLACING, Lexicon, describe_clash, word_clashes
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


def test_a_label_with_parentheses_is_matched_with_them() -> None:
    lex = Lexicon(types={"M8 nut (hex)": "Nut", "cap (m3) screw": "Screw", "nut": "Plain",
                         "box": "Box"},
                  actions={"pick": "pick"}, colors={"red": "red"})
    for text, obj in (
        ("pick the M8 nut (hex)", {"type": "Nut", "quantity": 1}),
        ("pick the red m8 nut (hex)", {"type": "Nut", "color": "red", "quantity": 1}),
        # the closing parenthesis is part of the label: what follows it is read on
        ("pick the M8 nut (hex) next to the box",
         {"type": "Nut", "quantity": 1,
          "relation": {"relation": "next_to", "object": {"type": "Box", "quantity": 1}}}),
        ("pick the cap (M3) screw", {"type": "Screw", "quantity": 1}),
        ("pick the cap (m3) screw next to the box",
         {"type": "Screw", "quantity": 1,
          "relation": {"relation": "next_to", "object": {"type": "Box", "quantity": 1}}}),
    ):
        frame = parse(text, lex).to_json()
        assert frame["unknown"] == [] and frame["ok"], text
        assert frame["steps"] == [{"action": "pick", "object": obj, "destination": None}], text
    # a parenthesis the label does not have is no part of it
    frame = parse("pick the nut (hex)", lex).to_json()
    assert frame["steps"][0]["object"] == {"type": "Plain", "quantity": 1}
    assert frame["unknown"] == ["hex"]


def test_every_word_of_every_entry_is_a_word_of_the_lexicon() -> None:
    lex = Lexicon(types={"hex nut": "Nut"}, robots={"yumi": "YuMi"}, colors={"dark red": "red"},
                  sizes={"tiny": "small"}, shapes={"round": "round"},
                  actions={"pick up": "pick"}, plurals={"mice": "mouse"})
    assert lex.all_words() == {"hex", "nut", "yumi", "dark", "red", "tiny", "round", "pick",
                               "up", "mice"}
    assert Lexicon().all_words() == set()


def test_rows_without_a_word_or_of_another_kind_are_skipped_not_the_rest() -> None:
    lex = Lexicon.from_rows([
        ("type", "Nut", "nut"),
        ("type", "Blank", "  "),
        ("type", "Box", "box"),
        ("comment", "Nut", "a part"),
        ("color", "Red", "Red"),
        ("size", "BIG", "large"),
        ("robot", "YuMi", "YuMi"),
    ])
    assert dict(lex.types) == {"nut": "Nut", "box": "Box"}
    assert dict(lex.colors) == {"red": "red"} and dict(lex.sizes) == {"large": "big"}
    assert dict(lex.robots) == {"yumi": "YuMi"}


def test_placing_actions_added_to_the_ontologys_own_are_both_kept() -> None:
    own = Lexicon.from_rows([("placing", "Stow", ""), ("action", "Stow", "stow")])
    assert own.placing == frozenset({"stow"})
    both = own.extended([("placing", "Drop", ""), ("action", "Drop", "drop")])
    assert both.placing == frozenset({"stow", "drop"})
    # rows with no placing keep what there was; the default is replaced, not added to
    assert own.extended([("type", "Nut", "nut")]).placing == frozenset({"stow"})
    assert Lexicon().extended([("placing", "Drop", "")]).placing == frozenset({"drop"})


def test_an_irregular_plural_of_a_class_with_several_nouns_takes_the_first_in_order() -> None:
    lex = Lexicon.from_rows([
        ("type", "Fastener", "nut"),
        ("type", "Fastener", "hex nut"),
        ("type", "Bolt", "cap bolt"),
        ("plural", "Fastener", "nutz"),
        ("plural", "Cap  Bolt", "cap bolts!"),
    ])
    assert dict(lex.plurals) == {"nutz": "hex nut", "cap bolts!": "cap bolt"}


def test_a_word_of_two_terms_is_a_clash_and_is_described_in_full() -> None:
    rows = [
        ("action", "http://example.org/onto#Pick", "pick"),
        ("type", "http://example.org/onto#Nut", "Pick"),
        ("type", "Nut", "nut"),
        ("robot", "Nut", "nut"),  # a robot class is also a type: no clash
        ("plural", "Nut", "pick"),  # a plural is a fact about a word, not a term
        ("placing", "Pick", "pick"),
        ("color", "red", "red"),
        ("size", "big", " Red "),
        ("shape", "round", "ring"),
    ]
    clashes = word_clashes(rows)
    assert clashes == {"pick": [("action", "Pick"), ("type", "Nut")],
                       "red": [("color", "red"), ("size", "big")]}
    assert list(clashes) == ["pick", "red"]
    assert describe_clash("pick", clashes["pick"]) == (
        "'pick' is the word of the action Pick and of the type Nut")
    assert describe_clash("red", clashes["red"]) == (
        "'red' is the word of the colour red and of the size big")
    assert describe_clash("ring", [("action", "Ring"), ("color", "gold"), ("type", "Ring"),
                                   ("shape", "round")]) == (
        "'ring' is the word of the action Ring, the colour gold, the type Ring and of the "
        "shape round")


def test_a_local_name_is_what_follows_the_last_hash_or_slash() -> None:
    from semmem.language.lexicon import local_name

    assert local_name("https://w3id.org/semmem/base#Nut") == "Nut"
    assert local_name("http://example.org/parts/M8/Nut") == "Nut"
    assert local_name("http://example.org/a#b#Nut") == "Nut"
    assert local_name("http://example.org/onto#parts/Nut") == "Nut"
    assert local_name("http://example.org/a/b/c/Hex Nut") == "Hex Nut"
    assert local_name("Nut") == "Nut"


def test_a_clash_of_two_word_labels_is_named_as_written_once() -> None:
    # "Hex  Nut" and "hex nut" are one word of the lexicon, named with single spaces
    assert word_clashes([("type", "Nut", "Hex  Nut"), ("color", "red", "hex nut"),
                         ("type", "Bolt", "bolt")]) == {
        "hex nut": [("color", "red"), ("type", "Nut")]}


def test_extending_reads_every_row_after_a_placing_one() -> None:
    lex = Lexicon.from_rows([("type", "Nut", "nut"), ("action", "place", "put")])
    extended = lex.extended([("placing", "place", ""), ("type", "Gear", "gear")])
    assert extended.types == {"nut": "Nut", "gear": "Gear"}
    assert extended.placing == frozenset({"place"})
