category: spelling
cases:
  - {text: "pikc up teh bleu srcew", steps: [{action: pick, object: {type: Screw, color: blue, quantity: 1}}]}
  - {text: "plase pick the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the gren nut nxt to the box", steps: [{action: pick, object: {type: Nut, color: green, quantity: 1, relation: {relation: next_to, object: {type: Box, quantity: 1}}}}]}
  - {text: "YuMi pls grab teh big clip", actor: YuMi, steps: [{action: pick, object: {type: Clip, size: big, quantity: 1}}]}
  - {text: "pick the grren nut", steps: [{action: pick, object: {type: Nut, color: green, quantity: 1}}]}
  - {text: "pick the blue scrw", steps: [{action: pick, object: {type: Screw, color: blue, quantity: 1}}]}
  - {text: "pcik the nut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "pick the nuut", steps: [{action: pick, object: {type: Nut, quantity: 1}}]}
  - {text: "put the wahser inot the bin", steps: [{action: place, object: {type: Washer, quantity: 1}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "grab the smallets nut", steps: [{action: pick, object: {type: Nut, quantity: 1, superlative: smallest}}]}
  - {text: "pick the nut and plce it on the tary", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
