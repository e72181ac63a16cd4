"""The instruction parser of another git revision, importable beside the current one.

``load(rev)`` copies ``semmem/language/*.py`` of revision ``rev`` (``git show``) into a fresh
temporary folder as the package ``semmem_baseline_language`` (its ``semmem.language``
imports rewritten, everything else of semmem shared), and returns its ``parser`` module, so
that ``bench/bench_parse.py --baseline REV`` can time both parsers side by side in one
process on the same lexicon.
"""

from __future__ import annotations

import importlib
import re
import subprocess
import sys
import tempfile
from pathlib import Path
from types import ModuleType

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "semmem_baseline_language"


def load(rev: str) -> ModuleType:
    """The ``semmem.language.parser`` module of ``rev``, as ``semmem_baseline_language.parser``.

    Raises:
        SystemExit: ``rev`` is no revision of this repository, or has no parser.
    """
    listing = _git("ls-tree", "--name-only", f"{rev}:semmem/language")
    names = [n for n in listing.split() if n.endswith(".py")]
    if "parser.py" not in names:
        raise SystemExit(f"revision {rev!r} has no semmem/language/parser.py")
    folder = Path(tempfile.mkdtemp(prefix="semmem-baseline-")) / PACKAGE
    folder.mkdir()
    for name in names:
        source = _git("show", f"{rev}:semmem/language/{name}")
        source = re.sub(r"\bsemmem\.language\b", PACKAGE, source)
        (folder / name).write_text(source, encoding="utf-8")
    sys.path.insert(0, str(folder.parent))
    try:
        return importlib.import_module(f"{PACKAGE}.parser")
    finally:
        sys.path.remove(str(folder.parent))


def _git(*args: str) -> str:
    done = subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True,
                          check=False)
    if done.returncode != 0:
        raise SystemExit(f"git {' '.join(args)}: {done.stderr.strip()}")
    return done.stdout
