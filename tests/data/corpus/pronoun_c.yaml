category: pronoun
cases:
  - {text: "put it there", steps: [{action: place, object: {pronoun: it}}]}
  - {text: "pick it from the box", steps: [{action: pick, object: {pronoun: it}}]}
  - {text: "grab this red screw", steps: [{action: pick, object: {pronoun: that one, color: red, type: Screw}}]}
  - {text: "put these on the tray", steps: [{action: place, object: {pronoun: them}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
