name: experiment3_learning
description: The paper's Experiment 3 - an unknown object is learned as a new type, linked to an existing skill, kept after a restart.
scene: experiment3.yaml
steps:
  - run: "YuMi, pick the new object!"
    expect: {status: unknown_concept, question_contains: ["new_obj_1", "orange", "irregular"]}
  - run: "YuMi, pick the new object!"
    mode: answers
    answers: ["sprocket is a part", "pick_nut"]
    expect:
      status: done
      targets: [new_obj_1]
      actions: [pick_sprocket]
      learned_contains: ["new type Sprocket", "new_obj_1 is now a Sprocket", "new action pick_sprocket"]
      scene_types: {new_obj_1: Sprocket}
  - restart: true
  - run: "pick the orange sprocket"
    expect: {status: done, targets: [new_obj_1], actions: [pick_sprocket]}
  - load: experiment3.yaml
    expect: {scene_types: {new_obj_1: Sprocket}}
