"""One memory kept open (``semmem.open_memory.OpenMemory``, behind ``semmem.Memory``, the
shell and the service): nothing is opened or read again between calls, an ontology file edited
meanwhile (Protégé) is taken at the next call with the checks an opening runs, and what costs a
start-up is kept on disk by content (owlready2's SPARQL parse table, the vocabulary)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import semmem
from semmem.errors import OntologyError
from semmem.memory.files import packaged_ontology
from tests.conftest import SCENES

ROOT = Path(__file__).resolve().parents[1]
SPROCKET = """
<owl:Class rdf:about="https://w3id.org/semmem/base#Sprocket">
    <rdfs:subClassOf rdf:resource="https://w3id.org/semmem/base#Part"/>
    <rdfs:label xml:lang="en">sprocket</rdfs:label>
</owl:Class>
"""


def _edit(path: Path, fragment: str) -> None:
    """An ontology file edited by hand (as Protégé saves it): a fragment before its end."""
    text = path.read_text(encoding="utf-8")
    path.write_text(text.replace("</rdf:RDF>", fragment + "\n</rdf:RDF>"), encoding="utf-8")


def test_the_memory_stays_open_between_calls(tmp_path: Path,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    from semmem.memory.embedded import EmbeddedStore

    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        store = memory.store
        memory.run("pick the green nut", simulate=False)
        opened: list[object] = []
        monkeypatch.setattr(EmbeddedStore, "__init__",
                            lambda *a, **k: opened.append(a))  # an opening would fail
        for text in ("pick the green nut", "pick the blue screw", "pick the sprocket"):
            memory.run(text, simulate=False)
        memory.parse("pick the box")
        memory.objects()
        assert memory.store is store and opened == []


def test_a_protege_edit_is_taken_by_the_next_call(tmp_path: Path) -> None:
    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        assert memory.parse("pick the sprocket")["unknown"] == ["sprocket"]
        _edit(tmp_path / "m.owl", SPROCKET)
        frame = memory.parse("pick the sprocket")
        assert frame["unknown"] == [] and frame["steps"][0]["object"]["type"] == "Sprocket"


def test_an_edit_that_breaks_the_file_is_refused_and_the_memory_keeps_what_it_knew(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import semmem.memory.prior_check as prior_check

    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        onto = tmp_path / "m.owl"
        good = onto.read_bytes()
        _edit(onto, '<owl:Class rdf:about="https://w3id.org/semmem/base#Nut">'
                    '<owl:disjointWith rdf:resource="https://w3id.org/semmem/base#Part"/>'
                    "</owl:Class>")   # Nut ⊑ Part and disjoint with it: unsatisfiable
        with pytest.raises(OntologyError, match="Nut"):
            memory.parse("pick the nut")
        checks: list[object] = []
        real = prior_check.check_prior_source
        monkeypatch.setattr(prior_check, "check_prior_source",
                            lambda *a, **k: checks.append(a) or real(*a, **k))
        with pytest.raises(OntologyError, match="Nut"):   # the same file: refused at once
            memory.parse("pick the nut")
        assert checks == []
        onto.write_bytes(good)
        assert memory.run("pick the green nut", simulate=False).status == "done"


def test_an_unchanged_ontology_file_is_not_parsed_again(tmp_path: Path,
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    import semmem.reasoner.owl_files as owl_files

    semmem.Memory.open(tmp_path / "m.sqlite3").close()
    monkeypatch.setattr(owl_files, "read_ontology",
                        lambda *a, **k: pytest.fail("the unchanged file was parsed again"))
    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        assert memory.run("pick the green nut", simulate=False).status == "done"


def test_an_unchanged_import_keeps_the_short_path_and_a_changed_one_is_read(
        tmp_path: Path) -> None:
    extra = tmp_path / "extra.owl"
    extra.write_text(f"""<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
         xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#"
         xmlns:owl="http://www.w3.org/2002/07/owl#">
