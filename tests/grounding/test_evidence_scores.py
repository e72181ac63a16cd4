"""The evidence of a type, and the actions proposed by it, figure by figure: on a vocabulary
written here (no ontology file), each score is worked out by hand from the rule in
``semmem.grounding.evidence``'s docstring and asserted as a literal, at both sides of each
tolerance (20 % as a ratio, 2 mm absolute), with the reason in words, so that a changed
tolerance, factor or comparison shows."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from semmem.grounding.actions import closest_actions
from semmem.grounding.evidence import candidate_types, rank_types, type_evidence
from semmem.language.lexicon import Lexicon
from semmem.memory.vocabulary import ActionInfo, Vocabulary
from semmem.records import SceneObject, Signature


def _sig(name: str, cls: str, dims_mm: tuple[float, float, float], *, shape: str | None = None,
         color: str | None = None, source: str = "model") -> Signature:
    long_side, short_side, height = (v / 1000 for v in dims_mm)
    return Signature(name=name, type=cls, long_side=long_side, short_side=short_side,
                     height=height, color=color, shape=shape, source=source)


def _vocabulary() -> Vocabulary:
    parents = {"PhysicalObject": (), "NewObject": ("PhysicalObject",), "Part": ("PhysicalObject",),
               "Gizmo": ("Part",), "Widget": ("Part",), "Sprocket": ("Part",), "Cog": ("Part",),
               "Bracket": ("Part",), "Gadget": ("Part",), "MiniGadget": ("Gadget",),
               "Twin": ("Part",), "Alike": ("Part",), "Spacer": ("Part",), "Pallet": ("Part",),
               "Color": ()}
    signatures = {
        # a model signature's colour is no evidence (only what was seen of named objects is)
        "Gizmo": (_sig("sig_gizmo", "Gizmo", (20, 10, 5), shape="hexagonal", color="gray"),),
        "Widget": (_sig("sig_widget", "Widget", (40, 30, 10)),),
        "Sprocket": (_sig("sig_sprocket_1", "Sprocket", (30, 30, 6), color="blue",
                          source="observed"),
                     _sig("sig_sprocket_2", "Sprocket", (31, 30, 6), color="blue",
                          source="observed")),
        "Cog": (_sig("sig_cog_1", "Cog", (30, 30, 6), color="blue", shape="ring",
                     source="observed"),
                _sig("sig_cog_2", "Cog", (31, 30, 6), color="green", shape="cylindrical",
                     source="observed")),
        "Gadget": (_sig("sig_gadget", "Gadget", (60, 50, 20)),),
        "MiniGadget": (_sig("sig_mini", "MiniGadget", (40, 30, 10), source="observed"),),
        "Twin": (_sig("sig_twin", "Twin", (100, 100, 100)),),
        "Alike": (_sig("sig_alike", "Alike", (100, 100, 100)),),
        "Pallet": (_sig("sig_pallet", "Pallet", (1200, 800, 150)),),
    }
    labels = {c: c.lower() for c in parents if c != "Spacer"}  # a class saved without a label
    return Vocabulary(parents=parents, labels=labels, prefixes={}, colors={}, sizes={},
                      shapes=frozenset({"hexagonal", "ring", "cylindrical"}),
                      fixed_values={"Widget": {"color": "red", "shape": "ring"}}, actions=(),
                      lexicon=Lexicon(), signatures=signatures)


def _object(dims_mm: tuple[float, float, float] | None, *, shape: str | None = None,
            color: str | None = None) -> SceneObject:
    dims = None if dims_mm is None else tuple(v / 1000 for v in dims_mm)
    return SceneObject(name="new_obj_1", type="NewObject", position=(0.4, 0.0, 0.01),
                       color=color, shape=shape, dimensions=dims)  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def vocab() -> Vocabulary:
    return _vocabulary()


def test_measurements_that_agree_give_full_evidence_whatever_the_footprints_order(
        vocab: Vocabulary) -> None:
    seen = type_evidence(_object((10, 20, 5), shape="hexagonal"), "Gizmo", vocab)
    assert seen.score == 1.0 and seen.rank == 0.0
    assert seen.reasons == ("20 x 10 x 5 mm like a gizmo (20 x 10 x 5 mm)", "hexagonal like it")
    assert seen.reason == ("20 x 10 x 5 mm like a gizmo (20 x 10 x 5 mm); hexagonal like it; "
                           "evidence 1.00")


@pytest.mark.parametrize(("dims", "score", "reason"), [
    ((23.9, 10, 5), 0.62, "24 x 10 x 5 mm like a gizmo (20 x 10 x 5 mm)"),       # 19.5 % over
    ((24.5, 10, 5), 0.538, "24 x 10 x 5 mm, a gizmo is 20 x 10 x 5 mm (long side differs)"),
    ((30, 10, 5), 0.084, "30 x 10 x 5 mm, a gizmo is 20 x 10 x 5 mm (long side differs)"),
    ((20, 8.2, 5), 0.607, "20 x 8 x 5 mm like a gizmo (20 x 10 x 5 mm)"),  # 1.8 mm under
    ((20, 7.5, 5), 0.288, "20 x 8 x 5 mm, a gizmo is 20 x 10 x 5 mm (short side differs)"),
    # 1.9 mm off is within the 2 mm tolerance, however large the ratio: exactly at its edge
    ((20, 10, 6.9), 0.607, "20 x 10 x 7 mm like a gizmo (20 x 10 x 5 mm)"),
    ((20, 10, 7), 0.607, "20 x 10 x 7 mm like a gizmo (20 x 10 x 5 mm)"),        # 2 mm exactly
    ((20, 10, 7.1), 0.157, "20 x 10 x 7 mm, a gizmo is 20 x 10 x 5 mm (height differs)"),
    ((20, 10, 3.1), 0.607, "20 x 10 x 3 mm like a gizmo (20 x 10 x 5 mm)"),
])
def test_a_side_is_scored_by_its_error_in_units_of_the_tolerance(
        vocab: Vocabulary, dims: tuple[float, float, float], score: float, reason: str) -> None:
    seen = type_evidence(_object(dims), "Gizmo", vocab)
    assert seen.score == score
    assert seen.reasons == (reason,)


def test_the_worst_side_decides(vocab: Vocabulary) -> None:
    one = type_evidence(_object((30, 10, 5)), "Gizmo", vocab)
    two = type_evidence(_object((30, 10.5, 5.2)), "Gizmo", vocab)
    assert one.score == two.score == 0.084


def test_a_shape_unlike_the_types_multiplies_the_evidence_by_0_3(vocab: Vocabulary) -> None:
    seen = type_evidence(_object((20, 10, 5), shape="cylindrical"), "Gizmo", vocab)
    assert seen.score == 0.3
    assert seen.reasons[1] == "cylindrical, a gizmo is hexagonal"
    assert seen.rank == pytest.approx(-1.2040, abs=1e-4)  # ln 0.3


def test_a_fixed_colour_speaks_a_little_and_a_fixed_shape_wins_over_the_signatures(
        vocab: Vocabulary) -> None:
    red = type_evidence(_object((40, 30, 10), shape="ring", color="red"), "Widget", vocab)
    assert red.score == 1.0
    assert red.reasons[1:] == ("ring like it", "red like it")
    blue = type_evidence(_object((40, 30, 10), shape="ring", color="blue"), "Widget", vocab)
    assert blue.score == 0.85
    assert blue.reasons[2] == "blue, the widgets known are red"
    both = type_evidence(_object((40, 30, 10), shape="hexagonal", color="blue"), "Widget", vocab)
    assert both.score == 0.255  # 0.3 x 0.85


def test_the_colour_of_a_model_signature_is_no_evidence(vocab: Vocabulary) -> None:
    seen = type_evidence(_object((20, 10, 5), color="red"), "Gizmo", vocab)
    assert seen.score == 1.0 and len(seen.reasons) == 1


def test_a_colour_every_named_example_had_is_evidence_and_mixed_colours_are_none(
        vocab: Vocabulary) -> None:
    sprocket = type_evidence(_object((30, 30, 6), color="green"), "Sprocket", vocab)
    assert sprocket.score == 0.85
    assert sprocket.reasons == ("30 x 30 x 6 mm like a sprocket (30 x 30 x 6 mm, seen)",
                                "green, the sprockets known are blue")
    cog = type_evidence(_object((30, 30, 6), color="red"), "Cog", vocab)
    assert cog.score == 1.0 and len(cog.reasons) == 1


@pytest.mark.parametrize(("shape", "score", "reasons"), [
    ("hexagonal", 0.4, ("no dimensions measured to compare", "hexagonal like it")),
    ("cylindrical", 0.12, ("no dimensions measured to compare",
                           "cylindrical, a gizmo is hexagonal")),
    (None, 0.2, ("no dimensions measured to compare",)),
])
def test_without_dimensions_only_the_shape_speaks_and_never_above_0_4(
        vocab: Vocabulary, shape: str | None, score: float, reasons: tuple[str, ...]) -> None:
    seen = type_evidence(_object(None, shape=shape), "Gizmo", vocab)
    assert seen.score == score and seen.reasons == reasons


def test_a_type_whose_size_is_not_known(vocab: Vocabulary) -> None:
    sized = type_evidence(_object((20, 10, 5)), "Bracket", vocab)
    assert sized.score == 0.2 and sized.reasons == ("nothing known of a bracket's size",)
    unlabelled = type_evidence(_object((20, 10, 5)), "Spacer", vocab)
    assert unlabelled.reasons == ("nothing known of a Spacer's size",)
    unsized = type_evidence(_object(None, shape="hexagonal"), "Bracket", vocab)
    assert unsized.score == 0.2  # a shape the type says nothing of is no evidence either


def test_the_nearest_signature_of_the_type_or_its_subtypes_is_compared(
        vocab: Vocabulary) -> None:
    seen = type_evidence(_object((41, 29, 10)), "Gadget", vocab)
    assert seen.score == 0.983
    assert seen.reasons == ("41 x 29 x 10 mm like a gadget (40 x 30 x 10 mm, seen)",)
    far = type_evidence(_object((61, 49, 20)), "Gadget", vocab)
    assert far.reasons == ("61 x 49 x 20 mm like a gadget (60 x 50 x 20 mm)",)


def test_types_that_all_score_about_0_are_still_ranked_by_how_far_off_they_are(
        vocab: Vocabulary) -> None:
    huge = _object((400, 300, 100))
    ranked = rank_types(huge, vocab, ["Gizmo", "Widget", "Gadget"])
    assert [e.score for e in ranked] == [0.0, 0.0, 0.0]
    assert [e.type for e in ranked] == ["Gadget", "Widget", "Gizmo"]
    assert ranked[0].rank > ranked[1].rank > ranked[2].rank


def test_equal_evidence_is_ranked_by_name(vocab: Vocabulary) -> None:
    ranked = rank_types(_object((100, 100, 100)), vocab, ["Twin", "Alike"])
    assert [(e.type, e.score) for e in ranked] == [("Alike", 1.0), ("Twin", 1.0)]


def test_the_candidates_are_the_leaf_types_of_physical_object(vocab: Vocabulary) -> None:
    assert candidate_types(vocab) == ["Alike", "Bracket", "Cog", "Gizmo", "MiniGadget",
                                      "Pallet", "Spacer", "Sprocket", "Twin", "Widget"]
    ranked = rank_types(_object((20, 10, 5), shape="hexagonal"), vocab)
    assert [e.type for e in ranked][:1] == ["Gizmo"] and len(ranked) == 10


def _with_actions(vocab: Vocabulary) -> Vocabulary:
    parents = {**vocab.parents, "Action": (), "Pick": ("Action",), "Place": ("Action",),
               "Robot": (), "YuMi": ("Robot",), "Gofa": ("Robot",)}

    def pick(name: str, obj: str, robot: str = "YuMi") -> ActionInfo:
        return ActionInfo(name=name, action_class="Pick", actor_types=(robot,), object_type=obj,
                          destination_types=(), skill="pick")
    actions = (pick("pick_gizmo", "Gizmo"), pick("pick_widget", "Widget"),
               pick("pick_bracket", "Bracket"), pick("pick_mini", "MiniGadget"),
               pick("pick_gizmo_gofa", "Gizmo", "Gofa"),
               ActionInfo(name="place_gizmo", action_class="Place", actor_types=("YuMi",),
                          object_type="Gizmo", destination_types=(), skill="place"))
    return replace(vocab, parents=parents, actions=actions, _ancestors={})


def test_the_actions_proposed_are_ranked_by_the_evidence_for_their_object_type(
        vocab: Vocabulary) -> None:
    with_actions = _with_actions(vocab)
    target = _object((24.5, 10, 5))                      # a gizmo 22 % too long
    proposals = closest_actions(with_actions, "Pick", "NewObject", "YuMi", target=target)
    assert [(p.answer, p.evidence, p.score) for p in proposals] == [
        ("pick_gizmo", 0.538, 0.462), ("pick_bracket", 0.2, 0.8), ("pick_widget", 0.0, 1.0),
        ("pick_mini", 0.0, 1.0)]
    assert proposals[0].reason == (
        "skill pick for Gizmo: 24 x 10 x 5 mm, a gizmo is 20 x 10 x 5 mm (long side differs); "
        "evidence 0.54; 3 steps from NewObject in the type tree")
    # the widget and the mini gadget look alike (40 x 30 x 10): the nearer type in the tree first
    assert [p.answer for p in closest_actions(with_actions, "Pick", "NewObject", "YuMi",
                                              limit=2, target=target)] == [
        "pick_gizmo", "pick_bracket"]


def test_without_measurements_the_actions_proposed_go_by_the_type_tree_and_carry_no_evidence(
        vocab: Vocabulary) -> None:
    with_actions = _with_actions(vocab)
    for target in (None, _object(None, shape="hexagonal")):
        proposals = closest_actions(with_actions, "Pick", "Gadget", "YuMi", target=target)
        assert [(p.answer, p.score, p.evidence) for p in proposals] == [
            ("pick_mini", 1.0, None), ("pick_bracket", 2.0, None), ("pick_gizmo", 2.0, None),
            ("pick_widget", 2.0, None)]
        assert proposals[0].reason == ("skill pick for MiniGadget, 1 step from Gadget in the "
                                       "type tree")
    gofa = closest_actions(with_actions, "Pick", "Gadget", "Gofa")
    assert [p.answer for p in gofa] == ["pick_gizmo_gofa"]


def test_the_shapes_a_types_examples_were_seen_with_are_each_like_it(vocab: Vocabulary) -> None:
    ring = type_evidence(_object((30, 30, 6), shape="ring"), "Cog", vocab)
    assert ring.score == 1.0 and ring.reasons[1] == "ring like it"
    hexagonal = type_evidence(_object((30, 30, 6), shape="hexagonal"), "Cog", vocab)
    assert hexagonal.score == 0.3
    assert hexagonal.reasons[1] == "hexagonal, a cog is cylindrical or ring"


def test_types_far_beyond_what_was_measured_are_ranked_though_their_score_is_0(
        vocab: Vocabulary) -> None:
    """A flake 0.1 mm thick against a pallet 150 mm high: 1,500 times, 40 tolerances, whose
    score exp(-40² / 2) is 0 in floating point; its rank is still the (finite) exponent."""
    flake = _object((1190, 790, 0.1))
    ranked = rank_types(flake, vocab, ["Gizmo", "Pallet"])
    assert [(e.type, e.score) for e in ranked] == [("Gizmo", 0.0), ("Pallet", 0.0)]
    # the gizmo is off by 24 tolerances (the short side, 79 times), the pallet by 40
    assert [round(e.rank, 1) for e in ranked] == [-287.2, -804.5]


def test_without_dimensions_a_shape_unlike_the_types_ranks_below_knowing_nothing(
        vocab: Vocabulary) -> None:
    ranked = rank_types(_object(None, shape="cylindrical"), vocab, ["Gizmo", "Bracket"])
    assert [(e.type, e.score) for e in ranked] == [("Bracket", 0.2), ("Gizmo", 0.12)]
    assert [e.rank for e in ranked] == pytest.approx([math.log(0.2), math.log(0.12)])
