category: correction
cases:
  - {text: "no, that's wrong, the blue one", correction: true, steps: [{action: null, object: {type: null, color: blue, quantity: 1}}]}
  - {text: "oops, I meant the bolt", correction: true, steps: [{action: null, object: {type: Bolt, quantity: 1}}]}
  - {text: "not the red one!", correction: true, steps: [{action: null, object: {type: null, quantity: 1, negated: {color: red}}}]}
  - {text: "no, the nut on the left", correction: true, steps: [{action: null, object: {type: Nut, quantity: 1, relation: {relation: left_of, object: {pronoun: you}}}}]}
  - {text: "instead, the washer", correction: true, steps: [{action: null, object: {type: Washer, quantity: 1}}]}
