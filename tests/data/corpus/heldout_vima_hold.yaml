# Instructions in the phrasing of VIMA-Bench's multimodal prompt templates (vimalabs/VIMABench, vima_bench/tasks/task_suite/*: visual_manipulation, rotate, sweep_without_exceeding/touching, same_shape, same_texture, scene_understanding, follow_order, rearrange, pick_in_order_then_restore, novel_adj, novel_noun, twist), the image placeholders written out as the cell's parts and containers (textures -> colours, profiles -> shapes), keeping VIMA's made-up words (dax, blicket, daxer, blicker ...) and the words this cell does not know, which must be refused. Held-out corpus of issue 9 (second round): gold frames written by hand from docs/interfaces.md before the parser was read or run on them. This file holds the part drawn at random (a third, seeded) BEFORE the parser was read, which was not looked at while the parser was fixed: its score is the honest estimate.
category: heldback
source: VIMA-Bench
cases:
  - {text: Put the red nut into the box., steps: [{action: place, object: {type: Nut, quantity: 1, color: red}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: Put the daxer nut into the box., steps: [], ok: false, refuse: unknown, unknown: [daxer]}
  - {text: Put the nut into a blicket., steps: [], ok: false, refuse: unknown, unknown: [blicket]}
  - {text: First put the nut into the box then put the clip into the tray., steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}, {action: place, object: {type: Clip, quantity: 1}, destination: {relation: in, object: {type: Tray, quantity: 1}}}]}
  - {text: Put the green nut into the box. Finally restore it into its original container., steps: [], ok: false, refuse: unknown, unknown: [restore, original]}
  - {text: Twist all red objects., steps: [], ok: false, refuse: unknown, unknown: [twist]}
  - {text: Put the hexagonal object into the box., steps: [{action: place, object: {type: PhysicalObject, quantity: 1, shape: hexagonal}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: Put the cylindrical object into the tray., steps: [{action: place, object: {type: PhysicalObject, quantity: 1, shape: cylindrical}, destination: {relation: in, object: {type: Tray, quantity: 1}}}]}
  - {text: Put the nut into the box and the clip into the tray., steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}, {action: place, object: {type: Clip, quantity: 1}, destination: {relation: in, object: {type: Tray, quantity: 1}}}]}
  - {text: Put the orange piece into the box., steps: [{action: place, object: {type: Part, quantity: 1, color: orange}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
