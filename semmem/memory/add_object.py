"""The paper's add-object procedure: from a perceived record to a named, typed individual.

1. **type lookup**: the record's type (a class name or a label or synonym) is looked up in the
   prior knowledge; a record without a type becomes a ``NewObject`` (the paper's new object);
2. **naming**: the individual is named ``<label>_<N>`` with a per-type counter that starts at 1
   and never reuses a number in the scene (``nut_1``, ``new_obj_1``);
3. **instance-of**: the individual is linked to its type (``rdf:type``);
4. **has-structure**: the type's has-restrictions are copied: a value the type fixes (a Nut
   is hexagonal) is given to the individual, and a record that contradicts it is refused;
5. **property values**: colour, size, shape, pose and dimensions from the record; a size
   not given is derived from the dimensions and the size bounds of the ontology.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from semmem.errors import ValidationError
from semmem.memory.terms import individual_name
from semmem.memory.vocabulary import Vocabulary
from semmem.records import PerceivedObject, SceneObject

UNKNOWN_TYPE = "NewObject"


@dataclass
class Namer:
    """Per-type counters of one scene: gives ``nut_1``, ``nut_2`` … and never reuses a number."""

    vocabulary: Vocabulary
    counters: dict[str, int]

    def __post_init__(self) -> None:
        self.changed: dict[str, int] = {}

    def next_name(self, type_name: str) -> str:
        number = self.counters.get(type_name, 0) + 1
        self.counters[type_name] = number
        self.changed[type_name] = number
        return individual_name(self.vocabulary.prefix(type_name), number)


def resolve_record(record: PerceivedObject, vocab: Vocabulary, index: int = 0,
                   origin: str = "scene") -> SceneObject:
    """Steps 1, 3, 4 and 5 of add-object: the individual a record becomes, still unnamed.

    Args:
        record: a record that passed the SHACL shapes.
        vocab: the prior knowledge.
        index: the record's position in its file (for messages).
        origin: the file (for messages).

    Raises:
        ValidationError: the record contradicts its type's has-structure.
    """
    type_name = vocab.resolve_type(record.type) if record.type is not None else UNKNOWN_TYPE
    values: dict[str, str | None] = {}
    for kind in ("color", "size", "shape"):
        word = getattr(record, kind)
        values[kind] = vocab.resolve_quality(kind, word) if word is not None else None
    for kind, fixed in vocab.fixed(type_name).items():
        given = values.get(kind)
        if given is not None and given != fixed:
            where = f"{origin}: record {index + 1} (objects[{index}])"
            raise ValidationError(
                f"{where} contradicts the ontology",
                [f"{where}, field '{kind}': a {type_name} is {fixed} in the ontology, "
                 f"the record says {given}"],
            )
        values[kind] = fixed
    if values["size"] is None and record.dimensions is not None:
        values["size"] = vocab.size_for_extent(max(record.dimensions))
    return SceneObject(
        name="", type=type_name, position=record.position,
        color=values["color"], size=values["size"], shape=values["shape"],
        orientation=record.orientation, dimensions=record.dimensions,
        confidence=record.confidence, label=record.label,
    )


def add_object(record: PerceivedObject, vocab: Vocabulary, namer: Namer, index: int = 0,
               origin: str = "scene") -> SceneObject:
    """The whole add-object procedure for one record: the named individual to add."""
    obj = resolve_record(record, vocab, index, origin)
    return replace(obj, name=namer.next_name(obj.type))


def robot_individuals(robot_class: str, existing: Mapping[str, str], namer: Namer
                      ) -> dict[str, str]:
    """The robot individual of a scene (``yumi_1``): kept if present, else named anew."""
    for _name, cls in existing.items():
        if cls == robot_class:
            return {}
    return {namer.next_name(robot_class): robot_class}
