"""``semmem show`` on the command line: several formats of one layout, the views, an
episode, the focus options, what it refuses, and the same picture from a running service."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tests.cli.test_cli import invoke
from tests.conftest import SCENES
from tests.figures.svg import read_svg

pytestmark = pytest.mark.skipif(shutil.which("dot") is None,
                                reason="Graphviz's dot is not installed (scripts/setup.sh "
                                       "installs the system package 'graphviz')")


@pytest.fixture
def memory(tmp_path: Path) -> Path:
    path = tmp_path / "mem.sqlite3"
    answers = tmp_path / "answers.txt"
    answers.write_text("sprocket is a part\npick_nut\n")
    code, _, err = invoke("run", "YuMi, pick the new object!", "--no-sim", "--scene",
                          str(SCENES / "experiment3.yaml"), "--answers", str(answers),
                          "--memory", str(path))
    assert code == 0, err
    return path


def test_one_layout_in_several_formats_and_the_views(memory: Path, tmp_path: Path) -> None:
    svg, png, pdf = (tmp_path / f"k.{s}" for s in ("svg", "png", "pdf"))
    code, out, err = invoke("show", "-o", str(svg), "-o", str(png), "-o", str(pdf),
                            "--memory", str(memory))
    assert code == 0, err
    assert out.splitlines() == [f"wrote {svg}", f"wrote {png}", f"wrote {pdf}"]
    assert png.read_bytes()[:4] == b"\x89PNG" and pdf.read_bytes()[:4] == b"%PDF"
    both = read_svg(svg.read_bytes())
    assert "obj:new_obj_1" in both.boxes and "action:pick_sprocket" in both.boxes
    code, _, err = invoke("show", "--view", "prior", "-o", str(svg), "--memory", str(memory))
    assert code == 0, err
    prior = read_svg(svg.read_bytes())
    assert "action:pick_sprocket" in prior.boxes and "obj:new_obj_1" not in prior.boxes
    code, _, err = invoke("show", "--view", "scene", "--values", "dimensions", "-o", str(svg),
                          "--memory", str(memory))
    assert code == 0, err
    scene = read_svg(svg.read_bytes())
    assert "action:pick_sprocket" not in scene.boxes
    assert scene.boxes["obj:new_obj_1"] == ["new_obj_1", "28 x 28 x 12 mm",
                                            "\u201corange toothed disc\u201d"]


def test_the_last_episode_and_a_focus(memory: Path, tmp_path: Path) -> None:
    out = tmp_path / "e.svg"
    code, _, err = invoke("show", "--episode", "last", "-o", str(out), "--memory", str(memory))
    assert code == 0, err
    assert "candidates: new_obj_1" in read_svg(out.read_bytes()).box_text("episode")
    code, _, err = invoke("show", "--type", "sprocket", "--view", "prior", "-o", str(out),
                          "--memory", str(memory))
    assert code == 0, err
    focused = read_svg(out.read_bytes())
    assert {"type:Sprocket", "type:Part", "action:pick_sprocket"} <= set(focused.boxes)
    assert "type:Nut" not in focused.boxes


@pytest.mark.parametrize(("args", "message"), [
    (("-o", "k.gif"), "expected a .svg, .png or .pdf file"),
    (("-o", "a.svg", "-o", "b.png", "--format", "pdf"), "--format names the format of one"),
    (("--type", "sprockett"), "unknown type 'sprockett'"),
    (("--episode", "ep_none"), "no episode 'ep_none' in the history"),
    (("--depth", "-2"), "expected a depth of 0 to 50"),
    (("--limit", "501"), "expected a limit of 0 to 500"),
    (("--values", "mass"), "expected values from color, size, shape, pose, dimensions"),
])
def test_bad_options_are_refused_and_nothing_is_written(
        memory: Path, tmp_path: Path, args: tuple[str, ...], message: str) -> None:
    paths = [str(tmp_path / a) if a.endswith((".svg", ".png", ".gif")) else a for a in args]
    if "-o" not in args:
        paths += ["-o", str(tmp_path / "k.svg")]
    code, _, err = invoke("show", *paths, "--memory", str(memory))
    assert code == 2 and message in err, err
    assert not any(p.suffix in (".svg", ".png", ".gif", ".pdf") for p in tmp_path.iterdir())


def test_the_picture_from_a_running_service(tmp_path: Path) -> None:
    pytest.importorskip("fastapi", reason="the service needs the 'serve' extra")
    from tests.service.conftest import start_service

    srv = start_service(tmp_path)
    try:
        status, _, _ = srv.request("PUT", "/scene", raw=(SCENES / "experiment1.yaml").read_bytes(),
                                   headers={"Content-Type": "application/yaml"})
        assert status == 200
        out = tmp_path / "remote.svg"
        code, _, err = invoke("show", "--server", srv.url, "--view", "scene", "-o", str(out))
        assert code == 0, err
        pic = read_svg(out.read_bytes())
        assert ("type:Nut", "obj:nut_1", "instance-of") in pic.links
    finally:
        srv.stop()
