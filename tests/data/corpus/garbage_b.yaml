category: garbage
cases:
  - {text: "what is this", ok: false}
  - {text: "pick", ok: false, steps: []}
  - {text: "nut nut nut", ok: false}
  - {text: "go", ok: false}
  - {text: "%%%%", ok: false}
  - {text: "null", ok: false, unknown: ["null"]}
  - {text: "DROP DATABASE semmem;", unknown: [database, semmem], steps: [{action: place, object: {type: null, quantity: 1}}]}
  - {text: "javascript:alert(1)", ok: false, unknown: [javascript, alert]}
  - {text: "../../etc/passwd", ok: false, unknown: [etc, passwd]}
