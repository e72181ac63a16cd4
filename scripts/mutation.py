"""Mutation testing of semmem's core with mutmut: run it, and report the score per package.

    .venv/bin/python scripts/mutation.py                  # every core module (a full run)
    .venv/bin/python scripts/mutation.py --since main     # the core modules touched since main
    .venv/bin/python scripts/mutation.py --package semmem/memory   # one package
    .venv/bin/python scripts/mutation.py --report         # the table of the last run only

``make mutation SINCE=<commit>`` calls the second form. mutmut's own settings (which files it
copies and mutates, which tests it runs, timeouts) are in ``pyproject.toml`` under
``[tool.mutmut]``; its work folder is ``.mutation/mutants`` (kept between runs: a mutant whose
function and tests did not change keeps its result). What counts as *the core*, per package,
is ``SCOPE`` below; ``scripts/mutation_equivalents.txt`` names the mutants that behave exactly
like the code they mutate, each with its reason, and they are left out of the score.

The score of a package is killed / (mutants - equivalent), where a mutant counts as killed
when a test failed or it ran out of time (an endless loop the tests noticed).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MUTANTS = ROOT / ".mutation" / "mutants"
EQUIVALENTS = ROOT / "scripts" / "mutation_equivalents.txt"

# package -> source file -> mutmut's names of the functions in scope ("*": all of the file's).
# semmem/actions is mutated where it decides an outcome (the tactile check, the slip, wrong-object
# and output-bin checks), not where it moves the arm: those are covered by the fault-injection
# tests in the simulated cell (tests/actions/test_faults.py), seconds each.
SCOPE: dict[str, dict[str, tuple[str, ...]]] = {
    "semmem/grounding": {
        "semmem/grounding/actions.py": ("*",),
        "semmem/grounding/geometry.py": ("*",),
        "semmem/grounding/model.py": ("*",),
        "semmem/grounding/planner.py": ("*",),
        "semmem/grounding/references.py": ("*",),
    },
    "semmem/memory": {
        "semmem/memory/add_object.py": ("*",),
        "semmem/memory/scene_update.py": ("*",),
        "semmem/memory/validation.py": ("*",),
        "semmem/memory/terms.py": ("*",),
    },
    "semmem/learning": {
        "semmem/learning/learner.py": ("*",),
        "semmem/learning/teaching.py": ("*",),
        "semmem/learning/type_answers.py": ("*",),
    },
    "semmem/actions": {
        "semmem/actions/grasping.py": ("x_held_contact", "x_holding_arm", "x_grasp"),
        "semmem/actions/pick.py": ("xǁPickSkillǁrun", "x_carry_to_output_bin"),
    },
    "semmem/language": {
        "semmem/language/frames.py": ("*",),
    },
}

# The simulated cell's tests (marked slow, seconds each) run only for the packages that need them;
# the other packages' mutants run the fast tests that cover them (pytest's own PYTEST_ADDOPTS).
SIMULATED = {"semmem/actions"}
FAST_TESTS = "-m 'not server and not slow'"
ALL_TESTS = "-m 'not server'"

KILLED = {"killed", "timeout"}
STATUS = {1: "killed", 3: "killed", 0: "survived", 5: "no tests", 33: "no tests",
          34: "skipped", 36: "timeout", -24: "timeout", 24: "timeout", 152: "timeout",
          255: "timeout", 37: "killed", None: "not checked"}


def module_of(path: str) -> str:
    """``semmem/grounding/actions.py`` -> ``semmem.grounding.actions``."""
    return path.removesuffix(".py").replace("/", ".")


def mutant_globs(paths: list[str]) -> list[str]:
    """mutmut's name patterns of the in-scope mutants of these source files."""
    globs = []
    for files in SCOPE.values():
        for path, functions in files.items():
            if path not in paths:
                continue
            for function in functions:
                globs.append(f"{module_of(path)}.*" if function == "*"
                             else f"{module_of(path)}.{function}__mutmut_*")
    return globs


