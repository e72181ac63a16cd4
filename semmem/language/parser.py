"""The instruction parser: text to a ``Frame`` (INTERFACES.md, ``semmem parse``).

``parse(text, lexicon)`` never raises: whatever the string, it returns a frame, with
``ok: false`` and an ``error`` in words when no action is recognised, when the text is empty
or longer than ``MAX_CHARS``, or when it is not text at all.

How an instruction is read (the grammar is in code, the domain words in the lexicon):

1. ``normalize.tokenize`` lowercases and splits; ``Vocabulary.normalise_words`` corrects
   misspelt words against the lexicon and the function words; ``Vocabulary.tag`` matches
   phrases, longest first.
2. The addressee is a robot name that is not inside a noun phrase, wherever it stands
   ("YuMi, …", "…, YuMi", "hey YuMi …"); ``actor`` is its robot class, or null.
3. Clauses start at an action verb (politeness before it is skipped: "could you", "I'd like
   you to"); several clauses ("… and …", "…, then …", "… and then …") give several steps.
   "Would you mind picking …" reads the -ing form.
4. A clause is ``VERB [me] NP {("," | "and") NP} [particle] [destination] [negation]``.
   Coordinated objects ("the nut and the screw") give one step each, sharing the
   destination.
5. A noun phrase is ``[det | number | all/every/each] {colour | size | shape | superlative}
   head {relation | relative clause}``. The head is a type noun (singular or plural), "one"/
   "ones", or an unknown word (then ``type`` is null, ``noun`` is set, and the word is listed
   in ``unknown``, made singular when it has a plural ending). A plural head without a number
   means ``quantity: "all"``.
   Relations nest to the right: "the screw next to the green nut in the tray" is the screw
   next to (the green nut in the tray). "from X" and "out of X" read as ``in``, "off X" as
   ``on``. A relative clause gives attributes or, with "not", ``negated`` ("the nut that is not
   blue").
6. Destinations: "into"/"onto"/"to" always start one. After a verb that places (an action
   term in ``Lexicon.placing``), the outermost relation of the last object is the destination
   ("put the nut in the box"); "move/bring/put X to/in Y" is one step. A verb that does not
   place but is given a "to"/"into"/"onto" destination ("take the nut to the tray") becomes
   the placing action when the lexicon has exactly one. "Give me X" / "hand X to me" has the
   destination ``{"relation": "to", "object": {"pronoun": "me"}}``.
7. Pronouns: "it"; "them"/"they"/"those ones"/"all of them"; "that one"/"this one"/"that"/
   "this". "that red one" and "those screws" are pronoun phrases with attributes.
8. Points of view. ``left_of``/``right_of`` are the robot's unless the instruction says
   otherwise. "on my left" is ``{"relation": "left_of", "object": {"pronoun": "me"},
   "frame": "operator"}`` (left of the operator, from the operator's side, who faces the
   robot); "on the left"/"on your left" is left of the robot, ``{"pronoun": "you"}``, with no
   frame key. "… from my point of view" (or "from where I stand", "as I see it") puts every
   left/right/front/behind relation of that phrase into ``"frame": "operator"``; a relation
   whose anchor is "me" ("in front of me") is in the operator's frame too.
9. Negation: "the nut that is not blue" and "pick a nut, not the blue one" / "… except the
   blue ones" give ``negated: {"color": "blue"}`` on the object; a negated phrase that names
   a type gives ``{"type": "Nut"}``, a negated pronoun ``{"pronoun": "that one"}``.
10. Corrections: an instruction with no verb that starts with or contains a correction
   marker ("no", "not", "I meant", "instead", "sorry") is a correction of the previous
   instruction: ``correction: true`` and one step with ``action: null`` whose object is what
   is meant now, with what is not meant as its ``negated``. "not that one, the red one" gives
   ``{"type": null, "color": "red", "quantity": 1, "negated": {"pronoun": "that one"}}``; "no,
   the red one" gives the red one without ``negated``. An instruction with a verb that
   starts with a correction marker ("no, pick the red one") is parsed as usual and also has
   ``correction: true``.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Any

from semmem.language import morphology
from semmem.language.frames import Frame, NounPhrase, Relation, Step
from semmem.language.lexicon import Lexicon
from semmem.language.normalize import MAX_CHARS, tokenize
from semmem.language.tagger import Tag, Vocabulary

_ATTRS = ("color", "size", "shape")
_VIEW_RELATIONS = frozenset({"left_of", "right_of", "behind", "in_front_of"})
_NP_START = frozenset({"det", "quant", "num", "one", "ones", "pron", "dem", "type", "color",
                       "size", "shape", "super", "unknown", "me", "other"})
_SKIP_IN_CLAUSE = frozenset({"filler", "particle", "you", "participle"})
_CACHE_SIZE = 8


class _Cursor:
    """Reads one instruction's tags; collects the unknown words in order."""

    def __init__(self, tags: list[Tag]) -> None:
        self.tags = tags
        self.i = 0
        self.unknown: dict[int, str] = {}

    def peek(self, ahead: int = 0) -> Tag | None:
        j = self.i + ahead
        return self.tags[j] if j < len(self.tags) else None

    def kind(self, ahead: int = 0) -> str | None:
        tag = self.peek(ahead)
        return tag.kind if tag is not None else None

    def take(self) -> Tag:
        tag = self.tags[self.i]
        self.i += 1
        return tag

    def skip(self, kinds: frozenset[str]) -> None:
        while self.kind() in kinds:
            self.i += 1


