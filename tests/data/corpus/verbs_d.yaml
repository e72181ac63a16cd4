category: verbs
cases:
  - {text: "pick the nut with your left hand", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "grab the screw using the right arm and put it in the box", steps: [{action: pick, object: {type: Screw, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "put the nut back in place", steps: [{action: place, object: {type: Nut, quantity: 1}}]}
