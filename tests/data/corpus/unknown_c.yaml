category: unknown
cases:
  - {text: "pick the sprocket next to the gear", unknown: [sprocket, gear], steps: [{action: pick, object: {type: null, quantity: 1, relation: {relation: next_to, object: {type: null, quantity: 1}}}}]}
  - {text: "pick three sprockets", unknown: [sprocket], steps: [{action: pick, object: {type: null, quantity: 3}}]}
  - {text: "pick the cogwheel", unknown: [cogwheel], steps: [{action: pick, object: {type: null, quantity: 1}}]}
  - {text: "inspect the nut", ok: false, unknown: [inspect]}
  - {text: "pick the nut from the conveyor", unknown: [conveyor], steps: [{action: pick, object: {type: Nut, quantity: 1, relation: {relation: in, object: {type: null, quantity: 1}}}}]}