class Parser:
    """Parses instructions against one lexicon (compiled once).

    Args:
        lexicon: the domain words, from the ontology.
    """

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self.vocabulary = Vocabulary(lexicon)
        placing = sorted(set(lexicon.actions.values()) & set(lexicon.placing))
        self._placing = frozenset(placing)
        self._only_placing = placing[0] if len(placing) == 1 else None

    def parse(self, text: object) -> Frame:
        """Parse one instruction; never raises.

        Args:
            text: the instruction; anything that is not a ``str`` gives ``ok: false``.

        Returns:
            The frame (``ok: false`` with ``error`` set when no action is recognised).
        """
        if not isinstance(text, str):
            return Frame(instruction="", ok=False,
                         error=f"expected the instruction as text (str), got "
                               f"{type(text).__name__}")
        if len(text) > MAX_CHARS:
            return Frame(instruction=text, ok=False,
                         error=f"instruction too long: {len(text)} characters, at most "
                               f"{MAX_CHARS} are accepted")
        try:
            return self._parse(text)
        except Exception as exc:  # the contract: never raise on any string
            return Frame(instruction=text, ok=False,
                         error=f"internal parser error ({type(exc).__name__}: {exc}); "
                               "please report this instruction")

    # -- the instruction -------------------------------------------------------------

    def _parse(self, text: str) -> Frame:
        if not text.strip():
            return Frame(instruction=text, ok=False,
                         error="empty instruction: expected a sentence such as "
                               "'YuMi, pick the green nut!'")
        words, written = self.vocabulary.normalise_words(tokenize(text))
        tags = self.vocabulary.tag(words, written)
        actor, tags = self._addressee(tags)
        cur = _Cursor(tags)
        for idx, tag in enumerate(tags):
            if tag.kind == "unknown":
                cur.unknown[idx] = tag.value
        markers = {t.kind for t in tags}
        starts_corrected = self._starts_with_correction(tags)
        steps: list[Step] = []
        if "action" in markers:
            last_action: str | None = None
            while cur.peek() is not None:
                if cur.kind() == "action":
                    last_action = cur.peek().value  # type: ignore[union-attr]
                    steps.extend(self._clause(cur))
                elif last_action is not None and cur.kind() in ("conj", "comma"):
                    gapped = self._gapped(cur, last_action)
                    if gapped:
                        steps.extend(gapped)
                    else:
                        cur.i += 1
                else:
                    cur.i += 1
            correction = starts_corrected
        elif markers & {"corr", "neg", "except", "but"}:
            step = self._correction(cur)
            if step is not None:
                steps.append(step)
            correction = step is not None
        else:
            correction = False
        unknown = list(OrderedDict.fromkeys(w for _, w in sorted(cur.unknown.items())))
        if not steps:
            said = f" (words not known: {', '.join(unknown)})" if unknown else ""
            return Frame(instruction=text, ok=False, actor=actor, unknown=unknown,
                         error="no action recognised: expected a verb such as 'pick' or "
                               f"'place'{said}")
        return Frame(instruction=text, ok=True, actor=actor, steps=steps, unknown=unknown,
                     correction=correction)

    @staticmethod
    def _starts_with_correction(tags: list[Tag]) -> bool:
        for tag in tags:
            if tag.kind in ("filler", "comma", "end", "you"):
                continue
            return tag.kind in ("corr", "neg")
        return False

    @staticmethod
    def _addressee(tags: list[Tag]) -> tuple[str | None, list[Tag]]:
        """Take out robot names that are not inside a noun phrase."""
        actor: str | None = None
        kept: list[Tag] = []
        for tag in tags:
            if tag.kind == "robot":
                prev = kept[-1].kind if kept else None
                if prev not in ("det", "dem", "quant", "num", "of", "rel", "me"):
                    if actor is None:
                        actor = tag.value
                    continue
                kept.append(Tag("unknown_robot", tag.value, tag.words))
                continue
            kept.append(tag)
        return actor, kept

    # -- clauses ---------------------------------------------------------------------

    def _gapped(self, cur: _Cursor, action: str) -> list[Step]:
        """"…, then the screw" / "… and the screw to the tray": the verb left out.

        Reads the separators at the cursor; when a noun phrase (not a verb) follows, parses
        a clause with the previous clause's verb. Returns no steps, with the cursor where it
        was, otherwise.
        """
        save = cur.i
        cur.skip(frozenset({"conj", "comma", "filler"}))
        if cur.kind() not in _NP_START or cur.kind() in ("unknown",):
            cur.i = save
            return []
        return self._clause(cur, action)

    def _clause(self, cur: _Cursor, gapped_action: str | None = None) -> list[Step]:
        action = cur.take().value if gapped_action is None else gapped_action
        cur.skip(frozenset({"particle", "comma", "filler"}))
        recipient = False
        if cur.kind() == "me":
            cur.i += 1
            recipient = True
        objects: list[NounPhrase] = []
        first = self._np(cur)
        if first is not None:
            objects.append(first)
            while True:
                save = cur.i
                if cur.kind() == "comma" or (cur.kind() == "conj"
                                             and cur.peek().value == "and"):  # type: ignore[union-attr]
                    cur.i += 1
                    if cur.kind() == "conj" and cur.peek().value == "and":  # type: ignore[union-attr]
                        cur.i += 1
                    cur.skip(frozenset({"filler"}))
                    if cur.kind() in _NP_START:
                        nxt = self._np(cur)
                        if nxt is not None:
                            objects.append(nxt)
                            continue
                cur.i = save
                break
        destination: Relation | None = None
        while True:
            kind = cur.kind()
            tag = cur.peek()
            if tag is None:
                break
            if kind in _SKIP_IN_CLAUSE:
                cur.i += 1
            elif kind == "rel" and tag.value[1] == "dest" and destination is None:
                cur.i += 1
                anchor = self._np(cur)
                if anchor is None:
                    break
                destination = self._relation(tag.value[0], anchor)
            elif (kind in ("rel", "side") and destination is None and action in self._placing
                  and (kind == "side" or tag.value[1] == "at")):
                cur.i += 1
                if kind == "side":
                    destination = self._side(tag)
                    continue
                anchor = self._np(cur)
                if anchor is None:
                    break
                destination = self._relation(tag.value[0], anchor)
            elif kind in ("neg", "except", "but") and objects:
                cur.i += 1
                cur.skip(frozenset({"comma", "filler"}))
                other = self._np(cur)
                if other is None:
                    break
                _negate(objects[-1], other)
            elif kind == "comma" and cur.kind(1) in ("neg", "except", "but", "opframe"):
                cur.i += 1
            elif kind == "opframe":
                cur.i += 1
                for obj in objects:
                    _operator_frame(obj.relation)
                _operator_frame(destination)
            else:
                break
        if destination is None and action in self._placing and objects:
            last = objects[-1]
            if last.relation is not None:
                destination, last.relation = last.relation, None
        if destination is None and recipient:
            destination = Relation("to", NounPhrase(pronoun="me", quantity=None))
        if (destination is not None and action not in self._placing
                and self._only_placing is not None):
            action = self._only_placing
        if not objects:
            return [Step(action=action, object=None, destination=destination)]
        return [Step(action=action, object=obj, destination=destination) for obj in objects]

    def _correction(self, cur: _Cursor) -> Step | None:
        """A verbless correction: what is meant, with what is not meant as ``negated``."""
        positive: NounPhrase | None = None
        negatives: list[NounPhrase] = []
        negate_next = False
        while cur.peek() is not None:
            kind = cur.kind()
            if kind in ("neg", "except"):
                negate_next = True
                cur.i += 1
            elif kind == "but":
                negate_next = False
                cur.i += 1
            elif kind in _NP_START:
                np = self._np(cur)
                if np is None:
                    cur.i += 1
                    continue
                if negate_next:
                    negatives.append(np)
                elif positive is None:
                    positive = np
                negate_next = False
            else:
                if kind in ("comma", "end", "conj", "corr"):
                    negate_next = False if kind != "comma" else negate_next
                cur.i += 1
        if positive is None and not negatives:
            return None
        target = positive if positive is not None else NounPhrase()
        for neg in negatives:
            _negate(target, neg)
        return Step(action=None, object=target, destination=None)

    # -- noun phrases ----------------------------------------------------------------

    def _np(self, cur: _Cursor) -> NounPhrase | None:
        start = cur.i
        tag = cur.peek()
        if tag is None:
            return None
        if tag.kind == "pron":
            cur.i += 1
            np = NounPhrase(pronoun=tag.value, quantity=None)
            return self._postmodifiers(cur, np)
        if tag.kind == "me":
            cur.i += 1
            return NounPhrase(pronoun="me", quantity=None)
        if tag.kind == "you":
            cur.i += 1
            return NounPhrase(pronoun="you", quantity=None)
        if tag.kind == "dem":
            cur.i += 1
            plural = tag.value == "pl"
            np = NounPhrase(pronoun="them" if plural else "that one", quantity=None)
            self._modifiers(cur, np)
            head = cur.peek()
            if head is not None and head.kind == "type":
                np.type = head.value[0]
                cur.i += 1
            elif head is not None and head.kind in ("one", "ones"):
                cur.i += 1
            return self._postmodifiers(cur, np)
        quantity: Any = None
        seen_det = False
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind == "det":
                seen_det = True
                if tag.value == "indef" and quantity is None:
                    quantity = 1
                cur.i += 1
            elif tag.kind == "quant":
                quantity = "all"
                cur.i += 1
            elif tag.kind == "num" or (tag.kind == "one" and cur.kind(1) in (
                    "type", "color", "size", "shape", "unknown", "of", "super")):
                quantity = tag.value
                cur.i += 1
            elif tag.kind == "of" and (seen_det or quantity is not None):
                cur.i += 1
                if cur.kind() == "pron":
                    pron = cur.take()
                    return self._postmodifiers(cur, NounPhrase(pronoun=pron.value,
                                                               quantity=None))
            else:
                break
        np = NounPhrase(quantity=None)
        modifiers = self._modifiers(cur, np)
        # "the biggest of the clips": the phrase after "of" gives the head
        if cur.kind() == "of" and (modifiers or seen_det) and cur.kind(1) in _NP_START:
            cur.i += 1
            inner = self._np(cur)
            if inner is not None:
                for key in ("type", *_ATTRS, "superlative", "relation", "noun"):
                    if getattr(np, key) is None:
                        setattr(np, key, getattr(inner, key))
                np.quantity = quantity if quantity is not None else 1
                return np
        plural = False
        head_tag = cur.peek()
        if head_tag is not None and head_tag.kind == "type":
            cur.i += 1
            np.type, plural = head_tag.value
        elif head_tag is not None and head_tag.kind in ("one", "ones"):
            cur.i += 1
            plural = head_tag.kind == "ones"
        elif modifiers and modifiers[-1].kind == "unknown":
            noun_index = cur.i - 1
            word = modifiers[-1].value
            single = morphology.singular(word)
            if single is not None:
                plural = True
                word = single
            np.noun = word
            cur.unknown[noun_index] = word
        elif not modifiers and not seen_det and quantity is None:
            cur.i = start
            return None
        if quantity is None:
            quantity = "all" if plural else 1
        np.quantity = quantity
        return self._postmodifiers(cur, np)

    def _modifiers(self, cur: _Cursor, np: NounPhrase) -> list[Tag]:
        """Adjectives before the head; unknown words are kept as possible nouns."""
        seen: list[Tag] = []
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind in _ATTRS:
                setattr(np, tag.kind, tag.value)
            elif tag.kind == "other":
                np.negated = {**(np.negated or {}), "pronoun": "that one"}
            elif tag.kind == "super":
                np.superlative = tag.value
            elif tag.kind == "unknown":
                pass
            elif (tag.kind == "comma" or (tag.kind == "conj" and tag.value == "and")) and \
                    seen and seen[-1].kind in _ATTRS and cur.kind(1) in _ATTRS:
                cur.i += 1
                continue
            else:
                break
            seen.append(tag)
            cur.i += 1
        return seen

    def _postmodifiers(self, cur: _Cursor, np: NounPhrase) -> NounPhrase:
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind == "rel" and tag.value[1] in ("at", "src") and np.relation is None:
                save = cur.i
                cur.i += 1
                anchor = self._np(cur)
                if anchor is None:
                    cur.i = save
                    break
                np.relation = self._relation(tag.value[0], anchor)
            elif tag.kind == "side" and np.relation is None:
                cur.i += 1
                np.relation = self._side(tag)
            elif tag.kind == "participle" and cur.kind(1) in ("rel", "side"):
                cur.i += 1
            elif tag.kind in ("relpron", "dem") and (
                    tag.kind == "relpron" or cur.kind(1) == "cop"):
                save = cur.i
                cur.i += 1
                if tag.kind == "dem" or cur.kind() == "cop":
                    cur.skip(frozenset({"cop"}))
                if not self._predicate(cur, np):
                    cur.i = save
                    break
            else:
                break
        return np

    def _predicate(self, cur: _Cursor, np: NounPhrase) -> bool:
        """'(that is) [not] blue [and small]' or '(that is) in the box'."""
        said = False
        negate = False
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind == "neg":
                negate = True
            elif tag.kind in _ATTRS:
                if negate:
                    np.negated = {**(np.negated or {}), tag.kind: tag.value}
                else:
                    setattr(np, tag.kind, tag.value)
                said = True
            elif tag.kind == "super" and not negate:
                np.superlative = tag.value
                said = True
            elif tag.kind in ("det", "one", "filler"):
                pass
            elif tag.kind in ("rel", "side") and not negate and np.relation is None and (
                    tag.kind == "side" or tag.value[1] in ("at", "src")):
                cur.i += 1
                if tag.kind == "side":
                    np.relation = self._side(tag)
                else:
                    anchor = self._np(cur)
                    if anchor is None:
                        return said
                    np.relation = self._relation(tag.value[0], anchor)
                said = True
                continue
            elif tag.kind in ("comma", "conj", "except") and tag.value in (None, "and") \
                    and said and cur.kind(1) in ("neg", "cop", *_ATTRS):
                negate = False
            elif tag.kind == "cop" and said:
                pass
            else:
                break
            cur.i += 1
        return said

    @staticmethod
    def _relation(relation: str, anchor: NounPhrase) -> Relation:
        frame = "operator" if (anchor.pronoun == "me" and relation in _VIEW_RELATIONS) \
            else None
        return Relation(relation, anchor, frame=frame)

    @staticmethod
    def _side(tag: Tag) -> Relation:
        relation, anchor, frame = tag.value
        return Relation(relation, NounPhrase(pronoun=anchor, quantity=None), frame=frame)


