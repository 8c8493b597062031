# The two AEDE worlds of worlds/examples/ (their data read in place from ../shared/data/aede), each
# with its own goal sequence: one episode per (world, planner, seed).
#
#   fpas bench --suite worlds/suites/aede.yaml --planners grid,fpas --seeds 10 --out out/aede
#   fpas report out/aede
description: AEDE Forest (3 goals) and AEDE Tunnel (4 goals), the paper's real worlds
entries:
  - world: ../examples/aede-forest.yaml
    label: aede-forest
  - world: ../examples/aede-tunnel.yaml
    label: aede-tunnel
