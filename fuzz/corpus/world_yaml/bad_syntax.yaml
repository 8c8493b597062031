# Malformed on purpose: the goals list is never closed (tests/worlds: cli_world_bad_input).
bounds: {min: [0, 0], max: [10, 10]}
goals: [[1, 2]
start: {position: [1, 1]}
