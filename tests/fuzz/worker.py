"""One store under fuzzing, and the contract each case is held to.

A case is given to the same library calls that its command makes (``scene load``: read and
load the file; ``--ontology``: open a memory on the file; ``run --answers``: a run that asks
"what is it?" answered from the file; ``teach --demonstration``; ``run INSTRUCTION``), on a
store kept open from case to case, so that a case that left the store broken shows in the
next one. The contract (docs/interfaces.md): the outcome is an exit status 0, 1 or 2 (a
``SemmemError``'s or the run's), never another exception (a traceback); on 2 the memory is as
it was; after an accepted case every export parses in rdflib and in rapper. The time limit is
kept by the campaign, which runs this in a child process and kills it when a case overruns.

Every learning step is checked by the reasoner as in use (HermiT, on one JVM that the
worker's stores share, as a memory's stores do: semmem.reasoner.server).

One case in ``CLI_EVERY`` is given to the real command line too (click's runner, the same
process), after the library call: it must not end in a traceback or an internal error, its
exit status must be 0, 1 or 2, and 2 when the library refused the case (a refused case
changed nothing, so the command meets the same memory).
"""

from __future__ import annotations

import hashlib
import re
import shutil
import sqlite3
import subprocess
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tests.fuzz.strategies import Case

FULL_FINGERPRINT_EVERY = 10  # remote stores: every tenth case compares the triples themselves
CLI_EVERY = 100
RESET_EVERY = 400  # learning steps before the memory is made afresh
FRESH_EVERY = 2000  # cases before it is made afresh anyway (a multiple of 50: see _prepare):
# every instruction leaves a history episode, and the memory's fingerprint and exports cost
# what it holds (the stopped campaign of 2026-12-24: instructions from 52 to 117 ms a case
# over 20,000)
SKILLS = {"pick", "place", "replay"}
FIFO_WAIT_S = 0.3
ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "tests" / "data" / "scenes"
FORMATS = {"turtle": "turtle", "xml": "rdfxml", "nt": "ntriples", "json-ld": None}
_BNODE = re.compile(r"_:[A-Za-z0-9]+")


class ChangedOnRefusal(Exception):
    """A refused case changed the memory (a violation found inside a case)."""


class Broken(Exception):
    """A case broke the contract in a way the case itself checks (an output that replaced a
    memory's file or a device, a query that fetched): ``violation`` names it."""

    def __init__(self, violation: str, detail: str, code: int) -> None:
        super().__init__(detail)
        self.violation, self.detail, self.code = violation, detail, code


@dataclass
class Outcome:
    """What one case did."""

    exit_code: int | None  # None: not run (the store could not be set up)
    seconds: float
    violation: str | None = None  # traceback | exit status | changed on 2 | export | hang
    detail: str = ""
    changed: bool = False


