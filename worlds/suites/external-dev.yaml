# The development suite on the external maps beside the project (../shared/data/external, read in
# place: README.md there says what each map is). One episode per (scenario, planner, seed):
#
#   fpas bench --suite worlds/suites/external-dev.yaml --planners grid,fpas --seeds 3 --out out/external-dev
#   fpas report out/external-dev
#
# Scales: the rover is a 0.8 x 0.6 m car with a ~1 m turning radius that needs corridors of about
# 1.8 m or more (docs/worlds.md, "Scenario suites").
# - MRPB maps (0.1 m cells, drawn for a small indoor robot, corridors about 1 m): scale 2, so
#   0.2 m cells, corridors about 2 m, each map 76 x 76 m. All 10 start/goal tests of config.txt.
# - MovingAI city (Berlin, Boston) and Dragon Age (arena2, den520d) maps: 0.4 m cells (maps of
#   100-112 m). Their scenarios were picked where the widest route from start to goal is at least
#   5 cells (2.0 m) wide everywhere, start and goal included (a clearance transform of the map and
#   a bottleneck search; 80-110 cells of optimal length, 32-44 m).
# - maze512-8-0 (8-cell corridors): 0.3 m cells (2.4 m corridors, a 154 m map); two scenarios of
#   104 and 212 cells (31 and 64 m) whose route is at least 7 cells wide.
# - Left out: the MovingAI room maps (8room_000, 32room_000, 64room_001). Their doors are one cell
#   wide, so the rover fits only at 2 m cells or more: a 512-cell map becomes a kilometre across
#   (26 million ground-truth cells). Add them in your own suite with `cell_size: 2` if you want them.
description: MRPB indoor maps at twice their resolution and MovingAI grid maps, with their own start/goal sets
entries:
  - world: ../../../shared/data/external/mrpb/maze/map.yaml
    label: mrpb-maze
    options: {scale: 2}
    scenarios: all
  - world: ../../../shared/data/external/mrpb/office01add/map.yaml
    label: mrpb-office01add
    options: {scale: 2}
    scenarios: all
  - world: ../../../shared/data/external/mrpb/room02/map.yaml
    label: mrpb-room02
    options: {scale: 2}
    scenarios: all
  - world: ../../../shared/data/external/mrpb/track/map.yaml
    label: mrpb-track
    options: {scale: 2}
    scenarios: all
  - world: ../../../shared/data/external/movingai/Berlin_0_256.map
    label: berlin
    options: {cell_size: 0.4}
    scenarios: [203, 217, 245]
  - world: ../../../shared/data/external/movingai/Boston_2_256.map
    label: boston
    options: {cell_size: 0.4}
    scenarios: [203, 224, 231]
  - world: ../../../shared/data/external/movingai/arena2.map
    label: arena2
    options: {cell_size: 0.4}
    scenarios: [217, 238, 266]
  - world: ../../../shared/data/external/movingai/den520d.map
    label: den520d
    options: {cell_size: 0.4}
    scenarios: [203, 210, 217]
  - world: ../../../shared/data/external/movingai/maze512-8-0.map
    label: maze512
    options: {cell_size: 0.3}
    scenarios: [245, 525]
