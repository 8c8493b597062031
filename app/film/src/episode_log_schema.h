#pragma once
// The episode log's header and frame records field by field, written once: the encoder
// (episode_log_encode.cpp) and the decoder (episode_log_decode.cpp) both walk these functions with
// their own Coder, so the two cannot drift apart. A Coder has one operation per kind of field
// (a number, a pose, a list coded as changes from the previous frame, ...); the limits and rules
// given here are checked by both: the encoder refuses what the decoder would refuse.
// Private to the film room.

#include <array>

#include "episode_log_format.h"

namespace fpas::app {

/// The vehicle's dimensions in the order the header stores them (Shape: VehicleShape or const).
template <class Shape>
auto VehicleFields(Shape& v) {
  return std::array{&v.body_length_m,  &v.body_width_m,   &v.body_height_m, &v.ground_clearance_m,
                    &v.center_of_mass_height_m, &v.wheel_radius_m, &v.wheel_width_m};
}

/// Header: EpisodeLogHeader or const EpisodeLogHeader.
template <class Coder, class Header>
void VisitHeader(Coder& c, Header& h) {
  c.String(h.world.world);
  c.U64(h.world.world_seed);
  c.F64(h.world.wall_height_m);
  c.F64(h.world.map_cell_m);
  c.Sequence(h.world.mesh_dirs, [](Coder& cc, auto& dir) { cc.String(dir); });
  c.String(h.world.scenario);
  c.U64(h.world_fingerprint);
  c.Sequence(h.goals, [](Coder& cc, auto& goal) {
    cc.Finite(goal.x(), "goal");
    cc.Finite(goal.y(), "goal");
  });
  c.String(h.planner);
  c.U64(h.seed);
  for (auto* x : VehicleFields(h.vehicle)) c.F64(*x);
  c.Range(h.voxel_resolution_m, 1e-3, 1e3, "voxel size (m)");
  c.Range(h.frame_rate_hz, kMinFrameRateHz, kMaxFrameRateHz, "frame rate (frames per second)");
}

/// Frame: FrameState or const FrameState; `previous` is the frame before (a default frame first).
template <class Coder, class Frame>
void VisitFrame(Coder& c, const FrameState& previous, Frame& f) {
  c.Time(f.time_s, previous.time_s);
  c.Varint(f.goal_index, c.goal_count());  // == goal count once every goal is reached
  c.F64(f.travel_distance_m);
  c.F64(f.planner_ms);
  c.Stage(f.stage);
  c.Varint(f.graph_node_count, std::uint64_t{UINT32_MAX});
  c.Pose(f.chassis);
  for (auto& wheel : f.wheels) c.Pose(wheel);

  c.Vec3f(f.lidar_origin_world);
  c.Lidar(previous.lidar_returns, f.lidar_returns);
  c.PointsByReference(previous.local_frontiers, f.local_frontiers);
  c.PointsByReference(previous.global_frontiers, f.global_frontiers);
  c.PointsByReference(previous.tree_nodes, f.tree_nodes);
  // Lists as "keep the first K entries of the previous list, then append these"; each entry
  // coded by the lambda (list: the list being coded, i: the entry, the ones before it known).
  c.List(previous.tree_parents, f.tree_parents, [](Coder& cc, auto& list, std::size_t i) {
    cc.DeltaBelow(list[i], static_cast<std::int64_t>(i));  // parents sit close before their children
  });
  c.List(previous.graph_nodes, f.graph_nodes, [](Coder& cc, auto& list, std::size_t i) { cc.Vec3f(list[i]); });
  c.List(previous.graph_edges, f.graph_edges, [](Coder& cc, auto& list, std::size_t i) {
    cc.DeltaFrom(list[i].first, i > 0 ? list[i - 1].first : 0);
    cc.DeltaFrom(list[i].second, list[i].first);
  });
  c.List(previous.path, f.path, [](Coder& cc, auto& list, std::size_t i) {
    cc.F32(list[i].x());
    cc.F32(list[i].y());
  });
  c.Trail(previous, f);   // the points added (the trail only grows)
  c.Voxels(previous, f);  // the keys removed and the keys added
}

}  // namespace fpas::app
