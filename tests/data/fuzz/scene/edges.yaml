objects:
  - {type: Nut, position: [-0.2, 0.8, 0.6], orientation: [6.2832, -6.2832, 0], confidence: 1.0}
  - {type: Nut, position: [1.0, -0.8, -0.05], dimensions: [1.0, 1.0, 1.0], confidence: 0.0}
