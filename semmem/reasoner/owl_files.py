"""Reading ontology files as Protégé saves them, and their imports, without the network.

Formats: RDF/XML, Turtle and N-Triples are parsed by rdflib; OWL/XML is converted by owlready2;
Manchester syntax, functional syntax, OBO and JSON-LD are refused up front with the format
named (save as RDF/XML or Turtle). ``owl:imports`` are resolved only to files in the ontology's
own folder (through Protégé's ``catalog-v001.xml``, a file there that declares the imported
ontology's IRI, a ``file:`` IRI or a relative IRI) and merged into the graph; an http(s)
import without a local copy is refused, never fetched.

Every file (the ontology and each import) is read with issue 14's input limits
(``semmem.inputs``: at most ``MAX_ONTOLOGY_BYTES``, UTF-8, XML entities bounded, at most
``MAX_ONTOLOGY_TRIPLES`` triples while parsing), and the merged graph's terms are checked
by ``semmem.inputs.rdf.check_graph_terms`` (IRIs, literals, numbers) and its size against the
same triple limit. A failed check is an ``OntologyError`` (exit 2).
"""

from __future__ import annotations

import io
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path
from urllib.parse import unquote, urlparse

import rdflib
from rdflib import OWL, RDF, URIRef

from semmem.errors import BadInputError, FileSystemError, OntologyError
from semmem.inputs.limits import MAX_ONTOLOGY_BYTES, MAX_ONTOLOGY_TRIPLES
from semmem.inputs.rdf import check_graph_terms, check_xml_entities, parse_rdf_syntax
from semmem.inputs.reading import read_input
from semmem.inputs.text import bad_iri_reason
from semmem.memory.terms import BASE

CATALOG = "catalog-v001.xml"
_FIRST_ELEMENT = re.compile(rb"<([A-Za-z_][\w.:-]*)[\s>/]")
_COMMENT_OR_PI = re.compile(rb"<\?.*?\?>|<!--.*?-->|<!DOCTYPE[^>]*>", re.S)
_OWL_NS = "http://www.w3.org/2002/07/owl#"
_TRIPLE_START = re.compile(rb"<[^<>\s\"]+>\s+(<|[A-Za-z_][\w.-]*:|a\s)")
MAX_IMPORTS = 50
FOLDER_SUFFIXES = (".owl", ".rdf", ".ttl", ".owx", ".nt")
FOLDER_FILE_LIMIT = MAX_ONTOLOGY_BYTES  # bytes: a larger file in the folder is not looked into


class OntologyFormat(StrEnum):
    RDFXML = "RDF/XML"
    TURTLE = "Turtle"
    OWLXML = "OWL/XML"
    MANCHESTER = "Manchester syntax"
    FUNCTIONAL = "OWL functional syntax"
    OBO = "OBO"
    JSONLD = "JSON-LD"


READABLE = (OntologyFormat.RDFXML, OntologyFormat.TURTLE, OntologyFormat.OWLXML)


@dataclass
class OntologySource:
    """An ontology file read and merged with its imports.

    Attributes:
        graph: the merged triples, without ``owl:imports``.
        format: the main file's format.
        imported: the files merged in, in the order read.
        imported_bytes: their contents (part of the ontology's version).
    """

    graph: rdflib.Graph
    format: OntologyFormat
    imported: list[Path] = field(default_factory=list)
    imported_bytes: list[bytes] = field(default_factory=list)


def detect_format(data: bytes) -> OntologyFormat:
    """The syntax of an ontology file, from its first characters."""
    text = data.lstrip(b"\xef\xbb\xbf \t\r\n")
    if _TRIPLE_START.match(text):  # N-Triples (or Turtle) whose first subject is an IRI
        return OntologyFormat.TURTLE
    if text.startswith(b"<"):
        body = _COMMENT_OR_PI.sub(b"", text[:4096])
        match = _FIRST_ELEMENT.search(body)
        root = match.group(1).decode("ascii", "replace") if match else ""
        if root in ("Ontology", "owl:Ontology"):
            return OntologyFormat.OWLXML
        return OntologyFormat.RDFXML
    lines = [ln.strip() for ln in text[:4096].splitlines()
             if ln.strip() and not ln.strip().startswith(b"#")]
    first = lines[0] if lines else b""
    if first.startswith((b"Prefix(", b"Ontology(")):
        return OntologyFormat.FUNCTIONAL
    if first.startswith((b"Prefix:", b"Ontology:", b"Import:", b"Class:")):
        return OntologyFormat.MANCHESTER
    if first.startswith(b"format-version:"):
        return OntologyFormat.OBO
    if first.startswith((b"{", b"[")):
        return OntologyFormat.JSONLD
    return OntologyFormat.TURTLE


