# Instructions in the phrasing of VIMA-Bench's multimodal prompt templates (vimalabs/VIMABench, vima_bench/tasks/task_suite/*: visual_manipulation, rotate, sweep_without_exceeding/touching, same_shape, same_texture, scene_understanding, follow_order, rearrange, pick_in_order_then_restore, novel_adj, novel_noun, twist), the image placeholders written out as the cell's parts and containers (textures -> colours, profiles -> shapes), keeping VIMA's made-up words (dax, blicket, daxer, blicker ...) and the words this cell does not know, which must be refused. Held-out corpus of issue 9 (second round): gold frames written by hand from docs/interfaces.md before the parser was read or run on them. The other third of these instructions is in the matching *_hold.yaml file.
category: heldout
source: VIMA-Bench
cases:
  - {text: Put the green clip into the gray tray., steps: [{action: place, object: {type: Clip, quantity: 1, color: green}, destination: {relation: in, object: {type: Tray, quantity: 1, color: gray}}}]}
  - {text: Put the less blicker washer into the tray., steps: [], ok: false, refuse: unknown, unknown: [blicker]}
  - {text: This is a dax. Put the dax into the box., steps: [], ok: false, refuse: unknown, unknown: [dax]}
  - {text: Put the wug into the tray., steps: [], ok: false, refuse: unknown, unknown: [wug]}
  - {text: Rotate the washer 120 degrees., steps: [], ok: false, refuse: unknown, unknown: [rotate, degree]}
  - {text: Sweep the nuts into the box without touching the tray., steps: [], ok: false, refuse: unknown, unknown: [sweep, touching]}
  - {text: Sweep all the washers into the tray without exceeding the box., steps: [], ok: false, refuse: unknown, unknown: [sweep, exceeding]}
  - {text: Put all objects with the same shape as the nut into it., steps: [], ok: false, refuse: unknown, unknown: [same]}
  - {text: Put all objects with the same color as the box into it., steps: [], ok: false, refuse: unknown, unknown: [same]}
  - {text: Put the red object in the tray into the green object., steps: [{action: place, object: {type: PhysicalObject, quantity: 1, color: red, relation: {relation: in, object: {type: Tray, quantity: 1}}}, destination: {relation: in, object: {type: PhysicalObject, quantity: 1, color: green}}}]}
  - {text: Put the striped object in the tray into the red object., steps: [], ok: false, refuse: unknown, unknown: [striped]}
  - {text: 'First put the nut into the box, then put the object that was previously at its left into the same box.', steps: [], ok: false, refuse: unknown, unknown: [previously]}
  - {text: 'Stack objects in this order: nut, washer, clip.', steps: [], ok: false, refuse: unknown, unknown: [order]}
  - {text: Rearrange objects to this setup and then restore., steps: [], ok: false, refuse: unknown, unknown: [rearrange, setup, restore]}
  - {text: 'Follow this motion for the nut: from the box to the tray.', steps: [], ok: false, refuse: unknown, unknown: [follow, motion]}
  - {text: Put the ring into the gray box., steps: [{action: place, object: {type: null, quantity: 1, shape: ring}, destination: {relation: in, object: {type: Box, quantity: 1, color: gray}}}]}
  - {text: Put the spherical object into the bin., steps: [{action: place, object: {type: PhysicalObject, quantity: 1, shape: spherical}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: Put the red and green objects into the box., steps: [{action: place, object: {type: PhysicalObject, quantity: all, colors: [red, green]}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: Put the L-shaped object into the box., steps: [], ok: false, refuse: unknown, unknown: [l-shaped]}
  - {text: Put the yellow object into the white box., steps: [{action: place, object: {type: PhysicalObject, quantity: 1, color: yellow}, destination: {relation: in, object: {type: Box, quantity: 1, color: white}}}]}
  - {text: Put the blue object in the box into the bin., steps: [{action: place, object: {type: PhysicalObject, quantity: 1, color: blue, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: Put the purple cube into the brown crate., steps: [{action: place, object: {type: null, quantity: 1, color: purple, shape: rectangular}, destination: {relation: in, object: {type: Box, quantity: 1, color: brown}}}]}
