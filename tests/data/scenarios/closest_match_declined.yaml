name: closest_match_declined
description: No green screw; the operator declines the proposal; nothing is planned.
scene: experiment1.yaml
steps:
  - run: "pick the green screw"
    mode: answers
    answers: ["no"]
    expect: {status: no_match, targets: []}