<owl:Ontology rdf:about="http://example.org/extra"/>
{SPROCKET.replace("sprocket</rdfs", "gear</rdfs").replace("Sprocket", "Gear")}
</rdf:RDF>""", encoding="utf-8")
    onto = tmp_path / "m.owl"
    imports = f'<owl:imports rdf:resource="{extra.as_uri()}"/></owl:Ontology>'.encode()
    onto.write_bytes(packaged_ontology().read_bytes().replace(b"</owl:Ontology>", imports, 1))
    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        assert memory.parse("pick the gear")["unknown"] == []
        extra.write_text(extra.read_text().replace(">gear<", ">cog<"), encoding="utf-8")
        assert memory.parse("pick the cog")["unknown"] == []   # the import's edit is taken


def test_the_snapshot_keeps_the_last_referents_as_the_store_holds_them(tmp_path: Path) -> None:
    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        memory.load_scene(SCENES / "experiment2.yaml")
        memory.run("pick all the clips", simulate=False)
        held = memory.store.last_referents()
        assert held == sorted(memory.store._read_last_referents())  # type: ignore[attr-defined]
        assert held and all(name.startswith("clip_") for name in held)
        assert memory.run("pick it", simulate=False).status in ("done", "needs_answer")
    with semmem.Memory.open(tmp_path / "m.sqlite3") as again:   # read afresh: the same
        assert again.store.last_referents() == held


def test_an_instructions_history_and_referents_are_one_transaction(tmp_path: Path) -> None:
    with semmem.Memory.open(tmp_path / "m.sqlite3") as memory:
        memory.run("pick the green nut", simulate=False)   # the demo cell loaded, nut_1
        store = memory.store
        before = store._writes  # type: ignore[attr-defined]
        memory.run("pick the blue screw", simulate=False)
        assert store._writes == before + 1  # type: ignore[attr-defined]
        assert store.last_referents() == ["screw_1"]
        memory.run("pick the blue screw", simulate=False)   # the same referent: history only
        assert store._writes == before + 2  # type: ignore[attr-defined]
        assert [e.instruction for e in memory.episodes()] == [
            "pick the green nut", "pick the blue screw", "pick the blue screw"]


def test_a_new_memory_writes_ahead_with_small_pages(tmp_path: Path) -> None:
    import sqlite3

    semmem.Memory.open(tmp_path / "m.sqlite3").close()
    con = sqlite3.connect(tmp_path / "m.sqlite3")
    try:
        assert con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert con.execute("PRAGMA page_size").fetchone()[0] == 4096
    finally:
        con.close()


# ---------------------------------------------------------------------- what is kept on disk
def test_the_cached_sparql_parse_table_is_the_one_owlready2_builds(tmp_path: Path) -> None:
    code = f"""
import json, sys
from owlready2 import rply
from semmem.memory import sparql_parser
tables = []
real = rply.ParserGenerator.build
def build(generator):
    parser = real(generator)
    tables.append(parser.lr_table)
    return parser
rply.ParserGenerator.build = build
sparql_parser._cached_tables.__globals__  # imported
from pathlib import Path
folder = Path({str(tmp_path)!r})
with sparql_parser._cached_tables(folder):
    import owlready2.sparql.main
built = tables[0]
(cached_file,) = folder.glob("*.json")
from owlready2.sparql import parser as p
table = sparql_parser._read_table(rply, built.grammar, cached_file)
print(json.dumps([table.lr_action == built.lr_action, table.lr_goto == built.lr_goto,
                  table.default_reductions == built.default_reductions]))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout) == [True, True, True]


