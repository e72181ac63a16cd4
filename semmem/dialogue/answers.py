"""What an answer to a question means: a proposal chosen, a refusal, or free text (a type
definition or an action's name) for the learner."""

from __future__ import annotations

import re
from dataclasses import dataclass

from semmem.grounding.model import Proposal, Question

YES = {"yes", "y", "ok", "okay", "sure", "yep", "correct", "right", "do it", "go ahead"}
NO = {"no", "n", "none", "nope", "cancel", "stop", "neither", "nothing", "skip"}


@dataclass(frozen=True)
class Answer:
    """An interpreted answer.

    Attributes:
        declined: the operator said no.
        proposal: the proposal chosen, if any.
        text: the answer as given (normalised), for answers that are not a proposal.
    """

    declined: bool = False
    proposal: Proposal | None = None
    text: str = ""


def interpret(question: Question, raw: str) -> Answer:
    """Interpret ``raw`` as an answer to ``question``: yes/no, a number, or a proposal's
    answer; anything else is free text."""
    text = " ".join(raw.strip().strip(".!").split())
    low = text.lower()
    if low in NO:
        return Answer(declined=True, text=text)
    if low in YES:
        if question.proposals:
            return Answer(proposal=question.proposals[0], text=text)
        return Answer(text=text)
    if re.fullmatch(r"\d{1,3}", low):
        index = int(low) - 1
        if 0 <= index < len(question.proposals):
            return Answer(proposal=question.proposals[index], text=text)
        return Answer(text=text)
    for p in question.proposals:
        if p.answer.lower() == low:
            return Answer(proposal=p, text=text)
    return Answer(text=text)
