# Written instructions of the Collaborative Manipulation Corpus (Scalise, Li, Admoni, Rosenthal, Srinivasa, IJRR 2018:
# personalrobotics/collaborative_manipulation_corpus, data/NLICorpusData.csv at 59abf7d; 1,571 instructions crowd-written for
# pictures of blocks on a table; the repository states no licence, the corpus is published for research use). 170 drawn with a
# seeded shuffle (seed 25), taken in that order with none skipped; only the nouns were rewritten to this cell (a green block -> a
# green nut, blue -> screw, yellow -> washer, orange -> clip, purple -> bolt, 'block' alone -> part); everything else as written,
# typos, case and punctuation included. Gold frames written by hand (issue 25) from docs/interfaces.md and docs/language.md before
# the parser was run on any of them.
# The other third of these instructions is in the matching *_hold.yaml file (held back: scored only at the end).
category: round3
source: CMC-written
cases:
- text: grab the orange clip furthest away from you.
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
- text: there is a row of three green nuts with a yeellow underneath. You need to pick up the center green one on this row.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut that is farther away from you.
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
- text: the middle row of green nuts. the green nut that is in the center.
  steps: []
  ok: false
  refuse: unknown
- text: pick up the yellow washer that is touching both a green nut and a yellow washer
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the Green Nut that is completely separated from the three other Green Nuts.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw second from your left.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 2, from: left}
    destination: null
- text: Pick up the orange clip closest to you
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
- text: Pick the yellow washer that is touching the other yellow washer that is directly between the orange and blue screws to your right.
  steps: []
  ok: false
  refuse: unknown
- text: pick the blue screw on your left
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
- text: Pick up the blue screw behind the orange clip.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: behind
        object: {type: Clip, quantity: 1, color: orange}
    destination: null
- text: There is a blue screw on the table that is positioned to your farthest right. Please pick up the yellow washer directly behind, and closest to, that blue screw.
  steps: []
  ok: false
  refuse: unknown
- text: pick up the second blue screw from the left
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 2, from: left}
    destination: null
- text: The one you want will be green but it will be in the middle of the pack in between a blue and a yellow one
  steps: []
  ok: false
  refuse: unknown
- text: I would ask them to pick the part that's to their left.
  steps: []
  ok: false
  refuse: unknown
- text: Look for an orange clip. Pick up the orange clip that is closest to you.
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
- text: Pick up the only green nut on your left side.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      relation:
        relation: left_of
        object: {pronoun: you}
    destination: null
- text: Pick up the green nut that is furthest away from you and in front of two blue screws.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      relation:
        relation: in_front_of
        object: {type: Screw, quantity: 2, color: blue}
      proximity:
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: If you follow from the orange clip in front of you on your right and move forward, you will come to a yellow washer, then another yellow, then yet another yellow. This yellow washer is also touching a blue screw to the right - pick up this yellow washer.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the second yellow washer to your left, the one in the middle of three green nuts and one blue screw.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut that is closest to you
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Pick up the left blue screw that is in the pair of blue screws farthest from you.
  steps: []
  ok: false
  refuse: unknown
- text: I would tell the robot to pick up the orange clip that is group together with other orange clips but is closer to me.
  steps: []
  ok: false
  refuse: unknown
- text: Reach out and grab the blue screw that's next to the tan nut that's closest to you.
  steps: []
  ok: false
  refuse: unknown
- text: Please select the yellow washer next to the blue screw on your right hand side near the center of the table.
  steps: []
  ok: false
  refuse: unknown
- text: raise your right hand in the air,  reach directly across the table and touch the first orange clip that falls under the shadow of your right hand.
  steps: []
  ok: false
  refuse: unknown
- text: Pick the green nut that's on the right side of the screen and is directly between two other green nuts.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is right behind the green nut closest to you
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
          proximity:
            relation: nearest
            object: {pronoun: you}
    destination: null
- text: grab the blue screw that is the second furthest from you.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      proximity:
        relation: furthest
        object: {pronoun: you}
        rank: 2
    destination: null
- text: Pick up the blue screw between 2 other blue screws on the left.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: between
        object:
          type: Screw
          quantity: 2
          color: blue
          relation:
            relation: left_of
            object: {pronoun: you}
          negated: {pronoun: that one}
    destination: null
- text: Narrow search to only green nuts. Look at the left side of the table. Find the green nut that is fourth-closest to the left side of the table. Pick it up.
  steps: []
  ok: false
  refuse: unknown
