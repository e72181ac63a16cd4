name: ambiguous_reference
description: Two red clips - the robot asks which, lists how they differ, and takes the answer.
scene: experiment2.yaml
steps:
  - run: "pick the small clip"
    expect: {status: needs_answer, proposals: [clip_2, clip_3], question_contains: ["blue", "yellow"]}
  - run: "pick the small clip"
    mode: answers
    answers: ["clip_3"]
    expect: {status: done, targets: [clip_3]}
  - run: "pick the small clip"
    mode: answers
    answers: ["2"]
    expect: {status: done, targets: [clip_3]}
