name: scaled
base: tiny.map
base_options: {wall_height: 1, cell_size: 3, scale: 2, mesh_dirs: [.], scenario: tiny.map.scen, scenario_index: 0, max_scenario_goals: 2}
start: {position: [4.5, 10.5], yaw: 1}
