"""The instruction parser: text to a ``Frame`` (docs/interfaces.md, ``semmem parse``).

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
4. A clause is ``VERB [me] NP {("," | "and") NP} [particle] [where] [destination]
   [negation]`` (``clause.ClauseReader``). Coordinated objects ("the nut and the screw")
   give one step each, sharing the destination unless each names its own ("put the screw in
   the box and the clip in the tray"); "both the nut and the washer" is one of each; a colon
   list spells out a plural object ("put these parts in the box: a nut, a washer").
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
   term in ``Lexicon.placing``), a relation of the last object is the destination: the
   first one down its chain that is not fixed to its phrase by "from"/"out of"/"off" or by a
   relative clause ("put the nut in the box"; "put the nut that is in the box on the tray"
   puts onto the tray; "move the nut from the box" has no destination); "move/bring/put X
   to/in Y" is one step. A verb that does not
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
   a type gives ``{"type": "Nut"}``, a superlative ``{"superlative": "biggest"}``, a negated
   pronoun ``{"pronoun": "that one"}``. "the other nut" / "another screw" also give
   ``negated: {"pronoun": "that one"}`` (not the one referred to before). So ``negated`` may
   hold the keys ``color``, ``size``, ``shape``, ``type``, ``superlative`` and ``pronoun``.
10. Corrections: an instruction with no verb that starts with or contains a correction
   marker ("no", "not", "I meant", "instead", "sorry") is a correction of the previous
   instruction: ``correction: true`` and one step with ``action: null`` whose object is what
   is meant now, with what is not meant as its ``negated``. "not that one, the red one" gives
   ``{"type": null, "color": "red", "quantity": 1, "negated": {"pronoun": "that one"}}``; "no,
   the red one" gives the red one without ``negated``. An instruction with a verb that
   starts with a correction marker ("no, pick the red one") is parsed as usual and also has
   ``correction: true``.
11. Never a guess: the frame is ``ok: false`` with the reason as ``error`` for a negated
   command ("don't pick the nut", "never pick …"), a number that is none ("some", "several",
   "a few"), objects nobody named ("whatever you find", "anything"), "there"/"here" other
   than as the destination of a placing verb (then none is said, and asked) or the place a
   motion clause went to, "each other", a choice ("the nut or the screw"), several objects by
   rank or size ("the three leftmost nuts"), a place said of "it"/"them"/"me"/"the table"
   that no destination takes ("pick them in the box"), "me" and another destination ("bring
   me the nut to the tray"), and "the last nut" with no side.
12. Odds and ends: a shape word used as a noun ("the blue cylinder", "the ball") gives
   ``type: null`` with the shape and nothing unknown; a spelling correction is kept only
   where it makes a phrase the parser knows, else the word is reported in ``unknown`` as
   written; corrections and expanded abbreviations ("pickup", "u") are listed in
   ``corrections``.
13. Issue 25 (docs/language.md has every construction with its frame): "closest to you",
   "nearest the box", "the furthest clip", "the second closest nut" are ``proximity``;
   "directly behind" is "behind"; "these three nuts", "the same box", "everything"; "grasp
   and move all parts into the bin" is a pick and a place of "them"; parts of objects ("the
   top of the bolt", "in the middle of the row"), two directions at once ("to the upper
   left of", "the top left nut", "southwest of"), "away from", "three different parts", a
   verb with no object ("pick") and a destination that names nothing are refused, each with
   what to say instead. ``checks.problems`` checks every frame before it is ok.

Compiled parsers are cached per lexicon (``parser_for``): a few at most, keyed by the
lexicon object and a fingerprint of its words, so that a lexicon changed in place is
compiled again; the cache holds no other state and parsing never changes it otherwise.
"""

from __future__ import annotations

import copy
from collections import OrderedDict

from semmem.language.checks import problems
from semmem.language.clause import PRONOUN_RELATION, ClauseReader, is_plain_pronoun
from semmem.language.frames import Frame, NounPhrase, Relation, Step
from semmem.language.lexicon import Lexicon
from semmem.language.normalize import MAX_CHARS, normalise, unspoken_characters
from semmem.language.nounphrase import (
    NP_START,
    Cursor,
    NounPhraseReader,
    negate,
    not_negated,
    pronoun_with_relation,
)
from semmem.language.tagger import Tag, Vocabulary

