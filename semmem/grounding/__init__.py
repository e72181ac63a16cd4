"""Frames to scene individuals and action individuals: SPARQL candidates, filters, relations,
superlatives, quantities, closest-match proposals with reasons, and explanations."""
