"""The evaluation corpus of the parser: reading it and scoring frames against it.

The corpus (``tests/data/corpus/*.yaml``, described in its README) holds instructions with
the frame each must give. ``load_corpus`` reads it into ``CorpusCase`` records with the full
expected JSON object; ``compare`` says whether a frame is exactly right (or, for a case that must be
refused, whether it is refused) and ``silently_wrong`` whether a wrong frame would be acted on
without a word (``ok: true``, nothing in ``unknown``). The parametrised test and
``bench/bench_parse.py`` share these, so both score the same way.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from semmem.errors import BadInputError
from semmem.language.frames import Frame

_CASE_KEYS = frozenset({"text", "steps", "actor", "unknown", "ok", "correction", "refuse"})

#: The values of a case's ``refuse`` key: ``unknown``: the frame must not be ok, or must list
#: a word the memory does not know (so that nothing is acted on).
REFUSE_KINDS = frozenset({"unknown"})

#: The source corpus of a file that does not name one: the project's own instructions.
OWN_CORPUS = "semmem"


@dataclass(frozen=True)
class CorpusCase:
    """One instruction of the corpus.

    Attributes:
        category: the file's category (``paper``, ``negation``, …).
        text: the instruction.
        expected: the whole JSON object ``Frame.to_json()`` must give, without ``error``.
        source: ``file:index`` of the case, for messages.
        corpus: the public corpus whose phrasing the case follows (the file's ``source``),
            or ``OWN_CORPUS``.
        refuse: None, or how the case must be refused (``REFUSE_KINDS``).
    """

    category: str
    text: str
    expected: dict[str, Any]
    source: str
    corpus: str = OWN_CORPUS
    refuse: str | None = None


def _expected(case: object, source: str) -> dict[str, Any]:
    if not isinstance(case, Mapping):
        raise BadInputError(
            f"corpus case {source}: expected a mapping with 'text', got {type(case).__name__}"
        )
    extra = set(case) - _CASE_KEYS
    if case.get("refuse") not in (None, *REFUSE_KINDS):
        extra.add("refuse")
    if "text" not in case or extra:
        raise BadInputError(
            f"corpus case {source}: expected the keys {sorted(_CASE_KEYS)} with 'text' "
            f"required, got {sorted(case)}"
        )
    steps = []
    for step in case.get("steps") or []:
        steps.append(
            {
                "action": step.get("action"),
                "object": step.get("object"),
                "destination": step.get("destination"),
            }
        )
    out: dict[str, Any] = {
        "instruction": case["text"],
        "ok": case.get("ok", True),
        "actor": case.get("actor"),
        "steps": steps,
        "unknown": list(case.get("unknown") or []),
    }
    if case.get("correction"):
        out["correction"] = True
    return out


def load_corpus(directory: str | Path) -> list[CorpusCase]:
    """Read every ``*.yaml`` file of the corpus directory, in file-name order.

    Args:
        directory: the corpus folder.

    Returns:
        The cases, in file order and in order inside each file.

    Raises:
        BadInputError: a file is not a mapping with ``category`` and ``cases``, or a case
            has keys the corpus format does not define.
    """
    import yaml

    cases: list[CorpusCase] = []
    for path in sorted(Path(directory).glob("*.yaml")):
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        if not isinstance(data, dict) or "category" not in data or "cases" not in data:
            raise BadInputError(
                f"corpus file {path.name}: expected a mapping with 'category' and 'cases', "
                f"got {type(data).__name__}"
            )
        if not isinstance(data["cases"], list):
            raise BadInputError(
                f"corpus file {path.name}: expected 'cases' to be a list of cases, "
                f"got {type(data['cases']).__name__}"
            )
        corpus = str(data.get("source") or OWN_CORPUS)
        for index, case in enumerate(data["cases"]):
            source = f"{path.name}:{index}"
            expected = _expected(case, source)  # refuses a case without its text first
            cases.append(
                CorpusCase(
                    category=str(data["category"]),
                    text=str(case["text"]),
                    expected=expected,
                    source=source,
                    corpus=corpus,
                    refuse=case.get("refuse"),
                )
            )
    return cases


def frame_json(frame: Frame) -> dict[str, Any]:
    """A frame's JSON as the corpus compares it: without the ``error`` text and the spelling
    notes (``corrections``, ``suggestions``), which the explanation reports."""
    out = frame.to_json()
    for key in ("error", "corrections", "suggestions"):
        out.pop(key, None)
    return out


def compare(case: CorpusCase, frame: Frame) -> bool:
    """True when ``frame`` is exactly the expected frame (and says why when not ok); for a
    case that must be refused, when the frame is refused (not ok, or an unknown word)."""
    if not frame.ok and not frame.error:
        return False
    if case.refuse == "unknown":
        return not frame.ok or bool(frame.unknown)
    return frame_json(frame) == case.expected


def silently_wrong(case: CorpusCase, frame: Frame) -> bool:
    """True when a wrong frame would be acted on without a question: ``ok: true``, nothing in
    ``unknown``, and not the expected frame."""
    return frame.ok and not frame.unknown and not compare(case, frame)
