# Planner units on tiny hand-made maps and synthetic scans: no Bullet anywhere.
fpas_add_test(planner_map_test SOURCES map_test.cpp DEPS fpas::planner_testing ${OCTOMAP_LIBRARIES} LABEL unit)
# The map test reads a written .bt back with OctoMap itself (the library keeps OctoMap private).
target_include_directories(planner_map_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
fpas_add_test(planner_core_test SOURCES equations_test.cpp options_test.cpp frontier_test.cpp gain_test.cpp graph_test.cpp rrt_test.cpp
              DEPS fpas::planner_testing LABEL unit)
fpas_add_test(planner_fpas_test SOURCES fpas_planner_test.cpp cost_to_go_test.cpp DEPS fpas::planner_testing LABEL unit)
# The baselines (far, grid, dsvp-rrt, oracle); the oracle's test compares with worlds/' ground truth.
fpas_add_test(planner_baselines_test SOURCES grid_planner_test.cpp baselines_test.cpp
              DEPS fpas::planner_testing fpas::worlds LABEL unit)
# The planner in a kinematic loop on synthetic scans (a few seconds).
fpas_add_test(planner_synthetic_loop_test SOURCES synthetic_loop_test.cpp DEPS fpas::planner_testing LABEL loop)
