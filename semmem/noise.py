"""Third-party noise kept off the user's terminal.

PyBullet prints ``pybullet build time: …`` from C when it is imported (on standard error, as
measured here with 3.2.7), and open3d and owlready2 can print or warn too. ``quiet_import``
imports a module with the C-level standard output and standard error sent to ``/dev/null``
(both to standard error instead when the ``semmem`` logger is at DEBUG, i.e. ``--verbose``),
so that ``--json`` output stays one JSON document and a plain run prints only what semmem
says. ``silence_warnings`` turns the
Python warnings of those packages into log records.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
import os
import sys
import warnings
from collections.abc import Iterator
from types import ModuleType

log = logging.getLogger("semmem")

NOISY_PACKAGES = ("pybullet", "open3d", "owlready2", "torch", "pyshacl", "rdflib")


@contextlib.contextmanager
def c_stdout_muted() -> Iterator[None]:
    """Meanwhile, what C code writes to standard output goes to ``/dev/null`` (or to standard
    error while the ``semmem`` logger is at DEBUG)."""
    with _redirected(sys.stdout, None if log.isEnabledFor(logging.DEBUG) else os.devnull,
                     otherwise=2):
        yield


@contextlib.contextmanager
def _c_stderr_muted() -> Iterator[None]:
    """Meanwhile, what C code writes to standard error goes to ``/dev/null`` (kept while the
    ``semmem`` logger is at DEBUG)."""
    if log.isEnabledFor(logging.DEBUG):
        yield
        return
    with _redirected(sys.stderr, os.devnull):
        yield


@contextlib.contextmanager
def _redirected(stream: object, path: str | None, otherwise: int | None = None
                ) -> Iterator[None]:
    """Meanwhile, the file descriptor behind ``stream`` writes to ``path`` (None: to the
    descriptor ``otherwise``); C's buffered output is flushed before it is put back."""
    try:
        stream.flush()  # type: ignore[attr-defined]
        fd = int(stream.fileno())  # type: ignore[attr-defined]
    except (AttributeError, OSError, ValueError):  # no real stream (captured, closed)
        yield
        return
    saved = os.dup(fd)
    target = os.open(path, os.O_WRONLY) if path is not None else None
    try:
        os.dup2(target if target is not None else int(otherwise or 2), fd)
        yield
    finally:
        with contextlib.suppress(OSError, ValueError):
            stream.flush()  # type: ignore[attr-defined]
        _flush_c_stdio()  # C's output is block-buffered on a pipe: empty it while muted
        os.dup2(saved, fd)
        os.close(saved)
        if target is not None:
            os.close(target)


def _flush_c_stdio() -> None:
    import ctypes

    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None).fflush(None)


def quiet_import(module: str) -> ModuleType:
    """Import ``module`` without its import-time prints reaching the terminal (standard
    output and, unless ``--verbose``, standard error).

    Raises:
        ImportError: as ``importlib.import_module``.
    """
    if module in sys.modules:
        return sys.modules[module]
    with c_stdout_muted(), _c_stderr_muted():
        return importlib.import_module(module)


def silence_warnings() -> None:
    """Send the Python warnings of the noisy packages to the log instead of the terminal."""
    logging.captureWarnings(True)
    for package in NOISY_PACKAGES:
        warnings.filterwarnings("default", module=rf"{package}(\..*)?")
