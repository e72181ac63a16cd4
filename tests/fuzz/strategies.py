"""Hypothesis strategies for the fuzzing campaign: the five kinds of input semmem takes, each
drawn three ways, from the saved corpus (tests/data/fuzz) outward:

- a corpus file as it is, or mutated: bytes flipped, cut, repeated, hostile tokens spliced in
  (entity references, aliases, tags, NaN, 1e999, controls, surrogate escapes, deep brackets);
- generated structure: scene records and demonstrations whose fields take valid values, edge
  values and hostile ones (NaN, infinities, huge and negative numbers, booleans, strings,
  lists, controls, lone surrogates, very long text), written as JSON or YAML (with anchors);
- for ontology files, the packaged ontology with one hostile edit: a literal, an IRI, a
  language tag or a datatype replaced, an entity DOCTYPE (plain, nested, external,
  parameter), an import, an element removed, the file cut.

Each case is a ``Case``: its kind, a short name of how it was made, and the bytes of the file
(or the text of an instruction).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from hypothesis import strategies as st

CORPUS = Path(__file__).resolve().parents[1] / "data" / "fuzz"
KINDS = ("scene", "ontology", "answers", "demonstration", "instruction", "output", "query",
         "cloud", "image")
"""The kinds of input; the last four (issue 29) are drawn by tests/fuzz/output_cases.py,
query_cases.py and media_cases.py."""


@dataclass(frozen=True)
class Case:
    """One input of the campaign."""

    kind: str
    how: str
    data: bytes


@cache
def corpus(kind: str) -> tuple[bytes, ...]:
    """The saved files of ``kind`` (and the cases the campaign found and saved)."""
    files = sorted((CORPUS / kind).glob("*")) + sorted((CORPUS / "found" / kind).glob("*.case"))
    return tuple(p.read_bytes() for p in files if p.is_file())


@cache
def base_ontology() -> bytes:
    from semmem.memory.files import packaged_ontology

    return packaged_ontology().read_bytes()


# ---------------------------------------------------------------------- hostile atoms
HOSTILE_TEXT = ["\x00", "\x01", "\r", "\x7f", "\x85", "\u2028", "\u202e", "\ufeff", "\uffff",
                "\ud83e", "\udd5c", "\ud83e\udd5c", "é", "\t", "\n", '"', "'", "\\", "<", ">",
                "&", "{", "}", "]]>", "%", "%zz", " ", "\u00a0", "#", "$(reboot)",
                '" } ; DROP ALL ; #']
HOSTILE_TOKENS = [b"&a;", b"&#0;", b"&#1;", b"&#xD800;", b"*a", b"&a ", b"<<: *a",
                  b"!!python/object:os.system", b"!!binary", b"NaN", b"-Infinity", b"1e999",
                  b"-0.0", b"0x1f", b".inf",
                  b"\x00", b"\xff\xfe", b"\xef\xbb\xbf", b"\xed\xa0\x80", b"\\ud800",
                  b"[" * 40, b"{" * 40, b'"' * 3, b"\r\n", b"\x85", b"?", b"- ", b"---",
                  b"<!ENTITY", b"]]>", b"%p;", b"9" * 80]
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10 ** 30), max_value=10 ** 30),
    st.sampled_from([0.0, -0.0, -0.2, 1.0, 0.8, -0.8, -0.05, 0.6, 6.2832, -6.2832, 1e-300,
                     5e-324, 1e308, 0.05, 40.0, 0.5, 10 ** 400]),
)
SOME_NUMBER = st.one_of(NUMBERS, st.booleans(), st.none(), st.text(max_size=5),
                        st.lists(st.integers(), max_size=2))


def hostile_text(max_size: int = 40) -> st.SearchStrategy[str]:
    """Text that mixes words with the characters an RDF serialisation may not carry."""
    atoms = st.one_of(st.sampled_from(HOSTILE_TEXT), st.text(max_size=6),
                      st.sampled_from(["nut", "green", "Nut", "sprocket", "part", "a", "is"]))
    return st.lists(atoms, max_size=max_size // 4).map("".join) | st.text(max_size=max_size)


# ---------------------------------------------------------------------- byte mutations
@st.composite
def mutated(draw: st.DrawFn, seed: bytes) -> bytes:
    """A seed with a few byte-level mutations."""
    data = bytearray(seed)
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["flip", "insert", "delete", "cut", "repeat", "token"]))
        at = draw(st.integers(0, max(len(data), 1) - 1)) if data else 0
        if op == "flip" and data:
            data[at] = draw(st.integers(0, 255))
        elif op == "insert":
            data[at:at] = draw(st.binary(min_size=1, max_size=8))
        elif op == "delete" and data:
            del data[at:at + draw(st.integers(1, 16))]
        elif op == "cut":
            del data[at:]
        elif op == "repeat" and data:
            piece = bytes(data[at:at + draw(st.integers(1, 64))])
            data[at:at] = piece * draw(st.integers(2, 50))
        elif op == "token":
            data[at:at] = draw(st.sampled_from(HOSTILE_TOKENS))
    return bytes(data)


def from_corpus(kind: str, mutate: bool) -> st.SearchStrategy[Case]:
    seeds = st.sampled_from(corpus(kind))
    if not mutate:
        return seeds.map(lambda d: Case(kind, "corpus", d))
    return seeds.flatmap(mutated).map(lambda d: Case(kind, "mutated", d))


# ---------------------------------------------------------------------- scene files
TYPES = ["Nut", "Screw", "Bolt", "Washer", "Clip", "Box", "Tray", "nut", "hex nut", "unknown",
         "Color", "YuMi", "Sprockett", "PhysicalObject"]
COLORS = ["green", "blue", "red", "gray", "grey", "purpel", "Green"]


def _mostly(valid: st.SearchStrategy[object], hostile: st.SearchStrategy[object]
            ) -> st.SearchStrategy[object]:
    """Valid values six times in seven: the accepted path (writes, exports) is fuzzed too.
    (Not ``one_of(valid, valid, …)``: hypothesis would count the same branch once.)"""
    return st.sampled_from([True] * 6 + [False]).flatmap(lambda ok: valid if ok else hostile)


# True about one time in ten (hypothesis draws small integers more often than others, so
# ``integers(0, 9) == 0`` would be true far more often)
RARELY = st.sampled_from([False] * 9 + [True])


POSITION = st.tuples(st.floats(-0.2, 1.0), st.floats(-0.8, 0.8), st.floats(-0.05, 0.6))
ANGLES = st.tuples(*[st.floats(-6.2832, 6.2832)] * 3)
EXTENTS = st.tuples(*[st.floats(1e-4, 1.0)] * 3)


@st.composite
def scene_record(draw: st.DrawFn) -> object:
    def vector(valid: st.SearchStrategy[tuple[float, ...]]) -> object:
        return draw(_mostly(valid.map(list), st.one_of(st.lists(SOME_NUMBER, max_size=4),
                                                        SOME_NUMBER)))

    record: dict[object, object] = {"position": vector(POSITION)}
    fields = draw(st.sets(st.sampled_from(["type", "type", "color", "size", "shape",
                                           "orientation", "dimensions", "confidence",
                                           "label", "label", "colour"]), max_size=6))
    for name in fields:
        if name == "orientation":
            record[name] = vector(ANGLES)
        elif name == "dimensions":
            record[name] = vector(EXTENTS)
        elif name == "confidence":
            record[name] = draw(_mostly(st.floats(0, 1), SOME_NUMBER))
        elif name == "type":
            record[name] = draw(_mostly(st.sampled_from(TYPES[:9]),
                                        st.one_of(st.sampled_from(TYPES), hostile_text(),
                                                  SOME_NUMBER)))
        elif name == "color":
            record[name] = draw(_mostly(st.sampled_from(COLORS[:5]), hostile_text()))
        elif name == "size":
            record[name] = draw(_mostly(st.sampled_from(["big", "small"]), hostile_text()))
        elif name == "shape":
            record[name] = draw(_mostly(st.sampled_from(["hexagonal", "round"]),
                                        hostile_text()))
        elif name == "label":
            record[name] = draw(_mostly(st.text(max_size=40), st.one_of(
                hostile_text(300), st.sampled_from(["x" * 201, "x" * 1001]), SOME_NUMBER)))
        else:
            record[name] = draw(hostile_text())
    if not draw(RARELY):
        return record
    return draw(st.sampled_from([[record], "text", None, 3]))


@st.composite
def scene_document(draw: st.DrawFn) -> Case:
    objects = draw(st.lists(scene_record(), max_size=4))
    doc: dict[object, object] = {"objects": objects}
    if draw(st.booleans()):
        doc["robot"] = draw(_mostly(st.sampled_from(["YuMi", "yumi"]), st.one_of(
            st.sampled_from(["Nut", ""]), hostile_text(), SOME_NUMBER)))
    if draw(RARELY):
        doc[draw(st.sampled_from(["extra", "Objects", "3"]))] = 1
    as_json = json.dumps(doc, ensure_ascii=draw(st.booleans()), allow_nan=True,
                         default=str)
    style = draw(st.sampled_from(["json", "json", "yaml-flow", "yaml-flow", "yaml-anchors"]))
    if style == "json":
        return Case("scene", "generated-json", as_json.encode("utf-8", "surrogatepass"))
    if style == "yaml-flow":  # JSON is flow YAML; the JSON escapes hold in double quotes
        return Case("scene", "generated-yaml", as_json.encode("utf-8", "surrogatepass"))
    depth = draw(st.integers(1, 12))
    lines = ["objects:", "  - {type: Nut, position: &a0 [0.4, 0.0, 0.003], label: &t0 x}"]
    for i in range(1, depth):
        lines.append(f"  - {{type: Nut, position: [0.3, 0.{i}, 0.003], label: &t{i} [" + ", ".join(
            [f"*t{i - 1}"] * draw(st.integers(1, 12))) + "]}")
    lines.append("  - {type: Screw, position: *a0}")
    return Case("scene", "generated-aliases", ("\n".join(lines) + "\n").encode())


# ---------------------------------------------------------------------- demonstrations
@st.composite
def demonstration_document(draw: st.DrawFn) -> Case:
    def step() -> object:
        pose = draw(_mostly(
            st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1),
                      st.floats(-6.28, 6.28)).map(list),
            st.one_of(st.lists(SOME_NUMBER, max_size=5), SOME_NUMBER)))
        out: dict[str, object] = {"pose": pose}
        for key, valid, hostile in (
                ("motion", st.sampled_from(["joint", "linear"]), st.sampled_from(["fly", 1])),
                ("gripper", st.sampled_from(["open", "close", None]), st.just("x")),
                ("width", st.floats(0, 0.05), SOME_NUMBER),
                ("force", st.floats(0.5, 40), SOME_NUMBER)):
            if draw(st.booleans()):
                out[key] = draw(_mostly(valid, hostile))
        if draw(RARELY) and draw(RARELY):
            out["extra"] = 1
        return out

    doc: dict[str, object] = {"format": "semmem-demonstration", "version": 1,
                              "object_type": "Nut", "steps": []}
    doc["steps"] = [step() for _ in range(draw(_mostly(st.integers(1, 8), st.just(0))))]
    for key, values in (("format", st.sampled_from(["x", None, 1])),
                        ("version", st.sampled_from([2, "1", None, 1.0])),
                        ("object_type", st.one_of(st.sampled_from(["Screw", None, "nut"]),
                                                  hostile_text(), SOME_NUMBER)),
                        ("steps", st.sampled_from(["x", None, {}, [1]]))):
        if draw(RARELY) and draw(st.booleans()):
            doc[key] = draw(values)
    text = json.dumps(doc, allow_nan=True, default=str, ensure_ascii=draw(st.booleans()))
    return Case("demonstration", "generated", text.encode("utf-8", "surrogatepass"))


# ---------------------------------------------------------------------- answers files
@st.composite
def answers_document(draw: st.DrawFn) -> Case:
    name = draw(st.one_of(st.from_regex(r"[a-z]{3,12}", fullmatch=True), hostile_text(20),
                          st.sampled_from(["the", "green", "nut", "pick", "yumi", "a b c"])))
    parent = draw(st.sampled_from(["part", "parts", "container", "gadget", "nut", "Part",
                                   "action"]))
    forms = [f"{name} is a {parent}", f"a {name}, a kind of {parent}", "washer", "yes", "no",
             "1", "7", "pick_nut", "none", name, f"new {name} under {parent}"]
    if draw(st.booleans()):  # a dialogue that can end done: what it is, then how to act
        lines = [draw(st.sampled_from([*forms[:3], f"{name} is a part", "washer"])),
                 draw(st.sampled_from(["pick_nut", "pick_washer", "1", "2", "yes", "no",
                                       "pick_clip", name])),
                 *draw(st.lists(st.sampled_from(forms), max_size=2))]
        if draw(RARELY):  # an empty line, a comment or hostile text in between
            at = draw(st.integers(0, len(lines)))
            lines.insert(at, draw(st.one_of(st.just(""), st.just("#" + name),
                                            hostile_text(30))))
    else:
        lines = draw(st.lists(st.one_of(st.sampled_from(forms), hostile_text(30),
                                        st.just("#" + name), st.just("")), min_size=0,
                              max_size=5))
    end = draw(st.sampled_from(["\n", "\r\n", "\r", ""]))
    text = end.join(lines) + end
    raw = text.encode("utf-8", "surrogatepass")
    if draw(RARELY):
        raw = draw(mutated(raw))
    return Case("answers", "generated", raw)


# ---------------------------------------------------------------------- instructions
WORDS = ["pick", "place", "put", "grab", "the", "a", "green", "blue", "big", "nut", "screw",
         "box", "in", "on", "left", "of", "it", "them", "all", "two", "and", "then", "YuMi,",
         "please", "not", "that", "one", "!", ".", "?", "sprocket", "slide", "me", "between"]


@st.composite
def sentence(draw: st.DrawFn) -> str:
    """An instruction of the grammar's shape (``YuMi, pick the green nut left of the box!``)."""
    parts = [draw(st.sampled_from(["", "YuMi, ", "please ", "could you "])),
             draw(st.sampled_from(["pick", "grab", "take", "put", "place", "pick up"])),
             draw(st.sampled_from(["the", "a", "all the", "two", "the second"])),
             draw(st.sampled_from(["", "green", "blue", "big", "small", "red"])),
             draw(st.sampled_from(["nut", "screw", "box", "clip", "nuts", "washer", "bolt"]))]
    if draw(st.booleans()):
        parts += [draw(st.sampled_from(["left of", "in", "next to", "on", "into"])), "the",
                  draw(st.sampled_from(["box", "tray", "screw", "nut"]))]
    parts.append(draw(st.sampled_from(["", "!", ".", "?"])))
    return " ".join(p for p in parts if p)


