# The paper's Experiment 2: clips of different colours and sizes.
objects:
  - {type: Clip, color: red, size: big, position: [0.35, 0.12, 0.005], dimensions: [0.05, 0.02, 0.01]}
  - {type: Clip, color: blue, size: small, position: [0.35, -0.12, 0.004], dimensions: [0.03, 0.012, 0.008]}
  - {type: Clip, color: yellow, size: small, position: [0.42, 0.0, 0.004], dimensions: [0.03, 0.012, 0.008]}
