# The paper's Experiment 3: a part the robot does not know lies beside known ones.
objects:
  - {type: Nut, color: green, position: [0.36, 0.10, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {position: [0.33, -0.12, 0.006], color: orange, shape: irregular, dimensions: [0.028, 0.028, 0.012], label: "orange toothed disc"}
  - {type: Box, color: gray, position: [0.44, 0.0, 0.025], dimensions: [0.12, 0.09, 0.05]}