- text: Please pick up the orange clip that is located on your left and positioned closest to me.
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      relation:
        relation: left_of
        object: {pronoun: you}
      proximity:
        relation: nearest
        object: {pronoun: me}
    destination: null
- text: Look for a green nut. Pick up the green nut furthest from you.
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
- text: pick up the green nut on the top right, under the blue screws
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is the third from your left.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 3, from: left}
    destination: null
- text: Pick up the green nut in the very middle behind the yellow washer
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the fartherest blue screw. It is the one directly flanked by a yellow washer.
  steps: []
  ok: false
  refuse: unknown
- text: There is a part farthest to your right. Grab the one diagonally to the left of it.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut that is further away from you.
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
- text: Pick up the blue screw behind the orange clip
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: behind
        object: {type: Clip, quantity: 1, color: orange}
    destination: null
- text: Pick up the furthest away blue screw.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      proximity:
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: Pick up the furthest away green nut.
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
- text: pick up the middle green nut from the group of 5
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow washer that is closest to the rightmost blue screw.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      proximity:
        relation: nearest
        object:
          type: Screw
          quantity: 1
          color: blue
          ordinal: {rank: 1, from: right}
    destination: null
- text: Take the green nut nearest to you.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Pick up the nearest green nut that is directly northwest of the yellow washer closest to me.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the orange clip that is the furthest away from you on your left.
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      relation:
        relation: left_of
        object: {pronoun: you}
      proximity:
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: Pick up the orange clip that is closest to the left-hand side of the table.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw all the way in the back on the left
  steps: []
  ok: false
  refuse: unknown
- text: There are five parts that are green in close proximity to each other, you can see them starting from your left. Pick up the green nut that is in the middle of the group.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is next to the two green nuts
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: next_to
        object: {type: Nut, quantity: 2, color: green}
    destination: null
- text: grab the left-most orange clip.
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      ordinal: {rank: 1, from: left}
    destination: null
- text: Pick up the green nut located on the northwest corner of the table.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow washer on the right side that has another yellow washer between itself and the orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: pick up the farthest away green nut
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
- text: the furthest green nut from you
  steps: []
  ok: false
  refuse: unknown
- text: Move the second orange clip from the right corner and then pick up the green nut.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut nearest to you.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Pick up the blue cube closest to me on your right.
  steps:
  - action: pick
    object:
      type: null
      quantity: 1
      color: blue
      shape: rectangular
      relation:
        relation: right_of
        object: {pronoun: you}
      proximity:
        relation: nearest
        object: {pronoun: me}
    destination: null
- text: grab the blue screw that is far away in the center.
  steps: []
  ok: false
  refuse: unknown
- text: There are two green blicks placed perfectly next to each other, pick up the green nut on the left.
  steps: []
  ok: false
  refuse: unknown
- text: Of the three orange clips, pick up the one closest to you.
  steps: []
  ok: false
  refuse: unknown
- text: I would tell the robot to pick up the blue screw on the far right that is closet to me at the top of the table. It is the one in the middle
  steps: []
  ok: false
  refuse: unknown
- text: Looking at the arrangement on the table, please pick up the blue screw that is furthest to the right.
  steps: []
  ok: false
  refuse: unknown
- text: Its near the back, just under two blue screws.
  steps: []
  ok: false
  refuse: unknown
- text: blue screw in front of green nut
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is close to me and is towards the middle
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is behind the green nut closest to you.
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
          proximity:
            relation: nearest
            object: {pronoun: you}
    destination: null
- text: the second blue screw from my left
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the second furthest yellow washer on your right.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: right_of
        object: {pronoun: you}
      proximity:
        relation: furthest
        object: {pronoun: you}
        rank: 2
    destination: null
- text: The left most orange clip.
  steps: []
  ok: false
  refuse: unknown
- text: Pick the green nut that is farthest from you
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
- text: pick up the green nut that is closest to you
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Pick up the orange clip that is in the middle of the three orange clips.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow washer that is in between the green and blue screws.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: between
        object: {type: Screw, quantity: 1, color: green}
        second: {type: Screw, quantity: 1, color: blue}
    destination: null
- text: Pick up the green nut to the upper left of the yellow washer that is at  the upper left of the yellow washer to the left of the orange clip at the bottom right of the table
  steps: []
  ok: false
  refuse: unknown
- text: Find the orange clip closest to you. Pick up the yellow washer just behind the yellow washer behind that orange clip.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: behind
        object:
          type: Washer
          quantity: 1
          color: yellow
          relation:
            relation: behind
            object: {pronoun: that one, type: Clip, color: orange}
    destination: null
