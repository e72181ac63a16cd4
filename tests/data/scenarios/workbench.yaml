name: workbench
description: Relations, quantities, superlatives, negation, destinations and pronouns on a busier table.
scene: workbench.yaml
steps:
  - run: "YuMi, pick the green nut and put it in the box!"
    expect: {status: done, targets: [nut_1, nut_1], actions: [pick_nut, place_in_container], destinations: [null, box_1]}
  - run: "pick all the blue screws"
    expect: {status: done, targets: [screw_1, screw_2]}
  - run: "pick all the nuts"
    expect: {status: done, targets: [nut_1, nut_2, nut_3]}
  - run: "pick the nut that is not blue"
    expect: {status: needs_answer, proposals: [nut_1, nut_2]}
  - run: "pick the nut left of the red nut"
    expect: {status: needs_answer, proposals: [nut_1, nut_3]}
  - run: "pick the nut on my left"
    expect: {status: done, targets: [nut_2]}
  - run: "put the washer on the tray"
    expect: {status: done, targets: [washer_1], destinations: [tray_1], actions: [place_in_container]}
  - run: "pick two screws"
    expect: {status: done, targets: [screw_1, screw_2]}
  - run: "pick three screws"
    expect: {status: needs_answer, question_contains: ["only 2"]}
  - run: "pick the red nut"
    expect: {status: done, targets: [nut_2]}
  - run: "put it in the box"
    expect: {status: done, targets: [nut_2], destinations: [box_1]}
