"""Colour terms to RGBA for the simulated cell, read from the ontology's ``srgb`` values.

``ontology_colors()`` reads every colour individual's reference sRGB (``#RRGGBB``) from the
ontology file (read safely: ``semmem.inputs.rdf``); ``rgba_of`` looks a term up in such a
mapping. A cell can also be given a mapping of its own.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from semmem.errors import OntologyError, SimulationError, did_you_mean

RGBA = tuple[float, float, float, float]

BASE_IRI = "https://w3id.org/semmem/base#"


def default_ontology_path() -> Path:
    """The shipped ``base.owl`` (package data, or the checkout's ``ontology/``)."""
    from semmem.memory.files import packaged_ontology

    return packaged_ontology()


def hex_to_rgba(value: str) -> RGBA:
    """``#RRGGBB`` as an opaque RGBA in 0..1.

    Raises:
        OntologyError: the value is not of the form ``#RRGGBB``.
    """
    text = value.strip()
    if len(text) != 7 or not text.startswith("#"):
        raise OntologyError(f"expected a colour as '#RRGGBB', got {value!r}")
    try:
        r, g, b = (int(text[i : i + 2], 16) / 255.0 for i in (1, 3, 5))
    except ValueError:
        raise OntologyError(f"expected a colour as '#RRGGBB', got {value!r}") from None
    return (r, g, b, 1.0)


def ontology_colors(path: Path | None = None) -> dict[str, RGBA]:
    """Every colour term of the ontology with its RGBA.

    Args:
        path: the ontology file (RDF/XML); the project's ``ontology/base.owl`` by default.

    Returns:
        ``{"green": (0.18, 0.61, 0.22, 1.0), …}``, keyed by the lowercase local name.

    Raises:
        OntologyError: the file cannot be read or has no colours.
    """
    import rdflib

    from semmem.errors import BadInputError
    from semmem.inputs.rdf import read_rdf_file

    source = path or default_ontology_path()
    try:  # safely (entities bounded, terms checked): semmem.inputs
        graph = read_rdf_file(str(source), BASE_IRI)
    except BadInputError as err:
        raise OntologyError(
            f"expected a readable RDF/XML ontology at {source}, got: {err.message}"
        ) from None
    srgb = rdflib.URIRef(BASE_IRI + "srgb")
    colors = {
        str(subject).rsplit("#", 1)[-1].lower(): hex_to_rgba(str(value))
        for subject, value in graph.subject_objects(srgb)
    }
    if not colors:
        raise OntologyError(
            f"expected colour individuals with 'srgb' values in {source}, found none"
        )
    return colors


def rgba_of(term: str, colors: Mapping[str, RGBA]) -> RGBA:
    """The RGBA of a colour term.

    Raises:
        SimulationError: the term is not in ``colors``.
    """
    try:
        return colors[term.lower()]
    except KeyError:
        raise SimulationError(
            f"expected a colour term of the ontology ({', '.join(sorted(colors))}), got {term!r}",
            hint=did_you_mean(term, colors),
        ) from None
