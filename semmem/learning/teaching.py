"""Teaching by demonstration (the paper's Experiment 3: "train a new task by demonstration").

A demonstration (gripper poses relative to the object and gripper events, as JSON data; or a
recording of tool poses in the robot base frame made outside the simulator, turned into one
by ``semmem.learning.recorded``) is stored in the ontology as a data-only action individual
for one object type, whose skill is ``replay``: the replay skill plays it back for any object
of that type at any pose. The demonstrated task is an existing action (``pick``, ``place``)
or a new one named by its verb ("shift"): then a new action class is learned too, with the
verb (and synonyms) as its labels, so that "YuMi, shift the sprocket" is understood at once.
No code is ever stored.
"""

from __future__ import annotations

import datetime as dt
import re
from dataclasses import dataclass, replace

from semmem.actions.demonstration import Demonstration
from semmem.actions.recording import is_recording
from semmem.errors import BadInputError, SkillError
from semmem.learning.recorded import recorded_demonstration
from semmem.learning.type_answers import check_new_word
from semmem.memory.changes import Learning, NewAction, NewClass
from semmem.memory.store import KnowledgeStore

REPLAY_SKILL = "replay"
_VERB = re.compile(r"^[a-z][a-z-]{1,29}$")


@dataclass(frozen=True)
class Lesson:
    """What to teach: a demonstration of a task for objects of one type (for a place, the
    type of the destination it was shown on)."""

    object_type: str
    task: str
    demonstration: str
    synonyms: tuple[str, ...] = ()
    actor_type: str = "YuMi"
    destination_type: str | None = None


def lesson_learning(store: KnowledgeStore, lesson: Lesson) -> Learning:
    """The learning step that stores a demonstration as a taught action individual.

    Raises:
        BadInputError: the type is unknown, the task is not a verb, or the demonstration is not
            a valid demonstration for that type (``_checked_demonstration``).
    """
    vocab = store.vocabulary()
    object_type = vocab.resolve_type(lesson.object_type)
    task = " ".join(lesson.task.lower().split())
    if not _VERB.match(task):
        raise BadInputError(f"the task {lesson.task!r} must be one verb (lowercase letters), "
                            "e.g. 'pick' or 'shift'")
    if is_recording(lesson.demonstration):
        demo = recorded_demonstration(store, lesson.demonstration, object_type, task)
    else:
        demo = _checked_demonstration(lesson.demonstration)
    demo_type = demo.object_type
    if demo_type not in (None, object_type):
        raise BadInputError(f"the demonstration was recorded on a {demo_type}, "
                            f"not on a {object_type}")
    if demo.task not in (None, task):
        raise BadInputError(f"the demonstration shows the task {demo.task!r}, not {task!r}; "
                            "nothing was learned", hint=f"teach it with --task {demo.task}, or "
                            f"record a demonstration of {task!r}")
    # what it demonstrates is kept with it: replay checks the task's effect
    demonstration = replace(demo, task=task).to_json()
    action_class = next((c for c in vocab.parents
                         if c.lower() == task and vocab.is_a(c, "Action")), None)
    classes: tuple[NewClass, ...] = ()
    stamp = dt.datetime.now(dt.UTC).replace(microsecond=0).isoformat()
    if action_class is None:
        check_new_word(task, vocab, what="task verb")
        for synonym in lesson.synonyms:
            check_new_word(synonym, vocab, what="synonym")
        action_class = task.replace("-", " ").title().replace(" ", "")
        if action_class in vocab.parents:
            raise BadInputError(f"{action_class!r} is already a term of the ontology, "
                                "not an action")
        classes = (NewClass(name=action_class, label=task, parent="Action",
                            synonyms=tuple(s.lower() for s in lesson.synonyms),
                            note=f"learned {stamp}: a task taught by demonstration"),)
    base_name = f"{task.replace('-', '_')}_{_snake(object_type)}_taught"
    taken = {a.name for a in vocab.actions}
    name, n = base_name, 2
    while name in taken:
        name, n = f"{base_name}_{n}", n + 1
    destination = (vocab.resolve_type(lesson.destination_type)
                   if lesson.destination_type is not None else None)
    action = NewAction(
        name=name, action_class=action_class, actor_type=vocab.resolve_robot(lesson.actor_type),
        object_type=object_type, skill=REPLAY_SKILL, destination_type=destination,
        parameters={"demonstration": demonstration},
        note=f"learned {stamp}: taught by demonstration ({len(demo.steps)} poses)",
    )
    return Learning(classes=classes, actions=(action,))


def _checked_demonstration(text: str) -> Demonstration:
    """The demonstration, validated against the ranges that replay accepts (finite poses
    within 1 m of the object, widths 0..0.05 m, forces 0.5..40 N, 1..1,000 steps), so that
    only what can be replayed is stored.

    Raises:
        BadInputError: it is not a valid demonstration (says what was expected).
    """
    try:
        return Demonstration.from_json(text)
    except SkillError as exc:
        raise BadInputError(f"the demonstration cannot be taught: {exc.message}; nothing was "
                            "learned", hint="record it again with semmem teach … --save FILE, "
                            "or see docs/formats.md (Demonstrations)") from None


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()
