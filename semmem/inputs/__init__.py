"""The input layer: every file semmem takes is read, decoded and parsed here, with limits.

- ``limits``: the limits themselves (sizes, depths, number and text lengths, entity
  expansion), documented in docs/formats.md ("Limits");
- ``reading``: bytes of a file or of standard input, for regular files, pipes and FIFOs
  (never waiting for ever on a FIFO nobody writes to), refusing folders and sockets, with
  the size bounded and every failure diagnosed (``semmem.errors.diagnose_os_error``);
- ``text``: decoding (UTF-8, BOMs), and the characters a name, a label or an IRI may hold,
  so that whatever enters memory can be written in every RDF serialisation;
- ``structured``: JSON read as JSON and YAML read with YAML 1.2's numbers, both with depth,
  node, alias and number-length limits, finite numbers and unique keys;
- ``rdf``: ontology files: XML entity declarations bounded (no nesting, no external
  entities or DTDs), no ``owl:imports``, every IRI and literal of the graph checked.

Every error raised here is a ``BadInputError`` (exit status 2) or a diagnosed
``FileSystemError`` that says what was wrong and what was expected.
"""
