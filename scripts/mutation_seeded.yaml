# Hand-seeded mutants of the code that decides whether and on what the robot acts
# (scripts/mutation_seeded.py runs them). Each: the file, the exact text it replaces (once in
# that file), what it breaks in words, and the tests a reviewer would run for that code.
#
# `seeded` was written down, all 24, before any of them was run (commit "Seed 24 mutants …");
# `issue` holds the five survivors issue 24 reports.

issue:
  - id: I1
    file: semmem/grounding/references.py
    find: "found = [o for o in found if o not in fitting]"
    replace: "found = [o for o in found if o in fitting]"
    what: the negated-relation filter inverted ("the nut not in the box" is the one in it)
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: I2
    file: semmem/grounding/planner.py
    find: 'if dest is not None and dest.object.pronoun in ("you", "table"):'
    replace: 'if dest is not None and dest.object.pronoun in ("you",):'
    what: the table dropped from the destinations refused
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: I3
    file: semmem/grounding/references.py
    find: "ROW_GAP = 0.005"
    replace: "ROW_GAP = 0.0"
    what: the row-gap tolerance set to zero (two level nuts never asked about)
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: I4
    file: semmem/inputs/structured.py
    find: "if len(text) > MAX_NUMBER_CHARS:"
    replace: "if len(text) > 2 * MAX_NUMBER_CHARS:"
    what: the number-length limit doubled (65-128 characters accepted)
    tests: tests/inputs tests/test_hostile_input.py
  - id: I5
    file: semmem/learning/forgetting.py
    find: '            classes |= {c["name"] for c in record.get("classes", [])}'
    replace: "            pass"
    what: a cascade no longer follows dependants' classes (Sprocket <- Cog <- Flange)
    tests: tests/learning tests/test_history.py tests/test_learning_lasts.py

