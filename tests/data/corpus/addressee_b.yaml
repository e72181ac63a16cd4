category: addressee
cases:
  - {text: "yumi, please pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nut yumi please", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "Yumi! Pick the nut!", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "OK robot, grab the screw", actor: Robot, steps: [{action: pick, object: {type: Screw, quantity: 1}}]}
  - {text: "hey there yumi, pick the clip", actor: YuMi, steps: [{action: pick, object: {type: Clip, quantity: 1}}]}
  - {text: "YuMi, can you hear me? pick the nut", actor: YuMi, unknown: [hear], steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "put the blue screw in the box, YuMi", actor: YuMi, steps: [{action: place, object: {type: Screw, color: blue, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "can you put the nut into the box please yumi", actor: YuMi, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