@dataclass
class Target:
    """A store of one kind (``embedded``, ``oxigraph``, ``virtuoso``) and its work folder."""

    kind: str
    work: Path
    query_url: str | None = None
    update_url: str | None = None
    rapper: bool = field(default_factory=lambda: shutil.which("rapper") is not None)

    def __post_init__(self) -> None:
        from semmem.memory.files import packaged_shapes
        from semmem.memory.validation import Validator
        from semmem.reasoner.server import HermitServer

        self.validator = Validator(packaged_shapes())
        self.hermit = HermitServer()  # one JVM for every store this worker opens
        self.verified: set[tuple[str, str, str]] = set()  # exports read without a fault
        self.count = 0
        self.learned = 0
        self.store: Any = None
        self._prior: set[Any] | None = None  # the prior whose exports were checked last
        self._fresh_prior: set[Any] | None = None
        self._last_kind = ""
        self._outputs: Any = None  # the output cases' scratch memory, made at the first
        self._listener: Any = None  # counts what the query cases' processes connect to
        self._camera: Any = None
        self.template = self.work / "template.sqlite3"
        if self.kind == "embedded":
            from semmem.memory.embedded import EmbeddedStore

            EmbeddedStore(self.template, skill_names=SKILLS, hermit=self.hermit).close()
        self.fresh()

    # ------------------------------------------------------------------ the store
    def fresh(self) -> None:
        """A memory as new (the template copied, or the server emptied)."""
        if self.store is not None:
            self.store.close()
        if self.kind == "embedded":
            from semmem.memory.embedded import EmbeddedStore

            memory = self.work / "memory.sqlite3"
            shutil.copy(self.template, memory)
            shutil.copy(self.template.with_suffix(".owl"), memory.with_suffix(".owl"))
            self.store = EmbeddedStore(memory, skill_names=SKILLS, hermit=self.hermit)
        else:
            self._server_update("DROP ALL" if self.kind == "oxigraph" else _virtuoso_drop())
            self.store = self._remote()
        if self._fresh_prior is None:  # the prior of a new memory: its exports read once,
            import rdflib  # then each learning step's are checked for what it added

            self._fresh_prior = set(self.store.export("prior"))
            graph = rdflib.Graph()
            for triple in self._fresh_prior:
                graph.add(triple)
            problem = _graph_parses(graph, self.work, "turtle" if self.rapper else None,
                                    self.verified)
            if problem:
                raise AssertionError(f"the exports of a new memory's prior: {problem}")
        self._prior = self._fresh_prior

    def _remote(self) -> Any:
        from semmem.memory.remote import RemoteStore

        return RemoteStore(str(self.query_url), update_url=self.update_url,
                           skill_names=SKILLS, outcomes=None, hermit=self.hermit)

    def _server_update(self, text: str) -> None:
        import urllib.parse
        import urllib.request

        body = urllib.parse.urlencode({"update": text}).encode()
        request = urllib.request.Request(str(self.update_url), data=body, method="POST")
        with urllib.request.urlopen(request, timeout=60):
            pass

    def fingerprint(self) -> str:
        """What the memory holds (knowledge, not SQLite's bookkeeping)."""
        if self.kind == "embedded":
            path = self.store.memory_path
            con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
            try:
                rows = sorted(map(repr, con.execute("SELECT * FROM quads")))
                rows += sorted(map(repr, con.execute("SELECT * FROM semmem_meta")))
            finally:
                con.close()
            rows.append(hashlib.sha256(self.store.ontology_path.read_bytes()).hexdigest())
            return hashlib.sha256("\n".join(rows).encode()).hexdigest()
        if self.count % FULL_FINGERPRINT_EVERY == 0:
            graph = self.store.export("all")  # blank nodes get new labels at each export:
            lines = sorted(_BNODE.sub("_:b", line)  # the same for all (coarser, still exact
                           for line in graph.serialize(format="nt").splitlines())  # enough)
            return hashlib.sha256("\n".join(lines).encode()).hexdigest()
        # every change through the store replaces a revision token and moves a count
        rows = self.store._rows("SELECT ?g (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } } "
                                "GROUP BY ?g", dataset=False)
        revisions = self.store._revisions()
        return hashlib.sha256(repr((sorted(map(repr, rows)), revisions)).encode()).hexdigest()

    # ------------------------------------------------------------------ a case
    def run(self, case: Case) -> Outcome:
        """Run one case and hold it to the contract."""
        from semmem.errors import SemmemError

        self.count += 1
        if ((case.kind in ("answers", "demonstration") and self.learned >= RESET_EVERY)
                or (self.count % FRESH_EVERY == 1 and self.count > 1)):
            self.learned = 0
            self.fresh()
        try:
            self._prepare(case)
        except SemmemError as exc:  # the harness's own set-up failed: a broken store
            return Outcome(None, 0.0, "traceback", f"set-up: {exc}")
        finally:
            self._last_kind = case.kind
        # a server's prior is put there by the harness for the case: checked in _server_prior
        harness = case.kind == "ontology" and self.kind != "embedded"
        before = "" if harness else self.fingerprint()
        prior = self.store.prior_version()
        started = time.monotonic()
        try:
            code = self._execute(case)
        except SemmemError as exc:
            code = exc.exit_code
        except ChangedOnRefusal as exc:
            return Outcome(2, time.monotonic() - started, "changed on 2", str(exc))
        except Broken as exc:
            return Outcome(exc.code, time.monotonic() - started, exc.violation, exc.detail)
        except Exception as exc:  # a traceback a user would have seen
            return Outcome(None, time.monotonic() - started, "traceback",
                           f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=-6)}")
        seconds = time.monotonic() - started
        if code not in (0, 1, 2):
            return Outcome(code, seconds, "exit status", f"exit status {code}")
        try:
            after = "" if harness else self.fingerprint()
        except Exception as exc:
            return Outcome(code, seconds, "traceback", f"after the case: {exc}")
        if code == 2 and after != before:
            return Outcome(code, seconds, "changed on 2", "memory changed although refused")
        if case.kind in ("query", "output", "cloud", "image") and after != before:
            return Outcome(code, seconds, "changed", f"a {case.kind} case changed the memory")
        if self.count % CLI_EVERY == 0:
            problem = self._through_the_command_line(case, code)
            if problem:
                return Outcome(code, seconds, "command line", problem)
            after = self.fingerprint()
        if after != before:
            learned = self.store.prior_version() != prior
            self.learned += learned
            problem = self._exports_parse(learned)
            if problem:
                return Outcome(code, seconds, "export", problem, changed=True)
        return Outcome(code, seconds, changed=after != before)

    def _through_the_command_line(self, case: Case, library_code: int) -> str | None:
        """What is wrong when the command line is given the same case, else None."""
        from click.testing import CliRunner

        from semmem.cli import main

        path = self.work / "cli-case"
        path.write_bytes(case.data)
        where = (["--memory", str(self.store.memory_path)] if self.kind == "embedded"
                 else ["--store", str(self.query_url), "--update-url", str(self.update_url)])
        if self.kind != "embedded" and case.kind == "ontology":
            return None  # a server's prior is no file given on the command line
        if case.kind in ("output", "cloud", "image"):
            return None  # no command of their own here: output cases are scenarios of
            # paths, and perceive would load its templates for each case
        if case.kind == "query":
            path.write_bytes(case.data.replace(b"{port}", str(self.listener.port).encode()))
        args = {"scene": ["scene", "load", str(path)],
                "ontology": ["scene", "show", "--ontology", str(path)],
                "answers": ["run", "YuMi, pick the new object!", "--no-sim", "--answers",
                            str(path)],
                "demonstration": ["teach", "Nut", "--task", self._task(), "--demonstration",
                                  str(path)],
                "instruction": ["run", case.data.decode("utf-8", "surrogateescape"),
                                "--no-sim", "--no-input"],
                "query": ["history", "--sparql", str(path), "--time-limit",
                          str(_query_seconds())]}[case.kind]
        if case.kind == "ontology":
            memory = self.work / "cli-onto.sqlite3"
            shutil.copy(self.template, memory)
            where = ["--memory", str(memory)]
        if case.kind == "instruction" and "\x00" in args[1]:
            return None  # no command line can carry a NUL
        self.store.close()
        try:
            result = CliRunner().invoke(main, [*args, *where])
        finally:
            self.store = self._reopen()
        said = result.stdout + result.stderr
        if result.exception is not None and not isinstance(result.exception, SystemExit):
            return f"the command raised {type(result.exception).__name__}: {result.exception}"
        if "internal error" in said or "Traceback" in said:
            return f"the command printed a traceback: {said[-600:]}"
        if result.exit_code not in (0, 1, 2):
            return f"the command exited {result.exit_code}: {said[-300:]}"
        if library_code == 2 and result.exit_code != 2:
            return f"refused by the library, the command exited {result.exit_code}: {said[-300:]}"
        return None

    def _reopen(self) -> Any:
        if self.kind == "embedded":
            from semmem.memory.embedded import EmbeddedStore

            return EmbeddedStore(self.store.memory_path, skill_names=SKILLS, hermit=self.hermit)
        return self._remote()

    def _prepare(self, case: Case) -> None:
        from semmem.memory.scene_update import load_scene
        from semmem.memory.scenefile import read_scene_file

        if case.kind == "ontology" and self.kind != "embedded":
            if self._last_kind != "ontology":  # each such case ends with a fresh server
                self.fresh()  # the case replaces the server's prior; it starts from a fresh one
        elif case.kind == "answers":  # a scene with an unknown object, asked about
            for _ in range(2):
                if any(o.type == "NewObject" for o in self.store.scene_objects()):
                    break
                load_scene(self.store, read_scene_file(SCENES / "experiment3.yaml"),
                           self.validator)
                if not any(o.type == "NewObject" for o in self.store.scene_objects()):
                    self.learned = 0  # memory has learned what it is (it is recognised now):
                    self.fresh()  # start again from the prior, so that the question comes
        elif case.kind in ("instruction", "demonstration") and self.count % 50 == 1:
            load_scene(self.store, read_scene_file(SCENES / "experiment1.yaml"), self.validator)
        elif case.kind == "query" and (self.count % 50 == 1 or self._last_kind != "query"):
            self._some_history()

    def _some_history(self) -> None:
        """A history for queries to read: the experiment-1 table and three instructions."""
        from semmem.dialogue.channels import NoInput
        from semmem.history import episodes
        from semmem.memory.scene_update import load_scene
        from semmem.memory.scenefile import read_scene_file

        if len(episodes(self.store)) >= 3:
            return
        load_scene(self.store, read_scene_file(SCENES / "experiment1.yaml"), self.validator)
        for text in ("YuMi, pick the green nut!", "pick the screw", "pick the sprocket"):
            self._session(NoInput()).run(text)

    def _execute(self, case: Case) -> int:
        path = self.work / {"scene": "case.yaml" if b"\n" in case.data[:200] else "case.json",
                            "ontology": "case.owl", "answers": "answers.txt",
                            "demonstration": "demo.json", "instruction": "case.txt",
                            "output": "output.json", "query": "case.rq", "cloud": "cloud.json",
                            "image": "image.json"}[case.kind]
        if case.how.startswith("generated-json"):
            path = path.with_suffix(".json")
        path.write_bytes(case.data)
        return getattr(self, f"_{case.kind}")(path, case)

    def _scene(self, path: Path, case: Case) -> int:
        from semmem.memory.scene_update import load_scene
        from semmem.memory.scenefile import read_scene_file

        load_scene(self.store, read_scene_file(path), self.validator)
        return 0

    def _ontology(self, path: Path, case: Case) -> int:
        if self.kind != "embedded":
            return self._server_prior(case)
        from semmem.memory.embedded import EmbeddedStore

        memory = self.work / "onto-memory.sqlite3"
        shutil.copy(self.template, memory)
        try:
            opened = EmbeddedStore(memory, path, skill_names=SKILLS, hermit=self.hermit)
        except Exception:
            if self._memory_digest(memory) != self._memory_digest(self.template):
                raise ChangedOnRefusal("the memory changed although its ontology file was "
                                       "refused") from None
            raise
        try:
            opened.scene_objects()  # as `semmem scene show`
            problem = _exports_parse(opened, "all", self.work, self.rapper)
            if problem:
                raise AssertionError(f"export after an accepted ontology: {problem}")
        finally:
            opened.close()
        return 0

    def _server_prior(self, case: Case) -> int:
        """The case's graph as the server's prior knowledge (as a hostile server would hold
        it), read by a store that opens on it."""
        from semmem.memory.terms import BASE_ONTOLOGY
        from semmem.reasoner.owl_files import read_ontology

        try:  # read with semmem's limits: a hostile file must not hang the harness itself
            graph = read_ontology(case.data, "case.owl", None).graph
            triples = graph.serialize(format="nt")
            self._server_update(f"DROP SILENT GRAPH <{BASE_ONTOLOGY}> ; INSERT DATA {{ GRAPH "
                                f"<{BASE_ONTOLOGY}> {{ {triples} }} }}")
        except Exception:  # refused (the limits, the syntax) or not accepted by the server
            self.fresh()
            return 2  # nothing a server would hold: no case for the remote store
        held = self._server_graphs()
        try:
            try:
                opened = self._remote()
            except Exception:
                if self._server_graphs() != held:
                    raise ChangedOnRefusal("the server's graphs changed although its prior "
                                           "was refused") from None
                raise
            try:
                opened.scene_objects()
                problem = _exports_parse(opened, "all", self.work, self.rapper)
                if problem:
                    raise AssertionError(f"export after an accepted server prior: {problem}")
            finally:
                opened.close()
            return 0
        finally:
            self.fresh()  # the harness put it there: the next case starts from the real prior

    def _server_graphs(self) -> str:
        import json
        import urllib.parse
        import urllib.request

        query = ("SELECT ?g ?s ?p ?o WHERE { GRAPH ?g { ?s ?p ?o } FILTER(!isBlank(?s) && "
                 "!isBlank(?o)) }")
        body = urllib.parse.urlencode({"query": query}).encode()
        request = urllib.request.Request(str(self.query_url), data=body, method="POST",
                                         headers={"Accept": "application/sparql-results+json"})
        with urllib.request.urlopen(request, timeout=60) as response:
            rows = json.loads(response.read())["results"]["bindings"]
        return hashlib.sha256("\n".join(sorted(map(repr, rows))).encode()).hexdigest()

    def _answers(self, path: Path, case: Case) -> int:
        from semmem.dialogue.channels import Scripted

        session = self._session(Scripted.from_file(path))
        return int(session.run("YuMi, pick the new object!").exit_code)

    def _demonstration(self, path: Path, case: Case) -> int:
        from semmem.inputs.limits import MAX_DEMONSTRATION_BYTES
        from semmem.inputs.reading import read_input
        from semmem.inputs.text import decode
        from semmem.learning.teaching import Lesson, lesson_learning

        text = decode(read_input(path, "demonstration", MAX_DEMONSTRATION_BYTES),
                      "demonstration", str(path))
        task = self._task()
        learning = lesson_learning(self.store, Lesson(object_type="Nut", task=task,
                                                      demonstration=text))
        self._learner().commit(learning)
        return 0

    def _output(self, path: Path, case: Case) -> int:
        from semmem.export import export_text
        from tests.fuzz.output_cases import ScratchMemory, run_output_case

        if self._outputs is None:
            self._outputs = ScratchMemory(self.work / "output-memory")
        payload = export_text(self.store, graph="scene", fmt="nt") if self.count % 5 == 0 \
            else b"<urn:a> <urn:b> <urn:c> .\n"
        code, problem = run_output_case(case, self.work, self._outputs, payload)
        if problem is not None:
            raise Broken("output", problem, code)
        return code

    def _query(self, path: Path, case: Case) -> int:
        from semmem.cli.history import _simple_strings
        from tests.fuzz.query_cases import run_query_case

        before = self.listener.connections
        code = 2  # unless it ends otherwise: refused
        try:
            code = run_query_case(case, self.work, _simple_strings(self.store.history_graph()),
                                  self.listener)
            return code
        finally:
            fetched = self.listener.connections - before
            if fetched:  # whatever the outcome: a query must never connect anywhere
                raise Broken("fetched", f"the query made {fetched} connection(s) to the "
                             "listener", code)

    def _cloud(self, path: Path, case: Case) -> int:
        from tests.fuzz.media_cases import run_media_case

        return run_media_case(case, self.work / "media", self.camera)

    _image = _cloud

    @property
    def camera(self) -> Any:
        if self._camera is None:
            from semmem.sim.camera import CellCamera

            self._camera = CellCamera()
        return self._camera

    @property
    def listener(self) -> Any:
        if self._listener is None:
            from tests.fuzz.query_cases import Listener

            self._listener = Listener()
        return self._listener

    def _task(self) -> str:
        return ("pick", "shift", "nudge")[self.count % 3]

    def _instruction(self, path: Path, case: Case) -> int:
        from semmem.dialogue.channels import NoInput

        text = case.data.decode("utf-8", "surrogateescape")  # as Python reads argv
        return int(self._session(NoInput()).run(text).exit_code)

    def _session(self, dialogue: Any) -> Any:
        from semmem.session import Session

        return Session(self.store, self.validator, dialogue, learner=self._learner())

    def _learner(self) -> Any:
        from semmem.learning.learner import Learner

        return Learner(self.store, self.validator)

    def _memory_digest(self, path: Path) -> str:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        try:
            rows = sorted(map(repr, con.execute("SELECT * FROM quads")))
        finally:
            con.close()
        return hashlib.sha256("\n".join(rows).encode()).hexdigest()

    def _exports_parse(self, learned: bool) -> str | None:
        """After an accepted case: the exports of what it changed parse.

        A scene change: the scene graph, in every format. A learning step: the triples it
        added to the prior (every format), and the ontology file itself (the RDF/XML export
        of the prior). rapper reads one format per case, in turn (it is a process each).
        Bytes that a reader has read before are not given to it again (``self.verified``)."""
        import rdflib

        rapper = list(RAPPER_TURNS)[self.count % len(RAPPER_TURNS)] if self.rapper else None
        if not learned:
            return _graph_parses(self.store.export("scene"), self.work, rapper, self.verified)
        prior = set(self.store.export("prior"))
        added = prior if self._prior is None else prior - self._prior
        self._prior = prior
        graph = rdflib.Graph()
        for triple in added:
            graph.add(triple)
        problem = _graph_parses(graph, self.work, rapper, self.verified)
        if problem is None and self.kind == "embedded":
            problem = _file_parses(self.store.ontology_path, self.rapper, self.verified)
        return problem


