# planner/: the OctoMap map, the 2.5D traversability view, frontiers, graph search, FPAS and the
# baselines. Depends on common, OctoMap and OpenCV (core + imgproc, the far baseline's contours;
# private) only: never Bullet, rendering, YAML or the CLI.
fpas_add_module(planner
  SOURCES
    src/traversability_grid.cpp
    src/occupancy_map.cpp
    src/ground_surface.cpp
    src/frontiers.cpp
    src/graph.cpp
    src/grid_search.cpp
    src/gain.cpp
    src/dynamic_rrt.cpp
    src/fpas_equations.cpp
    src/fpas_planner.cpp
    src/dsvp_graph.cpp
    src/obstacle_layer.cpp
    src/cycle_planner.cpp
    src/far_contours.cpp
    src/far_planner.cpp
    src/d_star_lite.cpp
    src/cost_to_go.cpp
    src/grid_planner.cpp
    src/oracle_planner.cpp
    src/planner.cpp
    src/registry.cpp
  PUBLIC_DEPS fpas::common
  PRIVATE_DEPS ${OCTOMAP_LIBRARIES} Threads::Threads fpas::opencv)
# OctoMap stays private: only occupancy_map.cpp includes it (the public header forward-declares
# octomap::OcTree and exposes voxels as VoxelKey).
target_include_directories(fpas_planner SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

# Test / benchmark support (synthetic scans, ASCII maps): never linked into the product.
if(FPAS_BUILD_TESTS OR FPAS_BUILD_BENCHMARKS)
  fpas_add_module(planner_testing
    SOURCES testing/src/synthetic_scan.cpp
    PUBLIC_DEPS fpas::planner)
  target_include_directories(fpas_planner_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing/include)
endif()
