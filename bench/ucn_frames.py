"""Convert the RGB-D frames of NVlabs/UnseenObjectClustering's ``data/demo`` to semmem's RGB-D
files, with the hand-written gold boxes of ``bench/data/ucn_demo_boxes.json``.

    python bench/ucn_frames.py SRC_DIR OUT_DIR

SRC_DIR holds ``NNNNNN-color.png``, ``NNNNNN-depth.png`` (16-bit, millimetres) and
``camera_params.json`` (``fx``, ``fy``, ``x_offset``, ``y_offset``, ``img_width``,
``img_height``). OUT_DIR receives ``development/`` and ``test/`` (``bench/gold_frames.py``).
Then ``bench/bench_perception.py --real OUT_DIR/development`` scores them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from gold_frames import copy_pair, load_gold, main, write_split


def convert(src: Path, out: Path) -> list[Path]:
    """Write the RGB-D files of every gold frame found in ``src``; return the JSON files."""
    params = json.loads((src / "camera_params.json").read_text("utf-8"))
    meta = {"width": int(params["img_width"]), "height": int(params["img_height"]),
            "fx": float(params["fx"]), "fy": float(params["fy"]),
            "cx": float(params["x_offset"]), "cy": float(params["y_offset"]),
            "depth_scale": 0.001}

    def write_frame(stem: str, folder: Path) -> tuple[str, str, dict[str, Any]]:
        colour, depth = copy_pair(src / f"{stem}-color.png", src / f"{stem}-depth.png", folder)
        return colour, depth, meta

    return write_split(load_gold("ucn_demo_boxes.json"), out, write_frame,
                       "NVlabs/UnseenObjectClustering data/demo")


if __name__ == "__main__":
    main(convert, __doc__)
