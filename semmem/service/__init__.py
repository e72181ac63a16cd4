"""The resident service: ``semmem serve`` keeps one memory open and answers over HTTP/JSON.

- ``semmem.service.core``: the memory service itself (one memory, one request at a time on
  it, questions that wait for answers, events), independent of HTTP;
- ``semmem.service.events``: the event stream (scene changes, questions, runs, learning);
- ``semmem.service.questions``: the questions runs wait on, answered by any client;
- ``semmem.service.access``: who may call it (loopback, a token, no cross-origin writes);
- ``semmem.service.http``: the HTTP application (FastAPI: routes, OpenAPI description);
- ``semmem.service.server``: running it (uvicorn), shutting down cleanly on SIGTERM;
- ``semmem.service.client``: what ``semmem run --server URL`` and the other commands use.

docs/service.md describes the requests and answers.
"""
