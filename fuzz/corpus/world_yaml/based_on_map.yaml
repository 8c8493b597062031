# A MovingAI map as the base, read with 2 m cells and 3 m walls, with its own goal.
name: maze with goals
base: tiny.map
base_options: {cell_size: 2.0, wall_height: 3.0, max_scenario_goals: 0}
goals: [[11, 3]]
