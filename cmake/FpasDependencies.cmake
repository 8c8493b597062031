# Every third-party dependency, found once, as imported targets. All come from Debian 12 packages
# installed by scripts/install-deps.sh.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Single-precision Bullet (Debian's default libbullet-dev). sim/ static_asserts sizeof(btScalar).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
# OcTree occupancy maps for planner/ (Debian's 1.9.7, single-threaded). Gives OCTOMAP_INCLUDE_DIRS /
# OCTOMAP_LIBRARIES (targets octomap, octomath; not namespaced).
find_package(octomap REQUIRED)
if(FPAS_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(FPAS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
# worlds/: mesh import, Gazebo SDF, images (ROS maps, heightmaps), PNG export.
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Offscreen OpenGL (link OSMesa only, never libGL) and the FFmpeg libraries for H.264 MP4.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# zlib compresses the episode log (app/, fpas render).
find_package(ZLIB REQUIRED)
