name: unknown_word
description: A noun the memory does not know is asked about, and can be taught as a synonym.
scene: experiment1.yaml
steps:
  - run: "pick the gizmo"
    expect: {status: unknown_concept, question_contains: ["gizmo"]}
  - run: "pick the gizmo"
    mode: answers
    answers: ["screw"]
    expect: {status: done, targets: [screw_1], learned_contains: ["'gizmo' now means Screw"]}
  - restart: true
  - run: "pick the gizmo"
    expect: {status: done, targets: [screw_1]}
