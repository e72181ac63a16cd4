"""Hostile and broken files through the command line (the saved corpus of tests/data/fuzz and
variants of the packaged ontology): each is refused with exit status 2 and a clear message
within a few seconds, or accepted (exit 0, or 1 for a valid run that asks), never a traceback
or a hang; memory and ontology file are unchanged after a refusal; after anything accepted,
every export parses in rdflib and in rapper."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import rdflib
from click.testing import CliRunner

from semmem.cli import main
from semmem.memory.files import packaged_ontology
from tests.cli.test_cli import digest
from tests.conftest import DATA, SCENES

CORPUS = DATA / "fuzz"
ROOT = Path(__file__).resolve().parents[1]
SECONDS = 5.0
ACCEPTED = {"scene": {"valid.json", "valid.yaml", "edges.yaml", "exponent.json",
                      "surrogate_pair.json", "surrogate_pair.yaml", "bom_utf8.json",
                      "negative_zero.json", "yaml11_words.yaml"},
            "demonstration": {"valid.json", "edges.json"},
            "answers": {"valid.txt", "crlf.txt", "injection.txt", "bidi.txt"},
            "instruction": {"valid.txt", "numbers.txt", "bidi.txt"}}
RDF_FORMATS = {"turtle": ("turtle", "turtle"), "xml": ("xml", "rdfxml"),
               "nt": ("nt", "ntriples"), "json-ld": ("json-ld", None)}


def _files(kind: str) -> list[Path]:
    return sorted((CORPUS / kind).iterdir())


def _run(*args: str) -> tuple[int, str, float]:
    started = time.monotonic()
    result = CliRunner().invoke(main, list(args))
    elapsed = time.monotonic() - started
    output = result.stdout + result.stderr
    assert not isinstance(result.exception, Exception) or isinstance(
        result.exception, SystemExit), f"{type(result.exception).__name__}: {result.exception}"
    assert "internal error" not in output and "Traceback" not in output, output
    return result.exit_code, output, elapsed


@pytest.fixture(scope="module")
def template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A memory with the experiment-1 table, made once and copied for each test."""
    path = tmp_path_factory.mktemp("template") / "mem.sqlite3"
    code, output, _ = _run("scene", "load", str(SCENES / "experiment1.yaml"), "--memory",
                           str(path))
    assert code == 0, output
    return path


@pytest.fixture
def memory(template: Path, tmp_path: Path) -> Path:
    path = tmp_path / "mem.sqlite3"
    shutil.copy(template, path)
    shutil.copy(template.with_suffix(".owl"), path.with_suffix(".owl"))
    return path


def _check_outcome(kind: str, name: str, code: int, output: str, elapsed: float,
                   before: list[str | None], after: list[str | None]) -> None:
    assert elapsed < SECONDS, f"{name} took {elapsed:.1f} s"
    if name in ACCEPTED.get(kind, set()):
        assert code in (0, 1), output
    else:
        assert code == 2, output
        said = output.strip()
        assert said.startswith("error: ") or ": error\n" in said or '"status": "error"' in said
        assert before == after, "refused, yet memory or ontology file changed"


def _exports_parse(memory: Path, tmp_path: Path) -> None:
    """Every export of the memory parses in rdflib and (where it reads the format) rapper."""
    for fmt, (rdflib_format, rapper_format) in RDF_FORMATS.items():
        out = tmp_path / f"export.{fmt}"
        code, output, _ = _run("export", "--memory", str(memory), "--format", fmt, "-o",
                               str(out))
        assert code == 0, output
        rdflib.Graph().parse(out, format=rdflib_format)
        if rapper_format and shutil.which("rapper"):
            done = subprocess.run(["rapper", "-q", "-c", "-i", rapper_format, str(out)],
                                  capture_output=True, text=True, check=False)
            assert done.returncode == 0, f"rapper refused the {fmt} export: {done.stderr}"


