category: quantity
cases:
  - {text: "pick a pair of washers", steps: [{action: pick, object: {type: Washer, quantity: 2}}]}
  - {text: "pick a single nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "grab all three clips", steps: [{action: pick, object: {type: Clip, quantity: 3}}]}
  - {text: "pick 4 of the nuts", steps: [{action: pick, object: {type: Nut, quantity: 4}}]}
  - {text: "pick every object on the tray", steps: [{action: pick, object: {type: PhysicalObject, quantity: all, relation: {relation: "on", object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick both of the screws", steps: [{action: pick, object: {type: Screw, quantity: 2}}]}
  - {text: "pick any of the clips", steps: [{action: pick, object: {type: Clip, quantity: 1}}]}
  - {text: "pick 20 screws", steps: [{action: pick, object: {type: Screw, quantity: 20}}]}
  - {text: "pick up the three small nuts", steps: [{action: pick, object: {type: Nut, size: small, quantity: 3}}]}
  - {text: "move the nuts and the screws into the bin", steps: [{action: place, object: {type: Nut, quantity: all}, destination: {relation: in, object: {type: Bin, quantity: 1}}}, {action: place, object: {type: Screw, quantity: all}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
