name: missing_action
description: No action lets YuMi pick a box - refused with the closest actions; linked when the operator says so.
scene: experiment1.yaml
steps:
  - run: "pick the box"
    expect: {status: refused, question_contains: ["No action lets YuMi pick a box"]}
  - run: "pick the box"
    mode: answers
    answers: ["none"]
    expect: {status: refused, targets: []}
  - run: "pick the box"
    mode: answers
    answers: ["pick_clip"]
    expect: {status: done, targets: [box_1], actions: [pick_box]}
