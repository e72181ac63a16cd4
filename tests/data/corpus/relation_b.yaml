category: relation
cases:
  - {text: "pick the nut sitting next to the box", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: next_to, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the nut located behind the tray", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: behind, object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick the washer lying on the tray", steps: [{action: pick, object: {type: Washer, quantity: 1, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick the screw at the back of the box", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: behind, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the clip near the nut on the tray", steps: [{action: pick, object: {type: Clip, quantity: 1, relation: {relation: next_to, object: {type: Nut, quantity: 1, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}}}]}
  - {text: "pick the screw which is behind the box", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: behind, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the nut right next to the box", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: next_to, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the nut from the tray", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Tray, quantity: 1}}}}]}
  - {text: "grab the nut that is left of the screw", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {type: Screw, quantity: 1}}}}]}
  - {text: "Please take the red clip off the tray", steps: [{action: pick, object: {type: Clip, color: red, quantity: 1, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick the one next to the box", steps: [{action: pick, object: {type: null, quantity: 1, relation: {relation: next_to, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the one on the right", steps: [{action: pick, object: {type: null, quantity: 1, relation: {relation: right_of, object: {pronoun: you}}}}]}
  - {text: "pick every nut on the tray", steps: [{action: pick, object: {type: Nut, quantity: all, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick the nut on the right side", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: right_of, object: {pronoun: you}}}}]}
