"""Mutation testing of semmem's core: run it, and report the score per package.

    .venv/bin/python scripts/mutation.py                    # every package of the core, in full
    .venv/bin/python scripts/mutation.py --package semmem/memory   # one package (repeatable)
    .venv/bin/python scripts/mutation.py --since main       # the packages touched since main
    .venv/bin/python scripts/mutation.py --sample 60        # 60 mutants per package, at random
    .venv/bin/python scripts/mutation.py --survivors        # again, those not killed last time
    .venv/bin/python scripts/mutation.py --report           # the table of the results kept
    .venv/bin/python scripts/mutation.py --show NAME        # what one mutant changes

``make mutation`` calls the first form (``make mutation SINCE=<commit>`` the third). What counts
as the core is ``scripts/mutation_scope.py``. mutmut generates the mutants (its settings, such as
the mutation types left out, are in ``pyproject.toml`` under ``[tool.mutmut]``); the rest is
here: the tests' coverage per test is measured once on the original code
(``mutation_coverage``), and each mutant runs only the tests that execute the statement it
changes, fastest first, until one fails (``mutation_runner``). Results are kept in
``.mutation/results.jsonl``: a mutant whose code, file and tests did not change is not run again.

The score of a package is killed / (mutants - equivalent), where a mutant counts as killed
when a test failed, it ran out of time (a loop the tests noticed) or its process died; the
equivalent mutants (``scripts/mutation_equivalents.txt``, each with its reason) behave exactly
like the code and are left out. A mutant no test runs counts as survived.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import random
import subprocess
import sys
import time
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path

from mutation_coverage import CoverageMap, measure, test_files
from mutation_mutants import Mutant, build_tree, show
from mutation_runner import CACHE_VARIABLES, Job, Outcome, Runner
from mutation_scope import (
    SCOPE,
    cache_tests_of,
    core_files,
    marker_of,
    package_of_path,
    test_paths_of,
)

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / ".mutation"
TREE = WORK / "tree"
RESULTS = WORK / "results.jsonl"
EQUIVALENTS = ROOT / "scripts" / "mutation_equivalents.txt"
KILLED = {"killed", "timeout", "crashed"}
SEED = 20261215
LIMIT_FACTOR = 3.0
LIMIT_CONSTANT = 30.0
"""A mutant may run LIMIT_FACTOR x its tests' time under coverage + LIMIT_CONSTANT seconds."""


@dataclass(frozen=True)
class Result:
    """A mutant's outcome as kept, with what it was run against."""

    mutant: str
    status: str
    killed_by: str | None
    seconds: float
    tests: int
    key: str
    """The mutant's fingerprint and its tests' (a result is reused while it matches)."""
    code: str | None = None
    """The mutant's fingerprint alone (its code, its function's, its file's); None in results
    kept before 2026-12-25, which ``--unfinished`` takes as unchanged."""


# ---------------------------------------------------------------------- results kept
def load_results() -> dict[str, Result]:
    out = {}
    if RESULTS.exists():
        for line in RESULTS.read_text(encoding="utf-8").splitlines():
            if line.strip():
                r = Result(**json.loads(line))
                out[r.mutant] = r
    return out


def keep(result: Result) -> None:
    with RESULTS.open("a", encoding="utf-8") as f:
        f.write(json.dumps(asdict(result)) + "\n")


def equivalents() -> dict[str, str]:
    """The equivalent mutants: name -> reason (``name  reason`` lines, ``#`` comments)."""
    out = {}
    if EQUIVALENTS.exists():
        for line in EQUIVALENTS.read_text(encoding="utf-8").splitlines():
            if line.strip() and not line.lstrip().startswith("#"):
                name, _, reason = line.strip().partition(" ")
                out[name] = reason.strip()
    return out


