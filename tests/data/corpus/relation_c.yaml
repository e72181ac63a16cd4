category: relation
cases:
  - {text: "pick the nut to the right of the red clip", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: right_of, object: {type: Clip, color: red, quantity: 1}}}}]}
  - {text: "pick the nut that is in front of the box", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in_front_of, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the screw lying next to the bin", steps: [{action: pick, object: {type: Screw, quantity: 1, relation: {relation: next_to, object: {type: Bin, quantity: 1}}}}]}
  - {text: "pick the nut on the left of the screw next to the box", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {type: Screw, quantity: 1, relation: {relation: next_to, object: {type: Box, quantity: 1}}}}}}]}
  - {text: "pick the washer which is close to the tray", steps: [{action: pick, object: {type: Washer, quantity: 1, relation: {relation: next_to, object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick the bolt beside the green nut", steps: [{action: pick, object: {type: Bolt, quantity: 1, relation: {relation: next_to, object: {type: Nut, color: green, quantity: 1}}}}]}
  - {text: "pick the nut inside of the box", steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: Box, quantity: 1}}}}]}
