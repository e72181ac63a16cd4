"""Answers to "what is it?" form by form: known types, new types with their parent, the words
that cannot become a new name (and why), and the class name a label becomes."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from semmem.errors import BadInputError
from semmem.learning.type_answers import TypeAnswer, check_new_word, parse_type_answer
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.vocabulary import Vocabulary
from tests.conftest import SKILLS


@pytest.fixture(scope="module")
def vocab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Vocabulary]:
    store = EmbeddedStore(Path(tmp_path_factory.mktemp("answers")) / "m.sqlite3",
                          skill_names=SKILLS)
    yield store.vocabulary()
    store.close()


@pytest.mark.parametrize(("answer", "existing"), [
    ("Washer", "Washer"), ("washer", "Washer"), ("a washer.", "Washer"), ("the nut!", "Nut"),
    ("it is a washer", "Washer"), ("it's a nut", "Nut"), ("this is a screw", "Screw"),
    ("that is a clip", "Clip"), ("washers", "Washer"), ("  A   Washer  ", "Washer"),
    ("an hex nut", "Nut"), ("boxes", "Box"),
    ("washer is a part", "Washer"), ("a nut, a kind of part", "Nut"),  # known: no new type
])
def test_a_known_type_is_recognised(vocab: Vocabulary, answer: str, existing: str) -> None:
    assert parse_type_answer(answer, vocab) == TypeAnswer(existing=existing)


@pytest.mark.parametrize(("answer", "label", "parent"), [
    ("sprocket is a part", "sprocket", "Part"),
    ("a sprocket is a part", "sprocket", "Part"),
    ("the sprocket is the part", "sprocket", "Part"),
    ("it is a sprocket, a kind of part", "sprocket", "Part"),
    ("it's a sprocket, a type of part", "sprocket", "Part"),
    ("this is a sprocket which is a sort of part", "sprocket", "Part"),
    ("a sprocket is a kind of part", "sprocket", "Part"),
    ("sprocket kind of part", "sprocket", "Part"),
    ("a hex key, a kind of parts", "hex key", "Part"),
    ("new sprocket under part", "sprocket", "Part"),
    ("new type gear below container", "gear", "Container"),
    ("new hopper in boxes", "hopper", "Box"),
    ("Sprocket is a Part.", "sprocket", "Part"),
    ("a lock-washer is a washer", "lock-washer", "Washer"),
])
def test_a_new_type_has_a_label_and_a_known_parent(vocab: Vocabulary, answer: str, label: str,
                                                   parent: str) -> None:
    assert parse_type_answer(answer, vocab) == TypeAnswer(label=label, parent=parent)


def test_a_new_types_class_name_is_its_label_in_camel_case() -> None:
    assert TypeAnswer(label="hex key", parent="Part").class_name == "HexKey"
    assert TypeAnswer(label="lock-washer", parent="Part").class_name == "LockWasher"
    assert TypeAnswer(label="sprocket", parent="Part").class_name == "Sprocket"


@pytest.mark.parametrize(("answer", "message"), [
    ("banana banana", "did not understand 'banana banana' as a type"),
    ("sprocket is a gadget", "'gadget' is not a type I know"),
    ("nut is a container", "'nut' is already a Nut, which is not a kind of Container"),
    ("red is a part", "it is a colour (red)"),
    ("big is a part", "it is a size (big)"),
    ("hexagonal is a part", "it is a shape (hexagonal)"),
    ("grab is a part", "it is a verb of the action 'pick'"),
    ("yumi is a part", "it is a robot's name"),
    ("the is a part", "it is a word of the grammar"),
    ("left is a part", "it is a word of the grammar"),
    ("newobject is a part", "already a NewObject, which is not a kind of Part"),
    ("name counter is a part", "already a term of the ontology"),
    ("x9 is a part", "expected a word of letters"),
])
def test_an_answer_that_cannot_be_learned_says_why(vocab: Vocabulary, answer: str,
                                                   message: str) -> None:
    with pytest.raises(BadInputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_type_answer(answer, vocab)


def test_a_taken_word_names_what_took_it(vocab: Vocabulary) -> None:
    with pytest.raises(BadInputError) as caught:
        check_new_word("Red", vocab, "synonym")
    assert str(caught.value).splitlines()[0] == (
        "'Red' cannot be a new synonym: it is a colour (red); nothing was learned")
    assert caught.value.hint == (
        "answer with a new word for the new thing, e.g. 'sprocket is a part'")
    check_new_word("sprocket", vocab)          # free: no error
    check_new_word("hex key", vocab)
    with pytest.raises(BadInputError, match="the type Nut"):
        check_new_word("hex  nut", vocab)      # a synonym, spaces folded
    with pytest.raises(BadInputError, match="expected a word of letters"):
        check_new_word("q", vocab)            # one letter


@pytest.mark.parametrize(("plural", "singular"), [
    ("brushes", "brush"), ("benches", "bench"), ("boxes", "box"), ("glasses", "glass"),
    ("nuts", "nut"), ("glass", "glass"), ("shoes", "shoe"), ("washer", "washer"),
])
def test_plurals_of_new_words_are_made_singular(plural: str, singular: str) -> None:
    from semmem.learning.type_answers import _singular

    assert _singular(plural) == singular


def test_refusals_carry_a_hint_of_what_to_say(vocab: Vocabulary) -> None:
    with pytest.raises(BadInputError) as bad_word:
        check_new_word("x9", vocab)
    assert bad_word.value.hint == "e.g. 'sprocket is a part'"
    with pytest.raises(BadInputError) as bad_parent:
        parse_type_answer("sprocket is a contaner", vocab)
    assert bad_parent.value.hint is not None and "container" in bad_parent.value.hint
    with pytest.raises(BadInputError) as not_understood:
        parse_type_answer("banana banana", vocab)
    assert not_understood.value.hint == (
        "answer with a known type (e.g. 'washer') or define a new one: 'sprocket is a part' or "
        "'a sprocket, a kind of part'")


def test_a_known_type_said_to_be_under_an_unknown_word_is_the_known_type(
        vocab: Vocabulary) -> None:
    """"nut is a gizmo": the nut is known and 'gizmo' is no type, so nothing contradicts what
    memory knows: the answer is the known Nut (not a refusal naming an empty parent)."""
    assert parse_type_answer("nut is a gizmo", vocab) == TypeAnswer(existing="Nut")
    assert parse_type_answer("a washer, a kind of widgets", vocab) == TypeAnswer(
        existing="Washer")


def test_a_contradicting_answer_says_how_to_answer_instead(vocab: Vocabulary) -> None:
    with pytest.raises(BadInputError) as caught:
        parse_type_answer("nut is a container", vocab)
    assert str(caught.value).splitlines()[0] == (
        "'nut' is already a Nut, which is not a kind of Container: that contradicts what I "
        "know, so nothing was learned")
    assert caught.value.hint == (
        "answer 'nut' to use the known type, or name the new thing with a new word")


def test_a_known_type_named_in_the_plural_is_the_known_type(vocab: Vocabulary) -> None:
    """"washers is a part": the plural of a known type is that type (not a new type
    'washers'), whichever form the definition takes."""
    assert parse_type_answer("washers is a part", vocab) == TypeAnswer(existing="Washer")
    assert parse_type_answer("nuts, a kind of part", vocab) == TypeAnswer(existing="Nut")


def test_a_phrase_of_the_grammar_cannot_be_a_new_name(vocab: Vocabulary) -> None:
    with pytest.raises(BadInputError) as caught:
        check_new_word("go  ahead and", vocab)
    assert str(caught.value).splitlines()[0] == (
        "'go  ahead and' cannot be a new type name: it is a word of the grammar (like 'the', "
        "'and', 'left'); nothing was learned")
    with pytest.raises(BadInputError) as in_an_answer:
        parse_type_answer("red is a part", vocab)
    assert str(in_an_answer.value).splitlines()[0] == (
        "'red' cannot be a new type name: it is a colour (red); nothing was learned")