# ---------------------------------------------------------------------- scene files
@pytest.mark.parametrize("path", _files("scene"), ids=lambda p: p.name)
def test_scene_files(memory: Path, tmp_path: Path, path: Path) -> None:
    before = digest(memory, memory.with_suffix(".owl"))
    code, output, elapsed = _run("scene", "load", str(path), "--memory", str(memory))
    _check_outcome("scene", path.name, code, output, elapsed, before,
                   digest(memory, memory.with_suffix(".owl")))
    if code == 0:
        _exports_parse(memory, tmp_path)


def test_validate_and_load_agree_on_every_scene_file(memory: Path) -> None:
    for path in _files("scene"):
        validated, _, _ = _run("validate", str(path), "--memory", str(memory))
        assert validated == (0 if path.name in ACCEPTED["scene"] else 2), path.name


# ---------------------------------------------------------------------- ontology files
def _base() -> str:
    return packaged_ontology().read_text(encoding="utf-8")


def _variant(pattern: str, replacement: str, count: int = 1) -> str:
    text, done = re.subn(pattern, replacement, _base(), count=count)
    assert done, pattern
    return text


def _turtle() -> str:
    return str(rdflib.Graph().parse(data=_base(), format="xml").serialize(format="nt"))


def _protege_entities() -> str:
    """The base ontology as Protégé writes it: namespace entities in the DOCTYPE."""
    entities = {"owl": "http://www.w3.org/2002/07/owl#",
                "xsd": "http://www.w3.org/2001/XMLSchema#",
                "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
                "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#"}
    text = _base()
    for name, iri in entities.items():
        text = text.replace(f'rdf:datatype="{iri}', f'rdf:datatype="&{name};')
    doctype = "<!DOCTYPE rdf:RDF [\n" + "".join(
        f'    <!ENTITY {n} "{i}" >\n' for n, i in entities.items()) + "]>\n"
    head, _, rest = text.partition("?>\n")
    return f"{head}?>\n{doctype}{rest}"


ONTOLOGY_VARIANTS = {
    "protege_entities": (_protege_entities, 0, ""),
    "nan_grasp_force": (lambda: _variant(r'(#double">)10\.0(</graspForce>)', r"\1NaN\2"), 2,
                        "not a finite number"),
    "infinite_size_bound": (lambda: _variant(r'(#double">)[0-9.]+(</)', r"\1INF\2"), 2,
                            "not a finite number"),
    "ill_typed_number": (lambda: _variant(r'(#double">)10\.0(</graspForce>)', r"\1ten\2"), 2,
                         "not a valid xsd:double"),
    "class_iri_with_space": (lambda: _variant(r'rdf:about="#Washer"', 'rdf:about="#Big Washer"'),
                             2, "not a valid IRI"),
    "broken_percent_escape": (lambda: _variant(r'rdf:about="#Washer"', 'rdf:about="#Wa%zz"'),
                              2, "not a valid IRI"),
    "local_name_with_dot": (lambda: _variant(r'rdf:about="#Washer"', 'rdf:about="#Wash.er"'),
                            2, "letters, digits"),
    "imports_dev_zero": (lambda: _variant(r"(<owl:Ontology [^>]*>)",
                                          r'\1<owl:imports rdf:resource="file:///dev/zero"/>'),
                         2, "imports"),
    "label_with_c1_control": (lambda: _variant(r'(<rdfs:label xml:lang="en">)', r"\1&#133;"),
                              2, "U+0085"),
    "label_with_xml_forbidden_character": (lambda: _variant(r'(<rdfs:label xml:lang="en">)',
                                                            r"\1&#1;"), 2, "does not parse"),
    "turtle_label_with_nul": (lambda: _turtle() + '\n<https://w3id.org/semmem/base#Nut> '
                              '<http://www.w3.org/2000/01/rdf-schema#comment> "a\\u0000b" .\n',
                              2, "U+0000"),
    "bad_language_tag": (lambda: _variant(r'<rdfs:label xml:lang="en">',
                                          '<rdfs:label xml:lang="e n">'), 2, "language tag"),
    "long_number": (lambda: _variant(r'(#double">)10\.0(</graspForce>)',
                                     r"\g<1>1" + "0" * 400 + r".0\2"), 2, "not a finite number"),
    "billion_laughs_inside_protege_file": (
        lambda: _protege_entities().replace(
            '<!ENTITY owl', '<!ENTITY l0 "lol"><!ENTITY l1 "&l0;&l0;&l0;"><!ENTITY owl', 1),
        2, "refers to other entities"),
}