def parse_bytes(data: bytes, origin: str) -> tuple[rdflib.Graph, OntologyFormat]:
    """Parse one ontology file (imports left as they are).

    Raises:
        OntologyError: a syntax semmem does not read, or the file does not parse.
    """
    fmt = detect_format(data)
    if fmt not in READABLE:
        raise OntologyError(
            f"ontology file {origin!r} is in {fmt}, which semmem does not read",
            hint="in Protégé: File → Save as → RDF/XML Syntax (or Turtle Syntax)")
    try:
        if fmt is OntologyFormat.OWLXML:
            return _parse_owlxml(data, origin), fmt
        syntax = "xml" if fmt is OntologyFormat.RDFXML else "turtle"
        return parse_rdf_syntax(data, origin, (syntax,)), fmt
    except FileSystemError:
        raise
    except OntologyError:
        raise
    except BadInputError as exc:  # the input layer's limits and checks
        raise OntologyError(exc.message, hint=exc.hint) from None


def _parse_owlxml(data: bytes, origin: str) -> rdflib.Graph:
    check_xml_entities(data, origin)  # before ElementTree or owlready2 expand any
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise OntologyError(f"ontology file {origin!r} is not well-formed OWL/XML: {exc}") from None
    if root.find(f"{{{_OWL_NS}}}Import") is not None:
        raise OntologyError(
            f"ontology file {origin!r} is OWL/XML with an Import, which semmem resolves only "
            "in RDF/XML and Turtle files", hint="save it as RDF/XML or Turtle in Protégé")
    import owlready2

    world = owlready2.World()
    try:
        onto = world.get_ontology("http://semmem.invalid/owlxml#")
        onto.load(fileobj=io.BytesIO(data), format="owlxml")
        buffer = io.BytesIO()
        world.save(file=buffer, format="ntriples")
    except Exception as exc:  # owlready2 raises many kinds on a bad file
        raise OntologyError(f"ontology file {origin!r} does not parse as OWL/XML: {exc}") from None
    finally:
        world.close()
    graph = parse_rdf_syntax(buffer.getvalue(), origin, ("nt",))
    graph.remove((URIRef("http://anonymous"), None, None))  # owlready2's placeholder
    return graph


def read_ontology(data: bytes, origin: str, folder: Path | None) -> OntologySource:
    """Parse an ontology file and merge the files it imports.

    Args:
        data: the file's bytes.
        origin: its name, for messages.
        folder: the folder imports may come from (None: no imports allowed but the
            ontology's own).

    Raises:
        OntologyError: the file does not parse, an import is not a local file, a file or
            the merged graph breaks the input limits, or a term is refused by
            ``check_graph_terms``.
    """
    graph, fmt = parse_bytes(data, origin)
    source = OntologySource(graph=rdflib.Graph(), format=fmt)
    _merge(graph, source, origin, folder, seen=set())
    try:
        check_graph_terms(source.graph, origin, BASE)  # no owl:imports left in it
    except BadInputError as exc:
        raise OntologyError(exc.message, hint=exc.hint) from None
    return source


def _merge(graph: rdflib.Graph, source: OntologySource, origin: str, folder: Path | None,
           seen: set[str]) -> None:
    imports = sorted({str(o) for o in graph.objects(None, OWL.imports)})
    for triple in graph:
        if triple[1] != OWL.imports:
            source.graph.add(triple)
    own = {str(s) for s in graph.subjects(RDF.type, OWL.Ontology)}
    for iri in imports:
        if iri in own or iri in seen:
            continue
        seen.add(iri)
        if len(seen) > MAX_IMPORTS:
            raise OntologyError(f"ontology file {origin!r} imports more than {MAX_IMPORTS} "
                                "ontologies")
        path = resolve_import(iri, origin, folder)
        data = _read_file(path)
        imported, _ = parse_bytes(data, str(path))
        source.imported.append(path)
        source.imported_bytes.append(data)
        for header in set(imported.subjects(RDF.type, OWL.Ontology)):
            for p, o in list(imported.predicate_objects(header)):
                if p != OWL.imports:
                    imported.remove((header, p, o))
        _merge(imported, source, str(path), folder, seen)
        if len(source.graph) > MAX_ONTOLOGY_TRIPLES:
            raise OntologyError(
                f"ontology file {origin!r} with its imports holds more than "
                f"{MAX_ONTOLOGY_TRIPLES:,} triples, the limit for an ontology file")


