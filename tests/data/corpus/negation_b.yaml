category: negation
cases:
  - {text: "pick a screw that is not black", steps: [{action: pick, object: {type: Screw, quantity: 1, negated: {color: black}}}]}
  - {text: "pick the nuts, but not the green ones", steps: [{action: pick, object: {type: Nut, quantity: all, negated: {color: green}}}]}
  - {text: "take every part except the boxes", steps: [{action: pick, object: {type: Part, quantity: all, negated: {type: Box}}}]}
  - {text: "pick the clip that isn't big", steps: [{action: pick, object: {type: Clip, quantity: 1, negated: {size: big}}}]}
  - {text: "pick all washers except the small gray ones", steps: [{action: pick, object: {type: Washer, quantity: all, negated: {color: gray, size: small}}}]}
  - {text: "pick the nut which is not green and put it in the box", steps: [{action: pick, object: {type: Nut, quantity: 1, negated: {color: green}}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "pick the screws that are not blue and put them in the bin", steps: [{action: pick, object: {type: Screw, quantity: all, negated: {color: blue}}}, {action: place, object: {pronoun: them}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "grab any clip except the red one", steps: [{action: pick, object: {type: Clip, quantity: 1, negated: {color: red}}}]}
