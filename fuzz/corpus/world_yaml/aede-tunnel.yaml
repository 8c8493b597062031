# AEDE's Tunnel (COLLADA mesh, read in place from the shared data folder beside the project) with
# a 4-goal sequence across the network, as in the paper's Tunnel task (its goal positions are not
# published; these are far apart, inside the tunnel and reachable).
name: aede-tunnel
description: AEDE Tunnel (252 x 327 m mesh) with 4 goals
base: ../../../shared/data/aede/tunnel.dae
start: {position: [11.6, -62.9], yaw: 0}
goals: [[155.5, -47.7], [64.7, -292.9], [217.1, -313.3], [147.1, -150.1]]
