name: unknown_object_known_type
description: The operator says the unknown (irregular) object is a washer; it becomes one, ring-shaped like every washer, and is picked with the washer's action.
scene: experiment3.yaml
steps:
  - run: "pick the new object"
    mode: answers
    answers: ["it is a washer"]
    expect:
      status: done
      targets: [new_obj_1]
      actions: [pick_washer]
      learned_contains: ["new_obj_1 is now a Washer; its shape is now ring"]
      scene_types: {new_obj_1: Washer}