#: Tags that carry meaning: one that no reading places makes the frame not ok.
_CONTENT = frozenset({
    "type", "color", "size", "shape", "super", "num", "det", "quant", "one", "ones", "pron",
    "dem", "rel", "side", "me", "table", "unknown_robot", "ordnum", "extreme", "held", "with",
    "other", "fromside", "neither", "nor", "or", "either", "wh", "deictic", "exist",
    "reciprocal", "vague", "rowend", "mult", "prox", "everything", "same", "region",
    "compound", "away", "amount",
})
#: Why a word no rule could place cannot be read, by its kind, the most telling first
#: (docs/language.md, "Refused").
_UNPLACED = {
    "or": "'or' asks me to choose: name the one you mean",
    "either": "'either … or' asks me to choose: name the one you mean",
    "reciprocal": "'each other': say where each part goes ('put the nut next to the screw')",
    "wh": "it names no object: say which ones ('the red nuts')",
    "exist": "'there is …' describes the table: say what to do ('pick the nut next to the box')",
    "deictic": "'there'/'here' is a place only you see: name it ('in the box')",
    "rel": "a relation without its object: say what it is said of ('in the box')",
    "prox": "'closest'/'furthest' of what? say 'the nut closest to you'",
    "neg": "'not' without what is not meant: say 'not the red one'",
}
#: Words that no reading takes, each with what to say instead (docs/language.md, "Refused").
_REFUSED = {
    "region": "'{}': a part of an object, or the middle of a group, is no place I can find; "
              "name an object and a relation ('on the bolt', 'between the nut and the "
              "screw', 'left of the box')",
    "compound": "'{}': one direction at a time, in the cell's words: left of, right of, "
                "behind, in front of, on, in, next to",
    "away": "'{}' says where it must not be, not where it goes: say where to put it ('next "
            "to the box', 'in the tray')",
    "amount": "'{}': a distance I cannot measure; say where it goes ('left of the box')",
    "nextwhich": "'next' between two objects: a place ('next to the box') or another object "
                 "(', then the box')? say which",
}
_CACHE_SIZE = 8


