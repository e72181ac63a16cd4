"""Which files ``semmem show`` writes, in which format."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from semmem.errors import BadInputError
from semmem.figures.dot import FORMATS


def figure_outputs(outputs: Sequence[Path], fmt: str | None) -> list[tuple[Path, str]]:
    """Each file with its format: from its suffix, or ``fmt`` for a single file (whose suffix
    then becomes ``fmt``'s).

    Raises:
        BadInputError: a suffix that is not .svg, .png or .pdf; ``fmt`` with several files; a
            format other than those.
    """
    if fmt is not None:
        if fmt not in FORMATS:
            raise BadInputError(f"expected a format svg, png or pdf; got {fmt!r}")
        if len(outputs) != 1:
            raise BadInputError("--format names the format of one -o file; with several, "
                                "each file's suffix says its format")
        path = outputs[0]
        return [(path if path.suffix.lower() == f".{fmt}" else path.with_suffix(f".{fmt}"),
                 fmt)]
    out = []
    for path in outputs:
        suffix = path.suffix.lower().lstrip(".")
        if suffix not in FORMATS:
            raise BadInputError(f"cannot draw to {str(path)!r}: expected a .svg, .png or .pdf "
                                "file (or --format svg|png|pdf)")
        out.append((path, suffix))
    return out