RAPPER_TURNS = {"turtle": "turtle", "xml": "rdfxml", "nt": "ntriples"}


def _query_seconds() -> float:
    from tests.fuzz.query_cases import QUERY_SECONDS

    return QUERY_SECONDS


def _graph_parses(graph: Any, work: Path, rapper: str | None,
                  verified: set[tuple[str, str, str]]) -> str | None:
    """None if ``graph`` serialised in every export format parses back (rdflib; and rapper
    for the format ``rapper``), else what failed. ``verified``: (reader, format, SHA-256)
    of the bytes read before without a fault; those are skipped, and the new ones added."""
    import rdflib

    try:  # a graph whose every export was read before (by the same readers) is not again
        whole = hashlib.sha256(b"\n".join(sorted(
            graph.serialize(format="nt", encoding="utf-8").splitlines()))).hexdigest()
    except Exception as exc:
        return f"the nt export cannot be written: {exc}"
    if ("graph", str(rapper), whole) in verified:
        return None
    for fmt in FORMATS:
        try:
            data = graph.serialize(format=fmt, encoding="utf-8")
        except Exception as exc:
            return f"the {fmt} export cannot be written: {exc}"
        digest = hashlib.sha256(data).hexdigest()
        if ("rdflib", fmt, digest) not in verified:
            try:
                rdflib.Graph().parse(data=data, format=fmt)
            except Exception as exc:
                return f"rdflib cannot read the {fmt} export: {exc}"
            verified.add(("rdflib", fmt, digest))
        if fmt == rapper and ("rapper", fmt, digest) not in verified:
            out = work / f"export.{fmt}"
            out.write_bytes(data)
            done = subprocess.run(["rapper", "-q", "-c", "-i", RAPPER_TURNS[fmt], str(out)],
                                  capture_output=True, text=True, check=False)
            if done.returncode != 0:
                return f"rapper cannot read the {fmt} export: {done.stderr[:300]}"
            verified.add(("rapper", fmt, digest))
    verified.add(("graph", str(rapper), whole))
    return None


