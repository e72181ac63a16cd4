# The paper's Experiment 1 table: a green nut, a blue screw, a gray box, and a YuMi.
robot: YuMi
objects:
  - {type: Nut, color: green, position: [0.36, 0.10, 0.00325], orientation: [0, 0, 0.3], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Screw, color: blue, position: [0.36, -0.10, 0.0053], orientation: [0, 0, -0.4], dimensions: [0.0267, 0.010, 0.0105]}
  - {type: Box, color: gray, position: [0.44, 0.0, 0.025], dimensions: [0.12, 0.09, 0.05]}
