category: relation
cases:
  - {text: "pick the nut closest to the box", steps: [{action: pick, object: {type: Nut, quantity: 1, proximity: {relation: nearest, object: {type: Box, quantity: 1}}}}]}
  - {text: "grab the screw nearest the tray", steps: [{action: pick, object: {type: Screw, quantity: 1, proximity: {relation: nearest, object: {type: Tray, quantity: 1}}}}]}
  - {text: "pick the washer nearest to the red clip", steps: [{action: pick, object: {type: Washer, quantity: 1, proximity: {relation: nearest, object: {type: Clip, color: red, quantity: 1}}}}]}