def _read_file(path: Path) -> bytes:
    """An imported file's bytes, read with the input layer's limits."""
    try:
        return read_input(path, "ontology file", MAX_ONTOLOGY_BYTES)
    except FileSystemError:
        raise
    except BadInputError as exc:
        raise OntologyError(exc.message, hint=exc.hint) from None


def resolve_import(iri: str, origin: str, folder: Path | None) -> Path:
    """The local file an ``owl:imports`` IRI names.

    Raises:
        OntologyError: no local file: an http(s) IRI without a catalog entry, or a path
            outside the ontology's folder, or a missing file.
    """
    if folder is None:
        raise OntologyError(
            f"ontology {origin!r} imports <{iri}>; imports are read only from the folder of "
            "an ontology file, and this ontology has none", hint="merge the imported axioms")
    folder = folder.resolve()
    target: Path | None = catalog_entry(folder, iri) or folder_entry(folder, iri)
    parsed = urlparse(iri)
    if target is None and parsed.scheme == "file":
        target = Path(unquote(parsed.path))
    elif target is None and parsed.scheme in ("", None):
        target = folder / unquote(iri)
    if target is None:
        raise OntologyError(
            f"ontology {origin!r} imports <{iri}>, which semmem does not fetch from the network",
            hint=f"put a copy in {str(folder)!r} and map the IRI to it in {CATALOG} "
                 "(Protégé writes this file), or merge the imported axioms")
    target = target.resolve()
    if folder not in target.parents:
        raise OntologyError(
            f"ontology {origin!r} imports {str(target)!r}, outside its folder {str(folder)!r}; "
            "imports are read only from the ontology's own folder")
    if not target.is_file():
        raise OntologyError(f"ontology {origin!r} imports <{iri}>, but {str(target)!r} "
                            "does not exist")
    return target


def catalog_entry(folder: Path, iri: str) -> Path | None:
    """The file that Protégé's ``catalog-v001.xml`` in ``folder`` maps ``iri`` to."""
    catalog = folder / CATALOG
    if not catalog.is_file():
        return None
    data = _read_file(catalog)
    try:
        check_xml_entities(data, str(catalog))
        root = ET.fromstring(data)
    except BadInputError as exc:
        raise OntologyError(exc.message, hint=exc.hint) from None
    except ET.ParseError as exc:
        raise OntologyError(f"{str(catalog)!r} is not well-formed XML: {exc}") from None
    for element in root.iter():
        if element.tag.rsplit("}", 1)[-1] == "uri" and element.get("name") == iri:
            uri = element.get("uri") or ""
            parsed = urlparse(uri)
            if parsed.scheme == "file":
                return Path(unquote(parsed.path))
            if parsed.scheme in ("", None):
                return folder / unquote(uri)
            raise OntologyError(f"{str(catalog)!r} maps <{iri}> to <{uri}>, which is no "
                                "local file")
    return None


def folder_entry(folder: Path, iri: str) -> Path | None:
    """A file in ``folder`` that declares the ontology ``iri`` (as Protégé maps an import
    to a file of the same folder when no catalog entry names one)."""
    for path in sorted(folder.iterdir()):
        if path.suffix.lower() not in FOLDER_SUFFIXES or not path.is_file():
            continue
        try:
            if path.stat().st_size > FOLDER_FILE_LIMIT:
                continue
            graph, _ = parse_bytes(_read_file(path), str(path))
        except (OSError, BadInputError, FileSystemError):
            continue
        for header in graph.subjects(RDF.type, OWL.Ontology):
            if str(header) == iri or (header, OWL.versionIRI, URIRef(iri)) in graph:
                return path
    return None


def is_valid_iri(iri: str) -> bool:
    """An IRI by RFC 3987's grammar (``semmem.inputs.text.bad_iri_reason``)."""
    return bad_iri_reason(iri) is None


def invalid_iris(graph: rdflib.Graph) -> list[str]:
    """The IRIs of ``graph`` that are not valid IRIs."""
    bad = {str(t) for triple in graph for t in triple
           if isinstance(t, URIRef) and not is_valid_iri(str(t))}
    return sorted(bad)
