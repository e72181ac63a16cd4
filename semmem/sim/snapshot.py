"""PNG images of the cell: one small render from a fixed viewpoint, written without extra packages.

The camera looks at the table from in front of and above the robot. Rendering uses PyBullet's
TinyRenderer (about 145 ms for 640 × 480 on these machines), so the default image is small and
is rendered only when asked for.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

EYE = (0.85, 0.0, 0.55)
TARGET = (0.32, 0.0, 0.02)
FOV_DEG = 50.0


def png_bytes(rgb: np.ndarray) -> bytes:
    """An 8-bit RGB image (height × width × 3) encoded as PNG."""
    image = np.ascontiguousarray(rgb, dtype=np.uint8)
    height, width = image.shape[:2]
    raw = b"".join(b"\x00" + image[row].tobytes() for row in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
        )

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(raw, 6))
        + chunk(b"IEND", b"")
    )


def render(client_id: int, *, width: int = 320, height: int = 240) -> np.ndarray:
    """Render the cell: an RGB array (height × width × 3, uint8)."""
    import pybullet as p

    view = p.computeViewMatrix(EYE, TARGET, (0.0, 0.0, 1.0), physicsClientId=client_id)
    projection = p.computeProjectionMatrixFOV(
        FOV_DEG, width / height, 0.05, 5.0, physicsClientId=client_id
    )
    _, _, rgba, _, _ = p.getCameraImage(
        width, height, view, projection, renderer=p.ER_TINY_RENDERER, physicsClientId=client_id
    )
    return np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[:, :, :3]


def write_snapshot(client_id: int, path: Path, *, width: int = 320, height: int = 240) -> None:
    """Render the cell and write it to ``path`` as PNG (through the output layer)."""
    from semmem.outputs import write_output

    write_output(path, png_bytes(render(client_id, width=width, height=height)),
                 what="snapshot")
