category: polite
cases:
  - {text: "would you be so kind as to fetch the washer", steps: [{action: pick, object: {type: Washer, quantity: 1}}]}
  - {text: "I'd like you to please grab the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "could you maybe pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "please could you pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "can you do me a favour and pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "let's pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "it would be great if you could pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "YuMi, would you please move the washer to the bin?", actor: YuMi, steps: [{action: place, object: {type: Washer, quantity: 1}, destination: {relation: to, object: {type: Bin, quantity: 1}}}]}
  - {text: "I need you to move every washer onto the tray", steps: [{action: place, object: {type: Washer, quantity: all}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "perhaps you could grab the bolt", steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
