category: garbage
cases:
  - {text: "asdfghjkl", ok: false, unknown: [asdfghjkl]}
  - {text: "...", ok: false}
  - {text: "1234 5678", ok: false}
  - {text: "the", ok: false}
