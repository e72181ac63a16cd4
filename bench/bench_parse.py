"""Benchmark of the instruction parser on the evaluation corpus.

Prints, per source corpus (the public corpus whose phrasing a file follows, or ``semmem`` for
the project's own) and per category, how many frames are exactly right and how many are
silently wrong (``ok: true``, nothing in ``unknown``, not the expected frame: what would be
acted on without a question), and the parse time
(median and 95th percentile over every instruction, each parsed ``--repeat`` times with a
compiled lexicon; the first, compiling call is timed apart). Then a typo check: in every
right instruction, one known word of five letters or more is misspelt (two neighbouring inner
letters swapped, or one inner letter dropped; seeded) and the frame compared with the
expected one.

    .venv/bin/python bench/bench_parse.py [--corpus tests/data/corpus] [--repeat 20]
        [--ontology ontology/base.owl] [--show-failures] [--baseline REV]

With ``--baseline REV`` the parser of git revision REV (``bench/baseline_parser.py``) is scored
on the same corpus and timed side by side with the current one, in one process on one lexicon:
every instruction is parsed by both, in alternating order, ``--repeat`` times.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import statistics
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path

from semmem.language.corpus import CorpusCase, compare, frame_json, load_corpus, silently_wrong
from semmem.language.frames import Frame
from semmem.language.lexicon import lexicon_from_ontology_file
from semmem.language.parser import Parser, parse, parser_for

ROOT = Path(__file__).resolve().parents[1]


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    k = max(0, min(len(ordered) - 1, round(q * (len(ordered) - 1))))
    return ordered[k]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", default=str(ROOT / "tests" / "data" / "corpus"))
    ap.add_argument("--ontology", default=str(ROOT / "ontology" / "base.owl"))
    ap.add_argument("--repeat", type=int, default=20)
    ap.add_argument("--show-failures", action="store_true")
    ap.add_argument("--seed", type=int, default=0, help="seed of the typo check")
    ap.add_argument("--baseline", metavar="REV",
                    help="also score and time the parser of this git revision, side by side")
    args = ap.parse_args()

    lexicon = lexicon_from_ontology_file(args.ontology)
    t0 = time.perf_counter()
    Parser(lexicon)
    compile_ms = (time.perf_counter() - t0) * 1e3
    cases = load_corpus(args.corpus)

    right: dict[tuple[str, str], int] = defaultdict(int)
    silent: dict[tuple[str, str], int] = defaultdict(int)
    total: dict[tuple[str, str], int] = defaultdict(int)
    failures = []
    for case in cases:
        frame = parse(case.text, lexicon)
        key = (case.corpus, case.category)
        total[key] += 1
        if compare(case, frame):
            right[key] += 1
        else:
            failures.append((case, frame))
            silent[key] += silently_wrong(case, frame)

    parsers: dict[str, Callable[[str], Frame]] = {"current": lambda text: parse(text, lexicon)}
    if args.baseline:
        from baseline_parser import load  # bench/, the folder of this script

        old = load(args.baseline)
        parsers[f"baseline {args.baseline}"] = lambda text: old.parse(text, lexicon)
    times = _timed(parsers, cases, args.repeat)

    _table("category", total, right, silent, lambda key: key[1])
    print()
    _table("source corpus", total, right, silent, lambda key: key[0])
    print()
    if args.baseline:
        old_parse = parsers[f"baseline {args.baseline}"]
        print(f"baseline {args.baseline}, scored on the same corpus (its frames compared with "
              "the same expectations):")
        _table("source corpus", total, *_scores(cases, old_parse), lambda key: key[0])
        print()
    print(f"{'parse time (µs)':<22} {'median':>8} {'p95':>8} {'max':>8}   n")
    for name, values in times.items():
        print(f"{name:<22} {statistics.median(values):>8.1f} "
              f"{_percentile(values, 0.95):>8.1f} {max(values):>8.1f}   {len(values)}")
    if args.baseline:
        base = times[f"baseline {args.baseline}"]
        print(f"p95 current / baseline: "
              f"{_percentile(times['current'], 0.95) / _percentile(base, 0.95):.2f} "
              "(side by side, alternating)")
    print(f"compiling the lexicon (once per lexicon): {compile_ms:.1f} ms")

    known = parser_for(lexicon).vocabulary.speller.is_known
    rng = random.Random(args.seed)
    typo_right = {"swap": 0, "drop": 0}
    typo_total = {"swap": 0, "drop": 0}
    typo_failures = []
    for case, _ in ((c, None) for c in cases if c.expected["ok"]):
        if (case, None) in failures:
            continue
        words = [m for m in re.finditer(r"[A-Za-z]{5,}", case.text) if known(m.group(0).lower())]
        if not words:
            continue
        m = rng.choice(words)
        w = m.group(0)
        for kind in ("swap", "drop"):
            i = rng.randrange(1, len(w) - 2)
            bad = w[:i] + w[i + 1] + w[i] + w[i + 2 :] if kind == "swap" else w[:i] + w[i + 1 :]
            if bad.lower() == w.lower():
                continue
            text = case.text[: m.start()] + bad + case.text[m.end() :]
            got = frame_json(parse(text, lexicon))
            got["instruction"] = case.text
            typo_total[kind] += 1
            if got == case.expected:
                typo_right[kind] += 1
            else:
                typo_failures.append((kind, text, got, case))
    print()
    print(f"{'typo check':<22} {'same frame':>10} {'total':>6} {'rate':>7}")
    for kind, label in (("swap", "letters swapped"), ("drop", "letter dropped")):
        n = typo_total[kind]
        rate = 100.0 * typo_right[kind] / n if n else 0.0
        print(f"{label:<22} {typo_right[kind]:>10} {n:>6} {rate:>6.1f}%")
    if args.show_failures:
        for case, frame in failures:
            print(f"\n{case.source} [{case.category}] {case.text!r}")
            print(f"  got:      {json.dumps(frame_json(frame))}")
            print(f"  expected: {json.dumps(case.expected)}")
        for kind, text, got, case in typo_failures:
            print(f"\ntypo ({kind}) {text!r}  [from {case.source}]")
            print(f"  got:      {json.dumps(got)}")


def _timed(parsers: dict[str, Callable[[str], Frame]], cases: list[CorpusCase],
           repeat: int) -> dict[str, list[float]]:
    """Microseconds per parse of every case by every parser, the parsers taking turns (their
    order reversed every case), so that both see the same machine load."""
    times: dict[str, list[float]] = {name: [] for name in parsers}
    order = list(parsers.items())
    for _ in range(repeat):
        for case in cases:
            order.reverse()
            for name, run in order:
                t = time.perf_counter()
                run(case.text)
                times[name].append((time.perf_counter() - t) * 1e6)
    return times


def _scores(cases: list[CorpusCase], run: Callable[[str], Frame]
            ) -> tuple[dict[tuple[str, str], int], dict[tuple[str, str], int]]:
    right: dict[tuple[str, str], int] = defaultdict(int)
    silent: dict[tuple[str, str], int] = defaultdict(int)
    for case in cases:
        frame = run(case.text)
        key = (case.corpus, case.category)
        if compare(case, frame):
            right[key] += 1
        else:
            silent[key] += silently_wrong(case, frame)
    return right, silent


def _table(title: str, total: dict[tuple[str, str], int], right: dict[tuple[str, str], int],
           silent: dict[tuple[str, str], int], group: Callable[[tuple[str, str]], str]) -> None:
    """Print exact and silently wrong frames per group of (corpus, category) keys."""
    rows: dict[str, list[int]] = defaultdict(lambda: [0, 0, 0])
    for key, n in total.items():
        row = rows[group(key)]
        row[0] += right[key]
        row[1] += silent[key]
        row[2] += n
    print(f"{title:<16} {'exact':>6} {'silent':>7} {'total':>6} {'exact %':>8} {'silent %':>9}")
    for name in sorted(rows):
        ok, bad, n = rows[name]
        print(f"{name:<16} {ok:>6} {bad:>7} {n:>6} {100.0 * ok / n:>7.1f}% "
              f"{100.0 * bad / n:>8.1f}%")
    ok, bad, n = (sum(r[i] for r in rows.values()) for i in range(3))
    print(f"{'ALL':<16} {ok:>6} {bad:>7} {n:>6} {100.0 * ok / n:>7.1f}% {100.0 * bad / n:>8.1f}%")


if __name__ == "__main__":
    main()
