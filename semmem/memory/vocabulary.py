"""The vocabulary: a snapshot of the prior knowledge that memory, grounding and perception use.

Built once per version of the prior knowledge from the store's query results (class tree,
colour/size/shape individuals, has-structure on the types, action individuals), so that the
hot path never re-reads the ontology.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from semmem.errors import UnknownTermError, did_you_mean
from semmem.language.lexicon import Lexicon
from semmem.memory.terms import local_name, name_prefix
from semmem.reasoner.properties import PropertyAxioms, PropertyReasoner
from semmem.reasoner.realise import ClassExpr, Realiser, Value
from semmem.records import Signature

if TYPE_CHECKING:
    from semmem.reasoner.classification import Classification
    from semmem.records import SceneObject

QUALITY_PROPERTIES = {"hasColor": "color", "hasSize": "size", "hasShape": "shape"}


@dataclass(frozen=True)
class ActionInfo:
    """One action individual of the ontology."""

    name: str
    action_class: str
    actor_types: tuple[str, ...]
    object_type: str
    destination_types: tuple[str, ...]
    skill: str
    learned: bool = False  # learned in dialogue or taught (not prior knowledge)


@dataclass(frozen=True)
class Vocabulary:
    """What memory knows about types and terms, by local name.

    Attributes:
        parents: class -> its direct named superclasses: the told ones and those HermiT
            entails (a named equivalent class is a parent both ways).
        labels: class -> its label.
        prefixes: class -> the prefix of its scene individuals' names.
        colors: colour term -> reference sRGB ``#RRGGBB``.
        sizes: size term -> (min, max) bounds on the largest extent, metres.
        shapes: the shape terms.
        fixed_values: class -> {"shape": "hexagonal", …} from hasValue restrictions (inherited).
        actions: the action individuals.
        lexicon: the words for all of it.
        told_parents: class -> its direct named superclasses as the ontology states them.
        definitions: defined class -> the class expressions it is equivalent to.
        property_parents: object property -> its told and inferred super-properties.
        individual_types: individual of the prior (a colour …) -> its types.
        property_axioms: inverse, symmetric and transitive properties, chains and the
            prior's assertions between individuals (for realisation).
        signatures: class -> its recognition signatures (nominal ones of the part models and
            those learned from named objects), in name order.
    """

    parents: Mapping[str, tuple[str, ...]]
    labels: Mapping[str, str]
    prefixes: Mapping[str, str]
    colors: Mapping[str, str]
    sizes: Mapping[str, tuple[float, float]]
    shapes: frozenset[str]
    fixed_values: Mapping[str, Mapping[str, str]]
    actions: tuple[ActionInfo, ...]
    lexicon: Lexicon
    version: str = ""
    told_parents: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    definitions: Mapping[str, tuple[ClassExpr, ...]] = field(default_factory=dict)
    property_parents: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    individual_types: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    signatures: Mapping[str, tuple[Signature, ...]] = field(default_factory=dict)
    _ancestors: dict[str, tuple[str, ...]] = field(default_factory=dict, compare=False, repr=False)
    _realised: dict[tuple[object, ...], frozenset[str]] = field(
        default_factory=dict, compare=False, repr=False)
    _hidden: dict[str, bool] = field(default_factory=dict, compare=False, repr=False)
    property_axioms: PropertyAxioms = field(default_factory=PropertyAxioms)
    _reasoner: list[PropertyReasoner] = field(default_factory=list, compare=False, repr=False)

    # ------------------------------------------------------------------ the class tree
    def ancestors(self, cls: str) -> tuple[str, ...]:
        """``cls`` and all its named superclasses, nearest first (breadth-first)."""
        cached = self._ancestors.get(cls)
        if cached is not None:
            return cached
        order: list[str] = []
        frontier = [cls]
        seen = set()
        while frontier:
            nxt: list[str] = []
            for c in frontier:
                if c in seen:
                    continue
                seen.add(c)
                order.append(c)
                nxt.extend(self.parents.get(c, ()))
            frontier = nxt
        result = tuple(order)
        self._ancestors[cls] = result
        return result

    def is_a(self, cls: str, ancestor: str) -> bool:
        """True if ``cls`` is ``ancestor`` or one of its subclasses."""
        return ancestor in self.ancestors(cls)

    def distance(self, cls: str, ancestor: str) -> int | None:
        """Number of 'is' steps from ``cls`` up to ``ancestor``, or None if not an ancestor."""
        depth = {cls: 0}
        frontier = [cls]
        while frontier:
            nxt = []
            for c in frontier:
                if c == ancestor:
                    return depth[c]
                for p in self.parents.get(c, ()):
                    if p not in depth:
                        depth[p] = depth[c] + 1
                        nxt.append(p)
            frontier = nxt
        return None

    def tree_distance(self, a: str, b: str) -> int:
        """Steps between two classes through their nearest common ancestor."""
        ups_a = {c: i for i, c in enumerate(self.ancestors(a))}
        best = 99
        for c in self.ancestors(b):
            if c in ups_a:
                db = self.distance(b, c) or 0
                da = self.distance(a, c) or 0
                best = min(best, da + db)
        return best

    def is_physical_type(self, cls: str) -> bool:
        return cls in self.parents and self.is_a(cls, "PhysicalObject")

    def physical_types(self) -> list[str]:
        """Every class under PhysicalObject, sorted."""
        return sorted(c for c in self.parents if self.is_a(c, "PhysicalObject"))

    def children(self, cls: str) -> list[str]:
        return sorted(c for c, ps in self.parents.items() if cls in ps)

    def prefix(self, cls: str) -> str:
        """Prefix of the names of ``cls``'s scene individuals (``nut``, ``new_obj``)."""
        if cls in self.prefixes:
            return self.prefixes[cls]
        return name_prefix(self.labels.get(cls, cls))

    # ------------------------------------------------------------------ resolving words
    def resolve_type(self, word: str) -> str:
        """A class local name for a type name or label as a person or a file gives it.

        Raises:
            UnknownTermError: the ontology has no such type of physical object.
        """
        key = " ".join(word.split())
        for cls in self.parents:
            if cls.lower() == key.lower() and self.is_physical_type(cls):
                return cls
        found = self.lexicon.types.get(key.lower())
        if found is not None and self.is_physical_type(found):
            return found
        choices = [*self.physical_types(), *self.lexicon.types]
        raise UnknownTermError(
            f"unknown type {word!r}: expected a type of the ontology "
            f"({', '.join(self.physical_types())}) or one of their labels",
            hint=did_you_mean(key, choices),
        )

    def resolve_robot(self, word: str) -> str:
        """A robot class for a robot name (``YuMi``, ``yumi``)."""
        key = " ".join(word.split()).lower()
        for cls in self.parents:
            if cls.lower() == key and self.is_a(cls, "Robot"):
                return cls
        found = self.lexicon.robots.get(key)
        if found is not None:
            return found
        robots = sorted(c for c in self.parents if self.is_a(c, "Robot"))
        raise UnknownTermError(
            f"unknown robot {word!r}: expected one of {', '.join(robots)}",
            hint=did_you_mean(key, [r.lower() for r in robots]),
        )

    def resolve_quality(self, kind: str, word: str) -> str:
        """A colour, size or shape term for a word (``grey`` -> ``gray``).

        Args:
            kind: ``color``, ``size`` or ``shape``.
            word: the word as given.

        Raises:
            UnknownTermError: the word is not a term of that kind.
        """
        table = {"color": self.lexicon.colors, "size": self.lexicon.sizes,
                 "shape": self.lexicon.shapes}[kind]
        terms = {"color": set(self.colors), "size": set(self.sizes),
                 "shape": set(self.shapes)}[kind]
        key = " ".join(word.split()).lower()
        if key in terms:
            return key
        if key in table:
            return table[key]
        raise UnknownTermError(
            f"unknown {kind} {word!r}: expected one of {', '.join(sorted(terms))}",
            hint=did_you_mean(key, [*terms, *table]),
        )

    def size_for_extent(self, extent: float) -> str | None:
        """The size term whose bounds hold the largest extent ``extent`` (metres)."""
        for term, (low, high) in sorted(self.sizes.items(), key=lambda kv: kv[1]):
            if low <= extent < high:
                return term
        return None

    def fixed(self, cls: str) -> dict[str, str]:
        """The attribute values fixed by the type (inherited hasValue restrictions)."""
        out: dict[str, str] = {}
        for c in reversed(self.ancestors(cls)):
            out.update(self.fixed_values.get(c, {}))
        return out

    # ------------------------------------------------------------------ what the reasoner adds
    def property_ancestors(self, prop: str) -> tuple[str, ...]:
        """``prop`` and its super-properties (told and inferred)."""
        order, frontier = [prop], [prop]
        while frontier:
            nxt = []
            for p in frontier:
                for q in self.property_parents.get(p, ()):
                    if q not in order:
                        order.append(q)
                        nxt.append(q)
            frontier = nxt
        return tuple(order)

    def entailed_types(self, obj: SceneObject) -> frozenset[str]:
        """Every class the ontology entails for a scene object: its told types, their
        inferred superclasses and the defined classes its types and has-values satisfy."""
        told = tuple(obj.types) or (obj.type,)
        key = (told, obj.color, obj.size, obj.shape, obj.dimensions is not None)
        cached = self._realised.get(key)
        if cached is not None:
            return cached
        said = {"color": obj.color, "size": obj.size, "shape": obj.shape}
        for t in told:
            for attr, value in self.fixed(t).items():
                said[attr] = said.get(attr) or value
        values: dict[str, tuple[Value, ...]] = {  # "_:…": anonymous individuals
            "hasPose": (("_:pose", frozenset({"Pose"})),)}
        if obj.dimensions is not None:
            values["hasDimensions"] = (("_:dimensions", frozenset({"Dimensions"})),)
        for prop, attr in QUALITY_PROPERTIES.items():
            term = said.get(attr)
            if term:
                values[prop] = ((term, frozenset(self.individual_types.get(term, ()))),)
        realiser = Realiser(self.definitions, self.ancestors, self.property_ancestors,
                            self.property_reasoner(), self._individual_types)
        result = realiser.types(set(told), values)
        self._realised[key] = result
        return result

    def property_reasoner(self) -> PropertyReasoner:
        """The property characteristics of the prior, closed once per vocabulary."""
        if not self._reasoner:
            self._reasoner.append(PropertyReasoner(self.property_axioms,
                                                   self.property_ancestors))
        return self._reasoner[0]

    def _individual_types(self, name: str) -> frozenset[str]:
        return frozenset(self.individual_types.get(name.lower(), ()))

    def hides_members(self, cls: str) -> bool:
        """True when the ontology entails instances of ``cls`` that the told 'is' closure
        misses: a class below it only by inference, or a defined class below it."""
        cached = self._hidden.get(cls)
        if cached is not None:
            return cached
        hidden = any(self.is_a(c, cls) and not self._told_is_a(c, cls) for c in self.parents)
        hidden = hidden or any(self.is_a(d, cls) for d in self.definitions)
        self._hidden[cls] = hidden
        return hidden

    def _told_is_a(self, cls: str, ancestor: str) -> bool:
        seen, frontier = {cls}, [cls]
        while frontier:
            if ancestor in frontier:
                return True
            nxt = [p for c in frontier for p in self.told_parents.get(c, ()) if p not in seen]
            seen.update(nxt)
            frontier = nxt
        return False

    def signatures_of(self, cls: str, *, observed_only: bool = False) -> tuple[Signature, ...]:
        """The recognition signatures of ``cls`` (``observed_only``: those learned from
        objects)."""
        found = self.signatures.get(cls, ())
        return tuple(s for s in found if s.observed) if observed_only else found

    def observed_signatures(self) -> list[Signature]:
        """Every signature learned from a named object, by type and name."""
        return [s for cls in sorted(self.signatures) for s in self.signatures[cls] if s.observed]

    # ------------------------------------------------------------------ building
    @classmethod
    def from_rows(
        cls,
        *,
        class_rows: Iterable[tuple[str, str | None, str | None, str | None]],
        quality_rows: Iterable[tuple[str, str, str | None, float | None, float | None]],
        restriction_rows: Iterable[tuple[str, str, str, str]],
        action_rows: Iterable[tuple[Any, ...]],
        lexicon: Lexicon,
        version: str = "",
        classification: Classification | None = None,
        definitions: Mapping[str, tuple[ClassExpr, ...]] | None = None,
        property_axioms: PropertyAxioms | None = None,
        signature_rows: Iterable[tuple[object, ...]] = (),
    ) -> Vocabulary:
        """Build the vocabulary from the rows of the store's vocabulary queries (IRIs) and
        what the reasoner entails (``classification``; None: the told hierarchy only)."""
        parents: dict[str, list[str]] = {}
        labels: dict[str, str] = {}
        prefixes: dict[str, str] = {}
        for c_iri, p_iri, label, prefix in class_rows:
            c = local_name(c_iri)
            parents.setdefault(c, [])
            if p_iri is not None:
                p = local_name(p_iri)
                if p != "Thing" and p != c and p not in parents[c]:
                    parents[c].append(p)
            if label is not None and c not in labels:
                labels[c] = str(label)
            if prefix is not None:
                prefixes[c] = str(prefix)
        colors: dict[str, str] = {}
        sizes: dict[str, tuple[float, float]] = {}
        shapes: set[str] = set()
        quality_rows_list = list(quality_rows)
        for t_iri, kind_iri, srgb, low, high in quality_rows_list:
            term, kind = local_name(t_iri).lower(), local_name(kind_iri)
            if kind == "Color":
                colors[term] = str(srgb) if srgb is not None else ""
            elif kind == "Size":
                sizes[term] = (float(low if low is not None else 0.0),
                               float(high if high is not None else float("inf")))
            else:
                shapes.add(term)
        fixed: dict[str, dict[str, str]] = {}
        for c_iri, p_iri, kind, value in restriction_rows:
            attr = QUALITY_PROPERTIES.get(local_name(p_iri))
            if kind == "value" and attr is not None:
                fixed.setdefault(local_name(c_iri), {})[attr] = local_name(value).lower()
        told = {c: tuple(ps) for c, ps in parents.items()}
        individual_types: dict[str, set[str]] = {}
        for t_iri, kind_iri, *_ in quality_rows_list:
            individual_types.setdefault(local_name(t_iri).lower(), set()).add(
                local_name(kind_iri))
        property_parents: dict[str, set[str]] = {}
        if classification is not None:
            _add_inferred(parents, classification)
            for p_iri, supers in classification.superproperties.items():
                property_parents.setdefault(local_name(p_iri), set()).update(
                    local_name(q) for q in supers)
            for i_iri, i_types in classification.instance_types.items():
                individual_types.setdefault(local_name(i_iri).lower(), set()).update(
                    local_name(t) for t in i_types)
        vocab = cls(
            parents={c: tuple(ps) for c, ps in parents.items()},
            labels=labels, prefixes=prefixes, colors=colors, sizes=sizes,
            shapes=frozenset(shapes), fixed_values=fixed, actions=(),
            lexicon=lexicon, version=version, told_parents=told,
            definitions=dict(definitions or {}),
            property_axioms=property_axioms or PropertyAxioms(),
            property_parents={p: tuple(sorted(q - {p})) for p, q in property_parents.items()},
            individual_types={i: tuple(sorted(t)) for i, t in individual_types.items()},
            signatures=_signatures(signature_rows),
        )
        # an action's class is read from the class tree (told and inferred) built above
        return replace(vocab, actions=_actions(action_rows, vocab))


