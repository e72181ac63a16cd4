category: destination
cases:
  - {text: "move the nut from the box", steps: [{action: place, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}}]}
  - {text: "put all the nuts into the box except the blue ones", steps: [{action: place, object: {type: Nut, quantity: all, negated: {color: blue}}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "put the nut that is in the box on the tray", steps: [{action: place, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "take the screw out of the box and put it on the tray", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "pick up the nut and the screw and put them in the box", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: pick, object: {type: Screw, quantity: 1}}, {action: place, object: {pronoun: them}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
