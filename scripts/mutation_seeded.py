"""Hand-seeded mutants: one-line changes to the code that decides what the robot acts on, each
written down (``scripts/mutation_seeded.yaml``) before it was run, and the test that kills it.

    .venv/bin/python scripts/mutation_seeded.py                 # every seeded mutant
    .venv/bin/python scripts/mutation_seeded.py --only S03 S07  # some of them
    .venv/bin/python scripts/mutation_seeded.py --set issue     # the issue's five survivors

Each mutant replaces one exact piece of text of one source file (it must occur there once) in
a copy of the project (``.mutation/seeded``), then runs its tests there with ``-x``; a mutant
is killed when a test fails. The table says which test failed first.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
SEEDED = ROOT / "scripts" / "mutation_seeded.yaml"
COPY = ROOT / ".mutation" / "seeded"
COPIED = ("semmem", "tests", "ontology", "bench", "pyproject.toml", "setup.py")
FAST = "not server and not slow"


def load(which: str) -> list[dict[str, Any]]:
    data = yaml.safe_load(SEEDED.read_text(encoding="utf-8"))
    return list(data[which])


def fresh_copy() -> None:
    if COPY.exists():
        shutil.rmtree(COPY)
    COPY.mkdir(parents=True)
    for name in COPIED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, COPY / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, COPY / name)


def run_one(mutant: dict[str, Any], marker: str) -> tuple[str, str | None, float, int]:
    """Apply one mutant to the copy, run its tests, put the file back: (status, the first
    failing test, seconds, the line changed)."""
    path = COPY / mutant["file"]
    original = path.read_text(encoding="utf-8")
    count = original.count(mutant["find"])
    if count != 1:
        raise SystemExit(f"{mutant['id']}: the text to replace occurs {count} times in "
                         f"{mutant['file']}; expected once")
    line = original[:original.index(mutant["find"])].count("\n") + 1
    path.write_text(original.replace(mutant["find"], mutant["replace"]), encoding="utf-8")
    started = time.perf_counter()
    try:
        run = subprocess.run(
            [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-m", marker,
             "-rf", *mutant["tests"].split()],
            cwd=COPY, capture_output=True, text=True, check=False, timeout=1800,
            env={**os.environ, "PYTHONPATH": str(COPY)})
    finally:
        path.write_text(original, encoding="utf-8")
    # "FAILED node id - message" (a parametrised id may hold spaces)
    failed = next((ln.removeprefix("FAILED ").split(" - ", 1)[0]
                   for ln in run.stdout.splitlines() if ln.startswith("FAILED ")), None)
    status = "killed" if run.returncode == 1 else "survived" if run.returncode == 0 else \
        f"exit {run.returncode}"
    return status, failed, time.perf_counter() - started, line


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--set", default="seeded", choices=("seeded", "issue"),
                        help="the 24 seeded mutants, or the issue's five survivors")
    parser.add_argument("--only", nargs="*", help="only these ids")
    parser.add_argument("--check", action="store_true",
                        help="only check that each text to replace occurs once")
    args = parser.parse_args()
    mutants = [m for m in load(args.set) if not args.only or m["id"] in args.only]
    if args.check:
        for m in mutants:
            count = (ROOT / m["file"]).read_text(encoding="utf-8").count(m["find"])
            print(f"{m['id']}: {'ok' if count == 1 else f'occurs {count} times'}")
        return 0
    fresh_copy()
    killed = 0
    print("| id | where | change | killed | by |\n| --- | --- | --- | --- | --- |")
    for m in mutants:
        status, failed, seconds, line = run_one(m, m.get("marker", FAST))
        killed += status == "killed"
        print(f"| {m['id']} | `{m['file']}:{line}` | {m['what']} | {status} ({seconds:.0f} s) | "
              f"{'`' + failed + '`' if failed else '-'} |", flush=True)
    print(f"\n{killed} of {len(mutants)} killed ({killed / max(1, len(mutants)):.0%})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
