category: spelling
cases:
  - {text: "graab the clip", steps: [{action: pick, object: {type: Clip, quantity: 1}}]}
  - {text: "pick teh smal bleu nut", steps: [{action: pick, object: {type: Nut, color: blue, size: small, quantity: 1}}]}
  - {text: "pick the scrwe", steps: [{action: pick, object: {type: Screw, quantity: 1}}]}
  - {text: "pick the yelloe clip", steps: [{action: pick, object: {type: Clip, color: yellow, quantity: 1}}]}
  - {text: "place the nut in teh box", steps: [{action: place, object: {type: Nut, quantity: 1}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "pick the wasehr", steps: [{action: pick, object: {type: Washer, quantity: 1}}]}
  - {text: "pick the boltt", steps: [{action: pick, object: {type: Bolt, quantity: 1}}]}
  - {text: "pick the biggset nut", steps: [{action: pick, object: {type: Nut, quantity: 1, superlative: biggest}}]}
  - {text: "pick the gery washer", steps: [{action: pick, object: {type: Washer, color: gray, quantity: 1}}]}
