category: formatting
cases:
  - {text: "pick the nut,put it in the box", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "PICK   UP  THE   SMALL   WASHER!!", steps: [{action: pick, object: {type: Washer, size: small, quantity: 1}}]}
  - {text: "pick the nut!!! then put it in the box", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "Pick the nut; then place it on the tray.", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "pick the nut... and put it in the box", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "pick the nut -- then put it in the box", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "pick the 'green' nut", steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}]}
  - {text: "pick the “green” nut.", steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}]}
  - {text: "YuMi… pick the nut", actor: YuMi, steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "  \t pick   THE nut\t\t", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
