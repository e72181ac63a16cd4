category: pronoun
cases:
  - {text: "pick it and put it in the bin", steps: [{action: pick, object: {pronoun: it}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "put those in the box", steps: [{action: place, object: {pronoun: them}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "pick them all", steps: [{action: pick, object: {pronoun: them}}]}
  - {text: "pick up the one on the tray", steps: [{action: pick, object: {type: null, quantity: 1, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}]}
  - {text: "move that to the tray", steps: [{action: place, object: {pronoun: that one}, destination: {relation: to, object: {type: Tray, quantity: 1}}}]}
  - {text: "put this in the box", steps: [{action: place, object: {pronoun: that one}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "grab it again", steps: [{action: pick, object: {pronoun: it}}]}
  - {text: "pick the other nut", steps: [{action: pick, object: {type: Nut, quantity: 1, negated: {pronoun: that one}}}]}
  - {text: "pick another screw", steps: [{action: pick, object: {type: Screw, quantity: 1, negated: {pronoun: that one}}}]}
