"""Instruction text to frames (roles); the lexicon is read from the ontology.

Public entry points:

- ``semmem.language.parser.parse(text, lexicon) -> Frame`` (never raises), and ``Parser``
  for a lexicon compiled once;
- ``semmem.language.lexicon.Lexicon`` (``from_rows``, ``extended``) and
  ``lexicon_from_ontology_file``;
- ``semmem.language.frames``: ``Frame``, ``Step``, ``NounPhrase``, ``Relation``.

Modules, in the order an instruction passes them: ``normalize`` (characters to tokens),
``spelling`` (misspelt words), ``morphology`` (plurals, superlatives, -ing forms),
``grammar`` (function words), ``tagger`` (phrases), ``nounphrase``, ``clause`` and ``parser``
(the grammar of a noun phrase, of a clause, of an instruction), ``frames`` (the result);
``corpus`` reads the evaluation corpus.
"""