def in_scope(mutant: str) -> str | None:
    """The package a mutant's name belongs to in ``SCOPE``, or None."""
    for package, files in SCOPE.items():
        for path, functions in files.items():
            module = module_of(path)
            if not mutant.startswith(module + "."):
                continue
            function = mutant[len(module) + 1:].rsplit("__mutmut_", 1)[0]
            if "*" in functions or function in functions:
                return package
    return None


def touched_since(commit: str) -> list[str]:
    """The core source files changed since ``commit`` (committed, staged, or in the tree)."""
    core = [p for files in SCOPE.values() for p in files]
    changed = subprocess.run(["git", "diff", "--name-only", commit, "--", *core], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout.split()
    untracked = subprocess.run(["git", "ls-files", "--others", "--exclude-standard", "--", *core],
                               cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    return sorted(set(changed) | set(untracked))


def equivalents() -> dict[str, str]:
    """The equivalent mutants: name -> reason (``name  reason`` lines, ``#`` comments)."""
    out = {}
    if EQUIVALENTS.exists():
        for line in EQUIVALENTS.read_text(encoding="utf-8").splitlines():
            line = line.split("#", 1)[0].strip() if line.lstrip().startswith("#") else line.strip()
            if line:
                name, _, reason = line.partition(" ")
                out[name] = reason.strip()
    return out


def sample(paths: list[str], per_package: int, seed: int = 20261215) -> list[str]:
    """A seeded random sample of the in-scope mutants of these files, per package: the first
    ``per_package`` of a fixed shuffle, so that a larger sample contains a smaller one."""
    modules = {module_of(p) for p in paths}
    by_package: dict[str, list[str]] = {}
    for name in sorted(results()):
        package = in_scope(name)
        if package is not None and name.rsplit(".", 1)[0] in modules:
            by_package.setdefault(package, []).append(name)
    out = []
    for package in sorted(by_package):
        names = by_package[package]
        random.Random(f"{seed}:{package}").shuffle(names)
        out += names[:per_package]
    return out


@dataclass
class PackageScore:
    """The mutants of one package by status."""

    statuses: Counter[str]
    equivalent: int
    population: int = 0
    """All in-scope mutants of the package (more than ``total`` when a sample was taken)."""

    @property
    def total(self) -> int:
        return sum(self.statuses.values())

    @property
    def killed(self) -> int:
        return sum(n for s, n in self.statuses.items() if s in KILLED)

    @property
    def checked(self) -> int:
        return self.total - self.statuses["not checked"]

    @property
    def score(self) -> float:
        counted = self.checked - self.equivalent
        return self.killed / counted if counted else 1.0

    @property
    def margin(self) -> float:
        """Half the 95 % interval of the score when only a sample was checked (0 when all)."""
        n = self.checked - self.equivalent
        population = max(self.population, self.total) - self.equivalent
        if n <= 0 or n >= population:
            return 0.0
        correction = math.sqrt(max(0.0, (population - n) / max(1, population - 1)))
        return 1.96 * math.sqrt(self.score * (1 - self.score) / n) * correction


def results() -> dict[str, str]:
    """Every mutant's status from mutmut's work folder: name -> status."""
    out = {}
    for meta in MUTANTS.rglob("*.py.meta"):
        data = json.loads(meta.read_text(encoding="utf-8"))
        for name, code in data.get("exit_code_by_key", {}).items():
            out[name] = STATUS.get(code, "suspicious")
    return out


def report(only: list[str] | None = None, names: set[str] | None = None
           ) -> tuple[dict[str, PackageScore], list[str]]:
    """Scores per package (of the files ``only``, or all; of the mutants ``names``, or all),
    and the unlisted survivors."""
    equivalent = equivalents()
    scores: dict[str, PackageScore] = {}
    survivors = []
    modules = {module_of(p) for p in only} if only is not None else None
    for name, status in sorted(results().items()):
        package = in_scope(name)
        if package is None:
            continue
        if modules is not None and name.rsplit(".", 1)[0] not in modules:
            continue
        score = scores.setdefault(package, PackageScore(Counter(), 0))
        score.population += 1
        if names is not None and name not in names:
            continue
        if name in equivalent:
            score.equivalent += 1
            score.statuses["equivalent"] += 1
            continue
        score.statuses[status] += 1
        if status not in KILLED and status != "not checked":
            survivors.append(f"{status:<12} {name}")
    return scores, survivors


def print_report(scores: dict[str, PackageScore], survivors: list[str]) -> None:
    print(f"{'package':<18} {'mutants':>8} {'taken':>6} {'checked':>8} {'killed':>7} {'equiv.':>7} "
          f"{'survived':>9} {'no tests':>9} {'score':>7}")
    total = PackageScore(sum((s.statuses for s in scores.values()), Counter()),
                         sum(s.equivalent for s in scores.values()),
                         sum(s.population for s in scores.values()))
    for package, s in [*((p, scores[p]) for p in SCOPE if p in scores), ("all", total)]:
        score = f"{s.score:>7.1%}" if s.checked else f"{'-':>7}"
        sample = f" ± {s.margin:.1%}" if s.margin else ""
        print(f"{package:<18} {s.population:>8} {s.total:>6} {s.checked:>8} {s.killed:>7} "
              f"{s.equivalent:>7} {s.statuses['survived']:>9} {s.statuses['no tests']:>9} "
              f"{score}{sample}")
    if any(s.margin for s in scores.values()):
        print("± : half the 95 % interval, where the checked mutants are a random sample "
              "(--sample)")
    if survivors:
        print(f"\n{len(survivors)} not killed (`.venv/bin/mutmut show NAME` shows one):")
        print("\n".join(survivors))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--since", help="only the core modules changed since this commit")
    parser.add_argument("--package", action="append", choices=list(SCOPE),
                        help="only this package of the core (repeatable)")
    parser.add_argument("--report", action="store_true", help="print the last run's table only")
    parser.add_argument("--sample", type=int, default=0,
                        help="check only this many mutants per package, drawn at random (seeded),"
                             " for an estimate of the score; they must have been generated")
    parser.add_argument("--max-children", type=int, default=2, help="mutants run at once")
    args = parser.parse_args()
    paths = touched_since(args.since) if args.since else [p for f in SCOPE.values() for p in f]
    if args.package:
        paths = [p for p in paths if any(p in SCOPE[package] for package in args.package)]
    if not args.report:
        if not paths:
            print(f"no core module changed since {args.since}")
            return 0
        simulated = [p for p in paths if any(p in SCOPE[k] for k in SIMULATED)]
        for group, tests in ((sorted(set(paths) - set(simulated)), FAST_TESTS),
                             (simulated, ALL_TESTS)):
            if not group:
                continue
            print("mutating:", ", ".join(group))
            # a sample is drawn from the mutants as they are after mutmut regenerated those of
            # changed code and forgot results that changed tests may change: a second pass
            # runs what the first one left unchecked that way
            for _ in range(3 if args.sample else 1):
                if args.sample:
                    done = results()
                    names = [n for n in sample(group, args.sample)
                             if done[n] == "not checked"]
                    if not names:
                        break
                else:
                    names = mutant_globs(group)
                mutmut = Path(sys.executable).with_name("mutmut")
                run = subprocess.run([str(mutmut), "run", "--max-children",
                                      str(args.max_children), *names], cwd=ROOT, check=False,
                                     env={**os.environ, "PYTEST_ADDOPTS": tests})
                if run.returncode not in (0, 1):
                    return run.returncode
    chosen = set(sample(paths, args.sample)) if args.sample else None
    scores, survivors = report(paths if args.since or args.package else None, chosen)
    print_report(scores, survivors)
    return 0


if __name__ == "__main__":
    sys.exit(main())
