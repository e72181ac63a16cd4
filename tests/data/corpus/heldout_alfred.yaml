# Instructions in the phrasing of ALFRED's human annotations (turk_annotations: task_desc and high_descs, as quoted from traj_data.json in public repositories that document the data set), not its task templates: missing articles, 'off of', 'on the edge of', several sentences, navigation steps; objects and receptacles rewritten to the cell's vocabulary (kettle, spoon, scoop, alarm clock -> nut, washer, clip, screw; stove, shelf, counter, drawer -> tray, box, crate, bin), keeping the words this cell does not know. Held-out corpus of issue 9 (second round): gold frames written by hand from docs/interfaces.md before the parser was read or run on them. The other third of these instructions is in the matching *_hold.yaml file.
category: heldout
source: ALFRED-human
cases:
  - {text: Put the hex nut on the crate, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: 'on', object: {type: Box, quantity: 1}}}]}
  - {text: Pick up the washer from the left side of the box., steps: [{action: pick, object: {type: Washer, quantity: 1, relation: {relation: left_of, object: {type: Box, quantity: 1}}}, destination: null}]}
  - {text: Turn left and walk towards the trays on the right., steps: [], ok: false, refuse: unknown}
  - {text: 'Place the nut on the middle tray, to the left of the clip.', steps: [], ok: false, refuse: unknown, unknown: [middle]}
  - {text: Put the nut on the tray left of the clear box, steps: [], ok: false, refuse: unknown, unknown: [clear]}
  - {text: Then turn around again walk to tray and place nut on tray, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: 'on', object: {type: Tray, quantity: 1}}}]}
  - {text: Turn left and walk over to the tray left of the box, steps: [], ok: false, refuse: unknown}
  - {text: Turn to your right go straight then turn to left, steps: [], ok: false, refuse: unknown}
  - {text: Turn on the lamp that is on the box, steps: [], ok: false, refuse: unknown, unknown: [lamp]}
  - {text: Look at a clip in the light., steps: [], ok: false, refuse: unknown, unknown: [look, light]}
  - {text: Put two nuts in the top box to the left of the tray., steps: [{action: place, object: {type: Nut, quantity: 2}, destination: {relation: in, object: {type: Box, quantity: 1, ordinal: {rank: 1, from: top}, relation: {relation: left_of, object: {type: Tray, quantity: 1}}}}}]}
  - {text: move to the tray in front of the box, steps: [], ok: false, refuse: unknown}
  - {text: move to the end of the tray to the left of the box, steps: [], ok: false, refuse: unknown, unknown: [end]}
  - {text: Pick up the gold nut with blue handle., steps: [], ok: false, refuse: unknown, unknown: [gold, handle]}
  - {text: Put the clip in the box below the tray., steps: [{action: place, object: {type: Clip, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1, relation: {relation: under, object: {type: Tray, quantity: 1}}}}}]}
  - {text: Turn around and face the tray., steps: [], ok: false, refuse: unknown, unknown: [face]}
  - {text: Put all the red nuts with blue stripes in the bottom box to the left of the tray., steps: [], ok: false, refuse: unknown, unknown: [stripe]}
  - {text: Put all the red nuts in the bottom box to the left of the tray., steps: [{action: place, object: {type: Nut, quantity: all, color: red}, destination: {relation: in, object: {type: Box, quantity: 1, ordinal: {rank: 1, from: bottom}, relation: {relation: left_of, object: {type: Tray, quantity: 1}}}}}]}
  - {text: Place a nut inside the box., steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: Rinse the nut and put it in the box., steps: [], ok: false, refuse: unknown, unknown: [rinse]}
  - {text: 'Walk forward to the box, pick up the clip on the left.', steps: [{action: pick, object: {type: Clip, quantity: 1, relation: {relation: left_of, object: {pronoun: you}}}, destination: null}]}
  - {text: Pick the bolt up from the crate., steps: [{action: pick, object: {type: Bolt, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: null}]}
  - {text: Carry the washer to the bin and drop it in., steps: [], ok: false, refuse: unknown, unknown: [carry]}
  - {text: Put the heated nut in the box., steps: [], ok: false, refuse: unknown, unknown: [heated]}
  - {text: Place the screw in the box to the right of the washer., steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1, relation: {relation: right_of, object: {type: Washer, quantity: 1}}}}}]}
  - {text: Move the two washers from the box to the tray., steps: [{action: place, object: {type: Washer, quantity: 2, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: {relation: to, object: {type: Tray, quantity: 1}}}]}
  - {text: Examine the clip under the light of the lamp., steps: [], ok: false, refuse: unknown, unknown: [examine, light, lamp]}
