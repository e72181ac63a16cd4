"""Learning in dialogue: answers become new types, synonyms, action links and re-links,
validated by SHACL, checked by the reasoner and saved to the ontology file."""
