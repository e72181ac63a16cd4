"""The fuzzing campaign in small (a few hundred cases, each kind of input on each store), held
to the same contract as the full campaign (bench/fuzz.py, 100,000 cases): exit 0, 1 or 2, no
traceback, no hang, memory unchanged on 2, exports after accepted input parse in rdflib and
rapper. The cases are the deterministic profile's (tests/conftest.py), so the same ones run
every time; ``--hypothesis-profile=explore`` draws new ones. The cases the full campaign saved
(tests/data/fuzz/found/) are part of every draw through the corpus.
"""

from __future__ import annotations

import pytest

from tests.conftest import SERVER_KINDS, fresh_server
from tests.fuzz.campaign import Campaign, report
from tests.fuzz.strategies import KINDS

CASES = {"scene": 40, "instruction": 30, "demonstration": 20, "answers": 15, "ontology": 8,
         "output": 20, "query": 15, "cloud": 15, "image": 15}


@pytest.mark.parametrize("store", ["embedded", *SERVER_KINDS])
def test_a_small_campaign_keeps_the_contract(request: pytest.FixtureRequest,
                                             store: str) -> None:
    if store == "embedded":
        urls: tuple[str | None, str | None] = (None, None)
    else:
        server = fresh_server(request, store)
        urls = (server.query_url, server.update_url)
    counts = CASES if store != "virtuoso" else {k: max(n // 4, 2) for k, n in CASES.items()}
    campaign = Campaign(stores={store: urls}, counts=counts, time_limit=30.0, save=False)
    tallies = campaign.run()
    assert set(counts) == set(KINDS)
    assert sum(t.cases for t in tallies.values()) > 0
    problems = [f"{case.kind} ({case.how}): {outcome.violation}: {outcome.detail[:400]}"
                for case, outcome in campaign.found]
    assert not problems, report(tallies, 0.0) + "\n" + "\n".join(problems[:5])
    # the draw reaches the accepted path as well as the refusals
    assert sum(t.exits[0] for t in tallies.values()) > 0
    assert sum(t.exits[2] for t in tallies.values()) > 0
