"""The JSON of a planned step and of a proposal, key for key as docs/interfaces.md gives them
(`semmem run --json`, the service's answers): a renamed or dropped key breaks every client."""

from __future__ import annotations

from semmem.grounding.model import PlannedStep, Proposal
from semmem.records import SceneObject

NUT = SceneObject(name="nut_1", type="Nut", position=(0.4, 0.0, 0.0035), color="green")
BOX = SceneObject(name="box_1", type="Box", position=(0.45, 0.2, 0.025))


def test_a_proposal_without_evidence_has_the_three_documented_keys() -> None:
    proposal = Proposal(answer="nut_1", targets=("nut_1",), reason="green like it", score=0.5)
    assert proposal.to_json() == {"answer": "nut_1", "targets": ["nut_1"],
                                  "reason": "green like it"}


def test_a_proposal_that_changes_memory_carries_its_evidence() -> None:
    proposal = Proposal(answer="pick_nut", reason="skill pick for Nut", evidence=0.607)
    assert proposal.to_json() == {"answer": "pick_nut", "targets": [],
                                  "reason": "skill pick for Nut", "evidence": 0.607}
    assert Proposal(answer="Nut", evidence=0.0).to_json()["evidence"] == 0.0


def test_a_planned_step_as_documented() -> None:
    pick = PlannedStep(action="pick", actor="yumi_1", target=NUT, action_individual="pick_nut",
                       skill="pick")
    assert pick.to_json() == {"action": "pick", "actor": "yumi_1", "target": "nut_1",
                              "destination": None, "action_individual": "pick_nut",
                              "skill": "pick"}
    place = PlannedStep(action="place", actor="yumi_1", target=NUT, destination=BOX,
                        relation="in", action_individual="place_in_container", skill="place")
    assert place.to_json() == {"action": "place", "actor": "yumi_1", "target": "nut_1",
                               "destination": "box_1",
                               "action_individual": "place_in_container", "skill": "place"}