@pytest.mark.parametrize("path", _files("ontology"), ids=lambda p: p.name)
def test_ontology_files(memory: Path, path: Path) -> None:
    onto = memory.with_suffix(".owl")
    before = digest(memory, onto)
    code, output, elapsed = _run("scene", "show", "--memory", str(memory), "--ontology",
                                 str(path))
    _check_outcome("ontology", path.name, code, output, elapsed, before,
                   digest(memory, onto))


@pytest.mark.parametrize("name", sorted(ONTOLOGY_VARIANTS))
def test_ontology_variants(memory: Path, tmp_path: Path, name: str) -> None:
    make, expected, fragment = ONTOLOGY_VARIANTS[name]
    onto = memory.with_suffix(".owl")
    onto.write_text(make(), encoding="utf-8")  # as if edited in Protégé
    before = digest(memory)
    code, output, elapsed = _run("scene", "show", "--memory", str(memory))
    assert elapsed < SECONDS
    assert code == expected, output
    assert fragment in output
    if code == 2:
        assert digest(memory) == before
    else:
        _exports_parse(memory, tmp_path)


# ---------------------------------------------------------------------- answers, teach, run
@pytest.mark.parametrize("path", _files("answers"), ids=lambda p: p.name)
def test_answers_files(memory: Path, tmp_path: Path, path: Path) -> None:
    code, output, _ = _run("scene", "load", str(SCENES / "experiment3.yaml"), "--memory",
                           str(memory))
    assert code == 0, output
    before = digest(memory, memory.with_suffix(".owl"))
    code, output, elapsed = _run("run", "pick the new object", "--no-sim", "--answers",
                                 str(path), "--memory", str(memory))
    _check_outcome("answers", path.name, code, output, elapsed, before,
                   digest(memory, memory.with_suffix(".owl")))
    if code != 2:
        _exports_parse(memory, tmp_path)


@pytest.mark.parametrize("path", _files("demonstration"), ids=lambda p: p.name)
def test_demonstrations(memory: Path, tmp_path: Path, path: Path) -> None:
    before = digest(memory, memory.with_suffix(".owl"))
    code, output, elapsed = _run("teach", "Nut", "--task", "pick", "--demonstration",
                                 str(path), "--memory", str(memory))
    _check_outcome("demonstration", path.name, code, output, elapsed + 0.0, before,
                   digest(memory, memory.with_suffix(".owl")))
    if code == 0:
        _exports_parse(memory, tmp_path)


@pytest.mark.parametrize("path", _files("instruction"), ids=lambda p: p.name)
def test_instructions(memory: Path, path: Path) -> None:
    before = digest(memory, memory.with_suffix(".owl"))
    code, output, elapsed = _run("run", path.read_text(encoding="utf-8"), "--no-sim",
                                 "--no-input", "--memory", str(memory))
    _check_outcome("instruction", path.name, code, output, elapsed, before,
                   digest(memory, memory.with_suffix(".owl")))


# ---------------------------------------------------------------------- odd files and places
def test_a_fifo_nobody_writes_to_is_refused_not_waited_for(memory: Path, tmp_path: Path,
                                                           monkeypatch: pytest.MonkeyPatch
                                                           ) -> None:
    from semmem.inputs import reading

    monkeypatch.setattr(reading, "FIFO_WRITER_WAIT_S", 0.5)
    fifo = tmp_path / "scene.fifo"
    os.mkfifo(fifo)
    code, output, elapsed = _run("scene", "load", str(fifo), "--memory", str(memory))
    assert code == 2 and "FIFO" in output and elapsed < 3


