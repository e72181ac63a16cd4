"""Convert the RGB-D frames of NVlabs/UnseenObjectClustering's ``data/demo`` to semmem's RGB-D
files, with the hand-written gold boxes of ``bench/data/ucn_demo_boxes.json``.

    python bench/ucn_frames.py SRC_DIR OUT_DIR

SRC_DIR holds ``NNNNNN-color.png``, ``NNNNNN-depth.png`` (16-bit, millimetres) and
``camera_params.json`` (``fx``, ``fy``, ``x_offset``, ``y_offset``, ``img_width``,
``img_height``). OUT_DIR receives ``development/`` and ``test/``, one ``NNNNNN.json`` per frame
naming the two PNGs (copied) and carrying the frame's gold ``boxes``; no camera pose (semmem fits
it to the support plane). Then ``bench/bench_perception.py --real OUT_DIR/development`` scores
them.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

GOLD = Path(__file__).resolve().parent / "data" / "ucn_demo_boxes.json"


def convert(src: Path, out: Path) -> list[Path]:
    """Write the RGB-D files of every gold frame found in ``src``; return the JSON files."""
    gold = json.loads(GOLD.read_text("utf-8"))
    params = json.loads((src / "camera_params.json").read_text("utf-8"))
    written = []
    for part in ("development", "test"):
        folder = out / part
        folder.mkdir(parents=True, exist_ok=True)
        for stem in gold[part]:
            colour, depth = src / f"{stem}-color.png", src / f"{stem}-depth.png"
            if not colour.exists() or not depth.exists():
                sys.exit(f"expected {colour.name} and {depth.name} in {src}, found none")
            shutil.copyfile(colour, folder / colour.name)
            shutil.copyfile(depth, folder / depth.name)
            meta = {"width": int(params["img_width"]), "height": int(params["img_height"]),
                    "fx": float(params["fx"]), "fy": float(params["fy"]),
                    "cx": float(params["x_offset"]), "cy": float(params["y_offset"]),
                    "depth_scale": 0.001, "color": colour.name, "depth": depth.name,
                    "source": f"NVlabs/UnseenObjectClustering data/demo/{stem}",
                    "boxes": gold["frames"][stem]}
            target = folder / f"{stem}.json"
            target.write_text(json.dumps(meta, indent=1), encoding="utf-8")
            written.append(target)
    return written


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    for path in convert(Path(sys.argv[1]), Path(sys.argv[2])):
        print(path)
