robot: YuMi
objects:
  - {type: Screw, color: blue, position: [0.4, -0.1, 0.005], orientation: [0, 0, 0.3]}