def test_a_fifo_with_a_writer_is_read(memory: Path, tmp_path: Path) -> None:
    fifo = tmp_path / "scene.fifo"
    os.mkfifo(fifo)

    def write() -> None:
        time.sleep(0.3)
        fifo.write_text((SCENES / "experiment2.yaml").read_text())

    threading.Thread(target=write, daemon=True).start()
    code, output, _ = _run("scene", "load", str(fifo), "--memory", str(memory))
    assert code == 0, output


@pytest.mark.parametrize("target", ["/dev/zero", "/dev/urandom"])
def test_endless_devices_are_refused_by_size(memory: Path, target: str) -> None:
    code, output, elapsed = _run("scene", "load", target, "--memory", str(memory))
    assert code == 2 and "larger than" in output and elapsed < SECONDS


def test_folders_symlinks_and_missing_files(memory: Path, tmp_path: Path) -> None:
    code, output, _ = _run("scene", "load", str(tmp_path), "--memory", str(memory))
    assert code == 2 and "directory" in output.lower()  # click: "is a directory"
    dangling = tmp_path / "dangling.yaml"
    dangling.symlink_to(tmp_path / "nowhere.yaml")
    code, output, _ = _run("scene", "load", str(dangling), "--memory", str(memory))
    assert code == 2 and "does not exist" in output
    link = tmp_path / "link.yaml"
    link.symlink_to(SCENES / "experiment2.yaml")
    code, output, _ = _run("scene", "load", str(link), "--memory", str(memory))
    assert code == 0, output
    code, output, _ = _run("run", "pick the nut", "--no-sim", "--answers",
                           str(tmp_path / "none.txt"), "--memory", str(memory))
    assert code == 2 and "does not exist" in output


def test_exports_to_unwritable_targets_exit_2(memory: Path, tmp_path: Path) -> None:
    code, output, _ = _run("export", "--memory", str(memory), "-o", "/dev/full")
    assert code == 2 and "no space" in output
    assert Path("/dev/full").is_char_device()  # written to, never replaced
    code, output, _ = _run("export", "--memory", str(memory), "-o", str(tmp_path))
    assert code == 2
    target = tmp_path / "real.ttl"
    target.write_text("old")
    link = tmp_path / "link.ttl"
    link.symlink_to(target)
    code, output, _ = _run("export", "--memory", str(memory), "-o", str(link))
    assert code == 0 and link.is_symlink() and target.read_text().startswith("@prefix")


def test_standard_output_on_a_full_disk_exits_2_without_a_traceback(memory: Path) -> None:
    with open("/dev/full", "w") as full:
        done = subprocess.run([sys.executable, "-m", "semmem", "export", "--memory",
                               str(memory)], cwd=ROOT, stdout=full, stderr=subprocess.PIPE,
                              text=True, check=False, timeout=120)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "no space" in done.stderr


def test_the_worst_files_in_a_real_process_end_in_seconds(memory: Path) -> None:
    """Interpreter start included, as a user meets them."""
    cases = [["scene", "load", str(CORPUS / "scene" / "alias_bomb.yaml")],
             ["scene", "load", str(CORPUS / "scene" / "deep.json")],
             ["scene", "show", "--ontology", str(CORPUS / "ontology" / "billion_laughs.owl")],
             ["scene", "show", "--store", "http://[::1"]]
    for args in cases:
        started = time.monotonic()
        done = subprocess.run([sys.executable, "-m", "semmem", *args, "--memory", str(memory)],
                              cwd=ROOT, capture_output=True, text=True, check=False,
                              timeout=60)
        assert done.returncode == 2, done.stderr
        assert "Traceback" not in done.stderr and done.stderr.startswith("error: ")
        assert time.monotonic() - started < 15
