category: viewpoint
cases:
  - {text: "pick the nut that is on my left", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the screw to the left of the nut, seen from me", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: left_of, object: {type: Nut, quantity: 1}, frame: operator}}}]}
  - {text: "put the clip to my right", steps: [{action: place, object: {type: Clip, quantity: 1}, destination: {relation: right_of, object: {pronoun: me}, frame: operator}}]}
  - {text: "pick the nut in front of the box from my point of view", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in_front_of, object: {type: Box, quantity: 1}, frame: operator}}}]}
  - {text: "grab the blue screw on my right hand side", steps: [{action: pick, object: {type: Screw, color: blue, quantity: 1, relation: {relation: right_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the washer left of the bin as seen from me", steps: [{action: pick, object: {type: Washer, quantity: 1, relation: {relation: left_of, object: {type: Bin, quantity: 1}, frame: operator}}}]}