def _actions(rows: Iterable[tuple[Any, ...]], vocab: Vocabulary) -> tuple[ActionInfo, ...]:
    """The action individuals from the rows of ``actions.rq`` (one per class, actor and
    destination of each): of an individual's classes, the narrowest under Action."""

    def action_class(c: str) -> bool:
        return c != "Action" and vocab.is_a(c, "Action")

    grouped: dict[str, dict[str, set[str] | str]] = {}
    for a_iri, k_iri, actor, obj, dest, skill, *rest in rows:
        cls = local_name(k_iri)
        if not action_class(cls):
            continue  # owl:NamedIndividual, or a class of another kind
        entry = grouped.setdefault(local_name(a_iri), {
            "class": cls, "actors": set(), "object": local_name(obj),
            "dests": set(), "skill": str(skill),
            "learned": "yes" if rest and rest[0] is not None else ""})
        if cls != entry["class"] and vocab.is_a(cls, str(entry["class"])):
            entry["class"] = cls  # of two action classes, the narrower
        actors = entry["actors"]
        dests = entry["dests"]
        assert isinstance(actors, set) and isinstance(dests, set)
        actors.add(local_name(actor))
        if dest is not None:
            dests.add(local_name(dest))
    return tuple(
        ActionInfo(name=name, action_class=str(e["class"]),
                   actor_types=tuple(sorted(e["actors"])),
                   object_type=str(e["object"]),
                   destination_types=tuple(sorted(e["dests"])),
                   skill=str(e["skill"]), learned=bool(e["learned"]))
        for name, e in sorted(grouped.items())
    )


