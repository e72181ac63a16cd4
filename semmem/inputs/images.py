"""Images of RGB-D frames (PNG, JPEG), read and checked before a decoder allocates anything.

The bytes are read through ``semmem.inputs.reading`` (size bounded, FIFOs waited for a while,
devices, folders and sockets refused), and the header's width and height are read from the
bytes themselves (PNG's IHDR chunk, JPEG's start-of-frame segment): an image that claims more
than ``MAX_IMAGE_PIXELS`` pixels, none, or that is neither PNG nor JPEG is refused before it
is decoded (a PNG of a few kilobytes may claim 65,535 x 65,535 pixels: 17 GB decoded).
Decoding is the caller's (OpenCV, in ``semmem.perception.io``).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

from semmem.errors import BadInputError, LimitError
from semmem.inputs.limits import MAX_IMAGE_BYTES, MAX_IMAGE_PIXELS
from semmem.inputs.reading import file_kind, read_input

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
JPEG_START = b"\xff\xd8"
_JPEG_FRAMES = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}


@dataclass(frozen=True)
class ImageHeader:
    """What an image's header claims."""

    format: str
    width: int
    height: int


def read_image(path: str | Path, what: str = "image") -> tuple[bytes, ImageHeader]:
    """The bytes of the image ``path`` and its checked header.

    Raises:
        BadInputError: missing, a folder, a device, a socket, a FIFO nobody writes to; not a
            PNG or JPEG image, or one whose header claims no pixels.
        LimitError: larger than ``MAX_IMAGE_BYTES``, or more than ``MAX_IMAGE_PIXELS``.
        FileSystemError: permissions or I/O, diagnosed.
    """
    file_kind(path, what)
    data = read_input(path, what, MAX_IMAGE_BYTES)
    return data, check_image_header(data, str(path), what)


def check_image_header(data: bytes, name: str, what: str = "image") -> ImageHeader:
    """The format, width and height the bytes' header claims, checked.

    Raises:
        BadInputError, LimitError: see ``read_image``.
    """
    if data.startswith(PNG_SIGNATURE):
        header = _png(data, name, what)
    elif data.startswith(JPEG_START):
        header = _jpeg(data, name, what)
    else:
        raise BadInputError(f"cannot read {what} {name!r}: it is not a PNG or JPEG image "
                            f"(it starts with {data[:8]!r})", hint="give a PNG (a depth "
                            "image: 16-bit PNG) or a JPEG")
    if header.width == 0 or header.height == 0:
        raise BadInputError(f"cannot read {what} {name!r}: its {header.format} header claims "
                            f"{header.width} x {header.height} pixels")
    if header.width * header.height > MAX_IMAGE_PIXELS:
        raise LimitError(f"cannot read {what} {name!r}: its {header.format} header claims "
                         f"{header.width:,} x {header.height:,} pixels; at most "
                         f"{MAX_IMAGE_PIXELS:,} are read", hint="scale it down")
    return header


def _png(data: bytes, name: str, what: str) -> ImageHeader:
    if len(data) < 33 or data[12:16] != b"IHDR":
        raise BadInputError(f"cannot read {what} {name!r}: a PNG image without its header "
                            "chunk (IHDR)", hint="check that it is a whole PNG file")
    width, height = struct.unpack(">II", data[16:24])
    return ImageHeader("PNG", width, height)


def _jpeg(data: bytes, name: str, what: str) -> ImageHeader:
    offset = 2
    while offset + 4 <= len(data):
        if data[offset] != 0xFF:
            break
        marker = data[offset + 1]
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7 or marker == 0xFF:
            offset += 1 if marker == 0xFF else 2
            continue
        length = struct.unpack(">H", data[offset + 2:offset + 4])[0]
        if marker in _JPEG_FRAMES and offset + 9 <= len(data):
            height, width = struct.unpack(">HH", data[offset + 5:offset + 9])
            return ImageHeader("JPEG", width, height)
        if marker in (0xD9, 0xDA) or length < 2:
            break
        offset += 2 + length
    raise BadInputError(f"cannot read {what} {name!r}: a JPEG image without a frame header "
                        "(SOF) before its data", hint="check that it is a whole JPEG file")
