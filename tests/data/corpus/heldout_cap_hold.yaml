# Instructions in the phrasing of the tabletop pick-and-place evaluation of Code as Policies and of the SayCan/Socratic-Models tabletop prompts (the instruction templates instructions_seen / instructions_unseen with their attributes: corner/side, direction, distance, nth, magnitude, line; and the prompt examples 'stack the blocks', 'group the blue objects together', 'sort all the blocks into their matching color bowls'), blocks and bowls rewritten to the cell's parts and containers, keeping the words this cell does not know (corner, farthest, a little, a lot, line, matching ...). Held-out corpus of issue 9 (second round): gold frames written by hand from docs/interfaces.md before the parser was read or run on them. This file holds the part drawn at random (a third, seeded) BEFORE the parser was read, which was not looked at while the parser was fixed: its score is the honest estimate.
category: heldback
source: CaP-tabletop
cases:
  - {text: put all the clips on the top left corner, steps: [], ok: false, refuse: unknown, unknown: [corner]}
  - {text: put all the nuts in the boxes with matching colors, steps: [], ok: false, refuse: unknown, unknown: [matching]}
  - {text: pick up the third washer from the right and place it in the bin, steps: [{action: pick, object: {type: Washer, quantity: 1, ordinal: {rank: 3, from: right}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: pick up the first clip from the top and place it in the box, steps: [{action: pick, object: {type: Clip, quantity: 1, ordinal: {rank: 1, from: top}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: put all the nuts in a horizontal line, steps: [], ok: false, refuse: unknown, unknown: [horizontal, line]}
  - {text: put all the washers in a diagonal line, steps: [], ok: false, refuse: unknown, unknown: [diagonal, line]}
  - {text: move all the nuts to the top left corner, steps: [], ok: false, refuse: unknown, unknown: [corner]}
  - {text: group the blue objects together, steps: [], ok: false, refuse: unknown, unknown: [group, together]}
  - {text: sort all the nuts into their matching color boxes, steps: [], ok: false, refuse: unknown, unknown: [sort, matching]}
  - {text: bring me a screw and a washer, steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: to, object: &id001 {pronoun: me}}}, {action: place, object: {type: Washer, quantity: 1}, destination: {relation: to, object: *id001}}]}
  - {text: put the nut in your gripper, steps: [], ok: false, refuse: unknown, unknown: [gripper]}
  - {text: I would like a nut, steps: [], ok: false, refuse: unknown}
