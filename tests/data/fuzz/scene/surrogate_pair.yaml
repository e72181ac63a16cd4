objects:
  - {type: Nut, position: [0.4, 0, 0.003], label: "\ud83e\udd5c peanut"}