@st.composite
def instruction_text(draw: st.DrawFn) -> Case:
    if draw(st.booleans()):
        text = draw(sentence())
        if draw(RARELY):
            at = draw(st.integers(0, len(text)))
            text = text[:at] + draw(hostile_text(6)) + text[at:]
        return Case("instruction", "sentence", text.encode("utf-8", "surrogatepass"))
    words = draw(st.lists(_mostly(st.sampled_from(WORDS),
                                  st.one_of(hostile_text(8), st.integers(-5, 10 ** 12).map(str))),
                          max_size=14))
    text = " ".join(words)
    if draw(RARELY) and draw(RARELY):
        text *= draw(st.integers(2, 300))
    return Case("instruction", "generated", text.encode("utf-8", "surrogatepass"))


# ---------------------------------------------------------------------- ontology files
ONTO_LITERAL = re.compile(rb'(rdf:datatype="http://www.w3.org/2001/XMLSchema#double">)'
                          rb"([^<]*)(<)")
ONTO_ABOUT = re.compile(rb'rdf:about="#([A-Za-z_]+)"')
ONTO_LABEL = re.compile(rb'(<rdfs:label xml:lang=")(en)(">)([^<]*)(<)')


@st.composite
def ontology_document(draw: st.DrawFn) -> Case:
    data = base_ontology()
    edit = draw(st.sampled_from(["literal", "about", "label", "lang", "doctype", "imports",
                                 "delete", "cut", "datatype", "bytes"]))
    matches: list[re.Match[bytes]]
    if edit == "literal":
        matches = list(ONTO_LITERAL.finditer(data))
        m = draw(st.sampled_from(matches))
        value = draw(st.sampled_from([b"NaN", b"INF", b"-INF", b"ten", b"1e400", b"-0", b"",
                                      b"1" * 70, b"0.5", b"&#1;", b"&#133;", b"1e-400"]))
        data = data[:m.start(2)] + value + data[m.end(2):]
    elif edit == "about":
        m = draw(st.sampled_from(list(ONTO_ABOUT.finditer(data))))
        name = draw(st.sampled_from([b"Big Nut", b"Nut%zz", b"Nut.x", b"N<u>t", b"9Nut",
                                     b"N\xc2\xa0ut", b"", b"Nut#2", b"x" * 120, b"N&amp;t"]))
        data = data[:m.start(1)] + name + data[m.end(1):]
    elif edit in ("label", "lang"):
        m = draw(st.sampled_from(list(ONTO_LABEL.finditer(data))))
        if edit == "label":
            text = draw(hostile_text(30)).encode("utf-8", "surrogatepass")
            data = data[:m.start(4)] + text + data[m.end(4):]
        else:
            lang = draw(st.sampled_from([b"e n", b"", b"en-", b"x" * 20, b"en-GB", b"123"]))
            data = data[:m.start(2)] + lang + data[m.end(2):]
    elif edit == "doctype":
        entities = draw(st.sampled_from([
            b'<!ENTITY owl "http://www.w3.org/2002/07/owl#">',
            b'<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;&a;">',
            b'<!ENTITY s SYSTEM "file:///etc/passwd">', b'<!ENTITY % p "x">',
            b'<!ENTITY big "' + b"x" * 5000 + b'">', b"<!ENTITY m '<a/>'>"]))
        head, _, rest = data.partition(b"?>\n")
        data = head + b"?>\n<!DOCTYPE rdf:RDF [" + entities + b"]>\n" + rest
    elif edit == "imports":
        target = draw(st.sampled_from([b"file:///dev/zero", b"http://192.0.2.1/x.owl",
                                       b"https://w3id.org/semmem/base"]))
        data = data.replace(b'<owl:Ontology rdf:about="https://w3id.org/semmem/base">',
                            b'<owl:Ontology rdf:about="https://w3id.org/semmem/base">'
                            b'<owl:imports rdf:resource="' + target + b'"/>', 1)
    elif edit == "delete":
        starts = [m.start() for m in re.finditer(rb"\n<owl:", data)]
        at = draw(st.sampled_from(starts))
        end = data.find(b"\n<", at + 1)
        data = data[:at] + data[end:]
    elif edit == "cut":
        data = data[:draw(st.integers(0, len(data)))]
    elif edit == "datatype":
        data = data.replace(b"XMLSchema#double", draw(st.sampled_from(
            [b"XMLSchema#integer", b"XMLSchema#boolean", b"XMLSchema#dateTime", b"bogus"])), 1)
    else:
        data = draw(mutated(data))
    return Case("ontology", edit, data)


def cases(kind: str) -> st.SearchStrategy[Case]:
    """All the ways of drawing a case of ``kind``: generated six times in ten, a mutated
    corpus file three, a corpus file as it is one (outputs, queries, clouds and images: as
    their modules draw them)."""
    if kind == "output":
        from tests.fuzz.output_cases import output_cases

        return output_cases()
    if kind == "query":
        from tests.fuzz.query_cases import query_cases

        return query_cases()
    if kind in ("cloud", "image"):
        from tests.fuzz.media_cases import cloud_cases, image_cases

        return cloud_cases() if kind == "cloud" else image_cases()
    generated = {"scene": scene_document(), "demonstration": demonstration_document(),
                 "answers": answers_document(), "instruction": instruction_text(),
                 "ontology": ontology_document()}[kind]
    ways = {"generated": generated, "mutated": from_corpus(kind, mutate=True),
            "corpus": from_corpus(kind, mutate=False)}
    return st.sampled_from(["generated"] * 6 + ["mutated"] * 3 + ["corpus"]).flatmap(
        ways.__getitem__)
