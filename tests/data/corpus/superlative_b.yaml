category: superlative
cases:
  - {text: "pick the smallest screw on the tray", steps: [{action: pick, object: {type: Screw, quantity: 1, superlative: smallest, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}]}
  - {text: "take the largest of the boxes", steps: [{action: pick, object: {type: Box, quantity: 1, superlative: biggest}}]}
  - {text: "grab the tiniest red nut", steps: [{action: pick, object: {type: Nut, color: red, quantity: 1, superlative: smallest}}]}
  - {text: "pick the biggest one next to the box", steps: [{action: pick, object: {type: null, quantity: 1, superlative: biggest, relation: {relation: next_to, object: {type: Box, quantity: 1}}}}]}
  - {text: "put the largest washer into the smallest box", steps: [{action: place, object: {type: Washer, quantity: 1, superlative: biggest}, destination: {relation: in, object: {type: Box, quantity: 1, superlative: smallest}}}]}
  - {text: "take the biggest clip then put it on the box", steps: [{action: pick, object: {type: Clip, quantity: 1, superlative: biggest}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Box, quantity: 1}}}]}
  - {text: "pick the smallest blue object", steps: [{action: pick, object: {type: PhysicalObject, color: blue, quantity: 1, superlative: smallest}}]}
