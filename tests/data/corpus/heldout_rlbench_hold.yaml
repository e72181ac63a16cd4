# Instructions in the phrasing of RLBench's task descriptions (stepjam/RLBench, rlbench/tasks/*.py: the strings returned by init_episode: pick_and_lift, place_cups, remove_cups, put_groceries_in_cupboard, put_item_in_drawer, take_item_out_of_drawer, stack_blocks, stack_cups, put_rubbish_in_bin, light_bulb_out, take_plate_off_colored_dish_rack, stack_wine, take_shoes_out_of_box, ...), objects rewritten to the cell's parts and containers (block, cup, item, shoe, bottle -> nut, clip, washer, screw, bolt; drawer, cupboard, holder, dish rack, bin -> box, tray, bin), keeping verbs, prepositions and the words this cell does not know (target, leave, slide, shelf, spoke, holder ...). Held-out corpus of issue 9 (second round): gold frames written by hand from docs/interfaces.md before the parser was read or run on them. This file holds the part drawn at random (a third, seeded) BEFORE the parser was read, which was not looked at while the parser was fixed: its score is the honest estimate.
category: heldback
source: RLBench
cases:
  - {text: grasp the blue clip to the target, steps: [], ok: false, refuse: unknown, unknown: [target]}
  - {text: place 3 nuts on the tray, steps: [{action: place, object: {type: Nut, quantity: 3}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: pick up 2 washers and slide their handles onto the tray, steps: [], ok: false, refuse: unknown, unknown: [slide, handle]}
  - {text: put all of the nuts in the box, steps: [{action: place, object: {type: Nut, quantity: all}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: pick up all of the screws and place them in the bin, steps: [{action: pick, object: {type: Screw, quantity: all}, destination: null}, {action: place, object: {pronoun: them}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: put the nut away in the box, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: put the washers in the box, steps: [{action: place, object: {type: Washer, quantity: all}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: take the washers out of the box, steps: [{action: pick, object: {type: Washer, quantity: all, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: null}]}
  - {text: put the washers found inside the box on the table, steps: [{action: place, object: {type: Washer, quantity: all, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: {relation: 'on', object: {pronoun: table}}}]}
  - {text: set the nuts down on the table, steps: [{action: place, object: {type: Nut, quantity: all}, destination: {relation: 'on', object: {pronoun: table}}}]}
  - {text: take out what you find inside the box, steps: [], ok: false, refuse: unknown}
  - {text: clear out the box, steps: [], ok: false, refuse: unknown, unknown: [clear]}
  - {text: make sure the box is empty, steps: [], ok: false, refuse: unknown, unknown: [make, sure, empty]}
  - {text: get the clip and then leave it on the table, steps: [], ok: false, refuse: unknown, unknown: [leave]}
  - {text: remove the clip from the tray, steps: [{action: pick, object: {type: Clip, quantity: 1, relation: {relation: in, object: {type: Tray, quantity: 1}}}, destination: null}]}
  - {text: build a tall tower out of 2 green clips, steps: [], ok: false, refuse: unknown, unknown: [build, tall, tower]}
  - {text: put the remaining two washers on top of the red washer, steps: [], ok: false, refuse: unknown, unknown: [remaining]}
  - {text: 'keeping the red washer on the table, stack the other two onto it', steps: [], ok: false, refuse: unknown, unknown: [keeping]}
  - {text: clear all items from the big tray and put them in the small box, steps: [], ok: false, refuse: unknown, unknown: [clear]}
  - {text: pull the washer straight, steps: [], ok: false, refuse: unknown, unknown: [pull, straight]}
  - {text: pick up the nut with the number 2, steps: [], ok: false, refuse: unknown, unknown: [number]}
  - {text: lift the 3 numbered clip, steps: [], ok: false, refuse: unknown, unknown: [numbered]}
  - {text: remove the nut from the box and put it in the tray, steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Tray, quantity: 1}}}]}
  - {text: take the nut out of the box and place it in the bin, steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: find the washer placed between the two boxes and drop it on the table, steps: [{action: place, object: {type: Washer, quantity: 1, relation: {relation: between, object: {type: Box, quantity: 2}}}, destination: {relation: 'on', object: {pronoun: table}}}]}
  - {text: touch the red ball with the gripper, steps: [], ok: false, refuse: unknown, unknown: [touch, gripper]}
  - {text: pick up 2 nuts and place them on the top shelf, steps: [], ok: false, refuse: unknown, unknown: [shelf]}
  - {text: pick up the ball and put it in the box, steps: [{action: pick, object: {type: null, quantity: 1, shape: spherical}, destination: null}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
