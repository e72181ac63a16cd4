# Written instructions of the Collaborative Manipulation Corpus (Scalise, Li, Admoni, Rosenthal, Srinivasa, IJRR 2018:
# personalrobotics/collaborative_manipulation_corpus, data/NLICorpusData.csv at 59abf7d; 1,571 instructions crowd-written for
# pictures of blocks on a table; the repository states no licence, the corpus is published for research use). 170 drawn with a
# seeded shuffle (seed 25), taken in that order with none skipped; only the nouns were rewritten to this cell (a green block -> a
# green nut, blue -> screw, yellow -> washer, orange -> clip, purple -> bolt, 'block' alone -> part); everything else as written,
# typos, case and punctuation included. Gold frames written by hand (issue 25) from docs/interfaces.md and docs/language.md before
# the parser was run on any of them.
# This is the held-back third (seeded shuffle, seed 2525, before anything was run): scored only at the end.
category: heldback3
source: CMC-written
cases:
- text: There are two yellow washers in front of an orange clip, but below a blue screw. Pick up the yellow washer that is closest to the blue screw.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the left-most green nut from your perspective.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      ordinal: {rank: 1, from: left}
    destination: null
- text: On the left side, pick up the yellow washer that is in-between the green and yellow washer
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: between
        object: {type: Washer, quantity: 1, color: green}
        second: {type: Washer, quantity: 1, color: yellow}
      relations:
      - relation: left_of
        object: {pronoun: you}
    destination: null
- text: Pick up the Orange Clip which is farthest away from the rest of the parts.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw closest to you
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Look at the orange clips which are on the table.  Please pick up the orange clip which is below and to the right of the left most yellow washer.
  steps: []
  ok: false
  refuse: unknown
- text: grab the orange clip that is right above the furthest most orange clip on the left.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw on the right.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: right_of
        object: {pronoun: you}
    destination: null
- text: The part is on the left side of the table. It is the one closest to the left corner.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut in the middle of the table.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the furthest green nut.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      proximity:
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: Pick up the green nut in the center next to the blue screw
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the part in the center
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw second from your right.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 2, from: right}
    destination: null
- text: Pick up the blue screw on the left side
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: left_of
        object: {pronoun: you}
    destination: null
- text: pick up the next to the farthest blue screw
  steps: []
  ok: false
  refuse: unknown
- text: Of the two purple bolts closest to me, pick up the one that is closest to you.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the orange clip that is in between the yellow and orange clips on your far right hand side.
  steps: []
  ok: false
  refuse: unknown
- text: Pick the farthest orange clip from you.
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      proximity:
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: Pick up the yellow washer that is in between two green nuts and above the blue screw.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: between
        object: {type: Nut, quantity: 2, color: green}
      relations:
      - relation: above
        object: {type: Screw, quantity: 1, color: blue}
    destination: null
- text: pick up the green nut that is in the middle of 2 pairs of green nuts
  steps: []
  ok: false
  refuse: unknown
- text: Find the two yellow washers that are in between two blue screws. Of those two yellow washers, pick up the one on your right.
  steps: []
  ok: false
  refuse: unknown
- text: Pick the orange clip that is closest to you
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Pick the yellow washer that is two parts behind the orange clip on your far right.
  steps: []
  ok: false
  refuse: unknown
- text: Looking to your direct left of the parts, you see a blue screw. Then two more blue screws. Please select blue screw of these that is the furtherest away from you
  steps: []
  ok: false
  refuse: unknown
- text: Grab the left-most blue screw.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 1, from: left}
    destination: null
- text: Directly in front of you is a yellow washer. Pick up the next yellow washer you see, the one right in front of the first.
  steps: []
  ok: false
  refuse: unknown
- text: Raise your right hand in the air, slide it towards your left,  towards the center of your chest area, reach directly across the table and touch the first blue screw that is directly adjacent to the green nut.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the last row orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: the orange clip that is the furthest from you
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow washer that is closest to a green nut.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      proximity:
        relation: nearest
        object: {type: Nut, quantity: 1, color: green}
    destination: null
- text: Directly in front of you is an orange clip between a yellow and blue screw. Please pick up that orange clip, which is above the yellow washer in front of you.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the orange clip that is second from the right.
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      ordinal: {rank: 2, from: right}
    destination: null
- text: Pick up the orange clip that is to the bottom left of the furthest right blue screw
  steps: []
  ok: false
  refuse: unknown
- text: pick up the yellow cube that is furthest away from you.
  steps:
  - action: pick
    object:
      type: null
      quantity: 1
      color: yellow
      shape: rectangular
      proximity:
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: Raise your left hand in the air, slide it to your right, towards the center of your chest area reach directly across the table, and touch the blue screw that is towards the end of the other side of the table, just in front  of and beside the orange and green nut respectively.
  steps: []
  ok: false
  refuse: unknown
- text: There is a part in the towards the  front of the pile. Lift your left hand and put it over the table. i will guide you as to what direction and when to pick up the part.it is the second part in.
  steps: []
  ok: false
  refuse: unknown
- text: Take the blue screw right behind the green nut that is directly in front of you.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: behind
        object:
          type: Nut
          quantity: 1
          color: green
          relation:
            relation: in_front_of
            object: {pronoun: you}
    destination: null
- text: On the right side, count 3 parts ahead of the one closest to you
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the Blue Screw that is directly in front of a green nut.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: in_front_of
        object: {type: Nut, quantity: 1, color: green}
    destination: null
- text: Grab blue screw furthest to the left right above yellow washer.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 1, from: left}
      relation:
        relation: above
        object: {type: Washer, quantity: 1, color: yellow}
    destination: null
- text: Please pick up the green nut on your left hand side that is closer to you.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      relation:
        relation: left_of
        object: {pronoun: you}
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Look for a blue screw. Pick up the blue screw that is the second furthest to the right.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 2, from: right}
    destination: null
- text: Pick up the leftmost green nut.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      ordinal: {rank: 1, from: left}
    destination: null
- text: Please pick up the blue screw that is closest to me on your right.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: right_of
        object: {pronoun: you}
      proximity:
        relation: nearest
        object: {pronoun: me}
    destination: null
- text: On your right side there is a blue screw sitting next to a yellow. No other parts are touching them. Pick up this blue screw.
  steps: []
  ok: false
  refuse: unknown
- text: To the right is one orange clip, then 2 yellow washers. Pick the 2nd yellow washer.
  steps: []
  ok: false
  refuse: unknown
- text: the blue screw furthest to your right
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow washer
  steps:
  - action: pick
    object: {type: Washer, quantity: 1, color: yellow}
    destination: null
- text: Grab the leftmost green nut.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      ordinal: {rank: 1, from: left}
    destination: null
- text: Pick up the blue screw to your right.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: right_of
        object: {pronoun: you}
    destination: null
- text: Pick up the blue screw that is behind the orange clip and next to the yellow washer.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: behind
        object: {type: Clip, quantity: 1, color: orange}
      relations:
      - relation: next_to
        object: {type: Washer, quantity: 1, color: yellow}
    destination: null
- text: Pick up the orange clip that is closest to me, and separated from the rest of the parts.
  steps: []
  ok: false
  refuse: unknown
- text: yellow washer in the back surrounded by orange clips
  steps: []
  ok: false
  refuse: unknown
- text: I would ask them to pick up the part in front of them to their top left corner.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the middle blue screw closest to you.
  steps: []
  ok: false
  refuse: unknown
