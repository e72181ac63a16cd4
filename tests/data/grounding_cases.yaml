# Grounding cases on tests/data/scenes/workbench.yaml, planning only. Each case: the
# instruction, optionally the objects referred to before ("previous"), and the expected plan
# (targets, destinations) or the question a person would ask (ask: kind; among: the objects
# an ambiguity question offers).
# The table: nut_1 green (0.33, 0.15), nut_2 red (0.33, -0.15), nut_3 blue (0.40, 0.05),
# screw_1 blue (0.36, -0.05), screw_2 blue (0.30, 0.02), washer_1 gray (0.45, 0.22),
# box_1 gray (0.46, -0.15), tray_1 black (0.48, 0.12); y is the robot's left.
scene: workbench.yaml
cases:
  - {text: "pick the green nut", targets: [nut_1]}
  - {text: "YuMi, could you please grab the blue nut", targets: [nut_3]}
  - {text: "grab the red nut", targets: [nut_2]}
  - {text: "pick the nut", ask: ambiguous, among: [nut_1, nut_2, nut_3]}
  - {text: "pick all the nuts", targets: [nut_1, nut_2, nut_3]}
  - {text: "pick every screw", targets: [screw_1, screw_2]}
  - {text: "pick the screws", targets: [screw_1, screw_2]}
  - {text: "pick two nuts", targets: [nut_1, nut_2]}
  - {text: "pick four nuts", ask: quantity}
  - {text: "pick all the blue parts", targets: [nut_3, screw_1, screw_2]}
  - {text: "pick the screw next to the box", targets: [screw_1]}
  - {text: "pick the nut left of the box", ask: ambiguous, among: [nut_1, nut_3]}
  - {text: "pick the nut right of the blue nut", targets: [nut_2]}
  - {text: "pick the screw in front of the blue nut", targets: [screw_2]}
  - {text: "pick the nut in the box", ask: closest_match}
  - {text: "pick the hex nut on my left", targets: [nut_2]}
  - {text: "pick the biggest nut", ask: ambiguous, among: [nut_1, nut_2, nut_3]}
  - {text: "take the biggest screw", ask: ambiguous, among: [screw_1, screw_2]}
  - {text: "pick the smallest thing", targets: [washer_1]}
  - {text: "pick the biggest object", ask: missing_action}
  - {text: "pick the nut that is not green", ask: ambiguous, among: [nut_2, nut_3]}
  - {text: "pick the small gray washer", targets: [washer_1]}
  - {text: "pick the ring-shaped part", targets: [washer_1]}
  - {text: "pick the purple nut", ask: closest_match}
  - {text: "pick the sprocket", ask: unknown_noun}
  - {text: "pick the box", ask: missing_action}
  - {text: "put the box in the tray", ask: missing_action}
  - {text: "pick it", ask: ambiguous}
  - {text: "pick it", previous: [screw_2], targets: [screw_2]}
  - {text: "pick the other nut", previous: [nut_1], ask: ambiguous, among: [nut_2, nut_3]}
  - {text: "pick the other nut", previous: [nut_1, nut_3], targets: [nut_2]}
  - {text: "pick the green nut and put it in the box", targets: [nut_1, nut_1], destinations: [null, box_1]}
  - {text: "put the red nut on the tray", targets: [nut_2], destinations: [tray_1]}
  - {text: "move the washer to the box", targets: [washer_1], destinations: [box_1]}
  - {text: "pick the green nut, then pick the red nut", targets: [nut_1, nut_2]}
  - {text: "pick the green nut and then put it next to the red nut", targets: [nut_1, nut_1], destinations: [null, nut_2]}
  - {text: "take the red nut, then put it in the tray", targets: [nut_2, nut_2], destinations: [null, tray_1]}
  - {text: "pick the green nut, then pick it", targets: [nut_1], destinations: [null]}  # the same action on "it" again is one step (issue 9)
  - {text: "put the nut in the box", ask: ambiguous, among: [nut_1, nut_2, nut_3]}
  - {text: "put the green nut in the crate", targets: [nut_1], destinations: [box_1]}
  - {text: "put the green nut in the bin", ask: closest_match}
