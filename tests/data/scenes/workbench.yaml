# A busier table for relations, quantities and destinations.
objects:
  - {type: Nut, color: green, position: [0.33, 0.15, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: red, position: [0.33, -0.15, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: blue, position: [0.40, 0.05, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Screw, color: blue, position: [0.36, -0.05, 0.0053], dimensions: [0.0267, 0.010, 0.0105]}
  - {type: Screw, color: blue, position: [0.30, 0.02, 0.0053], dimensions: [0.0267, 0.010, 0.0105]}
  - {type: Washer, color: gray, size: small, position: [0.45, 0.22, 0.0008], dimensions: [0.017, 0.017, 0.0016]}
  - {type: Box, color: gray, position: [0.46, -0.15, 0.025], dimensions: [0.12, 0.09, 0.05]}
  - {type: Tray, color: black, position: [0.48, 0.12, 0.005], dimensions: [0.16, 0.12, 0.01]}
