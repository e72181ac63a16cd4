"""Where semmem may make a new file: anywhere but among devices.

``/dev`` (and every folder under it but ``/dev/shm``, the shared-memory file system meant for
files) holds device nodes; a file made there (a memory's lock beside ``/dev/full``, an export
renamed over ``/dev/null``) would be seen by every program of the machine. So an output, a
memory, its lock and its ontology file are refused there before anything is made.
"""

from __future__ import annotations

import os
from pathlib import Path

from semmem.errors import BadInputError

DEVICE_FOLDERS = (Path("/dev"),)
"""Folders whose files are device nodes, not files."""
FILE_FOLDERS_AMONG_DEVICES = (Path("/dev/shm"),)
"""Folders under ``DEVICE_FOLDERS`` that hold ordinary files."""


def among_devices(folder: str | Path) -> bool:
    """Whether ``folder`` (symbolic links resolved) is ``/dev`` or a folder under it that is
    not meant for files (``/dev/shm`` is)."""
    real = Path(os.path.realpath(folder))
    for allowed in FILE_FOLDERS_AMONG_DEVICES:
        if real == allowed or allowed in real.parents:
            return False
    return any(real == d or d in real.parents for d in DEVICE_FOLDERS)


def refuse_among_devices(path: str | Path, what: str) -> None:
    """Refuse to make ``path`` (a file that does not exist yet) when its folder holds devices.

    Raises:
        BadInputError: the folder of ``path`` is ``/dev`` or under it (but ``/dev/shm``).
    """
    folder = Path(os.path.realpath(path)).parent
    if among_devices(folder):
        raise BadInputError(f"cannot make the {what} {str(path)!r}: {str(folder)!r} holds "
                            "devices, and semmem makes no file there",
                            hint="give a path in an ordinary folder (or an existing device "
                                 "such as /dev/null to write to)")
