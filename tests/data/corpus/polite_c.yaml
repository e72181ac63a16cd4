category: polite
cases:
  - {text: "Would it be possible to pick the nut?", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "Can I ask you to grab the clip?", steps: [{action: pick, object: {type: Clip, quantity: 1}}]}
  - {text: "please be careful and pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "please pick the nut for me, thank you", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "go pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
