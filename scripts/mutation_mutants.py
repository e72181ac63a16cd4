"""The mutants: a copy of the project whose in-scope files carry every mutant (mutmut's
generator and trampolines), and what each mutant changes.

mutmut writes each mutated function as the original (``x_f__mutmut_orig``) and one copy per
mutant (``x_f__mutmut_3``) behind a trampoline that calls the one ``MUTANT_UNDER_TEST``
names. The copy lives in ``.mutation/tree``: the package, its tests and the files they read;
a source file is mutated again only when it changed. Each ``Mutant`` records the lines of the
*original* file it changes (mutmut's source span, widened to the statement around it), which
is what the coverage of the tests is measured on.
"""

from __future__ import annotations

import ast
import difflib
import hashlib
import json
import shutil
from dataclasses import asdict, dataclass
from pathlib import Path

from mutation_scope import in_scope, module_of

COPIED = ("semmem", "tests", "ontology", "bench", "docs", "pyproject.toml", "setup.py",
          "cli.py")
"""What the tree holds besides the mutated files (the tests read data beside them)."""


@dataclass(frozen=True)
class Mutant:
    """One mutant of an in-scope function.

    Attributes:
        name: mutmut's name, ``semmem.grounding.references.x_f__mutmut_3``.
        path: the source file, relative to the project.
        function: the mangled function name (``x_f``, ``xǁClassǁmethod``).
        lines: the original file's lines whose execution can tell it apart (the statement
            it changes).
        body: the original function's lines (the fallback when ``lines`` is its signature).
        fingerprint: a hash of the mutant, the original function and the whole file.
    """

    name: str
    path: str
    function: str
    lines: tuple[int, ...]
    body: tuple[int, int]
    fingerprint: str


def build_tree(root: Path, tree: Path, paths: list[str]) -> dict[str, Mutant]:
    """Copy the project to ``tree`` with the files ``paths`` mutated; returns their
    in-scope mutants by name (files unchanged since the last build are not mutated again)."""
    from mutmut.mutation.file_mutation import mutate_file_contents

    tree.mkdir(parents=True, exist_ok=True)
    index_file = tree.parent / "mutants.json"
    index = json.loads(index_file.read_text(encoding="utf-8")) if index_file.exists() else {}
    _copy_project(root, tree)
    mutants: dict[str, Mutant] = {}
    for path in paths:
        source = (root / path).read_text(encoding="utf-8")
        digest = hashlib.sha256(source.encode()).hexdigest()
        entry = index.get(path)
        if entry is None or entry["digest"] != digest:
            mutated = mutate_file_contents(path, source)
            (tree / path).write_text(mutated.code, encoding="utf-8")
            entry = {"digest": digest, "code": mutated.code,
                     "mutants": _describe(path, source, mutated)}
            index[path] = entry
        else:
            (tree / path).write_text(entry["code"], encoding="utf-8")
        for m in entry["mutants"]:
            mutant = Mutant(**{**m, "lines": tuple(m["lines"]), "body": tuple(m["body"])})
            if in_scope(path, mutant.name):
                mutants[mutant.name] = mutant
    index_file.write_text(json.dumps(index), encoding="utf-8")
    return mutants


