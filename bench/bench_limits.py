"""How fast an ontology file past the triple limit is refused: prints a table.

    .venv/bin/python bench/bench_limits.py            # files of 60,000 triples
    .venv/bin/python bench/bench_limits.py --triples 200000 --repeats 5

For each syntax, a file a little past ``MAX_ONTOLOGY_TRIPLES`` (made here with rdflib), and
the packaged ontology for comparison, read by ``parse_rdf_syntax`` twice in one run: as
semmem reads it (the count before parsing, semmem/inputs/rdf_count.py) and with that count
switched off (the parse alone counts, the way files were refused before). Median of the
repeats, wall time.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--triples", type=int, default=60_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    import rdflib

    from semmem.errors import LimitError
    from semmem.inputs import rdf

    def document(fmt: str) -> bytes:
        graph = rdflib.Graph()
        ex = "https://example.org/big#"
        for i in range(args.triples):
            graph.add((rdflib.URIRef(f"{ex}s{i // 4}"), rdflib.URIRef(f"{ex}p{i % 4}"),
                       rdflib.Literal(f"value {i}")))
        return graph.serialize(format=fmt, encoding="utf-8")

    def timed(data: bytes, fmt: str, counted: bool) -> tuple[float, str]:
        real = rdf.check_statement_count
        if not counted:
            rdf.check_statement_count = lambda *a, **k: None
        try:
            times, outcome = [], ""
            for _ in range(args.repeats):
                started = time.perf_counter()
                try:
                    rdf.parse_rdf_syntax(data, "bench", (fmt,))
                    outcome = "read"
                except LimitError:
                    outcome = "refused"
                times.append(time.perf_counter() - started)
            return statistics.median(times), outcome
        finally:
            rdf.check_statement_count = real

    base = (Path(__file__).resolve().parents[1] / "ontology" / "base.owl").read_bytes()
    rows = [("file", "MiB", "count first", "parse alone", "ratio", "outcome")]
    for name, fmt, data in [("N-Triples", "nt", document("nt")),
                            ("Turtle", "turtle", document("turtle")),
                            ("RDF/XML", "xml", document("xml")),
                            ("base.owl (712 triples)", "xml", base)]:
        counted, outcome = timed(data, fmt, True)
        alone, _ = timed(data, fmt, False)
        rows.append((f"{name}" if name.startswith("base") else f"{name}, {args.triples:,}",
                     f"{len(data) / 2**20:.1f}", f"{counted:.3f} s", f"{alone:.3f} s",
                     f"{alone / counted:.1f}x", outcome))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for i, row in enumerate(rows):
        print("| " + " | ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)) + " |")
        if i == 0:
            print("| " + " | ".join("-" * w for w in widths) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
