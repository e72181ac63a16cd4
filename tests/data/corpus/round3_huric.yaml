# Spoken commands to a house robot, transcribed: HuRIC 2.1 (Bastianelli et al., LREC 2014; crux82/huric, en/*.hrc at 685c87c,
# Apache-2.0). 150 drawn with a seeded shuffle (seed 25), in that order with none skipped; objects rewritten to this cell's parts,
# rooms and furniture to its containers (the table stays the table), people and the rest as spoken. Gold frames written by hand
# (issue 25) from docs/interfaces.md and docs/language.md before the parser was run on any of them.
# The other third of these instructions is in the matching *_hold.yaml file (held back: scored only at the end).
category: round3
source: HuRIC-spoken
cases:
- text: robot move to your left and find a red washer please
  steps: []
  ok: false
  refuse: unknown
- text: carry the washer to my box
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: to
      object: {type: Box, quantity: 1}
- text: carry the nut near the box of the crate
  steps: []
  ok: false
  refuse: unknown
- text: take the steel screws in the box
  steps:
  - action: pick
    object:
      type: Screw
      quantity: all
      relation:
        relation: in
        object: {type: Box, quantity: 1}
    destination: null
  unknown: [steel]
- text: put my hex nut on the kitchen tray
  steps:
  - action: place
    object: {type: Nut, quantity: 1}
    destination:
      relation: 'on'
      object: {type: Tray, quantity: 1}
  unknown: [kitchen]
- text: can you go to the box find a washer and bring it to me
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: to
      object: {pronoun: me}
- text: please turn left
  steps: []
  ok: false
  refuse: unknown
- text: follow me slowly
  steps: []
  ok: false
  refuse: unknown
- text: please robot take the clip on the tray on the crate
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      relation:
        relation: 'on'
        object:
          type: Tray
          quantity: 1
          relation:
            relation: 'on'
            object: {type: Box, quantity: 1}
    destination: null
  actor: Robot
- text: take a coffee washer
  steps:
  - action: pick
    object: {type: Washer, quantity: 1}
    destination: null
  unknown: [coffee]
- text: carry the nut to the tray
  steps:
  - action: place
    object: {type: Nut, quantity: 1}
    destination:
      relation: to
      object: {type: Tray, quantity: 1}
- text: robot can you bring me a washer
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: to
      object: {pronoun: me}
  actor: Robot
- text: find the screw in the box
  steps: []
  ok: false
  refuse: unknown
- text: please find the bolt
  steps: []
  ok: false
  refuse: unknown
- text: go get the bolt
  steps:
  - action: pick
    object: {type: Bolt, quantity: 1}
    destination: null
- text: find my clip
  steps: []
  ok: false
  refuse: unknown
- text: robot could you move near the table
  steps: []
  ok: false
  refuse: unknown
- text: the bath-tub is on the left side
  steps: []
  ok: false
  refuse: unknown
- text: michael go to the box and get me some washers
  steps: []
  ok: false
  refuse: unknown
- text: go to the box and then in the tray
  steps: []
  ok: false
  refuse: unknown
- text: take the screw to the box
  steps:
  - action: place
    object: {type: Screw, quantity: 1}
    destination:
      relation: to
      object: {type: Box, quantity: 1}
- text: bring nut to tray
  steps:
  - action: place
    object: {type: Nut, quantity: 1}
    destination:
      relation: to
      object: {type: Tray, quantity: 1}
- text: take the washer on the tray near the red bolt
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      relation:
        relation: 'on'
        object:
          type: Tray
          quantity: 1
          relation:
            relation: next_to
            object: {type: Bolt, quantity: 1, color: red}
    destination: null
- text: i 'm hungry go to the box
  steps: []
  ok: false
  refuse: unknown
- text: go to the bin
  steps: []
  ok: false
  refuse: unknown
- text: find the clip in the tray
  steps: []
  ok: false
  refuse: unknown
- text: i would like to read an architecture magazine can you bring me one
  steps: []
  ok: false
  refuse: unknown
- text: this is a big box where we can find a nut and few washers and two clips
  steps: []
  ok: false
  refuse: unknown
- text: please pick my hex nut and put it on the tray near the box
  steps:
  - action: pick
    object: {type: Nut, quantity: 1}
    destination: null
  - action: place
    object: {pronoun: it}
    destination:
      relation: 'on'
      object:
        type: Tray
        quantity: 1
        relation:
          relation: next_to
          object: {type: Box, quantity: 1}
