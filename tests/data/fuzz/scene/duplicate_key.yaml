objects:
  - type: Nut
    position: [0.4, 0, 0]
    type: Screw
