"""The state of an ontology file, as ``semmem check`` reports it: the checks the memory runs
when it (re)loads its prior knowledge, every problem listed rather than the first raised."""

from __future__ import annotations

import hashlib
from collections.abc import Collection
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from semmem.errors import OntologyError, SemmemError
from semmem.inputs.limits import MAX_ONTOLOGY_BYTES
from semmem.inputs.reading import read_input
from semmem.memory.prior_check import structural_problems
from semmem.memory.terms import local_name
from semmem.memory.validation import Validator
from semmem.reasoner.checks import problems as reasoner_problems
from semmem.reasoner.classification import classify_cached, with_inferred_hierarchy
from semmem.reasoner.owl_files import read_ontology
from semmem.reasoner.realise import Unsupported, definitions


@dataclass
class OntologyReport:
    """What ``semmem check`` found (``--json`` prints it as an object)."""

    file: str
    ok: bool = False
    format: str | None = None
    imports: list[str] = field(default_factory=list)
    triples: int = 0
    consistent: bool | None = None
    unsatisfiable: list[str] = field(default_factory=list)
    defined_classes: list[str] = field(default_factory=list)
    checks_only: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


def check_ontology_file(path: Path, skill_names: Collection[str] | None,
                        validator: Validator | None = None) -> OntologyReport:
    """Run every check on an ontology file; writes nothing (but the reasoner's cache). The
    file is read as the memory reads it (``semmem.inputs``: its size bounded, a FIFO waited
    for a while, a folder or a device refused)."""
    try:
        data = read_input(path, "ontology file", MAX_ONTOLOGY_BYTES)
    except SemmemError as exc:
        return OntologyReport(file=str(path), problems=[exc.message])
    return check_ontology_data(data, str(path), path.parent, skill_names, validator)


def check_ontology_data(data: bytes, origin: str, folder: Path | None,
                        skill_names: Collection[str] | None,
                        validator: Validator | None = None) -> OntologyReport:
    """Run every check on the bytes of an ontology (a file's, or a SPARQL server's prior as
    N-Triples); ``folder`` is where its imports may lie (None: none)."""
    report = OntologyReport(file=origin)
    try:
        source = read_ontology(data, origin, folder)
    except OntologyError as exc:
        report.problems.append(str(exc))
        return report
    graph = source.graph
    report.format = str(source.format)
    report.imports = [str(p) for p in source.imported]
    report.triples = len(graph)
    found = structural_problems(graph, origin, skill_names, validator, shapes=False)
    report.problems.extend(p.message for p in found)
    defined = definitions(graph)
    report.defined_classes = sorted(defined)
    report.checks_only = sorted(c for c, exprs in defined.items()
                                if all(_only_in_checks(e) for e in exprs))
    try:
        key = hashlib.sha256(b"".join([data, *source.imported_bytes])).hexdigest()
        result = classify_cached(graph, key)
    except OntologyError as exc:
        report.problems.append(str(exc))
        return report
    report.consistent = result.consistent
    report.unsatisfiable = sorted(local_name(c) for c in result.unsatisfiable)
    report.problems.extend(reasoner_problems(graph, result))
    checked = with_inferred_hierarchy(graph, result) if result.consistent else graph
    report.problems.extend(p.message for p in structural_problems(
        checked, origin, skill_names, validator, header=False))
    report.ok = not report.problems
    return report


def _only_in_checks(expr: object) -> bool:
    """A definition that realisation cannot use (its classes still take part in the
    reasoner's classification)."""
    return isinstance(expr, Unsupported)
