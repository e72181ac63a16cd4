"""The heavy packages perception needs, imported on first use, and their console output.

``require("open3d")`` returns the module, or raises ``MissingDependencyError`` naming the
``perception`` extra to install, so that a missing package never degrades silently. Open3D
prints its warnings from C++ on standard output; ``require`` turns them down to errors, and
``native_stdout_to_stderr`` sends whatever native code prints meanwhile to standard error, so
that ``semmem perceive > scene.yaml`` and ``--json`` stay clean.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from types import ModuleType

from semmem.errors import MissingDependencyError
from semmem.noise import quiet_import

_PACKAGES = {"cv2": "opencv-python-headless", "open3d": "open3d", "pybullet": "pybullet",
             "scipy": "scipy", "scipy.spatial": "scipy", "scipy.optimize": "scipy",
             "torch": "torch"}


def require(module: str) -> ModuleType:
    """Import ``module``, or raise ``MissingDependencyError`` naming its package and extra.

    Args:
        module: ``cv2``, ``open3d``, ``pybullet``, ``scipy.spatial``, ``torch``, …

    Raises:
        MissingDependencyError: the module cannot be imported.
    """
    try:
        loaded = quiet_import(module)
    except ImportError as exc:
        package = _PACKAGES.get(module, module.split(".")[0])
        raise MissingDependencyError(package, "perception") from exc
    if module == "open3d":
        loaded.utility.set_verbosity_level(loaded.utility.VerbosityLevel.Error)
    return loaded


@contextlib.contextmanager
def native_stdout_to_stderr() -> Iterator[None]:
    """Meanwhile, send what is written to file descriptor 1 (C and C++ code included) to
    standard error."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
