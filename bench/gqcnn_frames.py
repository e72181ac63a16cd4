"""Convert the PrimeSense frames in BerkeleyAutomation/gqcnn's ``data/examples`` to semmem's
RGB-D files, with the hand-written gold boxes of ``bench/data/gqcnn_primesense_boxes.json``.

    python bench/gqcnn_frames.py GQCNN_DIR OUT_DIR

GQCNN_DIR is a checkout of the repository: ``data/examples/clutter/primesense`` and
``data/examples/single_object/primesense`` hold ``color_N.png`` and ``depth_N.npy`` (float
metres, 480 x 640 x 1), ``data/calib/primesense/primesense.intr`` the intrinsics (JSON with
``_fx``, ``_fy``, ``_cx``, ``_cy``, ``_width``, ``_height``). The depth is written as a 16-bit
PNG in 0.1 mm steps. OUT_DIR receives ``development/`` and ``test/`` (``bench/gold_frames.py``);
no camera pose is written (semmem fits it to the board, as a user without calibration would).
Then ``bench/bench_perception.py --real OUT_DIR/test`` scores them.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path
from typing import Any

import numpy as np
from gold_frames import load_gold, main, write_split

DEPTH_SCALE = 0.0001
"""Metres per unit of the written depth PNGs."""

FOLDERS = {"clutter": "clutter/primesense", "single": "single_object/primesense"}
"""Stem prefix -> folder under data/examples."""


def convert(src: Path, out: Path) -> list[Path]:
    """Write the RGB-D files of every gold frame found in ``src``; return the JSON files."""
    import cv2

    intr = json.loads((src / "data/calib/primesense/primesense.intr").read_text("utf-8"))
    meta = {"width": int(intr["_width"]), "height": int(intr["_height"]),
            "fx": float(intr["_fx"]), "fy": float(intr["_fy"]),
            "cx": float(intr["_cx"]), "cy": float(intr["_cy"]), "depth_scale": DEPTH_SCALE}

    def write_frame(stem: str, folder: Path) -> tuple[str, str, dict[str, Any]]:
        kind, number = stem.rsplit("_", 1)
        base = src / "data/examples" / FOLDERS[kind]
        colour, depth = base / f"color_{number}.png", base / f"depth_{number}.npy"
        for path in (colour, depth):
            if not path.exists():
                sys.exit(f"expected {path.name} in {base}, found none")
        metres = np.load(depth).reshape(meta["height"], meta["width"])
        units = np.where(np.isfinite(metres) & (metres > 0), metres / DEPTH_SCALE, 0.0)
        cv2.imwrite(str(folder / f"{stem}-depth.png"), np.round(units).astype(np.uint16))
        shutil.copyfile(colour, folder / f"{stem}-color.png")
        return f"{stem}-color.png", f"{stem}-depth.png", meta

    return write_split(load_gold("gqcnn_primesense_boxes.json"), out, write_frame,
                       "BerkeleyAutomation/gqcnn data/examples")


if __name__ == "__main__":
    main(convert, __doc__)
