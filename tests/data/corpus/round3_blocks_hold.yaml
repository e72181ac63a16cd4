# Written instructions for moving blocks on a board (Bisk, Yuret, Marcu, NAACL 2016), as shipped in lil-lab/blocks
# (BlockWorldSimulator/Assets/devset.json and testset.json at 798cba8, GPL-3.0). 130 drawn with a seeded shuffle (seed 25), in
# that order with none skipped; each named block (a logo or a number) rewritten to a coloured part of this cell, everything else as
# written. Gold frames written by hand (issue 25) from docs/interfaces.md and docs/language.md before the parser was run on any
# of them; 'above'/'under' are read as this cell's (height), the board's 'north'/'south' words are refused.
# This is the held-back third (seeded shuffle, seed 2525, before anything was run): scored only at the end.
category: heldback3
source: Blocks-written
cases:
- text: Position the green screw so its bottom edge touches the yellow bolt top edge.
  steps: []
  ok: false
  refuse: unknown
- text: Take the orange clip and put it above the red nut.
  steps:
  - action: pick
    object: {type: Clip, quantity: 1, color: orange}
    destination: null
  - action: place
    object: {pronoun: it}
    destination:
      relation: above
      object: {type: Nut, quantity: 1, color: red}
- text: Put the red nut on the lefthand side of the blue washer
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: red}
    destination:
      relation: left_of
      object: {type: Washer, quantity: 1, color: blue}
- text: Put the blue washer in line with the green screw and under the yellow bolt
  steps: []
  ok: false
  refuse: unknown
- text: Take the orange clip and place it so that it is 2 spaces down and 2 spaces to the left of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow bolt and place it so it is directly to the right of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Take the red nut and move it to the level just above the blue washer, move it so that it is to the left corner of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: place the blue washer to the immediate left of the green screw then slide it down one spot
  steps: []
  ok: false
  refuse: unknown
- text: the green screw should be placed so the bottom right corner of the green screw almost touches the top right corner of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: PLACE the yellow bolt NEXT TO the orange clip ON THE RIGHT.
  steps:
  - action: place
    object: {type: Bolt, quantity: 1, color: yellow}
    destination:
      relation: next_to
      object:
        type: Clip
        quantity: 1
        color: orange
        relation:
          relation: right_of
          object: {pronoun: you}
- text: the orange clip should be put three empty block spaces down from and in vertical line with the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Move the yellow bolt to the left of the orange clip.
  steps:
  - action: place
    object: {type: Bolt, quantity: 1, color: yellow}
    destination:
      relation: left_of
      object: {type: Clip, quantity: 1, color: orange}
- text: Place the green screw so that it's bottom touches the top of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Move the orange clip so it is above and to the left of the red nut
  steps: []
  ok: false
  refuse: unknown
- text: Place the red nut to the left and underneath the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Continue the diagonal row of the blue washer and the green screw downward with the yellow bolt
  steps: []
  ok: false
  refuse: unknown
- text: Place the green screw beside the yellow bolt
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: next_to
      object: {type: Bolt, quantity: 1, color: yellow}
- text: Slide the yellow bolt directly under the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Put the blue washer's bottom left corner adjacent to the green screw's top right corner.
  steps: []
  ok: false
  refuse: unknown
- text: Place the green screw west of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: move the orange clip so that the left hand sideof the orange clip touches the right hand side of the red nut
  steps: []
  ok: false
  refuse: unknown
- text: Put the blue washer on the same row as the green screw, to the left and with three intervening block spaces.
  steps: []
  ok: false
  refuse: unknown
- text: Put the green screw on the upper side of the yellow bolt touching each other.
  steps: []
  ok: false
  refuse: unknown
- text: the orange clip lines up with the red nut and the blue washer
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue washer. Sit the blue washer directly next to the green screw.
  steps: []
  ok: false
  refuse: unknown
- text: Place the yellow bolt right next to the orange clip, on the top.
  steps: []
  ok: false
  refuse: unknown
- text: Push the orange clip to the left until it is next to the red nut, then push it up until its bottom left corner touches the top right corner of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Move the blue washer to the left of the green screw.
  steps:
  - action: place
    object: {type: Washer, quantity: 1, color: blue}
    destination:
      relation: left_of
      object: {type: Screw, quantity: 1, color: green}
- text: Take the blue washer and place it underneath the green screw, where the top of the blue washer touches the bottom of the green screw completely
  steps: []
  ok: false
  refuse: unknown
- text: Place the green screw just under the yellow bolt.
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: under
      object: {type: Bolt, quantity: 1, color: yellow}
- text: Slide the red nut on top of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Take the blue washer and move it below the green screw, then slide it down until the blue washer lower left corner touches the yellow bolt upper right corner.
  steps: []
  ok: false
  refuse: unknown
- text: Move the green screw so the bottome left corner is touching the top right corner or the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Line the yellow bolt up beside the orange clip
  steps: []
  ok: false
  refuse: unknown
- text: place the red nut diagonally one down and to the left of the blue washer
  steps: []
  ok: false
  refuse: unknown
- text: Take the red nut and move it so it is two blocks above and two blocks to the right of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: place the green screw immediately  above the yellow bolt
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: above
      object: {type: Bolt, quantity: 1, color: yellow}
- text: Move the red nut up just slightly, then move it left until its bottom corner touches the top right corner of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Move the blue washer to the space left of the green screw
  steps: []
  ok: false
  refuse: unknown
- text: Place the yellow bolt so that its directly below and almost touching the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Put the red nut under the blue washer
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: red}
    destination:
      relation: under
      object: {type: Washer, quantity: 1, color: blue}
- text: Slide the blue washer up to the bottom of the green screw, then left until you get to the yellow bolt. Then one last slide up so that it is lined up directly to the right of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Move the green screw so that it is right under the yellow bolt. Such that the top of the green screw's logo is aligned with the top bottom of the yellow bolt's logo. Left and right edges should be lined up between those two blocks.
  steps: []
  ok: false
  refuse: unknown
