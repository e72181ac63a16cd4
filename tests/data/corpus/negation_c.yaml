category: negation
cases:
  - {text: "pick all the screws that are not red", steps: [{action: pick, object: {type: Screw, quantity: all, negated: {color: red}}}]}
  - {text: "pick the nut, except the green one", steps: [{action: pick, object: {type: Nut, quantity: 1, negated: {color: green}}}]}
  - {text: "pick all parts but not the bolts", steps: [{action: pick, object: {type: Part, quantity: all, negated: {type: Bolt}}}]}
  - {text: "pick any washer that's not gray", steps: [{action: pick, object: {type: Washer, quantity: 1, negated: {color: gray}}}]}
