category: paper
cases:
  - {text: "YuMi, pick the screw!", actor: YuMi, steps: [{action: pick, object: {type: Screw, quantity: 1}}]}
  - {text: "YuMi, pick the green nut!", actor: YuMi, steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}]}
  - {text: "YuMi, pick the big clip!", actor: YuMi, steps: [{action: pick, object: {type: Clip, size: big, quantity: 1}}]}
  - {text: "YuMi, pick the blue clip!", actor: YuMi, steps: [{action: pick, object: {type: Clip, color: blue, quantity: 1}}]}
  - {text: "YuMi, pick the new object!", actor: YuMi, steps: [{action: pick, object: {type: NewObject, quantity: 1}}]}
  - {text: "YuMi, pick the green nut and put it in the box!", actor: YuMi, steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "YuMi, pick the nut!", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "YuMi, pick the blue screw!", actor: YuMi, steps: [{action: pick, object: {type: Screw, color: blue, quantity: 1}}]}
  - {text: "YuMi, pick the gray box!", actor: YuMi, steps: [{action: pick, object: {type: Box, color: gray, quantity: 1}}]}
  - {text: "YuMi, pick the small clip!", actor: YuMi, steps: [{action: pick, object: {type: Clip, size: small, quantity: 1}}]}
  - {text: "YuMi, pick the unknown object!", actor: YuMi, steps: [{action: pick, object: {type: NewObject, quantity: 1}}]}
  - {text: "YuMi, pick the unrecognised object!", actor: YuMi, steps: [{action: pick, object: {type: NewObject, quantity: 1}}]}
  - {text: "YuMi, place the screw in the box!", actor: YuMi, steps: [{action: place, object: {type: Screw, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "YuMi, pick the washer!", actor: YuMi, steps: [{action: pick, object: {type: Washer, quantity: 1}}]}
  - {text: "YuMi, pick the red clip!", actor: YuMi, steps: [{action: pick, object: {type: Clip, color: red, quantity: 1}}]}
  - {text: "YuMi, pick the bolt!", actor: YuMi, steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
