category: verbs
cases:
  - {text: "take out the screw", steps: [{action: pick, object: {type: Screw, quantity: 1}}]}
  - {text: "put away the nut", steps: [{action: place, object: {type: Nut, quantity: 1}}]}
  - {text: "place the nut", steps: [{action: place, object: {type: Nut, quantity: 1}}]}
  - {text: "get me the washer", steps: [{action: place, object: {type: Washer, quantity: 1}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: "hey yumi grab me a nut", actor: YuMi, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: "insert the bolt in the box", steps: [{action: place, object: {type: Bolt, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "set it down on the tray", steps: [{action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "hand the blue screw over to me", steps: [{action: place, object: {type: Screw, color: blue, quantity: 1}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: "give me all the clips", steps: [{action: place, object: {type: Clip, quantity: all}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: "collect all the washers", steps: [{action: pick, object: {type: Washer, quantity: all}}]}