- text: could you put the clip on the coffee tray
  steps:
  - action: place
    object: {type: Clip, quantity: 1}
    destination:
      relation: 'on'
      object: {type: Tray, quantity: 1}
  unknown: [coffee]
- text: can you turn the shower on
  steps: []
  ok: false
  refuse: unknown
- text: find the big box
  steps: []
  ok: false
  refuse: unknown
- text: put the screw in the bin
  steps:
  - action: place
    object: {type: Screw, quantity: 1}
    destination:
      relation: in
      object: {type: Bin, quantity: 1}
- text: i need my washer find it please
  steps: []
  ok: false
  refuse: unknown
- text: please walk slowly to the tray
  steps: []
  ok: false
  refuse: unknown
- text: go to the tray and bring me my clip
  steps:
  - action: place
    object: {type: Clip, quantity: 1}
    destination:
      relation: to
      object: {pronoun: me}
- text: i would like some washers can you get me some washers
  steps: []
  ok: false
  refuse: unknown
- text: robot can you turn the electric oven on
  steps: []
  ok: false
  refuse: unknown
- text: go follow my sister around the house
  steps: []
  ok: false
  refuse: unknown
- text: take the corn screw on the kitchen tray
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      relation:
        relation: 'on'
        object: {type: Tray, quantity: 1}
    destination: null
  unknown: [corn, kitchen]
- text: robot release the washer on the tray
  steps: []
  ok: false
  refuse: unknown
- text: find the washer and put it on the tray
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: 'on'
      object: {type: Tray, quantity: 1}
- text: robot could you inspect the part and bring it in the box
  steps: []
  ok: false
  refuse: unknown
- text: find the bolt in the crate
  steps: []
  ok: false
  refuse: unknown
- text: could you please move to the bin and open the cold water
  steps: []
  ok: false
  refuse: unknown
- text: bring the bolt near the clip
  steps:
  - action: place
    object: {type: Bolt, quantity: 1}
    destination:
      relation: next_to
      object: {type: Clip, quantity: 1}
- text: take the washer on the tray in the box
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      relation:
        relation: 'on'
        object:
          type: Tray
          quantity: 1
          relation:
            relation: in
            object: {type: Box, quantity: 1}
    destination: null
- text: robot please grasp the nut near the washer on the tray
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      relation:
        relation: next_to
        object:
          type: Washer
          quantity: 1
          relation:
            relation: 'on'
            object: {type: Tray, quantity: 1}
    destination: null
  actor: Robot
- text: find the tv remote controller on the tray
  steps: []
  ok: false
  refuse: unknown
- text: turn off the white radio
  steps: []
  ok: false
  refuse: unknown
- text: go to the box and take the washer near the nut on the tray
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      relation:
        relation: next_to
        object:
          type: Nut
          quantity: 1
          relation:
            relation: 'on'
            object: {type: Tray, quantity: 1}
    destination: null
- text: put this clip on the tray
  steps:
  - action: place
    object: {pronoun: that one, type: Clip}
    destination:
      relation: 'on'
      object: {type: Tray, quantity: 1}
- text: search the big box for the red clip
  steps: []
  ok: false
  refuse: unknown
- text: please robot connect the screw to the socket
  steps: []
  ok: false
  refuse: unknown
- text: can you please follow that guy over there
  steps: []
  ok: false
  refuse: unknown
- text: take the bolt from the table and use it to water the plant
  steps: []
  ok: false
  refuse: unknown
- text: take my bolt from the bolt hook in my box
  steps: []
  ok: false
  refuse: unknown
- text: please go next to the radio and switch it on
  steps: []
  ok: false
  refuse: unknown
- text: find the crate
  steps: []
  ok: false
  refuse: unknown
- text: please follow me slowly
  steps: []
  ok: false
  refuse: unknown
- text: grab the clip on the tray in the crate
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      relation:
        relation: 'on'
        object:
          type: Tray
          quantity: 1
          relation:
            relation: in
            object: {type: Box, quantity: 1}
    destination: null
- text: please put the washer on the tray in the box
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: 'on'
      object:
        type: Tray
        quantity: 1
        relation:
          relation: in
          object: {type: Box, quantity: 1}
- text: come with me
  steps: []
  ok: false
  refuse: unknown
- text: let 's go to the big box
  steps: []
  ok: false
  refuse: unknown
