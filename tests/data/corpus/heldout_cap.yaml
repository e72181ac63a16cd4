# Instructions in the phrasing of the tabletop pick-and-place evaluation of Code as Policies and of the SayCan/Socratic-Models tabletop prompts (the instruction templates instructions_seen / instructions_unseen with their attributes: corner/side, direction, distance, nth, magnitude, line; and the prompt examples 'stack the blocks', 'group the blue objects together', 'sort all the blocks into their matching color bowls'), blocks and bowls rewritten to the cell's parts and containers, keeping the words this cell does not know (corner, farthest, a little, a lot, line, matching ...). Held-out corpus of issue 9 (second round): gold frames written by hand from docs/interfaces.md before the parser was read or run on them. The other third of these instructions is in the matching *_hold.yaml file.
category: heldout
source: CaP-tabletop
cases:
  - {text: pick up the red nut and place it on the blue nut, steps: [{action: pick, object: {type: Nut, quantity: 1, color: red}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Nut, quantity: 1, color: blue}}}]}
  - {text: pick up the green clip and place it on the gray box, steps: [{action: pick, object: {type: Clip, quantity: 1, color: green}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Box, quantity: 1, color: gray}}}]}
  - {text: put all the nuts on the left side, steps: [{action: place, object: {type: Nut, quantity: all}, destination: {relation: left_of, object: {pronoun: you}}}]}
  - {text: put the nuts in the green box, steps: [{action: place, object: {type: Nut, quantity: all}, destination: {relation: in, object: {type: Box, quantity: 1, color: green}}}]}
  - {text: pick up the nut to the left of the green box and place it on the bottom right corner, steps: [], ok: false, refuse: unknown, unknown: [corner]}
  - {text: pick up the nut closest to the gray box and place it on the tray, steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: next_to, object: {type: Box, quantity: 1, color: gray}}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: pick up the nut farthest from the gray box and place it on the tray, steps: [], ok: false, refuse: unknown, unknown: [farthest]}
  - {text: pick up the second nut from the left and place it on the tray, steps: [{action: pick, object: {type: Nut, quantity: 1, ordinal: {rank: 2, from: left}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: pick up the fourth nut from the bottom and place it on the tray, steps: [{action: pick, object: {type: Nut, quantity: 1, ordinal: {rank: 4, from: bottom}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: put all the washers in different corners, steps: [], ok: false, refuse: unknown, unknown: [different, corner]}
  - {text: put the nuts in the boxes with mismatched colors, steps: [], ok: false, refuse: unknown, unknown: [mismatched]}
  - {text: stack all the nuts on the tray, steps: [{action: place, object: {type: Nut, quantity: all}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: pick up the red nut and place it a little to the left of the box, steps: [], ok: false, refuse: unknown}
  - {text: pick up the blue clip and place it a lot to the right of the tray, steps: [], ok: false, refuse: unknown, unknown: [lot]}
  - {text: pick up the red nut and place it in the corner closest to the box, steps: [], ok: false, refuse: unknown, unknown: [corner]}
  - {text: put the yellow one the green thing, steps: [], ok: false, refuse: unknown}
  - {text: move the clip to the crate, steps: [{action: place, object: {type: Clip, quantity: 1}, destination: {relation: to, object: {type: Box, quantity: 1}}}]}
  - {text: stack the nuts, steps: [{action: place, object: {type: Nut, quantity: all}, destination: null}]}
  - {text: put any nuts on their matched colored boxes, steps: [], ok: false, refuse: unknown, unknown: [matched, colored]}
  - {text: bring me a nut, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: 'I spilled my nuts, can you help?', steps: [], ok: false, refuse: unknown, unknown: [spilled, help]}
  - {text: bring me the nut and put the screw in the bin, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: to, object: {pronoun: me}}}, {action: place, object: {type: Screw, quantity: 1}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: 'bring me a nut from the tray, please', steps: [{action: place, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Tray, quantity: 1}}}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: move the screw next to the washer, steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: next_to, object: {type: Washer, quantity: 1}}}]}
  - {text: pick up the nut to the right of the box and place it on the tray, steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: right_of, object: {type: Box, quantity: 1}}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: pick up the clip above the tray and place it on the box, steps: [{action: pick, object: {type: Clip, quantity: 1, relation: {relation: above, object: {type: Tray, quantity: 1}}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: 'on', object: {type: Box, quantity: 1}}}]}
