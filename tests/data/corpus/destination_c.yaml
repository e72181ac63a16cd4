category: destination
cases:
  - {text: "put the nut in the box on the left", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1, relation: {relation: left_of, object: {pronoun: you}}}}}]}
  - {text: "place the clip right next to the bolt", steps: [{action: place, object: {type: Clip, quantity: 1}, destination: {relation: next_to, object: {type: Bolt, quantity: 1}}}]}
  - {text: "put all of them in the bin", steps: [{action: place, object: {pronoun: them}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "move it into the tray", steps: [{action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Tray, quantity: 1}}}]}
  - {text: "put the nut on top of the box", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: "on", object: {type: Box, quantity: 1}}}]}
  - {text: "move the washer from the tray to the bin", steps: [{action: place, object: {type: Washer, quantity: 1, relation: {relation: in, object: {type: Tray, quantity: 1}}}, destination: {relation: to, object: {type: Bin, quantity: 1}}}]}
  - {text: "put the screw to the right of the nut", steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: right_of, object: {type: Nut, quantity: 1}}}]}
