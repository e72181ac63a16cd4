"""The lexicon: the words a person may use for the ontology's terms.

Domain words (type nouns, colours, sizes, shapes, action verbs, robot names) come from the
ontology's ``rdfs:label`` and ``skos:altLabel``; function words and grammar live in the
parser. A lexicon is plain data, built by the memory (``KnowledgeStore.lexicon()``), so that a
type learned in dialogue or added in Protégé is understood at once.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

#: The action term of docs/interfaces.md that takes a destination, used when the ontology's rows
#: do not say which actions place (rows of kind ``placing``).
DEFAULT_PLACING = frozenset({"place"})

_KINDS = ("type", "robot", "color", "size", "shape", "action")


@dataclass(frozen=True)
class Lexicon:
    """Lowercased words and phrases (possibly several words) to ontology terms.

    Attributes:
        types: noun (singular, as labelled) to class local name: ``"hex nut"`` -> ``"Nut"``.
        robots: robot name to robot class: ``"yumi"`` -> ``"YuMi"``.
        colors: colour word to colour term: ``"grey"`` -> ``"gray"``.
        sizes: size word to size term: ``"large"`` -> ``"big"``.
        shapes: shape word to shape term: ``"hex"`` -> ``"hexagonal"``.
        actions: verb or phrasal verb to action term: ``"pick up"`` -> ``"pick"``.
        plurals: irregular plural nouns to their singular, if the ontology gives them.
        placing: action terms whose verbs take a destination ("put it in the box"); from the
            ontology's actions with a ``destinationType`` (rows of kind ``placing``), else
            ``DEFAULT_PLACING``.
    """

    types: Mapping[str, str] = field(default_factory=dict)
    robots: Mapping[str, str] = field(default_factory=dict)
    colors: Mapping[str, str] = field(default_factory=dict)
    sizes: Mapping[str, str] = field(default_factory=dict)
    shapes: Mapping[str, str] = field(default_factory=dict)
    actions: Mapping[str, str] = field(default_factory=dict)
    plurals: Mapping[str, str] = field(default_factory=dict)
    placing: frozenset[str] = DEFAULT_PLACING

    def all_words(self) -> set[str]:
        """Every single word that occurs in a lexicon entry (for spelling correction)."""
        words: set[str] = set()
        for table in (
            self.types,
            self.robots,
            self.colors,
            self.sizes,
            self.shapes,
            self.actions,
            self.plurals,
        ):
            for phrase in table:
                words.update(phrase.split())
        return words

    @classmethod
    def from_rows(cls, rows: Iterable[tuple[str, str, str]]) -> Lexicon:
        """Build a lexicon from the rows of ``reasoner/queries/lexicon.rq``.

        Args:
            rows: ``(kind, term local name, word)`` with kind one of ``type``, ``robot``,
                ``color``, ``size``, ``shape``, ``action``; also ``plural`` (word: an
                irregular plural; term: the class local name, or the singular noun) and
                ``placing`` (an action term that takes a destination; word ignored).

        Returns:
            The lexicon; words are lowercased and whitespace-normalised; action terms and
            property values are lowercased local names, types keep their local name.
        """
        return cls().extended(rows)

    def extended(self, rows: Iterable[tuple[str, str, str]]) -> Lexicon:
        """A new lexicon with the words of ``rows`` added (same row form as ``from_rows``).

        Words already present keep their term; this lexicon is not changed. This is how a
        type or synonym learned in dialogue is understood at once.
        """
        tables: dict[str, dict[str, str]] = {
            "type": dict(self.types),
            "robot": dict(self.robots),
            "color": dict(self.colors),
            "size": dict(self.sizes),
            "shape": dict(self.shapes),
            "action": dict(self.actions),
        }
        plurals = dict(self.plurals)
        placing: set[str] = set()
        pending_plurals: list[tuple[str, str]] = []
        for kind, term, word in rows:
            if kind == "placing":
                placing.add(str(term).lower())
                continue
            key = " ".join(str(word).lower().split())
            if not key:
                continue
            if kind == "plural":
                pending_plurals.append((key, str(term)))
                continue
            table = tables.get(kind)
            if table is None:
                continue
            value = term if kind in ("type", "robot") else term.lower()
            table.setdefault(key, value)
        for plural_word, term in pending_plurals:
            singular = _singular_noun(term, tables["type"])
            if singular is not None:
                plurals.setdefault(plural_word, singular)
        if placing and self.placing is not DEFAULT_PLACING:
            placing |= self.placing
        return Lexicon(
            types=tables["type"],
            robots=tables["robot"],
            colors=tables["color"],
            sizes=tables["size"],
            shapes=tables["shape"],
            actions=tables["action"],
            plurals=plurals,
            placing=frozenset(placing) if placing else self.placing,
        )


def _singular_noun(term: str, types: Mapping[str, str]) -> str | None:
    """The noun an irregular plural belongs to: ``term`` itself when it is a type noun,
    else the first noun (in sorted order) of the class named ``term``."""
    key = " ".join(term.lower().split())
    if key in types:
        return key
    nouns = sorted(noun for noun, cls in types.items() if cls == term)
    return nouns[0] if nouns else None


def word_clashes(rows: Iterable[tuple[str, str, str]]) -> dict[str, list[tuple[str, str]]]:
    """The words that name more than one term: ``{"pick": [("action", "Pick"), ("type",
    "Nut")]}``. A lexicon keeps one term a word (the parser would read "pick the nut" with
    "pick" as a noun, and find no action), so such an ontology is refused.

    Args:
        rows: ``(kind, term, word)`` as ``from_rows`` takes them (a term's IRI or local
            name; a robot class is also a type, so one term under two kinds is no clash).
    """
    terms: dict[str, dict[str, str]] = {}
    for kind, term, word in rows:
        if kind not in _KINDS:  # plurals and placing are facts about those words
            continue
        key = " ".join(str(word).lower().split())
        if key:
            terms.setdefault(key, {}).setdefault(str(term), kind)
    return {word: sorted((kind, local_name(term)) for term, kind in named.items())
            for word, named in sorted(terms.items()) if len(named) > 1}


def describe_clash(word: str, named: Sequence[tuple[str, str]]) -> str:
    """``'pick' is the word of the action Pick and of the type Nut``."""
    said = [f"the {'colour' if kind == 'color' else kind} {term}" for kind, term in named]
    return f"{word!r} is the word of {', '.join(said[:-1])} and of {said[-1]}"


def lexicon_from_ontology_file(path: str | Path) -> Lexicon:
    """Read the lexicon straight from an ontology file (RDF/XML or Turtle) with rdflib.

    For tools and tests that have an ontology file but no memory; the memory builds its
    lexicon with the same query through its store.
    """

    from semmem.inputs.rdf import read_rdf_file
    from semmem.reasoner.queries import prepared_query

    graph = read_rdf_file(str(path), "https://w3id.org/semmem/base#")  # safely: semmem.inputs
    rows = []
    for query in ("lexicon", "lexicon_extra"):
        for kind, term, word in graph.query(prepared_query(query)):  # type: ignore[misc]
            rows.append((str(kind), local_name(str(term)), str(word)))
    return Lexicon.from_rows(rows)


def local_name(iri: str) -> str:
    """The part of an IRI after its last ``#`` or ``/``."""
    return iri.rsplit("#", 1)[-1].rsplit("/", 1)[-1]