def _negate(target: NounPhrase, other: NounPhrase) -> None:
    """Put what ``other`` says into ``target.negated``."""
    negated = dict(target.negated or {})
    if other.pronoun is not None and other.type is None and not any(
            getattr(other, a) for a in _ATTRS):
        negated["pronoun"] = other.pronoun
    for key in _ATTRS:
        value = getattr(other, key)
        if value is not None:
            negated[key] = value
    if other.type is not None and other.type != target.type:
        negated["type"] = other.type
    if other.superlative is not None:
        negated["superlative"] = other.superlative
    if negated:
        target.negated = negated


def _operator_frame(relation: Relation | None) -> None:
    """Mark every view-dependent relation of a chain as seen from the operator."""
    while relation is not None:
        if relation.relation in _VIEW_RELATIONS:
            relation.frame = "operator"
        relation = relation.object.relation


_parsers: OrderedDict[tuple[int, int], tuple[Lexicon, Parser]] = OrderedDict()


def _fingerprint(lexicon: Lexicon) -> int:
    return hash((
        frozenset(lexicon.types.items()), frozenset(lexicon.robots.items()),
        frozenset(lexicon.colors.items()), frozenset(lexicon.sizes.items()),
        frozenset(lexicon.shapes.items()), frozenset(lexicon.actions.items()),
        frozenset(lexicon.plurals.items()), lexicon.placing,
    ))


