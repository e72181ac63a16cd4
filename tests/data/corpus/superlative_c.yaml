category: superlative
cases:
  - {text: "pick the nut that is the smallest", steps: [{action: pick, object: {type: Nut, quantity: 1, superlative: smallest}}]}
  - {text: "pick the biggest nut in the box", steps: [{action: pick, object: {type: Nut, quantity: 1, superlative: biggest, relation: {relation: in, object: {type: Box, quantity: 1}}}}]}
  - {text: "pick the tiniest one", steps: [{action: pick, object: {type: null, quantity: 1, superlative: smallest}}]}
  - {text: "grab the largest red one", steps: [{action: pick, object: {type: null, color: red, quantity: 1, superlative: biggest}}]}
