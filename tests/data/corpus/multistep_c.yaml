category: multistep
cases:
  - {text: "pick the nut and put it in the box, and then pick the screw and put it on the tray", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}, {action: pick, object: {type: Screw, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "grab the bolt and then drop it into the bin", steps: [{action: pick, object: {type: Bolt, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Bin, quantity: 1}}}]}
  - {text: "pick the nut then put it down", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}}]}
  - {text: "take the nut, put it on the tray", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: "on", object: {type: Tray, quantity: 1}}}]}
  - {text: "pick the washer. Place it in the box.", steps: [{action: pick, object: {type: Washer, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "pick the clip and hand it to me", steps: [{action: pick, object: {type: Clip, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: to, object: {pronoun: me}}}]}
  - {text: "pick the nut, then the screw, then the bolt", steps: [{action: pick, object: {type: Nut, quantity: 1}}, {action: pick, object: {type: Screw, quantity: 1}}, {action: pick, object: {type: Bolt, quantity: 1}}]}
  - {text: "first grab the clip and afterwards put it into the box", steps: [{action: pick, object: {type: Clip, quantity: 1}}, {action: place, object: {pronoun: it}, destination: {relation: in, object: {type: Box, quantity: 1}}}]}
