fpas_add_module(worlds
  SOURCES
    src/world_spec.cpp
    src/registry.cpp
    src/world_source.cpp
    src/world_fingerprint.cpp
    src/flat_world.cpp
    src/image.cpp
    src/mesh_import.cpp
    src/sdf_import.cpp
    src/occupancy_import.cpp
    src/scenario_files.cpp
    src/yaml_util.cpp
    src/yaml_world.cpp
    src/procedural_common.cpp
    src/forest_world.cpp
    src/tunnel_world.cpp
    src/garage_world.cpp
    src/ground_truth.cpp
  PUBLIC_DEPS fpas::common yaml-cpp  # yaml_document.h is public: every YAML reader parses through it
  PRIVATE_DEPS assimp::assimp tinyxml2::tinyxml2 PkgConfig::STB)
