name: experiment1
description: The paper's Experiment 1 - pick the screw, then the green nut on the updated scene.
scene: experiment1.yaml
steps:
  - run: "YuMi, pick the screw!"
    expect: {status: done, targets: [screw_1], actions: [pick_screw], skills: [pick]}
  - load: experiment1_after_screw.yaml
    expect: {scene_names: [box_1, nut_1]}
  - run: "YuMi, pick the green nut!"
    expect: {status: done, targets: [nut_1], actions: [pick_nut]}
  - run: "YuMi, pick the screw!"
    expect: {status: no_match, question_contains: ["no screw"]}
