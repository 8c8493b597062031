# The soak episode (docs/performance.md, "Soak"; scripts/soak.sh runs it): a 20-goal tour of the
# 300 x 300 m built-in forest-large (world seed 1). Goals 1-10 spread over the south, west and
# north-west of the forest; goals 11-15 drive a closed five-corner circuit in the north-east for
# the first time (about 270 m round, first exploring it); goals 16-20 drive the same circuit
# again, over ground already known. Peak RSS at goals 5, 10, 15 and 20 against the known area
# says whether the episode's state grows with the ground explored; legs 16-20 say whether
# driving known ground adds anything. `scripts/soak.sh --laps N` repeats the circuit N times.
name: soak-tour
description: forest-large (300 x 300 m) with a 15-goal tour and one more lap of its closing circuit
base: forest-large
goals:
  # the tour: south edge west to east, back through the middle, up the west, across the north
  - [-40, -125]
  - [60, -120]
  - [125, -115]
  - [120, -45]
  - [40, -55]
  - [-45, -50]
  - [-125, -40]
  - [-120, 40]
  - [-45, 35]
  - [-60, 115]
  # the circuit: five corners 45 m from (70, 70), first lap
  - [70, 115]
  - [27, 84]
  - [44, 34]
  - [96, 34]
  - [113, 84]
  # the same circuit again, over known ground
  - [70, 115]
  - [27, 84]
  - [44, 34]
  - [96, 34]
  - [113, 84]
