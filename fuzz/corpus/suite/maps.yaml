description: a MovingAI map with two scenarios and a ROS map with an MRPB config
entries:
  - world: tiny.map
    label: tiny
    options: {cell_size: 2, wall_height: 3, max_scenario_goals: 1}
    scenarios: [1, 0]
  - world: room/map.yaml
    label: room
    options: {scale: 2, mesh_dirs: [room]}
    scenarios: all
