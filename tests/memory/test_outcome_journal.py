"""The journal of changes sent to a SPARQL server whose outcome is unknown
(``$SEMMEM_HOME/remote-outcomes.jsonl``, docs/servers.md): what it keeps, what it reads back
from a file that another process or a crash left damaged, and how settling a server's
changes removes them, and only them. No server: the question "was it applied?" is a
function here."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import pytest

from semmem.errors import StoreError
from semmem.memory.remote_outcomes import OutcomeJournal, Pending

A, B = "http://a.example:7878/update", "http://b.example:7878/update"


def _change(server: str, token: str) -> Pending:
    return Pending(server=server, cell="default", client="urn:semmem:client:1", token=token,
                   what="scene change of cell 'default'", sent="2026-12-25T13:00:00+00:00")


def test_changes_are_kept_one_per_line_and_read_back_per_server(tmp_path: Path) -> None:
    path = tmp_path / "remote-outcomes.jsonl"
    journal = OutcomeJournal(path)
    for change in (_change(A, "t1"), _change(B, "t2"), _change(A, "t3")):
        journal.record(change)
    lines = path.read_text(encoding="utf-8").splitlines()
    assert [json.loads(line)["token"] for line in lines] == ["t1", "t2", "t3"]
    later = OutcomeJournal(path)  # the next command
    assert later.pending(A) == [_change(A, "t1"), _change(A, "t3")]
    assert later.pending(B) == [_change(B, "t2")]
    assert journal.pending(A) == [_change(A, "t1"), _change(A, "t3")]  # not twice


def test_a_damaged_line_is_passed_over_and_the_others_are_read(tmp_path: Path) -> None:
    """Not JSON, JSON of other fields, JSON nested past the parser's depth: each such line
    is left out, the changes around them are read."""
    path = tmp_path / "remote-outcomes.jsonl"
    good = [json.dumps(asdict(_change(A, t))) for t in ("t1", "t2")]
    path.write_text("\n".join([good[0], "not json {", json.dumps({"server": A}),
                               '"a string"', "[" * 100_000, good[1]]) + "\n",
                    encoding="utf-8")
    assert OutcomeJournal(path).pending(A) == [_change(A, "t1"), _change(A, "t2")]


def test_settling_a_server_removes_its_changes_and_only_them(tmp_path: Path) -> None:
    path = tmp_path / "remote-outcomes.jsonl"
    journal = OutcomeJournal(path)
    for change in (_change(A, "t1"), _change(B, "t2"), _change(A, "t3")):
        journal.record(change)
    settled = OutcomeJournal(path).settle(A, lambda p: p.token == "t1")
    assert [(s.change.token, s.applied) for s in settled] == [("t1", True), ("t3", False)]
    assert str(settled[1]).endswith("whose outcome was unknown (the connection broke), "
                                    "was NOT applied")
    assert [json.loads(line)["token"] for line in path.read_text().splitlines()] == ["t2"]
    assert OutcomeJournal(path).settle(B, lambda p: True)[0].applied
    assert not path.exists()  # nothing left: the file goes
    assert OutcomeJournal(path).settle(A, lambda p: True) == []


def test_a_change_stays_pending_while_its_server_cannot_be_asked(tmp_path: Path) -> None:
    path = tmp_path / "remote-outcomes.jsonl"
    journal = OutcomeJournal(path)
    journal.record(_change(A, "t1"))

    def away(change: Pending) -> bool:
        raise StoreError("the server is away")

    with pytest.raises(StoreError):
        journal.settle(A, away)
    assert OutcomeJournal(path).pending(A) == [_change(A, "t1")]


def test_a_journal_file_removed_meanwhile_is_no_error(tmp_path: Path) -> None:
    """The same process still holds the change; another removed the file: settling it
    finds no file to remove, and says so to no one."""
    path = tmp_path / "remote-outcomes.jsonl"
    journal = OutcomeJournal(path)
    journal.record(_change(A, "t1"))
    path.unlink()
    assert [s.applied for s in journal.settle(A, lambda p: True)] == [True]
    assert not path.exists() and journal.pending(A) == []


def test_a_journal_that_cannot_be_written_does_not_stop_settling(tmp_path: Path) -> None:
    """The file's place taken by a folder (it can be neither read nor removed): the changes
    this process holds are settled all the same."""
    path = tmp_path / "remote-outcomes.jsonl"
    journal = OutcomeJournal(path)
    journal.record(_change(A, "t1"))
    path.unlink()
    path.mkdir()
    assert [s.applied for s in journal.settle(A, lambda p: False)] == [False]
    assert journal.pending(A) == []