- text: robot take the box on the floor and inspect it
  steps: []
  ok: false
  refuse: unknown
- text: robot can you take me to the laundry box
  steps:
  - action: place
    object: {pronoun: me}
    destination:
      relation: to
      object: {type: Box, quantity: 1}
  unknown: [laundry]
  actor: Robot
- text: get the blue washers from the box
  steps:
  - action: pick
    object:
      type: Washer
      quantity: all
      color: blue
      relation:
        relation: in
        object: {type: Box, quantity: 1}
    destination: null
- text: go to the tray and grasp the bolt near the nut on the box
  steps:
  - action: pick
    object:
      type: Bolt
      quantity: 1
      relation:
        relation: next_to
        object:
          type: Nut
          quantity: 1
          relation:
            relation: 'on'
            object: {type: Box, quantity: 1}
    destination: null
- text: michael find my screw on the tray near the box
  steps: []
  ok: false
  refuse: unknown
- text: please move to the front of the crate
  steps: []
  ok: false
  refuse: unknown
- text: robot move to your right and find the box
  steps: []
  ok: false
  refuse: unknown
- text: could you take the screw on the cutting tray
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      relation:
        relation: 'on'
        object: {type: Tray, quantity: 1}
    destination: null
  unknown: [cutting]
- text: robot can you open the box
  steps: []
  ok: false
  refuse: unknown
- text: robot please search for the horn washers
  steps: []
  ok: false
  refuse: unknown
- text: robot could you please move to the washing machine and turn it on
  steps: []
  ok: false
  refuse: unknown
- text: could you please turn right
  steps: []
  ok: false
  refuse: unknown
- text: please follow the person in front of you
  steps: []
  ok: false
  refuse: unknown
- text: can you please search the nut and bring it to me
  steps: []
  ok: false
  refuse: unknown
- text: follow the guy in the blue hoodie
  steps: []
  ok: false
  refuse: unknown
- text: find vittorio 's screw
  steps: []
  ok: false
  refuse: unknown
- text: take both washers to the box on the tray
  steps:
  - action: place
    object: {type: Washer, quantity: 2}
    destination:
      relation: to
      object:
        type: Box
        quantity: 1
        relation:
          relation: 'on'
          object: {type: Tray, quantity: 1}
- text: move away from the box
  steps: []
  ok: false
  refuse: unknown
- text: get me my washer
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: to
      object: {pronoun: me}
- text: go to the box and take the screw near the washer on the tray
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      relation:
        relation: next_to
        object:
          type: Washer
          quantity: 1
          relation:
            relation: 'on'
            object: {type: Tray, quantity: 1}
    destination: null
- text: bring me the bolt from the box
  steps:
  - action: place
    object:
      type: Bolt
      quantity: 1
      relation:
        relation: in
        object: {type: Box, quantity: 1}
    destination:
      relation: to
      object: {pronoun: me}
- text: can you bring the washer over here
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination: null
- text: close the box on the right
  steps: []
  ok: false
  refuse: unknown
- text: bring the washer near the box
  steps:
  - action: place
    object: {type: Washer, quantity: 1}
    destination:
      relation: next_to
      object: {type: Box, quantity: 1}
- text: robot check whether the box is hot
  steps: []
  ok: false
  refuse: unknown
- text: go to the box and look at the window
  steps: []
  ok: false
  refuse: unknown
- text: move towards the tray
  steps: []
  ok: false
  refuse: unknown
- text: put the small nut on the dining tray
  steps:
  - action: place
    object: {type: Nut, quantity: 1, size: small}
    destination:
      relation: 'on'
      object: {type: Tray, quantity: 1}
  unknown: [dining]
- text: hey robot follow john everywhere he goes and keep the same pace as he has
  steps: []
  ok: false
  refuse: unknown
- text: find the washer
  steps: []
  ok: false
  refuse: unknown
- text: please go back
  steps: []
  ok: false
  refuse: unknown
- text: come to the table
  steps: []
  ok: false
  refuse: unknown
- text: robot go near the box and switch it off please
  steps: []
  ok: false
  refuse: unknown
- text: move to the crate
  steps: []
  ok: false
  refuse: unknown
- text: bring the clip to the bin
  steps:
  - action: place
    object: {type: Clip, quantity: 1}
    destination:
      relation: to
      object: {type: Bin, quantity: 1}
- text: go along with them
  steps: []
  ok: false
  refuse: unknown