- text: the closest green nut separated from the rest.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the center blue screw on your left.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the yellow washer that is between the two green nuts
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: between
        object: {type: Nut, quantity: 2, color: green}
    destination: null
- text: the third blue screw from my left
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is the to the right of the leftmost blue screw from your perspective.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw in the exact center of the table closest to you.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut that is next to the two blue screws
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      relation:
        relation: next_to
        object: {type: Screw, quantity: 2, color: blue}
    destination: null
- text: Pick up the blue screw on the left.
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
- text: Pickup the green nut that is closest to you.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: There are 2 orange clips that are touching or are very close together. Pick up the part of those 2 that is closest to you.
  steps: []
  ok: false
  refuse: unknown
- text: There are four yellow washers near the middle of the formation that almost form a crude square - pick up the one that is near the top-left corner of that formation.
  steps: []
  ok: false
  refuse: unknown
- text: pick up the orange clip that is near the top of the table and to the right
  steps: []
  ok: false
  refuse: unknown
- text: Near you in the middle, you see one green, then two blue screws.  Please select blue screw number 1.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the furthest left orange clip.
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      ordinal: {rank: 1, from: left}
    destination: null
- text: Choose the orange clip that is closest to you.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the part most close to you
  steps:
  - action: pick
    object:
      type: Part
      quantity: 1
      proximity:
        relation: nearest
        object: {pronoun: you}
    destination: null
- text: Pick up the green nut that is in the middle of the five green nuts that are on the left side of the table.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the blue screw that is the furthest to the right.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 1, from: right}
    destination: null
- text: Pick up the green nut on your left side that is the farthest away from you.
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
        relation: furthest
        object: {pronoun: you}
    destination: null
- text: Pick up the blue screw that is in between a yellow and an orange clip.
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: between
        object: {type: Clip, quantity: 1, color: yellow}
        second: {type: Clip, quantity: 1, color: orange}
    destination: null
- text: Grab the blue screw that is closer to your side of the table.
  steps: []
  ok: false
  refuse: unknown
- text: I would tell the robot to pick up the orange clip on the far right, first row
  steps: []
  ok: false
  refuse: unknown
- text: There is a small grouping of two green nuts to your left. Pick up the part that is closer to the blue screw next to that group.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the farthest orange clip from you.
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
- text: In front of you, on your left side are two green nuts close together. I want you to pick up the green nut that is right above those two.
  steps: []
  ok: false
  refuse: unknown
- text: Grab the green nut at the very top right above yellow washer.
  steps: []
  ok: false
  refuse: unknown
- text: Pick the yellow washer to the left of the purple bolt furthest to your right.
  steps:
  - action: pick
    object:
      type: Washer
      quantity: 1
      color: yellow
      relation:
        relation: left_of
        object:
          type: Bolt
          quantity: 1
          color: purple
          ordinal: {rank: 1, from: right}
    destination: null
- text: Take the green nut that has a yellow washer behind it.
  steps: []
  ok: false
  refuse: unknown
- text: pick up the green nut that is in the direct center of the table
  steps: []
  ok: false
  refuse: unknown
- text: The box at the utmost top, grab the one immediately to the left of it.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the orange clip one that is nearest you.
  steps: []
  ok: false
  refuse: unknown
- text: Pick up the green nut that is directly behind the farthest yellow washer from you.
  steps:
  - action: pick
    object:
      type: Nut
      quantity: 1
      color: green
      relation:
        relation: behind
        object:
          type: Washer
          quantity: 1
          color: yellow
          proximity:
            relation: furthest
            object: {pronoun: you}
    destination: null
- text: PIck up the orange clip closest to me
  steps:
  - action: pick
    object:
      type: Clip
      quantity: 1
      color: orange
      proximity:
        relation: nearest
        object: {pronoun: me}
    destination: null
- text: Pick up the green nut in the middle of the five green nut on your left.
  steps: []
  ok: false
  refuse: unknown
- text: grab the blue screw that is right in front of the orange clip .
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      relation:
        relation: in_front_of
        object: {type: Clip, quantity: 1, color: orange}
    destination: null
- text: pick up the far right blue screw
  steps:
  - action: pick
    object:
      type: Screw
      quantity: 1
      color: blue
      ordinal: {rank: 1, from: right}
    destination: null
- text: Pick up the first blue screw directly in front of the first green nut closest and centered to you.
  steps: []
  ok: false
  refuse: unknown
