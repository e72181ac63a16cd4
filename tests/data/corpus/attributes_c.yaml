category: attributes
cases:
  - {text: "pick the blue, small screw", steps: [{action: pick, object: {type: Screw, color: blue, size: small, quantity: 1}}]}
  - {text: "pick the grey hex bolt", steps: [{action: pick, object: {type: Bolt, color: gray, quantity: 1}}]}
  - {text: "pick the big fat nut", unknown: [fat], steps: [{action: pick, object: {type: Nut, size: big, quantity: 1}}]}
  - {text: "pick the nut that is colored green", steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}]}
  - {text: "pick the nut that looks blue", steps: [{action: pick, object: {type: Nut, color: blue, quantity: 1}}]}
  - {text: "pick the purple cuboid", steps: [{action: pick, object: {type: null, color: purple, shape: rectangular, quantity: 1}}]}
