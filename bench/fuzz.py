"""The fuzzing campaign over semmem's inputs, at full size: prints the report table.

    .venv/bin/python bench/fuzz.py --jobs 2             # 100,000 cases, embedded + Oxigraph
    .venv/bin/python bench/fuzz.py --cases 2000 --stores embedded,oxigraph,virtuoso
    .venv/bin/python bench/fuzz.py --cases 20000 --kinds output,query,cloud,image --jobs 2
    make fuzz

Scene files, ontology files, answers files, demonstrations, instructions, and (issue 29) the
paths outputs are written to, user SPARQL queries, point clouds and RGB-D images (tests/fuzz/:
hypothesis strategies from the saved corpus tests/data/fuzz), on the embedded store and on
real SPARQL servers started on loopback, each case held to the contract: exit status 0, 1 or
2, no traceback, no hang (``--time-limit`` per case), memory unchanged on 2, exports after
accepted input parse in rdflib and rapper. Cases that break it are saved under
tests/data/fuzz/found/. The tests (tests/fuzz/test_fuzz.py) run a few hundred of the same
cases; this is the campaign.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

# how the cases are shared out among the kinds (the slow ones, which open a memory or learn,
# get fewer: an answers case runs a dialogue and often learns, about 0.4 s; an ontology case
# opens a memory on the file, on a server twice; a scene or instruction case takes 10-30 ms)
SHARES = {"scene": 0.40, "instruction": 0.40, "demonstration": 0.10, "answers": 0.06,
          "ontology": 0.04,
          # issue 29's kinds (tests/fuzz/output_cases.py, query_cases.py, media_cases.py):
          # an output case builds a scenario of paths, a query case runs in a child under a
          # time limit, a cloud or image case decodes a real frame's worth of pixels
          "output": 0.10, "query": 0.10, "cloud": 0.10, "image": 0.10}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=100_000,
                        help="cases in all, shared out among kinds and stores")
    parser.add_argument("--stores", default="embedded,oxigraph",
                        help="comma-separated: embedded, oxigraph, virtuoso")
    parser.add_argument("--kinds", default=",".join(SHARES), help="comma-separated")
    parser.add_argument("--time-limit", type=float, default=15.0, help="seconds per case")
    parser.add_argument("--seed", type=int, default=20261215)
    parser.add_argument("--jobs", type=int, default=1,
                        help="stores fuzzed at the same time, each in a process of its own")
    parser.add_argument("--tallies-out", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args()

    kinds = [k for k in args.kinds.split(",") if k]
    stores = [s for s in args.stores.split(",") if s]
    weight = sum(SHARES[k] for k in kinds)
    counts = {k: round(args.cases * SHARES[k] / weight / len(stores)) for k in kinds}
    if args.tallies_out is None:
        print(f"fuzzing {sum(counts.values()) * len(stores):,} cases: "
              + ", ".join(f"{k} {n:,}" for k, n in counts.items())
              + f" per store, on {', '.join(stores)}; seed {args.seed}", flush=True)
    started = time.monotonic()
    if args.jobs > 1 and len(stores) > 1:
        tallies, found = _in_parallel(args, stores)
    else:
        tallies, found = _campaign(args, stores, counts)
    if args.tallies_out is not None:
        args.tallies_out.write_text(json.dumps({
            "tallies": [[kind, store, _tally_json(t)] for (kind, store), t in tallies.items()],
            "found": found}), encoding="utf-8")
        return 0
    from tests.fuzz.campaign import report

    print()
    print(report(tallies, time.monotonic() - started))
    for line in found[:20]:
        print(f"\n{line}")
    return 1 if found else 0


def _campaign(args: argparse.Namespace, stores: list[str], counts: dict[str, int]
              ) -> tuple[dict[tuple[str, str], Any], list[str]]:
    from tests.fuzz.campaign import Campaign
    from tests.remote.server import (
        OxigraphServer,
        VirtuosoServer,
        oxigraph_executable,
        virtuoso_executables,
    )

    servers: list[Any] = []
    urls: dict[str, tuple[str | None, str | None]] = {}
    try:
        for store in stores:
            if store == "embedded":
                urls[store] = (None, None)
            elif store == "oxigraph":
                executable = oxigraph_executable()
                if executable is None:
                    sys.exit("the Oxigraph server is not installed (pip install -e '.[server]')")
                servers.append(OxigraphServer(executable))
                urls[store] = (servers[-1].query_url, servers[-1].update_url)
            elif store == "virtuoso":
                found = virtuoso_executables()
                if found is None:
                    sys.exit("Virtuoso is not installed (apt-get install virtuoso-opensource)")
                servers.append(VirtuosoServer(*found))
                urls[store] = (servers[-1].query_url, servers[-1].update_url)
            else:
                sys.exit(f"unknown store {store!r}; expected embedded, oxigraph or virtuoso")
        campaign = Campaign(stores=urls, counts=counts, time_limit=args.time_limit,
                            seed=args.seed, progress=lambda line: print(line, flush=True))
        tallies = campaign.run()
        found = [f"{case.kind} ({case.how}): {outcome.violation}: {outcome.detail[:600]}"
                 for case, outcome in campaign.found]
        return tallies, found
    finally:
        for server in servers:
            server.stop()


def _in_parallel(args: argparse.Namespace, stores: list[str]
                 ) -> tuple[dict[tuple[str, str], Any], list[str]]:
    """One process per store, each with its share of the cases; their tallies merged."""
    import subprocess
    import tempfile

    from tests.fuzz.campaign import Tally

    with tempfile.TemporaryDirectory() as folder:
        jobs = []
        for store in stores:
            out = Path(folder) / f"{store}.json"
            command = [sys.executable, __file__, "--cases", str(args.cases // len(stores)),
                       "--stores", store, "--kinds", args.kinds, "--time-limit",
                       str(args.time_limit), "--seed", str(args.seed), "--tallies-out",
                       str(out)]
            jobs.append((subprocess.Popen(command), out))
        tallies: dict[tuple[str, str], Any] = {}
        found: list[str] = []
        for process, out in jobs:
            if process.wait() != 0 or not out.exists():
                sys.exit(f"a fuzzing job failed ({process.args})")
            data = json.loads(out.read_text(encoding="utf-8"))
            for kind, store, t in data["tallies"]:
                tallies[(kind, store)] = Tally(
                    cases=t["cases"], exits=Counter({int(k): v for k, v in t["exits"].items()}),
                    violations=Counter(t["violations"]), seconds=t["seconds"],
                    slowest=t["slowest"])
            found += data["found"]
    return tallies, found


def _tally_json(t: Any) -> dict[str, Any]:
    return {"cases": t.cases, "exits": dict(t.exits), "violations": dict(t.violations),
            "seconds": t.seconds, "slowest": t.slowest}


if __name__ == "__main__":
    sys.exit(main())
