# render/: an abstract Scene (what to draw), the OSMesa backend (how), the HUD, the video encoder.
# Link OSMesa only: with libGL also linked, GL_VERSION is null and nothing draws, without error.
fpas_add_module(render
  SOURCES src/mesh.cpp src/osmesa_renderer.cpp src/hud.cpp src/video_encoder.cpp src/top_down_plot.cpp src/bar_chart.cpp
          src/png_file.cpp
  PUBLIC_DEPS fpas::common
  # worlds: the shared unit meshes (plain data); render never sees Bullet or the planner.
  PRIVATE_DEPS fpas::worlds PkgConfig::OSMESA PkgConfig::CAIRO PkgConfig::LIBAV)
target_compile_definitions(fpas_render PRIVATE GL_GLEXT_PROTOTYPES)
