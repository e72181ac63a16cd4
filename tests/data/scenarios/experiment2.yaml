name: experiment2
description: The paper's Experiment 2 - the big clip, then the blue clip; closest match for a green one.
scene: experiment2.yaml
steps:
  - run: "YuMi, pick the big clip!"
    expect: {status: done, targets: [clip_1], actions: [pick_clip]}
  - run: "YuMi, pick the blue clip!"
    expect: {status: done, targets: [clip_2], actions: [pick_clip]}
  - run: "YuMi, pick the small clip!"
    expect: {status: needs_answer, question_contains: ["Which clip", "clip_2", "clip_3"], proposals: [clip_2, clip_3]}
  - run: "YuMi, pick the green clip!"
    expect: {status: needs_answer, question_contains: ["no green clip"], proposals: [clip_1, clip_2, clip_3]}
