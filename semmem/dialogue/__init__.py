"""Questions to the operator and their answers: on the terminal, from a file of answers
(``--answers``), accepting the first proposal (``--yes``), or not at all (``--no-input``)."""
