"""Colour naming in CIELAB against the ontology's reference colours."""

from __future__ import annotations

import numpy as np
import pytest

from semmem.perception.colour import ColourNamer, srgb255_to_lab
from semmem.perception.knowledge import PerceptionKnowledge


def test_lab_of_reference_whites_and_blacks() -> None:
    assert np.allclose(srgb255_to_lab(np.array([255.0, 255.0, 255.0])), [100, 0, 0], atol=0.05)
    assert np.allclose(srgb255_to_lab(np.array([0.0, 0.0, 0.0])), [0, 0, 0], atol=1e-6)


def test_every_reference_colour_names_itself(knowledge: PerceptionKnowledge) -> None:
    namer = ColourNamer(knowledge.colors)
    for term, rgb in knowledge.colors.items():
        name, delta = namer.name(np.array(rgb, dtype=float))
        assert name == term
        assert delta < 1.0


@pytest.mark.parametrize("shade", [0.7, 0.8, 0.9])
def test_shaded_colours_keep_their_name(knowledge: PerceptionKnowledge, shade: float) -> None:
    namer = ColourNamer(knowledge.colors)
    for term, rgb in knowledge.colors.items():
        lin = ((np.array(rgb) / 255.0 + 0.055) / 1.055) ** 2.4 * shade**2.2
        shaded = (1.055 * lin ** (1 / 2.4) - 0.055) * 255.0
        assert namer.name(shaded)[0] == term, (term, shade)


def test_grey_is_not_made_white_nor_black_grey(knowledge: PerceptionKnowledge) -> None:
    namer = ColourNamer(knowledge.colors)
    assert namer.name((113, 113, 113))[0] == "gray"
    assert namer.name((197, 197, 197))[0] == "white"
    assert namer.name((28, 28, 28))[0] == "black"


def test_white_balance_undoes_a_gain_seen_on_the_table(knowledge: PerceptionKnowledge) -> None:
    from semmem.perception.colour import srgb_to_linear
    from semmem.perception.pipeline import white_balance

    table_ref = np.array([181.0, 153.0, 114.0])
    gain = np.array([0.6, 0.7, 0.9])  # a dim, bluish light, applied in linear RGB

    def seen(rgb: np.ndarray) -> np.ndarray:
        lin = srgb_to_linear(rgb / 255.0) * gain
        return 255.0 * (1.055 * lin ** (1 / 2.4) - 0.055)

    namer = ColourNamer(knowledge.colors)
    for term, rgb in knowledge.colors.items():
        balanced = white_balance(seen(np.array(rgb, float)), seen(table_ref), table_ref)
        assert np.allclose(balanced, rgb, atol=1.0)
        assert namer.name(balanced)[0] == term