def _file_parses(path: Path, rapper: bool, verified: set[tuple[str, str, str]]) -> str | None:
    import rdflib

    data = path.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    if ("rdflib", "file", digest) not in verified:
        try:
            rdflib.Graph().parse(data=data, format="xml")
        except Exception as exc:
            return f"rdflib cannot read the ontology file: {exc}"
        verified.add(("rdflib", "file", digest))
    if rapper and ("rapper", "file", digest) not in verified:
        done = subprocess.run(["rapper", "-q", "-c", "-i", "rdfxml", str(path)],
                              capture_output=True, text=True, check=False)
        if done.returncode != 0:
            return f"rapper cannot read the ontology file: {done.stderr[:300]}"
        verified.add(("rapper", "file", digest))
    return None


def _exports_parse(store: Any, graph: str, work: Path, rapper: bool) -> str | None:
    """None if every export of ``graph`` (``semmem export``'s own text) parses in rdflib
    and rapper, else what failed."""
    import rdflib

    from semmem.export import export_text

    for fmt, rapper_format in FORMATS.items():
        data = export_text(store, graph=graph, fmt=fmt)
        try:
            rdflib.Graph().parse(data=data, format=fmt)
        except Exception as exc:
            return f"rdflib cannot read the {fmt} export: {exc}"
        if rapper and rapper_format:
            out = work / f"export.{fmt}"
            out.write_bytes(data)
            done = subprocess.run(["rapper", "-q", "-c", "-i", rapper_format, str(out)],
                                  capture_output=True, text=True, check=False)
            if done.returncode != 0:
                return f"rapper cannot read the {fmt} export: {done.stderr[:300]}"
    return None


