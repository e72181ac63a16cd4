category: formatting
cases:
  - {text: "pick-the-nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "PiCk ThE gReEn NuT", steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}]}
  - {text: "pick the nut\r\n", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nut!!!!!!!!!!", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "¡pick the nut!", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nut (please)", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
