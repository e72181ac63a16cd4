"""RGB-D files of a public data set's frames, with the hand-written gold boxes of
``bench/data/*_boxes.json`` (written from the colour images before semmem ran on the frames).

A gold file names its ``development`` and ``test`` frames and holds each frame's ``boxes``;
``write_split`` writes one folder per part, one ``STEM.json`` per frame naming its two PNGs
(copied or written) with the intrinsics and the boxes, and no camera pose (semmem fits it to
the support plane). ``bench/bench_perception.py --real OUT/development`` then scores them.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

DATA = Path(__file__).resolve().parent / "data"

FrameWriter = Callable[[str, Path], tuple[str, str, dict[str, Any]]]
"""Given a frame's stem and the folder to write in: writes (or copies) its colour and depth
PNGs there and returns their names and the frame's intrinsics and depth unit."""


def load_gold(name: str) -> dict[str, Any]:
    """The gold file ``bench/data/NAME``."""
    return dict(json.loads((DATA / name).read_text("utf-8")))


def copy_pair(colour: Path, depth: Path, folder: Path) -> tuple[str, str]:
    """Copy a colour and a depth PNG into ``folder``; their names there.

    Raises:
        SystemExit: either file is missing.
    """
    for path in (colour, depth):
        if not path.exists():
            raise SystemExit(f"expected {path.name} in {path.parent}, found none")
    shutil.copyfile(colour, folder / colour.name)
    shutil.copyfile(depth, folder / depth.name)
    return colour.name, depth.name


def write_split(gold: dict[str, Any], out: Path, write_frame: FrameWriter,
                source: str) -> list[Path]:
    """Write every gold frame's RGB-D files under ``out/development`` and ``out/test``.

    Args:
        gold: a gold file (``load_gold``).
        out: the folder to write in.
        write_frame: writes one frame's PNGs (see ``FrameWriter``).
        source: where the frames come from, prefixed to each frame's stem in its JSON.

    Returns:
        The JSON files written.
    """
    written = []
    for part in ("development", "test"):
        folder = out / part
        folder.mkdir(parents=True, exist_ok=True)
        for stem in gold[part]:
            colour, depth, meta = write_frame(stem, folder)
            target = folder / f"{stem}.json"
            target.write_text(json.dumps({**meta, "color": colour, "depth": depth,
                                          "source": f"{source}/{stem}",
                                          "boxes": gold["frames"][stem]}, indent=1),
                              encoding="utf-8")
            written.append(target)
    return written


def main(convert: Callable[[Path, Path], list[Path]], usage: str | None) -> None:
    """The command line of a converter: ``SOURCE_DIR OUT_DIR``; prints the JSON files."""
    import sys

    if len(sys.argv) != 3:
        sys.exit(usage)
    for path in convert(Path(sys.argv[1]), Path(sys.argv[2])):
        print(path)