def _add_inferred(parents: dict[str, list[str]], classification: Classification) -> None:
    """Add HermiT's direct superclasses and equivalences to the told parents (in place)."""
    for related in (classification.superclasses, classification.equivalents):
        for c_iri, others in related.items():
            c = local_name(c_iri)
            own = parents.setdefault(c, [])
            for o_iri in others:
                p = local_name(o_iri)
                if p != c and p not in own:
                    own.append(p)


def _signatures(rows: Iterable[tuple[object, ...]]) -> dict[str, tuple[Signature, ...]]:
    """Signatures by class from the rows of ``signatures.rq`` (one per signature: a row
    repeated by a second colour or shape keeps the first)."""
    found: dict[str, Signature] = {}
    for sig, typ, long_side, short_side, height, color, shape, source, view, note in rows:
        name = local_name(str(sig))
        if name in found:
            continue
        found[name] = Signature(
            name=name, type=local_name(str(typ)), long_side=float(str(long_side)),
            short_side=float(str(short_side)), height=float(str(height)),
            color=local_name(str(color)).lower() if color is not None else None,
            shape=local_name(str(shape)).lower() if shape is not None else None,
            source=str(source) if source is not None else "observed",
            view=str(view) if view is not None else None,
            note=str(note) if note is not None else "")
    by_type: dict[str, list[Signature]] = {}
    for s in sorted(found.values(), key=lambda s: s.name):
        by_type.setdefault(s.type, []).append(s)
    return {t: tuple(v) for t, v in by_type.items()}
