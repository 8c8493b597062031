# An office floor for the rover (issue 11's closed-loop test, tests/app/closed_loop_worlds_test.cpp,
# ClosedLoop/OfficeLoop): every planner must drive it without touching anything.
# - The start faces the closed east end of corridor A, 1.1 m from its nose: the car has to back
#   out of the dead end (it cannot turn in 1.8 m at its 1.04 m turning radius).
# - Corridors of 1.82 m (A, B, C) joined by 90-degree turns.
# - The goal is in a room behind a 1.22 m door at the end of corridor C.
# Every wall face lies 1 cm inside a 0.3 m map cell: a face exactly on a cell boundary is binned
# into either cell by a float rounding, and one cell more makes a 1.2 m door 0.9 m in the map,
# which the planners' 0.4 m inflation closes. 1.22 m is the narrowest door the map can hold open
# whatever the rounding.
description: an office floor - 1.82 m corridors with 90-degree turns, a 1.22 m door into the goal room, a start facing a dead end
bounds: {min: [-3, -3], max: [21, 15]}
boxes:
  # corridor A (y 0..1.8), the start at its closed east end
  - {pose: [8.4, -0.15, 1.25], size: [19.8, 0.28, 2.5], name: corridor A south wall}
  - {pose: [5.25, 1.95, 1.25], size: [13.5, 0.28, 2.5], name: corridor A north wall west of B}
  - {pose: [16.05, 1.95, 1.25], size: [4.5, 0.28, 2.5], name: corridor A north wall east of B}
  - {pose: [-1.35, 0.9, 1.25], size: [0.28, 1.8, 2.5], name: corridor A west end}
  - {pose: [18.15, 0.9, 1.25], size: [0.28, 1.8, 2.5], name: corridor A east end (the dead end)}
  # corridor B (x 12..13.8) north from A
  - {pose: [11.85, 5.25, 1.25], size: [0.28, 6.3, 2.5], name: corridor B west wall}
  - {pose: [13.95, 6.3, 1.25], size: [0.28, 8.4, 2.5], name: corridor B east wall}
  - {pose: [12.9, 10.35, 1.25], size: [2.4, 0.28, 2.5], name: corridor B north end}
  # corridor C (y 8.4..10.2) west from B to the room's door
  - {pose: [8.85, 8.25, 1.25], size: [5.7, 0.28, 2.5], name: corridor C south wall}
  - {pose: [8.85, 10.35, 1.25], size: [5.7, 0.28, 2.5], name: corridor C north wall}
  # the room (x 0..5.7, y 6..12.6), its door (y 8.7..9.9) in the east wall
  - {pose: [5.85, 7.195, 1.25], size: [0.28, 2.99, 2.5], name: room east wall south of the door}
  - {pose: [5.85, 11.405, 1.25], size: [0.28, 2.99, 2.5], name: room east wall north of the door}
  - {pose: [-0.15, 9.3, 1.25], size: [0.28, 7.2, 2.5], name: room west wall}
  - {pose: [2.85, 5.85, 1.25], size: [6.3, 0.28, 2.5], name: room south wall}
  - {pose: [2.85, 12.75, 1.25], size: [6.3, 0.28, 2.5], name: room north wall}
start: {position: [16.5, 0.9], yaw: 0}
goals: [[2.4, 9.3]]
