category: destination
cases:
  - {text: "put the nut back into the box", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "drop the screw into the bucket", steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "place the nut onto the box next to the tray", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: "on", object: {type: Box, quantity: 1, relation: {relation: next_to, object: {type: Tray, quantity: 1}}}}}]}
  - {text: "put the washers in the bin", steps: [{action: place, object: {type: Washer, quantity: all}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "place every clip on the tray", steps: [{action: place, object: {type: Clip, quantity: all}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "put the nut down next to the screw", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: next_to, object: {type: Screw, quantity: 1}}}]}
  - {text: "move the nut over to the tray", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: to, object: {type: Tray, quantity: 1}}}]}
  - {text: "put the screw that is next to the nut into the box", steps: [{action: place, object: {type: Screw, quantity: 1, relation: {relation: next_to, object: {type: Nut, quantity: 1}}}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "put all nuts from the tray into the box", steps: [{action: place, object: {type: Nut, quantity: all, relation: {relation: in, object: {type: Tray, quantity: 1}}}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "put it back in the box", steps: [{action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "place the bolt in front of the bin", steps: [{action: place, object: {type: Bolt, quantity: 1}, destination: {relation: in_front_of, object: {type: Bin, quantity: 1}}}]}
