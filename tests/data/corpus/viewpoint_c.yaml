category: viewpoint
cases:
  - {text: "pick the nut to the left of the box from your point of view", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {type: Box, quantity: 1}}}}]}
  - {text: "put the nut on the left side of the tray, from my point of view", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: left_of, object: {type: Tray, quantity: 1}, frame: operator}}]}
