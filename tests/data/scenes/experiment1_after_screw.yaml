# What the robot sees after it picked the screw: the nut and the box, the nut slightly moved.
objects:
  - {type: Nut, color: green, position: [0.362, 0.101, 0.00325], orientation: [0, 0, 0.3], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Box, color: gray, position: [0.44, 0.0, 0.025], dimensions: [0.12, 0.09, 0.05]}
