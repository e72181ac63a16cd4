"""IRIs and names: the namespaces of semmem and the paper's naming of scene individuals."""

from __future__ import annotations

import re

from semmem.errors import BadInputError

BASE = "https://w3id.org/semmem/base#"
BASE_ONTOLOGY = "https://w3id.org/semmem/base"
SCENE_ROOT = "https://w3id.org/semmem/scene/"
RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
RDFS_LABEL = "http://www.w3.org/2000/01/rdf-schema#label"
SKOS_ALT = "http://www.w3.org/2004/02/skos/core#altLabel"

_CELL_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")
_NAME_RE = re.compile(r"^[a-z][a-z0-9_]{0,79}$")


class IRI(str):
    """An IRI among query results and parameters (a ``str`` that says it is an IRI)."""

    __slots__ = ()

    @property
    def local(self) -> str:
        """The part after the last ``#`` or ``/``."""
        return local_name(self)


def local_name(iri: str) -> str:
    """The part of an IRI after its last ``#`` or ``/``."""
    return iri.rsplit("#", 1)[-1].rsplit("/", 1)[-1]


def base(name: str) -> IRI:
    """The IRI of a term of the prior ontology: ``base("Nut")``."""
    return IRI(BASE + name)


def check_cell(cell: str) -> str:
    """Return ``cell`` if it is a valid cell name, else raise BadInputError."""
    if not _CELL_RE.fullmatch(cell):
        raise BadInputError(
            f"invalid cell name {cell!r}: expected 1-64 letters, digits, '_' or '-', "
            "starting with a letter or digit"
        )
    return cell


def scene_graph(cell: str) -> str:
    """The named graph (ontology IRI) of a cell's scene: ``…/scene/default``."""
    return SCENE_ROOT + check_cell(cell)


def scene_namespace(cell: str) -> str:
    """The namespace of a cell's scene individuals: ``…/scene/default#``."""
    return scene_graph(cell) + "#"


def scene_iri(cell: str, name: str) -> IRI:
    """The IRI of the scene individual ``name`` of ``cell``."""
    return IRI(scene_namespace(cell) + name)


def individual_name(prefix: str, number: int) -> str:
    """The paper's name of a scene individual: ``nut_1``."""
    return f"{prefix}_{number}"


def name_prefix(label: str) -> str:
    """Prefix of scene-individual names from a type's label: ``"hex nut"`` -> ``hex_nut``."""
    prefix = re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")
    if not prefix or not prefix[0].isalpha():
        prefix = "obj_" + prefix
    return prefix


def check_individual_name(name: str) -> str:
    """Return ``name`` if it can name a scene individual, else raise BadInputError."""
    if not _NAME_RE.fullmatch(name):
        raise BadInputError(
            f"invalid individual name {name!r}: expected lowercase letters, digits and '_'"
        )
    return name
