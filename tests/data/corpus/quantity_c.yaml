category: quantity
cases:
  - {text: "pick all five screws", steps: [{action: pick, object: {type: Screw, quantity: 5}}]}
  - {text: "pick every one of the nuts", steps: [{action: pick, object: {type: Nut, quantity: all}}]}
  - {text: "pick the 3 blue clips", steps: [{action: pick, object: {type: Clip, color: blue, quantity: 3}}]}
  - {text: "pick two nuts and three screws", steps: [{action: pick, object: {type: Nut, quantity: 2}}, {action: pick, object: {type: Screw, quantity: 3}}]}
  - {text: "pick each of the washers", steps: [{action: pick, object: {type: Washer, quantity: all}}]}
