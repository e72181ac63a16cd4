category: viewpoint
cases:
  - {text: "pick the nut on my left", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the nut on my right", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: right_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the screw to my left", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: left_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the nut on your right", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: right_of, object: {pronoun: you}}}}]}
  - {text: "pick the nut left of the box from my point of view", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {type: Box, quantity: 1}, frame: operator}}}]}
  - {text: "pick the screw to the right of the tray as I see it", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: right_of, object: {type: Tray, quantity: 1}, frame: operator}}}]}
  - {text: "put the nut on my left", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: left_of, object: {pronoun: me}, frame: operator}}]}
  - {text: "pick the clip in front of me", steps: [{action: pick, object: {type: Clip, quantity: 1, relation: {relation: in_front_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the nut behind me", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: behind, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the washer on my left side", steps: [{action: pick, object: {type: Washer, quantity: 1, relation: {relation: left_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the nut to the left of the box, from where I stand", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {type: Box, quantity: 1}, frame: operator}}}]}
  - {text: "pick the nut in front of you", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in_front_of, object: {pronoun: you}}}}]}
  - {text: "pick the nut on the left of the box from my perspective", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {type: Box, quantity: 1}, frame: operator}}}]}
  - {text: "grab the nut on my left hand side", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "put the screw right of the box from my point of view", steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: right_of, object: {type: Box, quantity: 1}, frame: operator}}]}
  - {text: "pick the red clip to my right", steps: [{action: pick, object: {type: Clip, color: red, quantity: 1, relation: {relation: right_of, object: {pronoun: me}, frame: operator}}}]}
  - {text: "pick the nut on your left", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {pronoun: you}}}}]}
