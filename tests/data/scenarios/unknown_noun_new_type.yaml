name: unknown_noun_new_type
description: An unknown noun is taught as a new type, identified with an unknown object, linked to a skill; an unknown object said to be a known type takes that type's fixed values.
scene: experiment3.yaml
steps:
  - run: "pick the orange sprocket"
    mode: answers
    answers: ["a sprocket is a part", "new_obj_1", "pick_nut"]
    expect:
      status: done
      targets: [new_obj_1]
      actions: [pick_sprocket]
      learned_contains: ["new type Sprocket", "new_obj_1 is now a Sprocket", "new action pick_sprocket"]
      scene_types: {new_obj_1: Sprocket}
  - load: experiment3.yaml
    expect: {scene_types: {new_obj_1: Sprocket}}