# ---------------------------------------------------------------------- one package
def coverage_of(package: str, files: list[str]) -> CoverageMap:
    """The package's coverage map, kept per test file: a test file is measured again when it
    changed, every one when the package's files or the tests' helpers changed."""
    def digest(paths: list[str], extra: str = "") -> str:
        h = hashlib.sha256(extra.encode())
        for path in paths:
            h.update(path.encode() + b"\0" + (ROOT / path).read_bytes())
        return h.hexdigest()[:16]

    helpers = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "tests").rglob("*.py")
                     if not p.name.startswith("test_"))
    sources = digest([*files, *helpers], marker_of(package))
    kept_file = WORK / f"coverage-{package.replace('/', '-')}.json"
    kept = json.loads(kept_file.read_text(encoding="utf-8")) if kept_file.exists() else {}
    if kept.get("sources") != sources:
        kept = {"sources": sources, "files": {}}
    wanted = test_files(ROOT, test_paths_of(package))
    keys = {f: digest([f]) for f in wanted}
    stale = [f for f in wanted if kept["files"].get(f, {}).get("key") != keys[f]]
    if stale:
        print(f"{package}: measuring which tests run which lines ({len(stale)} of "
              f"{len(wanted)} test files) ...", flush=True)
        started = time.perf_counter()
        weights = {f: sum(kept["files"].get(f, {}).get("map", {}).get("durations", {}).values())
                   for f in stale}
        found = measure(ROOT, files, marker_of(package), stale, WORK / "work",
                        weights=weights, env={k: str(v) for k, v in _caches().items()})
        for f in stale:
            kept["files"][f] = {"key": keys[f], "map": found[f].to_json()}
        kept["files"] = {f: kept["files"][f] for f in wanted}
        kept_file.write_text(json.dumps(kept), encoding="utf-8")
        failed = sum(len(found[f].failed) for f in stale)
        print(f"{package}: measured in {time.perf_counter() - started:.0f} s"
              + (f" ({failed} tests failing on the original code, left out)" if failed else ""),
              flush=True)
    merged = CoverageMap()
    for f in wanted:
        merged.update(CoverageMap.from_json(kept["files"][f]["map"]))
    return merged


def tests_for(mutant: Mutant, coverage: CoverageMap) -> tuple[str, ...]:
    """The tests that run the statement the mutant changes (those that run its function,
    when it changes the signature), fastest first."""
    if mutant.lines and mutant.lines[0] < mutant.body[0]:
        # a signature (a default argument): its line runs once, when the module is imported,
        # in whichever test imported it first; the tests that call the function are those
        # that run its body
        tests = coverage.tests_of(mutant.path, range(mutant.body[0], mutant.body[1] + 1))
    else:
        tests = coverage.tests_of(mutant.path, mutant.lines)
    if tests:  # code no test runs stays "no tests", cache or not
        files = cache_tests_of(mutant.path, mutant.function)
        tests |= {t for t in coverage.durations if t.split("::", 1)[0] in files} \
            - coverage.failed
    return tuple(sorted(tests, key=lambda t: (coverage.durations.get(t, 0.0), t)))


def killer_first(tests: tuple[str, ...], before: Result | None) -> tuple[str, ...]:
    """``tests`` with the one that killed the mutant in its kept result first, when it is
    still among them: a mutant run again (its tests changed) is then most often decided by
    one test instead of all those quicker than its killer."""
    if before is None or before.killed_by not in tests:
        return tests
    return (before.killed_by, *(t for t in tests if t != before.killed_by))


def result_key(mutant: Mutant, tests: tuple[str, ...], test_hashes: dict[str, str]) -> str:
    digest = hashlib.sha256(mutant.fingerprint.encode())
    for t in tests:
        digest.update(t.encode() + test_hashes.get(t.split("::", 1)[0], "").encode())
    return digest.hexdigest()[:16]


def sample(names: list[str], n: int, package: str) -> list[str]:
    """The first ``n`` of a fixed shuffle: a larger sample contains a smaller one."""
    shuffled = sorted(names)
    random.Random(f"{SEED}:{package}").shuffle(shuffled)
    return shuffled[:n]


