"""The knowledge store: prior knowledge and scene graphs, the add-object procedure, persistence.

``KnowledgeStore`` is the one interface (``store.py``); ``EmbeddedStore`` keeps everything in
an owlready2 World on one SQLite file. Nothing here knows about language or PyBullet.
"""
