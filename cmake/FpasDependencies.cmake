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
# OpenCV contour extraction (cv::findContours, cv::approxPolyDP) for the far baseline in planner/:
# core + imgproc only. Debian's OpenCVConfig.cmake ships in libopencv-dev, which pulls in every
# OpenCV module (~140 packages); with just libopencv-core-dev and libopencv-imgproc-dev installed
# the two libraries are found directly. Either way: one target, fpas::opencv.
find_package(OpenCV QUIET COMPONENTS core imgproc)
add_library(fpas_opencv INTERFACE)
add_library(fpas::opencv ALIAS fpas_opencv)
if(OpenCV_FOUND)
  target_link_libraries(fpas_opencv INTERFACE opencv_core opencv_imgproc)
else()
  find_path(FPAS_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(FPAS_OPENCV_CORE_LIBRARY opencv_core REQUIRED)
  find_library(FPAS_OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
  target_include_directories(fpas_opencv SYSTEM INTERFACE ${FPAS_OPENCV_INCLUDE_DIR})
  target_link_libraries(fpas_opencv INTERFACE ${FPAS_OPENCV_IMGPROC_LIBRARY} ${FPAS_OPENCV_CORE_LIBRARY})
endif()
