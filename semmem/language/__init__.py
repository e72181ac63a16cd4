"""Instruction text to frames (roles); the lexicon is read from the ontology."""
