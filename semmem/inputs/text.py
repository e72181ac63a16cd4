"""Text as semmem accepts it: decoding, and the characters names, labels and IRIs may hold.

What enters memory must be writable in every RDF serialisation (RDF/XML is the strictest:
XML 1.0 cannot hold most control characters at all, not even escaped). So a text value may
hold any printable character, spaces, tabs and line feeds; it may not hold the other control
characters (NUL, ``\\x01``, carriage return, DEL, the C1 block), lone surrogates (half of a
UTF-16 pair, which no UTF-8 file can hold) or the non-characters U+FFFE and U+FFFF. A name
(a type, a colour, a robot) also holds no tab or line feed. An IRI follows RFC 3987's
grammar: a scheme, and no spaces, controls, ``<>"{}|^`\\`` or broken ``%`` escapes.
"""

from __future__ import annotations

import codecs
import re

from semmem.errors import BadInputError, LimitError
from semmem.inputs.limits import MAX_LABEL_CHARS, MAX_NAME_CHARS

_OTHER_BOMS = ((codecs.BOM_UTF32_LE, "UTF-32"), (codecs.BOM_UTF32_BE, "UTF-32"),
               (codecs.BOM_UTF16_LE, "UTF-16"), (codecs.BOM_UTF16_BE, "UTF-16"))
# XML 1.0's Char production, less carriage return (normalised away by XML parsers)
_BAD_TEXT = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")
_BAD_NAME = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")
_PAIR = re.compile("[\ud800-\udbff][\udc00-\udfff]")
_IRI = re.compile(r"[A-Za-z][A-Za-z0-9+.-]*:[^\x00-\x20<>\"{}|^`\\\x7f-\x9f\ud800-\udfff"
                  r"\ufffe\uffff]*")
_BROKEN_ESCAPE = re.compile(r"%(?![0-9A-Fa-f]{2})")


def decode(data: bytes, what: str, name: str) -> str:
    """Decode a text file: UTF-8 (a byte order mark at its start is dropped).

    Raises:
        BadInputError: the bytes are not UTF-8 text (binary data, Latin-1, UTF-16 …); the
            message gives the offset and line of the first bad byte.
    """
    encoding = "utf-8-sig"
    for bom, codec in _OTHER_BOMS:
        if data.startswith(bom) and not data.startswith(codecs.BOM_UTF8):
            raise BadInputError(f"cannot read {what} {name!r}: it starts with the byte order "
                                f"mark of {codec} (or is binary data); expected UTF-8 text",
                                hint="save it as UTF-8 (iconv -f " + codec.lower()
                                     + " -t utf-8 FILE)")
    try:
        text = data.decode(encoding)
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        kind = "binary data" if b"\x00" in data[:4096] else "not UTF-8 text"
        raise BadInputError(
            f"cannot read {what} {name!r}: it is {kind}: byte 0x{data[exc.start]:02x} at "
            f"offset {exc.start} (line {line}) is not valid UTF-8", hint="save it as UTF-8 text"
        ) from None
    if "\x00" in text:
        at = text.index("\x00")
        raise BadInputError(f"cannot read {what} {name!r}: it is binary data, not text (a NUL "
                            f"character at line {text.count(chr(10), 0, at) + 1})",
                            hint="save it as UTF-8 text")
    return text


def join_surrogate_pairs(text: str) -> str:
    """Join the escaped halves of a UTF-16 pair (``"\\ud83e\\udd5c"`` in YAML) into the one
    character they encode, as a JSON reader does."""
    if not _PAIR.search(text):
        return text
    return _PAIR.sub(lambda m: m.group().encode("utf-16", "surrogatepass").decode("utf-16"),
                     text)


def check_text(value: str, what: str, *, limit: int = MAX_LABEL_CHARS) -> str:
    """Return ``value`` if it may be a free-text value (a label) of memory.

    Raises:
        LimitError: it is longer than ``limit`` characters.
        BadInputError: it holds a character no RDF serialisation can carry (named, with its
            position).
    """
    return _check(value, what, limit, _BAD_TEXT, "printable text (tabs and line feeds allowed)")


def check_name(value: str, what: str, *, limit: int = MAX_NAME_CHARS) -> str:
    """Return ``value`` if it may be a name (type, colour, size, shape, robot, answer word).

    Raises:
        LimitError: it is longer than ``limit`` characters.
        BadInputError: it holds a control character, a lone surrogate or a non-character.
    """
    return _check(value, what, limit, _BAD_NAME, "printable text on one line")


def _check(value: str, what: str, limit: int, bad: re.Pattern[str], expected: str) -> str:
    if len(value) > limit:
        raise LimitError(f"{what} is {len(value):,} characters long; at most {limit:,} allowed")
    match = bad.search(value)
    if match is not None:
        char = match.group()
        kind = ("a lone surrogate (half of a UTF-16 pair)" if "\ud800" <= char <= "\udfff"
                else "a non-character" if char in "\ufffe\uffff" else "a control character")
        raise BadInputError(f"{what} holds {kind}, U+{ord(char):04X}, at position "
                            f"{match.start() + 1}; expected {expected}",
                            hint="remove it (a line break as \\n, a tab as \\t are fine in "
                                 "labels)" if kind == "a control character" else None)
    return value


def bad_iri_reason(value: str) -> str | None:
    """Why ``value`` is not an IRI by RFC 3987's grammar, or None when it is one (Unicode
    spaces, such as U+00A0, are refused too: RDF parsers read them as the end of the IRI)."""
    space = next((i for i, c in enumerate(value) if c.isspace()), None)
    if space is not None:
        return f"it holds a space (U+{ord(value[space]):04X}) at position {space + 1}"
    if not _IRI.fullmatch(value):
        match = re.search(r"[\x00-\x20<>\"{}|^`\\\x7f-\x9f\ud800-\udfff\ufffe\uffff]", value)
        if match is not None:
            char = match.group()
            shown = repr(char) if char.isprintable() and char != " " else f"U+{ord(char):04X}"
            return f"it holds {shown} at position {match.start() + 1}"
        return "it has no scheme (like 'https:')"
    if _BROKEN_ESCAPE.search(value):
        return "a '%' is not followed by two hexadecimal digits"
    return None


def check_iri(value: str, what: str) -> str:
    """Return ``value`` if it is an IRI.

    Raises:
        BadInputError: it is not (spaces, controls, quotes, braces, no scheme, broken ``%``).
    """
    reason = bad_iri_reason(value)
    if reason is not None:
        raise BadInputError(f"{what} {shorten(value)} is not a valid IRI: {reason}",
                            hint="IRIs hold no spaces, quotes, '<', '>', braces or control "
                                 "characters; write a space as %20")
    return value


def shorten(value: object, limit: int = 80) -> str:
    """``repr(value)``, cut to about ``limit`` characters (for messages about huge input)."""
    import reprlib

    short = reprlib.Repr()
    short.maxstring = limit
    short.maxother = limit
    short.maxlist = short.maxdict = short.maxtuple = short.maxset = 6
    short.maxlevel = 3
    return short.repr(value)