def parser_for(lexicon: Lexicon) -> Parser:
    """The compiled parser of ``lexicon``, reused while the lexicon's words stay the same.

    A few compiled parsers are kept (keyed by the lexicon object and a fingerprint of its
    words), so that a lexicon extended in place or replaced is compiled afresh.
    """
    key = (id(lexicon), _fingerprint(lexicon))
    hit = _parsers.get(key)
    if hit is not None and hit[0] is lexicon:
        _parsers.move_to_end(key)
        return hit[1]
    parser = Parser(lexicon)
    _parsers[key] = (lexicon, parser)
    while len(_parsers) > _CACHE_SIZE:
        _parsers.popitem(last=False)
    return parser


def parse(text: str, lexicon: Lexicon) -> Frame:
    """Parse an instruction into a frame; never raises on any string.

    Args:
        text: the instruction, as typed.
        lexicon: the domain words (``Lexicon.from_rows`` or ``lexicon_from_ontology_file``).

    Returns:
        The frame of INTERFACES.md; ``ok`` is False, with ``error`` saying why, when no
        action is recognised, the text is empty, or longer than ``MAX_CHARS`` characters.
    """
    try:
        parser = parser_for(lexicon)
    except Exception as exc:  # a malformed lexicon must not make parse raise either
        return Frame(instruction=text if isinstance(text, str) else "", ok=False,
                     error=f"the lexicon cannot be used ({type(exc).__name__}: {exc})")
    return parser.parse(text)