class Parser:
    """Parses instructions against one lexicon (compiled once).

    Args:
        lexicon: the domain words, from the ontology.
    """

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self.vocabulary = Vocabulary(lexicon)
        self._nps = NounPhraseReader()
        placing = frozenset(set(lexicon.actions.values()) & set(lexicon.placing))
        self._clauses = ClauseReader(self._nps, placing)

    def parse(self, text: object) -> Frame:
        """Parse one instruction; never raises.

        Args:
            text: the instruction; anything that is not a ``str`` gives ``ok: false``.

        Returns:
            The frame (``ok: false`` with ``error`` set when no action is recognised).
        """
        if not isinstance(text, str):
            return Frame(
                instruction="",
                ok=False,
                error=f"expected the instruction as text (str), got {type(text).__name__}",
            )
        if len(text) > MAX_CHARS:
            return Frame(
                instruction=text,
                ok=False,
                error=f"instruction too long: {len(text)} characters, at most "
                f"{MAX_CHARS} are accepted",
            )
        unspoken = unspoken_characters(text)
        if unspoken is not None:  # refused as run, the shell and answers files refuse it
            return Frame(instruction=text, ok=False, error=unspoken)
        try:
            return self._parse(text)
        except Exception as exc:  # the contract: never raise on any string
            return Frame(
                instruction=text,
                ok=False,
                error=f"internal parser error ({type(exc).__name__}: {exc}); "
                "please report this instruction",
            )

    # -- the instruction -------------------------------------------------------------

    def _parse(self, text: str) -> Frame:
        if not text.strip():
            return Frame(
                instruction=text,
                ok=False,
                error="empty instruction: expected a sentence such as 'YuMi, pick the green nut!'",
            )
        tokens, expanded = normalise(text)
        words, written = self.vocabulary.normalise_words(tokens)
        tags = self.vocabulary.tag(words, written)
        corrections, suggestions = self._spelling_notes(tags, written)
        corrections = [*expanded, *corrections]
        actor, tags = self._addressee(tags)
        cur = Cursor(tags)
        cur.notes.extend(_REFUSED[t.kind].format(t.value) for t in tags if t.kind in _REFUSED)
        for idx, tag in enumerate(tags):
            if tag.kind == "unknown":
                cur.unknown[idx] = tag.value
        markers = {t.kind for t in tags}
        starts_corrected = self._starts_with_correction(tags)
        steps: list[Step] = []
        if "action" in markers:
            steps = self._instruction(cur)
            correction = starts_corrected
        elif markers & {"corr", "neg", "except", "but"}:
            step = self._correction(cur)
            if step is not None:
                steps.append(step)
            correction = step is not None
        else:
            correction = False
        unknown = list(OrderedDict.fromkeys(w for _, w in sorted(cur.unknown.items())))
        notes = {"corrections": corrections,
                 "suggestions": {w: s for w, s in suggestions.items() if w in unknown}}
        if any(pronoun_with_relation(step.object, cur.fixed)
               or (step.destination is not None
                   and pronoun_with_relation(step.destination.object, cur.fixed))
               for step in steps):
            cur.notes.append(PRONOUN_RELATION)
        if steps and cur.notes:
            # a construction no reading takes: teaching an unknown word would not make the
            # instruction readable, so it is refused whatever else it holds
            return Frame(instruction=text, ok=False, actor=actor, unknown=unknown,
                         error=cur.notes[0], **notes)  # type: ignore[arg-type]
        if steps and cur.unread and not unknown:
            unplaced = " ".join(tags[i].text for i in sorted(set(cur.unread)))
            kinds = {tags[i].kind for i in cur.unread}
            why = next((reason for kind, reason in _UNPLACED.items() if kind in kinds),
                       "expected one action per clause, such as 'pick the green nut' or 'put "
                       "it in the box'")
            return Frame(
                instruction=text,
                ok=False,
                actor=actor,
                error=f"I could not place '{unplaced}' in the instruction: {why}",
                **notes,  # type: ignore[arg-type]
            )
        if not steps:
            said = f" (words not known: {', '.join(unknown)})" if unknown else ""
            return Frame(
                instruction=text,
                ok=False,
                actor=actor,
                unknown=unknown,
                error=f"no action recognised: expected a verb such as 'pick' or 'place'{said}",
                **notes,  # type: ignore[arg-type]
            )
        frame = Frame(
            instruction=text,
            ok=True,
            actor=actor,
            steps=steps,
            unknown=unknown,
            correction=correction,
            **notes,  # type: ignore[arg-type]
        )
        wrong = problems(frame)
        if wrong:  # the unknown words stay listed: teaching them would not mend the frame
            frame.ok, frame.error, frame.steps = False, wrong[0], []
        return frame

    def _spelling_notes(self, tags: list[Tag], written: list[str]
                        ) -> tuple[list[tuple[str, str]], dict[str, str]]:
        """The corrections the tags kept, and for each unknown common word the lexicon word
        it is close to (asked about, never applied)."""
        corrections: list[tuple[str, str]] = []
        suggestions: dict[str, str] = {}
        pos = 0
        speller = self.vocabulary.speller
        for tag in tags:
            for k, word in enumerate(tag.words):
                original = written[pos + k] if pos + k < len(written) else word
                if word != original:
                    corrections.append((original, word))
            if tag.kind == "unknown" and speller.is_common_word(str(tag.value)):
                close = speller.suggest(str(tag.value))
                if close is not None:
                    suggestions[str(tag.value)] = close
            pos += len(tag.words)
        return corrections, suggestions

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

    def _instruction(self, cur: Cursor) -> list[Step]:
        """The clauses of an instruction that has a verb, in order.

        Besides the action clauses: motion clauses ("go to the box", "walk over to the tray",
        "find the nut") give no step, only a context for the next clause (its "it", or the
        destination of a placing verb that names none); a locative before the verb ("in the
        tray, pick up the red nut") says where its objects are; a clause that repeats the
        previous action on "it" ("grasp the nut and lift it up") adds no step.
        """
        steps: list[Step] = []
        # a verb may be left out only right after a clause ("pick the nut, then the
        # screw"), not after words the grammar skipped ("… between the nut and the box")
        last_action: str | None = None
        context: NounPhrase | None = None
        locative: Relation | None = None
        went = False  # a motion clause went to a place: "there" is that place
        previous: str | None = None  # the kind of the last tag that is no filler
        while cur.peek() is not None:
            kind = cur.kind()
            tag = cur.peek()
            assert tag is not None
            if kind == "action" and previous == "neg":
                cur.notes.append(
                    f"'{tag.text}' is negated ('do not …', 'never …'): I only carry out what "
                    "is to be done; say what to do instead"
                )
            if kind not in ("filler", "comma"):
                previous = kind
            if kind in ("motion", "find") or (kind == "action" and self._moves_robot(cur)):
                cur.i += 1
                context = self._motion(cur, find=kind == "find", went=went) or context
                went = went or kind != "find"
                last_action = None
            elif kind == "action" and self._shares_object(cur):
                # "grasp and move all parts into the bin": the first verb acts on the
                # second's object
                first = tag.value
                cur.i += 1
                cur.skip(frozenset({"particle", "filler"}))
                cur.i += 1  # past "and", to the second verb
                last_action = cur.peek().value  # type: ignore[union-attr]
                new = self._clause(cur, context=context, locative=locative)
                _add_steps(steps, _shared(first, new))
                context = locative = None
            elif kind == "action":
                last_action = tag.value
                _add_steps(steps, self._clause(cur, context=context, locative=locative))
                context = locative = None
            elif last_action is not None and kind in ("conj", "comma"):
                gapped = self._gapped(cur, last_action)
                if gapped:
                    _add_steps(steps, gapped)
                else:
                    cur.i += 1
            elif ((kind == "rel" and tag.value[1] in ("at", "src")) or kind == "side") \
                    and last_action is None:
                locative = self._fronted_locative(cur) or locative
            else:
                if (kind in _CONTENT and (steps or kind not in ("pron", "ordnum"))
                        and not (kind == "rel" and cur.kind(1) not in NP_START)):
                    # before the first verb, "it would be great if …" and "first" are
                    # politeness and sequencing, not references
                    cur.unread.append(cur.i)
                if kind not in ("end", "filler"):
                    last_action = None
                cur.i += 1
        return steps

    def _moves_robot(self, cur: Cursor) -> bool:
        """ "move to the box", "move towards the tray": a placing verb with no object."""
        nxt = cur.peek(1)
        return (
            cur.peek().words[0] == "move"  # type: ignore[union-attr]
            and nxt is not None
            and nxt.kind == "rel"
            and nxt.value[1] == "dest"
        )

    def _motion(self, cur: Cursor, *, find: bool, went: bool) -> NounPhrase | None:
        """The place or object a motion clause goes to ("to the box"), or None.

        After a clause that went to a place, "there" in "find a nut there" is that place and
        says nothing more.
        """
        cur.skip(frozenset({"particle", "filler", "motion"}))
        tag = cur.peek()
        if tag is not None and tag.kind == "deictic":
            cur.i += 1  # "come here", "go over there": where the operator stands or points
            return None
        if tag is not None and tag.kind == "rel" and tag.value[1] in ("dest", "at"):
            cur.i += 1
        elif tag is None or tag.kind not in NP_START:
            return None
        found = self._nps.read(cur)
        if find and went and cur.kind() == "deictic":
            cur.i += 1
        return found

    def _shares_object(self, cur: Cursor) -> bool:
        """ "grasp and move …", "pick up and place …": a verb, "and", and another verb."""
        j = 1
        while cur.kind(j) in ("particle", "filler"):
            j += 1
        if cur.kind(j) != "conj" or cur.peek(j).value != "and":  # type: ignore[union-attr]
            return False
        return cur.kind(j + 1) == "action"

    def _fronted_locative(self, cur: Cursor) -> Relation | None:
        """ "in the tray, pick up the nut", "on the left side, pick …": the relation, when a
        verb follows it."""
        start = cur.i
        tag = cur.take()
        relation = (self._nps.side(tag) if tag.kind == "side"
                    else self._nps.read_relation(cur, tag.value[0]))
        cur.skip(frozenset({"comma", "filler"}))
        if relation is None or cur.kind() != "action":
            cur.unread.append(start)
            cur.i = start + 1
            return None
        return relation

    def _gapped(self, cur: Cursor, action: str) -> list[Step]:
        """ "…, then the screw" / "… and the screw to the tray": the verb left out.

        Reads the separators at the cursor; when a noun phrase (not a verb) follows, parses
        a clause with the previous clause's verb. Returns no steps, with the cursor where it
        was, otherwise.
        """
        save = cur.i
        cur.skip(frozenset({"conj", "comma", "filler"}))
        if cur.kind() not in NP_START or cur.kind() in ("unknown",):
            cur.i = save
            return []
        return self._clause(cur, action)

    def _clause(
        self,
        cur: Cursor,
        gapped_action: str | None = None,
        context: NounPhrase | None = None,
        locative: Relation | None = None,
    ) -> list[Step]:
        action = cur.take().value if gapped_action is None else gapped_action
        return self._clauses.read(cur, action, context=context, locative=locative)

    def _correction(self, cur: Cursor) -> Step | None:
        """A verbless correction: what is meant, with what is not meant as ``negated``."""
        positive: NounPhrase | None = None
        negatives: list[NounPhrase] = []
        negate_next = last_negative = False
        while cur.peek() is not None:
            kind = cur.kind()
            if kind in ("neg", "except"):
                negate_next = True
                cur.i += 1
            elif kind == "but":
                negate_next = False
                cur.i += 1
            elif kind in NP_START:
                np = self._nps.read(cur)
                if np is None:
                    cur.i += 1
                    continue
                if negate_next:
                    negatives.append(np)
                elif positive is None:
                    positive = np
                else:
                    cur.notes.append("a correction names one object: say which one you mean "
                                     "('no, the blue one')")
                last_negative, negate_next = negate_next, False
            else:
                if kind in ("conj", "or", "nor"):  # "not the red nut or the red screw"
                    negate_next = last_negative
                elif kind in ("end", "corr"):
                    negate_next = False
                cur.i += 1
        if positive is None and not negatives:
            return None
        target = positive if positive is not None else NounPhrase()
        heads = {neg.type for neg in negatives if neg.type is not None}
        if (positive is not None and positive.type is None and positive.noun is None
                and positive.pronoun is None and len(heads) == 1):
            target.type = heads.pop()  # "not the red nut but the blue one": a blue nut
        for neg in negatives:
            not_negated(cur, negate(target, neg))
        return Step(action=None, object=target, destination=None)