seeded:
  - id: S01
    file: semmem/grounding/references.py
    find: "kept = [o for o in kept if o.name not in referents]"
    replace: "kept = [o for o in kept if o.name in referents]"
    what: '"the other nut" is the one meant before'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S02
    file: semmem/grounding/references.py
    find: "distance(o) if nearest else -distance(o)"
    replace: "-distance(o) if nearest else distance(o)"
    what: '"closest to" and "furthest from" swapped'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S03
    file: semmem/grounding/references.py
    find: "if m is not None and abs(m - best) <= 0.05 * best]"
    replace: "if m is not None and abs(m - best) <= 0.5 * best]"
    what: a superlative's tolerance 50 % of the volume instead of 5 %
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S04
    file: semmem/grounding/references.py
    find: "chosen = sorted(found, key=_distance_to_robot)[:wanted]"
    replace: "chosen = sorted(found, key=_distance_to_robot)[-wanted:]"
    what: '"pick two nuts" takes the two furthest from the robot'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S05
    file: semmem/grounding/references.py
    find: "        if len(found) == wanted:"
    replace: "        if len(found) >= wanted:"
    what: a quantity takes every object that fits when more fit than asked for
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S06
    file: semmem/grounding/references.py
    # the code since changed to on_table(o, boxes) (a part in a box is not on the table:
    # the bug this mutant's survival showed); the mutant is the same change to it
    find: "kept = [o for o in found if geometry.on_table(o, boxes)]"
    replace: "kept = list(found)"
    what: '"on the table" keeps what lies in a box or on a tray'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S07
    file: semmem/grounding/references.py
    find: 'if (np.negated or {}).get("pronoun") and not referents and not anchor:'
    replace: 'if (np.negated or {}).get("pronoun") and not referents and anchor:'
    what: '"the other nut" with nothing mentioned before is no longer refused'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S08
    file: semmem/grounding/geometry.py
    find: 'return _OPERATOR_VIEW.get(relation, relation) if frame == "operator" else relation'
    replace: "return relation"
    what: a relation seen from the operator is taken from the robot's side
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S09
    file: semmem/grounding/geometry.py
    find: "(az - haz) < (bz + hbz - 0.002)"
    replace: "(az - haz) < (bz + hbz + 0.05)"
    what: a part resting on top of a box counts as in it
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S10
    file: semmem/grounding/geometry.py
    find: "return max(gap_x, gap_y) <= NEXT_TO_GAP and not inside_xy"
    replace: "return max(gap_x, gap_y) <= NEXT_TO_GAP"
    what: a part inside a box counts as next to it
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S11
    file: semmem/grounding/geometry.py
    find: "return dy > MARGIN and dy >= 0.5 * abs(dx)"
    replace: "return dy > MARGIN"
    what: '"left of" without its cone: anything a little to the left, however far behind'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S12
    file: semmem/grounding/geometry.py
    find: "return 0.1 < t < 0.9 and off"
    replace: "return 0.0 <= t <= 1.0 and off"
    what: '"between" reaches to the two anchors themselves'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S13
    file: semmem/grounding/geometry.py
    find: "robot_left = y > MARGIN"
    replace: "robot_left = y > -MARGIN"
    what: '"on your left" takes the middle of the table too'
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S14
    file: semmem/grounding/planner.py
    find: 'gone = [t.name for t in targets if term == "pick" and t.name in view.removed]'
    replace: "gone = []"
    what: a step picks what an earlier step of the plan took away
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S15
    file: semmem/grounding/planner.py
    find: "if destination is not None and destination.name == target.name:"
    replace: "if destination is not None and destination.name == target.type:"
    what: a part may be put in itself
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S16
    file: semmem/grounding/planner.py
    find: "q > max(count := physical(), 1):"
    replace: "q > max(count := physical(), 1) + 1:"
    what: a quantity one above every object of the cell is asked about, not refused
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S17
    file: semmem/grounding/actions.py
    find: "by_realisation = 0 if vocab.is_a(object_type, obj) else 1"
    replace: "by_realisation = 0"
    what: an action for a defined class the part belongs to ranks as the part type's own
    # the first run named only the three below and S17 survived: the test that kills it is
    # the reasoner's (a red nut is a WarningPart, and pick_hazard would tie with pick_nut)
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
      tests/reasoner/test_owl_semantics.py
  - id: S18
    file: semmem/grounding/actions.py
    find: "tied = [info for key, info in ranked if key[:4] == ranked[0][0][:4]]"
    replace: "tied = [info for key, info in ranked if key[:3] == ranked[0][0][:3]]"
    what: the robot type's specificity no longer separates actions
    tests: tests/grounding tests/test_scenarios.py tests/test_refusals.py
  - id: S19
    file: semmem/memory/scene_update.py
    find: "MATCH_DISTANCE = 0.03"
    replace: "MATCH_DISTANCE = 0.3"
    what: a record 30 cm from an individual of its type is taken for that individual
    tests: tests/memory tests/test_history.py tests/grounding
  - id: S20
    file: semmem/learning/forgetting.py
    find: "        if len(own) == 1:"
    replace: "        if len(own) >= 1:"
    what: a word learned in several steps is forgotten from the first of them, unasked
    tests: tests/learning tests/test_history.py tests/test_learning_lasts.py
  - id: S21
    file: semmem/learning/forgetting.py
    find: '    marks = tuple((e.node, sm("undoneBy"), forgetting.node) for e in chosen)'
    replace: "    marks = ()"
    what: a forget leaves no mark on the step it undid (summarising brings it back)
    tests: tests/learning tests/test_history.py tests/test_learning_lasts.py
  - id: S22
    file: semmem/actions/grasping.py
    find: "if contact.force_a > HOLD_FORCE_MIN and contact.force_b > HOLD_FORCE_MIN:"
    replace: "if contact.force_a > HOLD_FORCE_MIN or contact.force_b > HOLD_FORCE_MIN:"
    what: a grasp felt by one finger counts as held
    tests: tests/actions/test_tactile.py tests/actions/test_faults.py
    marker: not server
  - id: S23
    file: semmem/actions/pick.py
    find: "        if not cell.in_output_bin(key):"
    replace: "        if cell.in_output_bin(key) is None:"
    what: a part that missed the output bin is reported picked
    tests: tests/actions/test_faults.py
    marker: not server
  - id: S24
    file: semmem/inputs/structured.py
    find: "        if depth > MAX_DEPTH:"
    replace: "        if depth > MAX_DEPTH + 1:"
    what: JSON nested one level deeper than the documented 32 accepted
    tests: tests/inputs tests/test_hostile_input.py
