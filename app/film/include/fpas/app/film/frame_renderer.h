#pragma once
// Draws FrameStates: fills a render::Scene (terrain and obstacles once, then per frame the
// vehicle, LiDAR returns, voxels, frontiers, tree, graph, path, goals, trail and the HUD), moves
// the camera and renders it offscreen (OSMesa). The live video and `fpas render` both use it, so
// a frame drawn live and one drawn from the episode log are the same picture.

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fpas/app/film/frame_state.h"
#include "fpas/render/osmesa_renderer.h"
#include "fpas/render/scene.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::app {

enum class CameraMode { kChase, kTop, kOverview };

/// "chase" | "top" | "overview"; throws InputError naming the valid ones.
CameraMode ParseCameraMode(const std::string& name);
const char* ToString(CameraMode mode);

/// "WIDTHxHEIGHT"; throws InputError for anything else or an odd size.
void ParseResolution(const std::string& text, int* width, int* height);

struct FrameRenderSettings {
  CameraMode camera = CameraMode::kChase;
  int width = 1280;
  int height = 720;
  /// Frames per second of sim time: the camera's smoothing steps by 1 / fps.
  double fps = 30.0;
};

class FrameRenderer {
 public:
  /// Throws InputError for an odd or out-of-range size.
  FrameRenderer(const worlds::WorldSpec& world, const VehicleShape& vehicle, const FrameRenderSettings& settings);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// The next frame of a sequence (the chase and top cameras follow smoothly from frame to frame).
  const render::Image& Render(const FrameState& frame);

 private:
  render::Camera NextCamera(const FrameState& frame);
  void UpdateVoxelTiles(const std::shared_ptr<const VoxelSet>& voxels);
  void AddVehicle(const FrameState& frame, render::Scene& scene) const;
  void AddVoxels(const FrameState& frame, const Vec3& vehicle_position, render::Scene& scene);
  void AddGoals(const FrameState& frame, render::Scene& scene) const;

  struct VoxelTile {
    std::vector<std::uint64_t> keys;
    std::shared_ptr<const render::Mesh> mesh;
  };

  const worlds::WorldSpec& world_;
  VehicleShape vehicle_;
  FrameRenderSettings settings_;
  render::Scene static_scene_;  // terrain and obstacles, built once
  std::shared_ptr<const render::Mesh> wheel_mesh_;
  std::shared_ptr<const render::Mesh> cylinder_mesh_;
  std::unique_ptr<render::OsMesaRenderer> renderer_;
  std::map<std::pair<int, int>, VoxelTile> voxel_tiles_;  // by tile (x, y)
  // The set the tiles show (frames share it until the map changes); held, so a new set can never
  // be mistaken for it at a reused address.
  std::shared_ptr<const VoxelSet> tiled_voxels_;
  bool have_camera_ = false;
  Vec3 smoothed_eye_ = Vec3::Zero();
  Vec3 smoothed_target_ = Vec3::Zero();
};

}  // namespace fpas::app
