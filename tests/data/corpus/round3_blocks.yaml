# Written instructions for moving blocks on a board (Bisk, Yuret, Marcu, NAACL 2016), as shipped in lil-lab/blocks
# (BlockWorldSimulator/Assets/devset.json and testset.json at 798cba8, GPL-3.0). 130 drawn with a seeded shuffle (seed 25), in
# that order with none skipped; each named block (a logo or a number) rewritten to a coloured part of this cell, everything else as
# written. Gold frames written by hand (issue 25) from docs/interfaces.md and docs/language.md before the parser was run on any
# of them; 'above'/'under' are read as this cell's (height), the board's 'north'/'south' words are refused.
# The other third of these instructions is in the matching *_hold.yaml file (held back: scored only at the end).
category: round3
source: Blocks-written
cases:
- text: the red nut at the top of the blue washer should form a complete circle
  steps: []
  ok: false
  refuse: unknown
- text: Place the blue washer to the left of the green screw.
  steps:
  - action: place
    object: {type: Washer, quantity: 1, color: blue}
    destination:
      relation: left_of
      object: {type: Screw, quantity: 1, color: green}
- text: Place the green screw to the left of the yellow bolt.
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: left_of
      object: {type: Bolt, quantity: 1, color: yellow}
- text: the yellow bolt should be southwest of the orange clip
  steps: []
  ok: false
  refuse: unknown
- text: Take the orange clip and place it below and to the far right of the red nut, above the blue washer
  steps: []
  ok: false
  refuse: unknown
- text: place the red nut right at the right corner of the blue washer and the green screw
  steps: []
  ok: false
  refuse: unknown
- text: the blue washer moved from behind the green screw, next to the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: move the yellow bolt two spaces up from the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: the green screw should be north of the yellow bolt
  steps: []
  ok: false
  refuse: unknown
- text: Move the yellow bolt diagonally above and to the left of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Slide the red nut up towards the blue washer placing it as high as it can go on the blue washer right while still touching the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Underneath the blue washer, place the green screw.
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: under
      object: {type: Washer, quantity: 1, color: blue}
- text: Take the green screw and move it so it is two blocks above and two blocks to the right of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: place the orange clip so its bottom is flush with  the red nut
  steps: []
  ok: false
  refuse: unknown
- text: Move the blue washer by the green screw such that it continues the diagonal created between the yellow bolt and the green screw
  steps: []
  ok: false
  refuse: unknown
- text: Place the blue nut to the left of the red bolt.
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: blue}
    destination:
      relation: left_of
      object: {type: Bolt, quantity: 1, color: red}
- text: the yellow bolt has to go three spaces up from the orange clip
  steps: []
  ok: false
  refuse: unknown
- text: Move the orange clip so that it is directly on top of the red nut and to the right underneath the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Move the red nut so that it's upper left corner touches the lower right corner of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Position the blue washer so its right edge touches the green screw left edge
  steps: []
  ok: false
  refuse: unknown
- text: Move the green screw right until it's pas the yellow bolt, then move it up until it is even with the yellow bolt, then move it right until it is directly above the orange clip, the move it up until it s bottom left corner touches the top right corner of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Move the green nut diagonally above and to the left of the red clip.
  steps: []
  ok: false
  refuse: unknown
- text: Take the orange clip and move it above the red nut, slightly separated, then slide it to the left until it's even with the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Move the red nut down til it's at the bottom edge.
  steps: []
  ok: false
  refuse: unknown
- text: the blue washer moves to the right by one of its own width, then down one of its own height.
  steps: []
  ok: false
  refuse: unknown
- text: Take the green screw and place the top left corner of the green screw so that the top left corner is touching the bottom right corner of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Move the yellow bolt one space above and two spaces to the right of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: move the orange clip into line horizontally with the red nut and the blue washer it should be touching the red nut on it's right edge
  steps: []
  ok: false
  refuse: unknown
- text: Move the red nut to the left of the blue washer
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: red}
    destination:
      relation: left_of
      object: {type: Washer, quantity: 1, color: blue}
- text: the red nut, above and to the right of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Take the blue washer and place it directly above the green screw so they are almost touching.
  steps: []
  ok: false
  refuse: unknown
- text: Slide the green screw right box between the yellow bolt and the orange clip boxes, then down between the yellow bolt and the red nut boxes, and finally right until it is lined up with and touching the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Move the orange clip to the top of the red nut. The bottom edge of the orange clip should be against the top edge of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Move the red nut directly left of the blue washer.
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: red}
    destination:
      relation: left_of
      object: {type: Washer, quantity: 1, color: blue}
- text: Take the blue washer and move it so that the bottom right corner of the blue washer is touching the top left corner of the green screw.
  steps: []
  ok: false
  refuse: unknown
- text: Place the yellow bolt directly below the orange clip, then slide it to the right.
  steps: []
  ok: false
  refuse: unknown
- text: Slide the red nut to the right until it is in a vertical line with the blue washer. Then slide the red nut down until its bottom edge is just above the blue washer - the two should be close but not quite touching.
  steps: []
  ok: false
  refuse: unknown
- text: Move the blue washer diagonally below and to the left of the green screw.
  steps: []
  ok: false
  refuse: unknown
- text: relocate the green screw off the left of the yellow bolt
  steps: []
  ok: false
  refuse: unknown
- text: Move the yellow bolt above the orange clip.
  steps:
  - action: place
    object: {type: Bolt, quantity: 1, color: yellow}
    destination:
      relation: above
      object: {type: Clip, quantity: 1, color: orange}
