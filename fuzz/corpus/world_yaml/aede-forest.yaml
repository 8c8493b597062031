# AEDE's Forest (Gazebo SDF, read in place from the shared data folder beside the project) with a
# 3-goal sequence around it, as in the paper's Forest task (the paper does not publish its goal
# positions; these are far apart and reachable). Point `base` at your own copy to use it elsewhere.
name: aede-forest
description: AEDE Forest (234 oaks, 108 pines, 80 walls, 3 house stand-ins) with 3 goals
base: ../../../shared/data/aede/forest.world
start: {position: [0, 0], yaw: 0}
goals: [[62.2, 59.9], [-55.0, 55.1], [60.2, -60.1]]
