objects:
  - {type: Nut, position: [.inf, 0, 0]}
