name: closest_match_accepted
description: No green screw; the operator accepts the closest proposal.
scene: experiment1.yaml
steps:
  - run: "pick the green screw"
    mode: answers
    answers: ["yes"]
    expect: {status: done, targets: [screw_1], actions: [pick_screw]}