def run_package(package: str, sample_size: int, jobs: int, rerun: bool,
                only: list[str] | None = None, survivors: bool = False,
                unfinished: bool = False) -> int:
    """Generate, measure and run one package's mutants (of the files ``only``, when given;
    with ``survivors``, only those a kept result says survived or had no tests; with
    ``unfinished``, those and the ones with no kept result; equivalent ones left out), in
    this process (it forks)."""
    files = list(SCOPE[package])
    started = time.perf_counter()
    mutants = {n: m for n, m in build_tree(ROOT, TREE, files).items()
               if not only or m.path in only}
    names = sorted(mutants)
    if sample_size:
        names = sample(names, sample_size, package)
    if survivors or unfinished:
        before, equivalent = load_results(), equivalents()

        def chosen(name: str) -> bool:
            if name in equivalent:
                return False
            if name not in before:
                return unfinished
            kept_code = before[name].code
            if unfinished and kept_code is not None and kept_code != mutants[name].fingerprint:
                return True  # another mutant now: its file changed since it was killed
            return before[name].status not in KILLED

        names = [n for n in names if chosen(n)]
    coverage = coverage_of(package, files)
    test_hashes = {}
    for t in {t.split("::", 1)[0] for ts in coverage.lines.values() for n in ts.values()
              for t in n}:
        test_hashes[t] = hashlib.sha256((ROOT / t).read_bytes()).hexdigest()[:16]
    kept = load_results()
    todo: list[Job] = []
    keys: dict[str, str] = {}
    for name in names:
        mutant = mutants[name]
        tests = tests_for(mutant, coverage)
        keys[name] = key = result_key(mutant, tests, test_hashes)
        if not rerun and name in kept and kept[name].key == key:
            continue
        tests = killer_first(tests, kept.get(name))
        if not tests:
            keep(Result(name, "no tests", None, 0.0, 0, key, mutant.fingerprint))
            continue
        limit = LIMIT_FACTOR * sum(coverage.durations.get(t, 1.0) for t in tests) \
            + LIMIT_CONSTANT
        todo.append(Job(name, tests, limit))
    estimate = sum(j.limit for j in todo)
    print(f"{package}: {len(mutants)} mutants, {len(names)} chosen, {len(todo)} to run "
          f"(at most {estimate / 60 / jobs:.0f} min with {jobs} at once)", flush=True)
    if todo:
        todo.sort(key=lambda j: j.limit)  # the quick ones first
        runner = Runner(TREE, marker_of(package), _caches(), jobs=jobs)
        collected = runner.warm_up(sorted({t.split("::", 1)[0] for j in todo for t in j.tests}))
        missing = sorted({t for j in todo for t in j.tests} - collected)
        if missing:  # a test the copy cannot collect would count its mutants as errors
            raise SystemExit(f"{package}: {len(missing)} of the tests measured are not "
                             f"collected in {TREE} (a file the tests read is not copied "
                             f"there? see COPIED in scripts/mutation_mutants.py), e.g. "
                             f"{', '.join(missing[:3])}")
        runner.check(min((j.tests for j in todo), key=len)[:3])
        counts: Counter[str] = Counter()

        def done(outcome: Outcome) -> None:
            counts[outcome.status] += 1
            keep(Result(outcome.mutant, outcome.status, outcome.killed_by, outcome.seconds,
                        outcome.tests, keys[outcome.mutant], mutants[outcome.mutant].fingerprint))
            finished = sum(counts.values())
            if finished % 50 == 0 or finished == len(todo):
                print(f"  {finished}/{len(todo)} {dict(counts)} "
                      f"{(time.perf_counter() - started) / 60:.1f} min", flush=True)

        runner.run(todo, done)
    print(f"{package}: done in {(time.perf_counter() - started) / 60:.1f} min", flush=True)
    return 0


def _caches() -> dict[str, Path]:
    """The warm caches the children copy (the measurement's, kept under .mutation)."""
    base = WORK / "cache"
    out = {}
    for variable in CACHE_VARIABLES:
        path = base / variable
        path.mkdir(parents=True, exist_ok=True)
        out[variable] = path
    return out


# ---------------------------------------------------------------------- the report
@dataclass
class PackageScore:
    """The mutants of one package by status."""

    statuses: Counter[str]
    population: int

    @property
    def checked(self) -> int:
        return sum(n for s, n in self.statuses.items() if s not in ("not checked",
                                                                    "equivalent"))

    @property
    def killed(self) -> int:
        return sum(n for s, n in self.statuses.items() if s in KILLED)

    @property
    def score(self) -> float:
        return self.killed / self.checked if self.checked else 1.0

    @property
    def margin(self) -> float:
        """Half the 95 % interval of the score when only a sample was checked (0 when all)."""
        n = self.checked
        population = self.population - self.statuses["equivalent"]
        if n <= 0 or n >= population:
            return 0.0
        correction = math.sqrt(max(0.0, (population - n) / max(1, population - 1)))
        return 1.96 * math.sqrt(self.score * (1 - self.score) / n) * correction


def report(packages: list[str], sample_size: int) -> tuple[dict[str, PackageScore], list[str]]:
    """Scores per package from the kept results, and the mutants not killed."""
    index = json.loads((WORK / "mutants.json").read_text(encoding="utf-8")) \
        if (WORK / "mutants.json").exists() else {}
    kept = load_results()
    equivalent = equivalents()
    scores: dict[str, PackageScore] = {}
    alive = []
    for package in packages:
        names = sorted(m["name"] for path in SCOPE[package] if path in index
                       for m in index[path]["mutants"] if _in_scope(path, m["name"]))
        chosen = set(sample(names, sample_size, package)) if sample_size else set(names)
        score = scores.setdefault(package, PackageScore(Counter(), len(names)))
        for name in names:
            if name not in chosen:
                continue
            if name in equivalent:
                score.statuses["equivalent"] += 1
                continue
            status = kept[name].status if name in kept else "not checked"
            score.statuses[status] += 1
            if status not in KILLED and status != "not checked":
                alive.append(f"{status:<10} {name}")
    return scores, alive