def _virtuoso_drop() -> str:
    return ("DROP SILENT GRAPH <https://w3id.org/semmem/base> ; DROP SILENT GRAPH "
            "<https://w3id.org/semmem/meta> ; DROP SILENT GRAPH "
            "<https://w3id.org/semmem/scene/default>")


# ---------------------------------------------------------------------- the child process
def serve(connection: Any, kind: str, query_url: str | None, update_url: str | None) -> None:
    """Run cases sent over ``connection`` until it sends None (in a child process)."""
    import logging

    logging.disable(logging.CRITICAL)  # the cases' warnings are expected; outcomes are kept
    from semmem.inputs import reading
    from semmem.noise import silence_warnings
    from semmem.outputs import writing

    silence_warnings()
    # a FIFO's other end is waited for 0.3 s here (the commands: 10 s), so that a case that
    # gives one nobody opens stays well inside the time limit
    reading.FIFO_WRITER_WAIT_S = writing.FIFO_WRITER_WAIT_S = FIFO_WAIT_S
    with tempfile.TemporaryDirectory(prefix="semmem-fuzz-") as work:
        target = Target(kind, Path(work), query_url, update_url)
        connection.send("ready")
        while True:
            case = connection.recv()
            if case is None:
                break
            connection.send(target.run(case))
        if target.store is not None:
            target.store.close()
        target.hermit.close()
