"""semmem's limits on input (docs/formats.md, "Limits"). Each is far above what a real file
holds and low enough that a hostile file is refused within a second or two."""

from __future__ import annotations

MiB = 1024 * 1024

MAX_SCENE_BYTES = 32 * MiB
"""A scene file in JSON: about 200,000 records."""
MAX_YAML_BYTES = 4 * MiB
"""A scene file in YAML (read about twenty times slower than JSON): about 30,000 records."""
MAX_ONTOLOGY_BYTES = 64 * MiB
"""An ontology file (RDF/XML or Turtle)."""
MAX_ONTOLOGY_TRIPLES = 50_000
"""Triples of one ontology file, counted while it is parsed (rdflib reads some 5,000 to
8,000 a second on a loaded 2-core machine): the shipped ontology has about 700, a taught task
adds about 8, so this is some 6,000 taught tasks."""
MAX_ANSWERS_BYTES = 1 * MiB
"""An answers file (``--answers``)."""
MAX_DEMONSTRATION_BYTES = 4 * MiB
"""A demonstration file (``semmem teach --demonstration``)."""
MAX_LINE_CHARS = 10_000
"""One line of an answers file, of piped answers or of piped instructions."""

MAX_DEPTH = 32
"""Nesting of lists and mappings in JSON and YAML (a scene file needs 4)."""
MAX_NODES = 5_000_000
"""Values in one JSON or YAML document, counting what aliases repeat."""
MAX_ALIASES = 10_000
"""YAML aliases (``*name``) in one document."""
MAX_NUMBER_CHARS = 64
"""Characters of one number in JSON, YAML or an RDF literal (``1e-2``: 4)."""

MAX_NAME_CHARS = 200
"""A term, type, colour, size, shape or robot name as written in a file or an answer."""
MAX_LABEL_CHARS = 1_000
"""A free-text label (a detector's ``label``)."""
MAX_LITERAL_CHARS = 1 * MiB
"""One literal of an ontology file (a stored demonstration is one)."""

MAX_ENTITIES = 256
"""XML entity declarations in an ontology file's DOCTYPE (Protégé writes about ten)."""
MAX_ENTITY_CHARS = 4_096
"""The replacement text of one XML entity."""
MAX_ENTITY_EXPANSION = 16 * MiB
"""Characters that the entity references of one XML document expand to, in all."""

MAX_DEMONSTRATION_STEPS = 1_000
"""Steps of one demonstration."""

FIFO_WRITER_WAIT_S = 10.0
"""How long a FIFO given as an input file may wait for a writer before it is refused."""

MAX_CLOUD_BYTES = 512 * MiB
"""A point-cloud file (PCD, PLY, XYZ): a depth camera's binary PCD of 640 x 480 points with
colour has about 5 MiB, a dense scan of ten million points about 160 MiB."""
MAX_CLOUD_POINTS = 10_000_000
"""Points (or PLY elements) a point-cloud file may claim in its header."""
MAX_IMAGE_BYTES = 256 * MiB
"""An image of an RGB-D frame (PNG, JPEG)."""
MAX_IMAGE_PIXELS = 4096 * 4096
"""Pixels an image may claim in its header (a 4K colour frame has 8.3 million)."""
