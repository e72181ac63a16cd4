category: attributes
cases:
  - {text: "pick the blue cylinder", steps: [{action: pick, object: {type: null, color: blue, shape: cylindrical, quantity: 1}}]}
  - {text: "pick the hexagonal small red nut", steps: [{action: pick, object: {type: Nut, color: red, size: small, shape: hexagonal, quantity: 1}}]}
  - {text: "pick the dark washer", steps: [{action: pick, object: {type: Washer, color: black, quantity: 1}}]}
  - {text: "grab the workpiece", steps: [{action: pick, object: {type: Part, quantity: 1}}]}
  - {text: "grab the component", steps: [{action: pick, object: {type: Part, quantity: 1}}]}
  - {text: "pick the M8 nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the flat washer", steps: [{action: pick, object: {type: Washer, quantity: 1}}]}
  - {text: "pick the gray case", steps: [{action: pick, object: {type: Box, color: gray, quantity: 1}}]}
  - {text: "pick the clip which is yellow and big", steps: [{action: pick, object: {type: Clip, color: yellow, size: big, quantity: 1}}]}
  - {text: "pick the white ball", steps: [{action: pick, object: {type: null, color: white, shape: spherical, quantity: 1}}]}
  - {text: "grab the small round black washer", steps: [{action: pick, object: {type: Washer, color: black, size: small, shape: cylindrical, quantity: 1}}]}