def _copy_project(root: Path, tree: Path) -> None:
    """The project's files into the tree where they differ (mutated files are written after)."""
    for name in COPIED:
        src = root / name
        if src.is_dir():
            shutil.copytree(src, tree / name, dirs_exist_ok=True, copy_function=_copy_if_changed,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        elif src.exists():
            _copy_if_changed(str(src), str(tree / name))


def _copy_if_changed(src: str, dst: str) -> None:
    s, d = Path(src), Path(dst)
    if d.exists() and d.stat().st_size == s.stat().st_size and \
            d.stat().st_mtime_ns >= s.stat().st_mtime_ns:
        return
    shutil.copy2(s, d)


def _describe(path: str, source: str, mutated: object) -> list[dict[str, object]]:
    """Each mutant of one file: name, function, lines, fingerprint."""
    code = mutated.code.splitlines()  # type: ignore[attr-defined]
    spans = mutated.line_span_by_function_name  # type: ignore[attr-defined]
    functions = _functions(source)
    file_hash = hashlib.sha256(source.encode()).hexdigest()
    out = []
    for name in mutated.mutant_names:  # type: ignore[attr-defined]
        function = name.rsplit("__mutmut_", 1)[0]
        span = mutated.source_span_by_mutant_name.get(name)  # type: ignore[attr-defined]
        body, statements = functions.get(function, ((0, 0), []))
        lines = (_statement_lines(statements, span.start_line, span.end_line)
                 if span is not None else ())
        text = "\n".join(code[spans[name].start - 1:spans[name].end]) if name in spans else name
        orig = f"{function}__mutmut_orig"
        original = "\n".join(code[spans[orig].start - 1:spans[orig].end]) if orig in spans else ""
        fingerprint = hashlib.sha256("\0".join((text, original, file_hash)).encode()).hexdigest()
        out.append(asdict(Mutant(name=f"{module_of(path)}.{name}", path=path, function=function,
                                 lines=lines, body=body, fingerprint=fingerprint[:16])))
    return out


def _functions(source: str) -> dict[str, tuple[tuple[int, int], list[tuple[int, int, int]]]]:
    """Per mangled function name: its body's lines, and every statement in it as (first
    line, last line, last line of its header) — a compound statement's header ends before
    its body."""
    out: dict[str, tuple[tuple[int, int], list[tuple[int, int, int]]]] = {}

    def visit(nodes: list[ast.stmt], cls: str | None) -> None:
        for node in nodes:
            if isinstance(node, ast.ClassDef) and cls is None:
                visit(node.body, node.name)
            elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                name = f"xǁ{cls}ǁ{node.name}" if cls else f"x_{node.name}"
                statements = []
                for sub in ast.walk(node):
                    if isinstance(sub, ast.stmt) and sub is not node:
                        body = getattr(sub, "body", None)
                        header = (body[0].lineno - 1 if isinstance(body, list) and body
                                  and isinstance(body[0], ast.stmt) else sub.end_lineno)
                        statements.append((sub.lineno, sub.end_lineno or sub.lineno,
                                           max(sub.lineno, header or sub.lineno)))
                out[name] = ((node.body[0].lineno, node.end_lineno or node.lineno), statements)

    visit(ast.parse(source).body, None)
    return out


def _statement_lines(statements: list[tuple[int, int, int]], start: int, end: int
                     ) -> tuple[int, ...]:
    """The lines of the innermost statement around ``start`` (a compound statement's header
    only), with the span's own lines."""
    around = [s for s in statements if s[0] <= start <= s[1]]
    lines = set(range(start, end + 1))
    if around:
        first, last, header = min(around, key=lambda s: s[1] - s[0])
        lines |= set(range(first, (header if start <= header else last) + 1))
    return tuple(sorted(lines))


def show(code: str, mutant: Mutant) -> str:
    """The change a mutant makes, as a unified diff of its function (``code``: its file as
    mutated)."""
    module = ast.parse(code)
    short = mutant.name.rsplit(".", 1)[1]
    texts: dict[str, str] = {}
    for node in ast.walk(module):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name in (
                short, f"{mutant.function}__mutmut_orig"):
            texts[node.name] = (ast.get_source_segment(code, node) or "") + "\n"
    original = texts.get(f"{mutant.function}__mutmut_orig", "").replace(
        f"{mutant.function}__mutmut_orig", mutant.function)
    changed = texts.get(short, "").replace(short, mutant.function)
    return "".join(difflib.unified_diff(original.splitlines(keepends=True),
                                        changed.splitlines(keepends=True),
                                        fromfile=mutant.path, tofile=mutant.name))
