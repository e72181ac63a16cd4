category: correction
cases:
  - {text: "no, the one on the right", correction: true, steps: [{action: null, object: {type: null, quantity: 1, relation: {relation: right_of, object: {pronoun: you}}}}]}
  - {text: "wrong one, I meant the blue clip", correction: true, steps: [{action: null, object: {type: Clip, color: blue, quantity: 1}}]}
  - {text: "not the big one, the small one", correction: true, steps: [{action: null, object: {type: null, size: small, quantity: 1, negated: {size: big}}}]}
  - {text: "no not that one the green one", correction: true, steps: [{action: null, object: {type: null, color: green, quantity: 1, negated: {pronoun: that one}}}]}
  - {text: "actually, the red screw", correction: true, steps: [{action: null, object: {type: Screw, color: red, quantity: 1}}]}
  - {text: "not the screw", correction: true, steps: [{action: null, object: {type: null, quantity: 1, negated: {type: Screw}}}]}
  - {text: "I said the yellow one", correction: true, steps: [{action: null, object: {type: null, color: yellow, quantity: 1}}]}
  - {text: "no, the other one", correction: true, steps: [{action: null, object: {type: null, quantity: 1, negated: {pronoun: that one}}}]}
  - {text: "not the nut, the bolt", correction: true, steps: [{action: null, object: {type: Bolt, quantity: 1, negated: {type: Nut}}}]}
