"""The output layer: every file semmem writes for a user goes through here, as every file it
reads goes through ``semmem.inputs``.

- ``places``: where a new file may be made at all (never in ``/dev``, but in ``/dev/shm``);
  also what the memory's own lock and files are checked against;
- ``protected``: the files of a memory (the memory file, its write-ahead log and index,
  journal, lock and simulated cell's state, its ontology file and that file's ``.pending``
  and ``.previous``), which no output may replace, whatever path (a symbolic link, ``./``,
  a hard link) names them;
- ``writing``: ``write_output`` and ``write_outputs``: a regular file is written to a
  temporary file beside it and renamed over it (whole or not at all, mode 0644); a
  terminal, ``/dev/null``, ``/dev/full``, a FIFO or standard output is written through as a
  stream, never replaced; a folder, a socket, a block device or another device is refused; a
  full or read-only device is diagnosed (``semmem.errors.diagnose_os_error``).

Every error raised here is a ``BadInputError`` (exit status 2) or a diagnosed
``FileSystemError`` that says what was wrong and what was expected.
"""

from semmem.outputs.writing import write_output, write_outputs

__all__ = ["write_output", "write_outputs"]