def test_a_damaged_parse_table_is_built_again(tmp_path: Path) -> None:
    env = {**os.environ, "SEMMEM_CACHE_DIR": str(tmp_path)}
    code = "from semmem.memory.sparql_parser import import_sparql_engine; import_sparql_engine()"
    assert subprocess.run([sys.executable, "-c", code], env=env, cwd=ROOT).returncode == 0
    (table,) = (tmp_path / "sparql").glob("*.json")
    table.write_text('{"lr_action": [{"x": "not a number"}]')
    out = subprocess.run([sys.executable, "-m", "semmem", "run", "pick the green nut",
                          "--no-sim", "--memory", str(tmp_path / "m.sqlite3")], env=env,
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert json.loads(table.read_text())["default_reductions"]   # written whole again


def test_the_vocabulary_kept_on_disk_is_the_one_built(tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    from semmem.memory.embedded import EmbeddedStore
    from semmem.memory.vocabulary_cache import VocabularyCache

    monkeypatch.setenv("SEMMEM_CACHE_DIR", str(tmp_path / "cache"))
    with EmbeddedStore(tmp_path / "a.sqlite3") as store:
        built = store.vocabulary()
    kept = VocabularyCache().load(built.version)
    assert kept is not None and kept == built and kept.lexicon == built.lexicon
    with EmbeddedStore(tmp_path / "b.sqlite3") as other:   # the same content: the same
        monkeypatch.setattr(EmbeddedStore, "_build_vocabulary",
                            lambda *a: pytest.fail("built again"))
        assert other.vocabulary() == built


def test_a_vocabulary_others_may_write_is_not_read(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    from semmem.memory.embedded import EmbeddedStore
    from semmem.memory.vocabulary_cache import VocabularyCache

    monkeypatch.setenv("SEMMEM_CACHE_DIR", str(tmp_path / "cache"))
    with EmbeddedStore(tmp_path / "a.sqlite3") as store:
        version = store.vocabulary().version
    cache = VocabularyCache()
    path = cache.path(version)
    path.chmod(0o666)
    assert cache.load(version) is None
    path.chmod(0o600)
    path.parent.chmod(0o777)
    assert cache.load(version) is None
    path.parent.chmod(0o700)
    assert cache.load(version) is not None
    path.write_bytes(b"not a pickle")
    assert cache.load(version) is None


def test_parse_reads_the_lexicon_without_opening_the_memory(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite3"
    env = {**os.environ, "SEMMEM_CACHE_DIR": str(tmp_path / "cache")}
    subprocess.run([sys.executable, "-m", "semmem", "parse", "pick the nut", "--memory",
                    str(memory)], env=env, cwd=ROOT, check=True, capture_output=True)
    code = f"""
import sys
from pathlib import Path
from semmem.app import MemoryOptions, read_lexicon
lexicon = read_lexicon(MemoryOptions(memory=Path({str(memory)!r})))
print("nut" in lexicon.types, "owlready2" in sys.modules)
"""
    out = subprocess.run([sys.executable, "-c", code], env=env, cwd=ROOT, capture_output=True,
                         text=True, timeout=120)
    assert out.stdout.split() == ["True", "False"], out.stderr
    _edit(tmp_path / "m.owl", SPROCKET)   # an edit: the memory is opened, checked, reloaded
    out = subprocess.run([sys.executable, "-m", "semmem", "parse", "--json",
                          "pick the sprocket", "--memory", str(memory)], env=env, cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert json.loads(out.stdout)["unknown"] == []


HEAVY = ("torch", "open3d", "pybullet", "cv2")


@pytest.mark.parametrize("args", [
    ["parse", "pick the nut"], ["run", "pick the green nut", "--no-sim"], ["scene", "show"],
    ["export", "--graph", "prior"], ["history"], ["check"],
])
def test_commands_that_need_no_simulator_import_none_of_it(tmp_path: Path,
                                                           args: list[str]) -> None:
    memory = ["--memory", str(tmp_path / "m.sqlite3")]
    if args[0] == "check":
        memory = []
    out = subprocess.run([sys.executable, "-X", "importtime", "-m", "semmem", *args, *memory],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert out.returncode in (0, 1), out.stderr[-2000:]
    imported = {line.split("|")[-1].strip() for line in out.stderr.splitlines()
                if line.startswith("import time:")}
    assert not {m for m in imported if m.split(".")[0] in HEAVY}