- text: Place the top left corner of the orange clip to the bottom right corner of the red nut
  steps: []
  ok: false
  refuse: unknown
- text: the orange clip tops the red nut
  steps: []
  ok: false
  refuse: unknown
- text: Place the red nut above the blue washer.
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: red}
    destination:
      relation: above
      object: {type: Washer, quantity: 1, color: blue}
- text: Put the yellow bolt above the orange clip the same way the orange clip is above the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: The top of the red nut should touch the bottom of the blue washer
  steps: []
  ok: false
  refuse: unknown
- text: Take the yellow bolt and put it above the orange clip and to the left.
  steps: []
  ok: false
  refuse: unknown
- text: the orange clip is placed so that it is even on the top and bottom with the red nut, and even on the left with the blue washer right
  steps: []
  ok: false
  refuse: unknown
- text: Place the red nut directly south of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: Place the blue washer directly south of the green screw.
  steps: []
  ok: false
  refuse: unknown
- text: Move the green screw diagonally below and to the left of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Put the yellow bolt on the same row as the orange clip, to the left and with four intervening empty block spaces.
  steps: []
  ok: false
  refuse: unknown
- text: Slide the red nut right until it is directly above the blue washer, then slide it down until it touches the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: place the green screw right above the yellow bolt
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: above
      object: {type: Bolt, quantity: 1, color: yellow}
- text: Place the yellow bolt directly west of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: move the orange clip so it is in the spot directly left of the red nut
  steps: []
  ok: false
  refuse: unknown
- text: Put the red nut northeast of the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: place the bottom right corner of the blue washer so that it touches the top left corner of the green screw
  steps: []
  ok: false
  refuse: unknown
- text: Place the green screw under the yellow bolt
  steps:
  - action: place
    object: {type: Screw, quantity: 1, color: green}
    destination:
      relation: under
      object: {type: Bolt, quantity: 1, color: yellow}
- text: Move the red nut a relative position of -1 vertical block length with respect to the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: place the green screw to the immediate left of the yellow bolt then slide it one space up
  steps: []
  ok: false
  refuse: unknown
- text: Put the yellow bolt next to the orange clip. the yellow bolt should be on the right of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Put the orange clip under the red nut.
  steps:
  - action: place
    object: {type: Clip, quantity: 1, color: orange}
    destination:
      relation: under
      object: {type: Nut, quantity: 1, color: red}
- text: Move the red nut left until it's in line with the delivery company block.
  steps: []
  ok: false
  refuse: unknown
- text: move the yellow bolt so it is in the middle of the board right of the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Take the orange clip and place it 3 blocks over to the left from the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Move the orange clip a space downwards from the red nut and to the right
  steps: []
  ok: false
  refuse: unknown
- text: Slide the blue washer to the left past the green screw and then down until it is lined up with the yellow bolt, then slide it right until it is directly beside the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Place the green screw flush against the top of the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Put the yellow bolt on the same row as the orange clip, to the left and with six intervening block spaces.
  steps: []
  ok: false
  refuse: unknown
- text: Put the orange clip in the first open space above and to the right of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Position the blue washer so its bottom edge touches the green screw top edge
  steps: []
  ok: false
  refuse: unknown
- text: place the green screw so its lower left corner touches the upper right corner of the yellow bolt
  steps: []
  ok: false
  refuse: unknown
- text: Put the yellow bolt at the left end of the row of blocks with the blocks the orange clip and the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Put the orange clip in the first empty space to the left of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Same move with the red nut to the blue washer as the blue washer to the green screw
  steps: []
  ok: false
  refuse: unknown
- text: Underneath the orange screw, place the green bolt.
  steps:
  - action: place
    object: {type: Bolt, quantity: 1, color: green}
    destination:
      relation: under
      object: {type: Screw, quantity: 1, color: orange}
- text: slide the yellow bolt so that its top edge is aligned with the bottom edge of the orange clip and its right edge is aligned with the right edge of the red nut.
  steps: []
  ok: false
  refuse: unknown
- text: Above the orange clip, place the red nut.
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: red}
    destination:
      relation: above
      object: {type: Clip, quantity: 1, color: orange}
- text: the green screw moves southeast so that it is four spaces below the yellow bolt.
  steps: []
  ok: false
  refuse: unknown
- text: Move the orange clip below the red nut and even with the blue washer.
  steps: []
  ok: false
  refuse: unknown
- text: move the yellow bolt so that that the upper right hand corner of the yellow bolt touches the lower left hand corner of the orange clip
  steps: []
  ok: false
  refuse: unknown
- text: the orange clip Next to the red nut
  steps: []
  ok: false
  refuse: unknown
- text: Move the yellow nut directly left of the green clip.
  steps:
  - action: place
    object: {type: Nut, quantity: 1, color: yellow}
    destination:
      relation: left_of
      object: {type: Clip, quantity: 1, color: green}
- text: Pickup the blue washer an place it so that it is directly above and lined up with the green screw.
  steps: []
  ok: false
  refuse: unknown
- text: Put the green screw to the south-west side of the yellow bolt that they touch each other.
  steps: []
  ok: false
  refuse: unknown
- text: Line the yellow bolt up with the orange clip horizontally.
  steps: []
  ok: false
  refuse: unknown
- text: Slide the orange clip to the position above the red nut.
  steps: []
  ok: false
  refuse: unknown
