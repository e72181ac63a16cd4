category: addressee
cases:
  - {text: "Yumi could you pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nut for me yumi", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "alright yumi, grab the bolt", actor: YuMi, steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
  - {text: "YuMi — take the washer", actor: YuMi, steps: [{action: pick, object: {type: Washer, quantity: 1}}]}
  - {text: "Yumi, Yumi! pick the screw", actor: YuMi, steps: [{action: pick, object: {type: Screw, quantity: 1}}]}
  - {text: "Robot: pick the nut", actor: Robot, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
