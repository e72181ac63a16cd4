"""``semmem show``'s figures, read back from the SVG as text: the shipped ontology (figure
(a)), the Experiment 1 scene (figure (b)) and the Experiment 3 learning episode (figure (c))
hold every action individual, skill, has-property and instance-of link of the paper's
figures, and no label covers another (checked on Graphviz's layout coordinates).

The expected links are written out here from ontology/base.owl and the scene files, not
read from the code under test."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import ClassVar

import pytest

from semmem.api import Memory
from semmem.errors import BadInputError, UnknownTermError
from semmem.figures.build import build_figure
from semmem.figures.dot import Layout, dot_source, render
from semmem.figures.model import Figure, Node, Row
from semmem.figures.options import FigureOptions
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import parse_scene_text
from semmem.memory.validation import Validator
from tests.conftest import SCENES
from tests.figures.svg import read_svg

needs_dot = pytest.mark.skipif(shutil.which("dot") is None,
                               reason="Graphviz's dot is not installed (scripts/setup.sh "
                                      "installs the system package 'graphviz')")

# the action individuals of ontology/base.owl: (robot type, object type, skill, destination)
ACTIONS = {
    "pick_nut": ("YuMi", "Nut", "pick", None), "pick_screw": ("YuMi", "Screw", "pick", None),
    "pick_bolt": ("YuMi", "Bolt", "pick", None), "pick_clip": ("YuMi", "Clip", "pick", None),
    "pick_washer": ("YuMi", "Washer", "pick", None),
    "place_in_container": ("YuMi", "Part", "place", "Container"),
    "place_part": ("YuMi", "Part", "place", "PhysicalObject"),
}
# the 'some' has-restrictions of ontology/base.owl: type -> (has-property, the quality)
HAS_LINKS = {("Part", "has colour", "Color"), ("Part", "has size", "Size"),
             ("Part", "has shape", "Shape"), ("Container", "has colour", "Color"),
             ("Container", "has shape", "Shape"), ("PhysicalObject", "has pose", "Pose"),
             ("PhysicalObject", "has dimensions", "Dimensions"), ("Robot", "has pose", "Pose")}
# its 'value' has-restrictions
HAS_VALUES = {"Nut": "has shape = hexagonal", "Screw": "has shape = cylindrical",
              "Bolt": "has shape = cylindrical", "Washer": "has shape = ring",
              "Box": "has shape = rectangular", "Tray": "has shape = rectangular"}
IS_LINKS = {("Part", "Nut"), ("Part", "Screw"), ("Part", "Bolt"), ("Part", "Clip"),
            ("Part", "Washer"), ("Container", "Box"), ("Container", "Tray"),
            ("Container", "Bin"), ("PhysicalObject", "Part"), ("PhysicalObject", "Container"),
            ("Robot", "YuMi")}


def draw(store: EmbeddedStore, tmp_path: Path, name: str, **options: object
         ) -> tuple[Figure, Layout, Path, Path]:
    figure = build_figure(store, FigureOptions.parse(**options))  # type: ignore[arg-type]
    layout, files = render(figure, ["svg", "png"])
    svg, png = tmp_path / f"{name}.svg", tmp_path / f"{name}.png"
    svg.write_bytes(files["svg"])
    png.write_bytes(files["png"])
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return figure, layout, svg, png


def check_prior(svg: Path) -> None:
    pic = read_svg(svg.read_bytes())
    for action, (robot, obj, skill, destination) in ACTIONS.items():
        node = f"action:{action}"
        assert action in pic.boxes[node], pic.boxes.get(node)
        assert (f"type:{robot}", node, "actor") in pic.links
        assert (f"type:{obj}", node, "object") in pic.links
        assert (node, f"skill:{skill}", "skill") in pic.links
        assert skill in pic.boxes[f"skill:{skill}"]
        if destination is not None:
            assert (f"type:{destination}", node, "destination") in pic.links
    for cls, prop, quality in HAS_LINKS:
        assert (f"type:{cls}", f"quality:{quality}", prop) in pic.links, (cls, prop)
    for cls, text in HAS_VALUES.items():
        assert text in pic.boxes[f"type:{cls}"], pic.box_text(f"type:{cls}")
    for parent, child in IS_LINKS:
        assert (f"type:{parent}", f"type:{child}", "is") in pic.links
    assert "dimensions 15 x 13 x 6 mm" in pic.boxes["type:Nut"]  # the nut model's signature
    assert any("green" in t and "#2d9b37" in t for t in pic.boxes["quality:Color"])
    assert "small: largest extent under 35 mm" in pic.boxes["quality:Size"]


@needs_dot
def test_the_shipped_ontology_figure_holds_every_action_skill_and_has_property(
        store: EmbeddedStore, tmp_path: Path) -> None:
    _, layout, svg, _ = draw(store, tmp_path, "prior", view="prior")
    check_prior(svg)
    assert layout.overlaps() == []
    # and the store's own knowledge, whatever it holds: every action and its skill
    pic = read_svg(svg.read_bytes())
    for action in store.vocabulary().actions:
        assert action.name in pic.texts and action.skill in pic.texts


@needs_dot
def test_the_experiment1_scene_figure_holds_instance_of_values_pose_and_relations(
        demo_store: EmbeddedStore, tmp_path: Path) -> None:
    _, layout, svg, _ = draw(demo_store, tmp_path, "scene", view="scene")
    pic = read_svg(svg.read_bytes())
    for name, cls in (("nut_1", "Nut"), ("screw_1", "Screw"), ("box_1", "Box"),
                      ("yumi_1", "YuMi")):
        assert (f"type:{cls}", f"obj:{name}", "instance-of") in pic.links, name
    assert pic.boxes["obj:nut_1"][:3] == ["nut_1", "green", "small"]
    assert "at (0.36, 0.10, 0.00) m, yaw 17\u00b0" in pic.boxes["obj:nut_1"]  # 0.3 rad
    assert "blue" in pic.boxes["obj:screw_1"] and "gray" in pic.boxes["obj:box_1"]
    # by hand from experiment1.yaml: the nut's and the screw's footprints lie 49 mm from the
    # box's (next to: at most 60 mm); the nut and the screw 190 mm apart (not next to)
    relations = {frozenset((a, b)) for a, b, label in pic.links if label == "next to"}
    assert relations == {frozenset(("obj:nut_1", "obj:box_1")),
                         frozenset(("obj:screw_1", "obj:box_1"))}
    assert ("type:Part", "type:Nut", "is") in pic.links
    assert layout.overlaps() == []


@needs_dot
def test_the_experiment3_learning_episode_is_marked_on_prior_and_scene(
        tmp_path: Path) -> None:
    with Memory.open(tmp_path / "memory.sqlite3") as memory:
        result = memory.run("YuMi, pick the new object!", scene=SCENES / "experiment3.yaml",
                            simulate=False, answers=["sprocket is a part", "pick_nut"])
        assert result.status == "done"
        store = memory.store
        figure, layout, svg, _ = draw(store, tmp_path, "episode", episode="last")  # type: ignore[arg-type]
    check_prior(svg)
    pic = read_svg(svg.read_bytes())
    episode = pic.box_text("episode")
    for text in ("\u201cYuMi, pick the new object!\u201d", "status: done",
                 "frame: YuMi: pick NewObject", "candidates: new_obj_1",
                 "answered: sprocket is a part", "answered: pick_nut",
                 "chose: pick_sprocket on new_obj_1 (planned, not executed)",
                 "learned: new type Sprocket ('sprocket'), a kind of Part"):
        assert text in episode, (text, episode)
    assert pic.boxes["type:Sprocket"][:2] == ["Sprocket", "learned"]
    assert pic.boxes["action:pick_sprocket"][:2] == ["pick_sprocket", "learned"]
    assert pic.boxes["obj:new_obj_1"][:2] == ["new_obj_1", "chosen"]
    assert ("type:Part", "type:Sprocket", "is") in pic.links
    assert ("type:Sprocket", "obj:new_obj_1", "instance-of") in pic.links
    assert ("type:Sprocket", "action:pick_sprocket", "object") in pic.links
    assert ("action:pick_sprocket", "skill:pick", "skill") in pic.links
    learned = {(e.source, e.target) for e in figure.edges if e.mark == "learned"}
    assert {("type:Sprocket", "type:Part"), ("obj:new_obj_1", "type:Sprocket"),
            ("action:pick_sprocket", "type:Sprocket")} <= learned
    assert figure.nodes["skill:pick"].mark == "used"
    assert layout.overlaps() == []


@needs_dot
def test_a_thousand_objects_are_grouped_by_type_and_stay_readable(
        store: EmbeddedStore, validator: Validator, tmp_path: Path) -> None:
    kinds = [("Nut", "green", 0.015), ("Screw", "blue", 0.026), ("Washer", "gray", 0.016),
             ("Clip", "red", 0.025)]
    lines = []
    for i in range(1000):
        cls, colour, size = kinds[i % 4]
        x, y = 0.25 + 0.012 * (i % 40), -0.3 + 0.024 * (i // 40)
        lines.append(f"  - {{type: {cls}, color: {colour}, position: [{x:.3f}, {y:.3f}, 0.004],"
                     f" dimensions: [{size}, 0.01, 0.006]}}")
    load_scene(store, parse_scene_text("objects:\n" + "\n".join(lines) + "\n"), validator)
    _figure, layout, svg, _ = draw(store, tmp_path, "thousand")
    pic = read_svg(svg.read_bytes())
    assert "Nut \u00d7250" in pic.boxes["group:Nut"]
    assert "colours: green 250" in pic.boxes["group:Nut"]
    assert ("type:Nut", "group:Nut", "instance-of \u00d7250") in pic.links
    assert not any(k.startswith("obj:nut_") for k in pic.boxes)
    assert any("1,000 scene objects: 0 drawn one by one, 1,000 grouped by type into 4 boxes"
               in t for t in pic.texts)
    assert layout.overlaps() == []


@needs_dot
def test_focus_depth_and_limit(demo_store: EmbeddedStore, tmp_path: Path) -> None:
    figure = build_figure(demo_store, FigureOptions.parse(focus="nut"))
    kinds = {n.id for n in figure.nodes.values()}
    assert {"type:Nut", "type:Part", "type:PhysicalObject", "action:pick_nut",
            "obj:nut_1"} <= kinds
    assert "type:Screw" not in kinds and "obj:screw_1" not in kinds
    assert "action:place_part" in kinds  # places any part: a nut too
    shallow = build_figure(demo_store, FigureOptions.parse(view="prior", depth=1))
    assert "type:Part" in shallow.nodes and "type:Nut" not in shallow.nodes
    grouped = build_figure(demo_store, FigureOptions.parse(view="scene", limit=2))
    assert "group:Nut" in grouped.nodes and "obj:nut_1" not in grouped.nodes
    with pytest.raises(UnknownTermError, match="unknown type 'nutt'"):
        build_figure(demo_store, FigureOptions.parse(focus="nutt"))
    with pytest.raises(BadInputError, match="no episode 'ep_x' in the history"):
        build_figure(demo_store, FigureOptions.parse(episode="ep_x"))
    with pytest.raises(BadInputError, match="history holds no instruction"):
        build_figure(demo_store, FigureOptions.parse(episode="last"))


def test_options_are_checked() -> None:
    with pytest.raises(BadInputError, match="expected values from color, size"):
        FigureOptions.parse(values="weight")
    with pytest.raises(BadInputError, match="expected a depth of 0 to 50"):
        FigureOptions.parse(depth=-1)
    with pytest.raises(BadInputError, match="expected a limit of 0 to 500"):
        FigureOptions.parse(limit=100000)
    with pytest.raises(BadInputError, match="expected a view prior, scene, all"):
        FigureOptions.parse(view="everything")
    assert FigureOptions.parse(values="none").values == ()
    options = FigureOptions.parse(view="scene", focus="Nut", depth=2, limit=5)
    assert FigureOptions.parse(**_from_query(options.query())) == options


def _from_query(query: dict[str, str]) -> dict[str, object]:
    return {"view": query["view"], "focus": query.get("type"),
            "depth": int(query["depth"]) if "depth" in query else None,
            "episode": query.get("episode"), "limit": int(query["limit"]),
            "values": query["values"], "actions": query["actions"] == "true"}


@needs_dot
def test_markup_in_a_label_is_drawn_as_its_characters(tmp_path: Path) -> None:
    figure = Figure(title="a <b>title</b> & more")
    figure.add_node(Node("obj:x", "individual", "x", [Row('<script>alert("x")</script>')]))
    source = dot_source(figure)
    assert "<script>" not in source and "&lt;script&gt;" in source
    _, files = render(figure, ["svg"])
    pic = read_svg(files["svg"])
    assert '<script>alert("x")</script>' in pic.boxes["obj:x"]
    assert b"<script>" not in files["svg"]


def test_the_overlap_check_finds_texts_that_cover_each_other() -> None:
    def text(x: float, y: float, words: str) -> dict[str, object]:
        return {"op": "T", "pt": [x, y], "align": "c", "width": 60.0, "text": words}

    data = {"bb": "0,0,400,200", "objects": [
        {"name": "a", "pos": "100,100", "width": "1", "height": "0.5",
         "_ldraw_": [{"op": "F", "size": 12.0}, text(100, 100, "first")]},
        {"name": "b", "pos": "300,100", "width": "1", "height": "0.5",
         "_ldraw_": [text(300, 100, "far away")]}],
        "edges": [{"_gvid": 0, "id": "edge0:is", "_ldraw_": [text(120, 104, "covering")]},
                  {"_gvid": 1, "id": "edge1:is", "_ldraw_": [text(200, 30, "alone")]}]}
    layout = Layout.from_json(data)
    found = layout.overlaps()
    assert any("'first' (a) covers 'covering'" in f for f in found)
    assert any("edge label 'covering' (edge:edge0:is) covers node a" in f for f in found)
    assert not any("alone" in f or "far away" in f for f in found)
    assert layout.crowded_edges() == {0}


@needs_dot
def test_labels_that_overlap_are_laid_out_again_in_boxes_of_their_own(
        store: EmbeddedStore) -> None:
    from semmem.figures.dot import _run_dot, dot_program

    figure = build_figure(store, FigureOptions.parse(view="prior"))
    first = _run_dot(dot_program(), dot_source(figure), ())
    if not first.overlaps():
        pytest.skip("this Graphviz lays the shipped prior out without overlapping labels at "
                    "once (2.43 does not): nothing to lay out again")
    layout, _ = render(figure)
    assert layout.overlaps() == []


def test_levels_of_a_tree_with_equivalent_classes_end() -> None:
    from semmem.figures.prior import levels

    class Tree:  # two named equivalents are each other's parents (HermiT's classification)
        parents: ClassVar[dict[str, tuple[str, ...]]] = {
            "PhysicalObject": (), "Part": ("PhysicalObject",), "Gizmo": ("Part", "Gadget"),
            "Gadget": ("Gizmo",), "RingA": ("RingB",), "RingB": ("RingA",)}

        def children(self, cls: str) -> list[str]:
            return sorted(c for c, ps in self.parents.items() if cls in ps)

    found = levels(Tree(), set(Tree.parents))  # type: ignore[arg-type]
    assert found == {"PhysicalObject": 0, "Part": 1, "Gizmo": 2, "Gadget": 3, "RingA": 0,
                     "RingB": 0}


def test_without_graphviz_the_page_gets_the_figure_unplaced_and_show_says_what_to_install(
        demo_store: EmbeddedStore, monkeypatch: pytest.MonkeyPatch) -> None:
    import json

    from semmem.errors import MissingProgramError
    from semmem.figures import dot
    from semmem.service.figures import _render

    monkeypatch.setattr(dot.shutil, "which", lambda name: None)
    figure = build_figure(demo_store, FigureOptions.parse())
    data, _ = _render(figure, "json", {"green": "#2D9B37"}, frozenset())
    page = json.loads(data)
    assert page["laid_out"] is False and page["size"] is None
    assert not any("x" in n for n in page["nodes"])  # the page lays it out itself
    assert {"obj:nut_1", "type:Nut", "action:pick_nut"} <= {n["id"] for n in page["nodes"]}
    with pytest.raises(MissingProgramError, match="needs the program 'dot'") as caught:
        render(figure, ["svg"])
    assert "apt-get install graphviz" in str(caught.value)