def _shared(first: str, new: list[Step]) -> list[Step]:
    """The steps of "V1 and V2 OBJECT …": V1 on the object, then V2's steps on "it"/"them"
    (one step when both verbs are the same action)."""
    if not new or new[0].object is None:
        return new
    if new[0].action == first:
        return new
    obj = new[0].object
    plural = obj.quantity == "all" or (isinstance(obj.quantity, int) and obj.quantity > 1) \
        or obj.pronoun == "them"
    head = Step(action=first, object=copy.deepcopy(obj), destination=None)
    new[0] = Step(action=new[0].action, object=NounPhrase(
        pronoun="them" if plural else "it", quantity=None), destination=new[0].destination)
    return [head, *new]


def _add_steps(steps: list[Step], new: list[Step]) -> None:
    """Append ``new``, unless it only repeats the previous step's action on "it" ("grasp the
    nut and lift it up" is one pick)."""
    if (
        len(new) == 1
        and steps
        and new[0].destination is None
        and new[0].object is not None
        and is_plain_pronoun(new[0].object)
        and new[0].action == steps[-1].action
    ):
        return
    steps.extend(new)


_parsers: OrderedDict[tuple[int, int], tuple[Lexicon, Parser]] = OrderedDict()


def _fingerprint(lexicon: Lexicon) -> int:
    return hash(
        (
            frozenset(lexicon.types.items()),
            frozenset(lexicon.robots.items()),
            frozenset(lexicon.colors.items()),
            frozenset(lexicon.sizes.items()),
            frozenset(lexicon.shapes.items()),
            frozenset(lexicon.actions.items()),
            frozenset(lexicon.plurals.items()),
            lexicon.placing,
        )
    )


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
        The frame of docs/interfaces.md; ``ok`` is False, with ``error`` saying why, when no
        action is recognised, the text is empty, or longer than ``MAX_CHARS`` characters.
    """
    try:
        parser = parser_for(lexicon)
    except Exception as exc:  # a malformed lexicon must not make parse raise either
        return Frame(
            instruction=text if isinstance(text, str) else "",
            ok=False,
            error=f"the lexicon cannot be used ({type(exc).__name__}: {exc})",
        )
    return parser.parse(text)
