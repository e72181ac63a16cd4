"""Regular English inflection rules."""

from __future__ import annotations

import pytest

from semmem.language import morphology


@pytest.mark.parametrize(
    ("noun", "plural"),
    [
        ("nut", "nuts"),
        ("box", "boxes"),
        ("washer", "washers"),
        ("clip", "clips"),
        ("screw", "screws"),
        ("assembly", "assemblies"),
        ("tray", "trays"),
        ("brush", "brushes"),
        ("waltz", "waltzes"),
        ("match", "matches"),
        ("toy", "toys"),
        ("day", "days"),
        ("hex nut", "hex nuts"),
        ("glass", "glasses"),
        ("piece", "pieces"),
    ],
)
def test_plural(noun: str, plural: str) -> None:
    assert morphology.plural(noun) == plural


@pytest.mark.parametrize(
    ("word", "singular"),
    [
        ("sprockets", "sprocket"),
        ("gaskets", "gasket"),
        ("assemblies", "assembly"),
        ("boxes", "box"),
        ("brushes", "brush"),
        ("glass", None),
        ("bus", None),
        ("gear", None),
        ("its", None),
        # four letters is the shortest plural undone; endings of words that are no plural
        ("cogs", "cog"),
        ("nuts", "nut"),
        ("axis", None),
        ("famous", None),
        ("cactus", None),
        ("status", None),
        ("m8s", None),
        # -es after s, x, z, ch, sh
        ("classes", "class"),
        ("buzzes", "buzz"),
        ("benches", "bench"),
        ("flies", "fly"),
    ],
)
def test_singular(word: str, singular: str | None) -> None:
    assert morphology.singular(word) == singular


@pytest.mark.parametrize(
    ("adjective", "superlative", "comparative"),
    [
        ("big", "biggest", "bigger"),
        ("small", "smallest", "smaller"),
        ("large", "largest", "larger"),
        ("tiny", "tiniest", "tinier"),
        ("long", "longest", "longer"),
        ("huge", "hugest", "huger"),
        ("thin", "thinnest", "thinner"),
        ("dry", "driest", "drier"),
        ("coy", "coyest", "coyer"),
    ],
)
def test_graded(adjective: str, superlative: str, comparative: str) -> None:
    assert morphology.superlative(adjective) == superlative
    assert morphology.comparative(adjective) == comparative


@pytest.mark.parametrize(
    ("verb", "gerund"),
    [
        ("pick", "picking"),
        ("pick up", "picking up"),
        ("take", "taking"),
        ("put", "putting"),
        ("place", "placing"),
        ("grab", "grabbing"),
        ("move", "moving"),
        ("lay", "laying"),
        ("get", "getting"),
        ("insert", "inserting"),
        ("tie", "tying"),
        # two syllables: no consonant doubled; "ee" keeps its "e"; "be", "use" lose none / theirs
        ("visit", "visiting"),
        ("open", "opening"),
        ("see", "seeing"),
        ("free", "freeing"),
        ("be", "being"),
        ("use", "using"),
        # two letters: no consonant doubled
        ("go", "going"),
        ("do", "doing"),
    ],
)
def test_gerund(verb: str, gerund: str) -> None:
    assert morphology.gerund(verb) == gerund
