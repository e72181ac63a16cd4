# Spoken commands to a house robot, transcribed: HuRIC 2.1 (Bastianelli et al., LREC 2014; crux82/huric, en/*.hrc at 685c87c,
# Apache-2.0). 150 drawn with a seeded shuffle (seed 25), in that order with none skipped; objects rewritten to this cell's parts,
# rooms and furniture to its containers (the table stays the table), people and the rest as spoken. Gold frames written by hand
# (issue 25) from docs/interfaces.md and docs/language.md before the parser was run on any of them.
# This is the held-back third (seeded shuffle, seed 2525, before anything was run): scored only at the end.
category: heldback3
source: HuRIC-spoken
cases:
- text: turn on the heating
  steps: []
  ok: false
  refuse: unknown
- text: put the bolt in the bin
  steps:
  - action: place
    object: {type: Bolt, quantity: 1}
    destination:
      relation: in
      object: {type: Bin, quantity: 1}
- text: can you follow my mother to the tray
  steps: []
  ok: false
  refuse: unknown
- text: could you please go to the box
  steps: []
  ok: false
  refuse: unknown
- text: move to the tray
  steps: []
  ok: false
  refuse: unknown
- text: go near the box
  steps: []
  ok: false
  refuse: unknown
- text: go in the box and switch off the coffee machine and the dishwasher
  steps: []
  ok: false
  refuse: unknown
- text: enter the building via backstairs
  steps: []
  ok: false
  refuse: unknown
- text: put the baking tray in the box
  steps:
  - action: place
    object: {type: Tray, quantity: 1}
    destination:
      relation: in
      object: {type: Box, quantity: 1}
  unknown: [baking]
- text: follow that person
  steps: []
  ok: false
  refuse: unknown
- text: please go to the mirror
  steps: []
  ok: false
  refuse: unknown
- text: robot come with me to the tray
  steps: []
  ok: false
  refuse: unknown
- text: follow this guy
  steps: []
  ok: false
  refuse: unknown
- text: take the bolt on the tray
  steps:
  - action: pick
    object:
      type: Bolt
      quantity: 1
      relation:
        relation: 'on'
        object: {type: Tray, quantity: 1}
    destination: null
- text: robot go to the bin through the main door
  steps: []
  ok: false
  refuse: unknown
- text: can you bring me the washer from the crate
  steps:
  - action: place
    object:
      type: Washer
      quantity: 1
      relation:
        relation: in
        object: {type: Box, quantity: 1}
    destination:
      relation: to
      object: {pronoun: me}
- text: robot please check whether the nut is on the tray
  steps: []
  ok: false
  refuse: unknown
- text: i want to watch tv bring me the screw
  steps: []
  ok: false
  refuse: unknown
- text: enter the box
  steps: []
  ok: false
  refuse: unknown
- text: get the nut and take it to the box
  steps:
  - action: pick
    object: {type: Nut, quantity: 1}
    destination: null
  - action: place
    object: {pronoun: it}
    destination:
      relation: to
      object: {type: Box, quantity: 1}
- text: robot can you get me a glass of water from the box
  steps: []
  ok: false
  refuse: unknown
- text: please enter the box slowly turn left and turn off the lights
  steps: []
  ok: false
  refuse: unknown
- text: go to the bin through the main door
  steps: []
  ok: false
  refuse: unknown
- text: can you take the nut to the coffee tray in the box
  steps:
  - action: place
    object: {type: Nut, quantity: 1}
    destination:
      relation: to
      object:
        type: Tray
        quantity: 1
        relation:
          relation: in
          object: {type: Box, quantity: 1}
  unknown: [coffee]
- text: catch the nut at the right of the box
  steps: []
  ok: false
  refuse: unknown
- text: take the clip to the tray
  steps:
  - action: place
    object: {type: Clip, quantity: 1}
    destination:
      relation: to
      object: {type: Tray, quantity: 1}
- text: turn on the switch
  steps: []
  ok: false
  refuse: unknown
- text: look at daniel
  steps: []
  ok: false
  refuse: unknown
- text: turn left by almost 90 degrees
  steps: []
  ok: false
  refuse: unknown
- text: bring the screws here and put them on the tray next to the box
  steps:
  - action: place
    object: {type: Screw, quantity: all}
    destination: null
  - action: place
    object: {pronoun: them}
    destination:
      relation: 'on'
      object:
        type: Tray
        quantity: 1
        relation:
          relation: next_to
          object: {type: Box, quantity: 1}
- text: please move to the far end of this table
  steps: []
  ok: false
  refuse: unknown
- text: go straight to the tray
  steps: []
  ok: false
  refuse: unknown
- text: robot move to your left and find a red bolt
  steps: []
  ok: false
  refuse: unknown
- text: bring the red clip to the left of the box
  steps:
  - action: place
    object: {type: Clip, quantity: 1, color: red}
    destination:
      relation: left_of
      object: {type: Box, quantity: 1}
- text: please follow me to the table
  steps: []
  ok: false
  refuse: unknown
- text: veer to the left
  steps: []
  ok: false
  refuse: unknown
- text: go to the crate
  steps: []
  ok: false
  refuse: unknown
- text: grab the key clip
  steps:
  - action: pick
    object: {type: Clip, quantity: 1}
    destination: null
  unknown: [key]
- text: reach the big tray from the small tray
  steps: []
  ok: false
  refuse: unknown
- text: john can you go to the bin to the down right box and take a washer for me please thank you
  steps: []
  ok: false
  refuse: unknown
- text: could you put the bolt on the tray please
  steps:
  - action: place
    object: {type: Bolt, quantity: 1}
    destination:
      relation: 'on'
      object: {type: Tray, quantity: 1}
- text: reach martina from behind
  steps: []
  ok: false
  refuse: unknown
- text: take the orange clip from the box
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      relation:
        relation: in
        object: {type: Box, quantity: 1}
    destination: null
- text: please take the bolt to the box on the left
  steps:
  - action: place
    object: {type: Bolt, quantity: 1}
    destination:
      relation: to
      object:
        type: Box
        quantity: 1
        relation:
          relation: left_of
          object: {pronoun: you}
- text: switch on the tv
  steps: []
  ok: false
  refuse: unknown
- text: move to tray
  steps: []
  ok: false
  refuse: unknown
- text: you are in a very big cell
  steps: []
  ok: false
  refuse: unknown
- text: open the box on the left of the crate
  steps: []
  ok: false
  refuse: unknown
- text: grab the washer at the left of the tray
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      relation:
        relation: left_of
        object: {type: Tray, quantity: 1}
    destination: null
- text: go next to the box
  steps: []
  ok: false
  refuse: unknown
