category: addressee
cases:
  - {text: "YuMi, pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nut, YuMi", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "hey YuMi, pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "YuMi pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "Hey yumi pick up the screw please", actor: YuMi, steps: [{action: pick, object: {type: Screw, quantity: 1}}]}
  - {text: "robot, grab the clip", actor: Robot, steps: [{action: pick, object: {type: Clip, quantity: 1}}]}
  - {text: "IRB 14000, take the washer", actor: YuMi, steps: [{action: pick, object: {type: Washer, quantity: 1}}]}
  - {text: "ok YuMi, now pick the bolt", actor: YuMi, steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
  - {text: "Pick the red clip please, YuMi.", actor: YuMi, steps: [{action: pick, object: {type: Clip, color: red, quantity: 1}}]}
  - {text: "YuMi: place the nut in the bin", actor: YuMi, steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "hi yumi! pick the blue screw.", actor: YuMi, steps: [{action: pick, object: {type: Screw, color: blue, quantity: 1}}]}
  - {text: "YuMi, YuMi, pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "manipulator, pick the box", actor: Robot, steps: [{action: pick, object: {type: Box, quantity: 1}}]}
  - {text: "Grab the small nut, yumi, and put it on the tray", actor: YuMi, steps: [{action: pick, object: {type: Nut, size: small, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "Dear YuMi, could you pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "irb14000 pick the clip", actor: YuMi, steps: [{action: pick, object: {type: Clip, quantity: 1}}]}
  - {text: "take the bolt yumi", actor: YuMi, steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
