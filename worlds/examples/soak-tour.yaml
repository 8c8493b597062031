# The soak episode (docs/performance.md, "Soak"; scripts/soak.sh runs it): a 20-goal tour of the
# 300 x 300 m built-in forest-large (world seed 1). Goals 1-9 go round the outside of the forest,
# goal 10 enters a closed five-corner circuit in its middle (45 m from the centre, about 265 m
# round) at its last corner; goals 11-15 drive the circuit's five edges for the first time
# (exploring them), goals 16-20 drive the same five edges again, over ground already known. Peak
# RSS at goals 5, 10, 15 and 20 against the known area says whether the episode's state grows
# with the ground explored; legs 16-20 say whether driving known ground adds anything. `scripts/soak.sh --laps N` repeats the circuit N times.
name: soak-tour
description: forest-large (300 x 300 m) with a 15-goal tour ending in a lap of a circuit, and one more lap of it
base: forest-large
goals:
  # the tour: round the outside of the forest counter-clockwise from the south-west start
  - [-30, -125]
  - [70, -120]
  - [125, -100]
  - [120, 0]
  - [125, 100]
  - [60, 125]
  - [-40, 120]
  - [-120, 110]
  - [-125, 10]
  # ...then in to the circuit: five corners 45 m from the centre, entered at its last corner
  - [-43, 14]
  # the circuit, first lap: all five of its edges, the last one back into goal 10's corner
  - [0, 45]
  - [43, 14]
  - [26, -36]
  - [-27, -37]
  - [-43, 14]
  # the same circuit again, over known ground
  - [0, 45]
  - [43, 14]
  - [26, -36]
  - [-27, -37]
  - [-43, 14]
