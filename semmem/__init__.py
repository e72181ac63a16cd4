"""semmem: a semantic memory for industrial robots.

Prior knowledge is an OWL ontology (``ontology/base.owl``), the scene graph an ABox of
perceived individuals; instructions are parsed into frames, grounded with SPARQL over both
graphs, and executed by skills on a simulated ABB YuMi.
"""

__version__ = "0.1.0"