def _in_scope(path: str, name: str) -> bool:
    from mutation_scope import in_scope

    return in_scope(path, name)


def print_report(scores: dict[str, PackageScore], alive: list[str]) -> None:
    print(f"{'package':<18} {'mutants':>8} {'checked':>8} {'killed':>7} {'timeout':>8} "
          f"{'equiv.':>7} {'survived':>9} {'no tests':>9} {'score':>7}")
    for package, s in scores.items():
        score = f"{s.score:>7.1%}" if s.checked else f"{'-':>7}"
        margin = f" ± {s.margin:.1%}" if s.margin else ""
        print(f"{package:<18} {s.population:>8} {s.checked:>8} {s.killed:>7} "
              f"{s.statuses['timeout']:>8} {s.statuses['equivalent']:>7} "
              f"{s.statuses['survived']:>9} {s.statuses['no tests']:>9} {score}{margin}")
    if any(s.margin for s in scores.values()):
        print("± : half the 95 % interval, where the checked mutants are a random sample")
    if alive:
        print(f"\n{len(alive)} not killed (scripts/mutation.py --show NAME shows one):")
        print("\n".join(alive))


# ---------------------------------------------------------------------- the command
def touched_since(commit: str) -> list[str]:
    """The packages of the core whose files changed since ``commit``."""
    changed = subprocess.run(["git", "diff", "--name-only", commit, "--", *core_files()],
                             cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    return sorted({p for path in changed if (p := package_of_path(path)) is not None})


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--package", action="append", choices=list(SCOPE),
                        help="only this package of the core (repeatable)")
    parser.add_argument("--since", help="only the packages changed since this commit")
    parser.add_argument("--sample", type=int, default=0,
                        help="only this many mutants per package, drawn at random (seeded)")
    parser.add_argument("--report", action="store_true", help="print the kept results only")
    parser.add_argument("--show", metavar="NAME", help="print what one mutant changes")
    parser.add_argument("--jobs", type=int, default=2, help="mutants run at once")
    parser.add_argument("--rerun", action="store_true", help="run kept mutants again")
    parser.add_argument("--survivors", action="store_true",
                        help="only the mutants not killed in their kept result (those whose "
                        "tests changed since; with --rerun all of them), equivalent ones left "
                        "out")
    parser.add_argument("--unfinished", action="store_true",
                        help="as --survivors, and the mutants with no kept result (a run "
                        "stopped before them)")
    parser.add_argument("--file", action="append", metavar="PATH",
                        help="only the mutants of this source file of the package (repeatable)")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.show:
        return _show(args.show)
    packages = args.package or (touched_since(args.since) if args.since else list(SCOPE))
    if args.worker:
        (package,) = packages
        return run_package(package, args.sample, args.jobs, args.rerun, args.file,
                           args.survivors, args.unfinished)
    WORK.mkdir(exist_ok=True)
    if not args.report:
        if not packages:
            print(f"no core module changed since {args.since}")
            return 0
        for package in packages:  # one process each: it imports that package's mutants
            code = subprocess.run([sys.executable, __file__, "--worker", "--package", package,
                                   "--sample", str(args.sample), "--jobs", str(args.jobs),
                                   *(["--rerun"] if args.rerun else []),
                                   *(["--survivors"] if args.survivors else []),
                                   *(["--unfinished"] if args.unfinished else []),
                                   *(f"--file={f}" for f in args.file or [])],
                                  check=False, env={**os.environ, "PYTHONHASHSEED": "0"}
                                  ).returncode
            if code:
                return code
    print_report(*report(packages, args.sample))
    return 0


def _show(name: str) -> int:
    index = json.loads((WORK / "mutants.json").read_text(encoding="utf-8")) \
        if (WORK / "mutants.json").exists() else {}
    for _path, entry in index.items():
        for m in entry["mutants"]:
            if m["name"] == name:
                mutant = Mutant(**{**m, "lines": tuple(m["lines"]), "body": tuple(m["body"])})
                kept = load_results().get(name)
                print(f"# {name}: {kept.status if kept else 'not checked'}"
                      + (f" (by {kept.killed_by})" if kept and kept.killed_by else ""))
                print(show(entry["code"], mutant))
                return 0
    print(f"no mutant {name} (run the package once to generate its mutants)", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
