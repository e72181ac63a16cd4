"""OWL reasoning, consistency checks, and the SPARQL query files (``queries/*.rq``)."""
