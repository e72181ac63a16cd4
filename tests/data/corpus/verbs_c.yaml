category: verbs
cases:
  - {text: "take away the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "lift up the bolt", steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
  - {text: "set down the clip on the tray", steps: [{action: place, object: {type: Clip, quantity: 1}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "place the screw down", steps: [{action: place, object: {type: Screw, quantity: 1}}]}
  - {text: "put the nut inside the box", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "bring the nut over here", steps: [{action: place, object: {type: Nut, quantity: 1}}]}
  - {text: "move the screw onto the box", steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: "on", object: {type: Box, quantity: 1}}}]}
