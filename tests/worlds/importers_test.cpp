// Every importer on a tiny file the team wrote, pinned to the geometry in the file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fpas/common/error.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/importers.h"
#include "fpas/worlds/registry.h"
#include "test_data.h"

namespace fpas::worlds {
namespace {

using testing::DataFile;

TEST(YamlWorld, LoadsEveryElement) {
  const WorldSpec w = LoadWorld(DataFile("tiny.yaml"), 1);
  EXPECT_EQ(w.name, "tiny");
  EXPECT_EQ(w.description, "a 20 x 10 m test world");
  EXPECT_EQ(w.bounds.min_m, Vec2(0, 0));
  EXPECT_EQ(w.bounds.max_m, Vec2(20, 10));
  EXPECT_EQ(w.terrain.cell_size_m, 2.0);
  EXPECT_EQ(w.terrain.cols, 11);
  EXPECT_EQ(w.terrain.rows, 6);
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_EQ(w.boxes[0].name, "block");
  EXPECT_TRUE(w.boxes[0].T_world_box.translation().isApprox(Vec3(5, 5, 1)));
  EXPECT_TRUE(w.boxes[0].half_extents_m.isApprox(Vec3(0.5, 2, 1)));
  EXPECT_NEAR(YawOf(w.boxes[1].T_world_box.linear()), kPi / 4, 1e-9);
  EXPECT_EQ(w.boxes[1].name, "boxes[1]");  // unnamed elements are named by their place in the file
  ASSERT_EQ(w.cylinders.size(), 2u);
  EXPECT_EQ(w.cylinders[0].center_m, Vec3(10, 8, 1.5));
  EXPECT_EQ(w.cylinders[0].radius_m, 0.5);
  EXPECT_EQ(w.cylinders[0].height_m, 3.0);
  ASSERT_EQ(w.meshes.size(), 2u);
  EXPECT_EQ(w.meshes[0].mesh, w.meshes[1].mesh);  // one file, loaded once, shared
  EXPECT_EQ(w.meshes[0].mesh->triangles.size(), 12u);
  EXPECT_EQ(w.meshes[0].mesh->vertices_m.size(), 24u);  // 6 quads x 4 corners (assimp does not weld)
  EXPECT_EQ(w.meshes[1].scale, Vec3(2, 1, 2));
  EXPECT_NEAR(YawOf(w.meshes[1].T_world_mesh.linear()), kPi / 2, 1e-9);
  EXPECT_EQ(w.start.position_m, Vec2(1, 5));
  ASSERT_EQ(w.goals.size(), 2u);
  EXPECT_EQ(w.goals[1], Vec2(19, 5));
}

TEST(YamlWorld, GroundTruthSeesWhatTheFileSays) {
  const WorldSpec w = LoadWorld(DataFile("tiny.yaml"), 1);
  GroundTruthOptions options;
  options.cell_size_m = 0.1;
  const OccupancyGrid2 grid = RasterizeObstacles(w, options);
  EXPECT_TRUE(grid.BlockedAt(Vec2(5, 5)));     // box centre (interior filled)
  EXPECT_TRUE(grid.BlockedAt(Vec2(10, 8.3)));  // pillar
  EXPECT_FALSE(grid.BlockedAt(Vec2(10, 2)));   // canopy from 2.5 m: above the vehicle
  EXPECT_TRUE(grid.BlockedAt(Vec2(17, 8)));    // crate mesh (1 m cube on the ground)
  // The rotated, scaled crate: 2 m along y after the yaw, 1 m along x; closed, so its inside
  // blocks too, up to its faces at y = 9 and x = 3.5.
  EXPECT_TRUE(grid.BlockedAt(Vec2(3, 8.5)));
  EXPECT_TRUE(grid.BlockedAt(Vec2(3, 9.05)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(3, 9.15)));
  EXPECT_TRUE(grid.BlockedAt(Vec2(3.55, 8)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(3.65, 8)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(1, 5)));
}

TEST(YamlWorld, HeightmapTerrainFromAnImage) {
  const WorldSpec w = LoadWorld(DataFile("heightmap.yaml"), 1);
  ASSERT_EQ(w.terrain.cols, 3);
  ASSERT_EQ(w.terrain.rows, 2);
  EXPECT_EQ(w.bounds.max_m, Vec2(2, 1));  // from the image when the file gives no bounds
  // Image row 0 (0 128 255) is the north row; white = offset + scale.
  EXPECT_FLOAT_EQ(w.terrain.At(0, 1), -0.5f);
  EXPECT_FLOAT_EQ(w.terrain.At(1, 1), static_cast<float>(-0.5 + 0.2 * 128 / 255.0));
  EXPECT_FLOAT_EQ(w.terrain.At(2, 0), -0.3f);
  EXPECT_FLOAT_EQ(w.terrain.At(1, 0), -0.5f);
}

TEST(YamlWorld, NoiseTerrainFollowsTheSeed) {
  const std::string path = DataFile("noise.yaml");
  const WorldSpec a = LoadWorld(path, 1), b = LoadWorld(path, 1), c = LoadWorld(path, 2);
  EXPECT_EQ(a.terrain.heights_m, b.terrain.heights_m);
  EXPECT_NE(a.terrain.heights_m, c.terrain.heights_m);
  const auto [lo, hi] = std::minmax_element(a.terrain.heights_m.begin(), a.terrain.heights_m.end());
  EXPECT_LE(*hi - *lo, 2 * 0.3 * 1.5f + 1e-5f);  // two octaves of amplitude 0.3 and 0.15
  EXPECT_GT(*hi - *lo, 0.05f);
}

TEST(YamlWorld, BaseWorldGetsNewGoals) {
  const WorldSpec w = LoadWorld(DataFile("based_on_map.yaml"), 1);
  EXPECT_EQ(w.name, "maze with goals");
  EXPECT_EQ(w.boxes.size(), 6u);  // the MovingAI map's walls
  EXPECT_DOUBLE_EQ(w.boxes[0].half_extents_m.z(), 1.5);  // base_options.wall_height: 3
  ASSERT_EQ(w.goals.size(), 1u);
  EXPECT_EQ(w.goals[0], Vec2(11, 3));  // cell_size 2: cell (5, 3) of the 5-row map
}

TEST(MeshImport, ObjTriangulatedAndDaeStaysZUp) {
  const auto cube = LoadTriangleMesh(DataFile("cube.obj"));
  EXPECT_EQ(cube->triangles.size(), 12u);
  const auto wall = LoadTriangleMesh(DataFile("wall.dae"));
  ASSERT_EQ(wall->triangles.size(), 2u);
  Eigen::AlignedBox3f box;
  for (const auto& v : wall->vertices_m) box.extend(v);
  // The file's wall stands in the x-z plane (Z up), 4 m wide, 2 m high, its node at x = 10.
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3f(8, 0, 0)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3f(12, 0, 2)));
}

TEST(MeshImport, DaeUnitIsHonoured) {
  const auto wall = LoadTriangleMesh(DataFile("wall_cm.dae"));
  Eigen::AlignedBox3f box;
  for (const auto& v : wall->vertices_m) box.extend(v);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3f(0.08f, 0, 0)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3f(0.12f, 0, 0.02f)));
}

TEST(MeshImport, StlAndPly) {
  const auto tetra = LoadTriangleMesh(DataFile("tetra.stl"));
  EXPECT_EQ(tetra->triangles.size(), 4u);
  const auto quad = LoadTriangleMesh(DataFile("quad.ply"));
  ASSERT_EQ(quad->triangles.size(), 2u);  // the quad, triangulated
  Eigen::AlignedBox3f box;
  for (const auto& v : quad->vertices_m) box.extend(v);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3f(0, 0, 0.5)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3f(2, 3, 0.5)));
}

TEST(MeshImport, MeshAsWorld) {
  const WorldSpec w = LoadWorld(DataFile("wall.dae"), 1);
  EXPECT_EQ(w.bounds.min_m, Vec2(7, -1));
  EXPECT_EQ(w.bounds.max_m, Vec2(13, 1));
  EXPECT_FLOAT_EQ(w.terrain.At(0, 0), 0.0f);  // flat ground at the mesh's lowest z
  GroundTruthOptions options;
  EXPECT_FALSE(Inflate(RasterizeObstacles(w, options), options.inflation_radius_m).BlockedAt(w.start.position_m));
}

TEST(SdfImport, BoxesCylindersMeshesStandInsAndState) {
  std::vector<std::string> missing;
  const WorldSpec w = LoadSdfWorld(DataFile("small.world"), {}, &missing);
  EXPECT_EQ(w.bounds.min_m, Vec2(-15, -15));  // the 40 x 30 m plane at (5, 0)
  EXPECT_EQ(w.bounds.max_m, Vec2(25, 15));
  ASSERT_EQ(w.boxes.size(), 2u);
  // The saved state moved the wall to (2, -3) and turned it 90 deg; the link lifts it 1.4 m.
  EXPECT_TRUE(w.boxes[0].T_world_box.translation().isApprox(Vec3(2, -3, 1.4)));
  EXPECT_NEAR(YawOf(w.boxes[0].T_world_box.linear()), kPi / 2, 1e-9);
  EXPECT_TRUE(w.boxes[0].half_extents_m.isApprox(Vec3(3.75, 0.1, 1.4)));
  // The missing house mesh became the stand-in box, scaled like the mesh, standing on the ground.
  EXPECT_EQ(w.boxes[1].name, "house (stand-in)");
  EXPECT_TRUE(w.boxes[1].half_extents_m.isApprox(0.5 * 1.5 * SdfImportOptions{}.stand_in_size_m));
  EXPECT_NEAR(w.boxes[1].T_world_box.translation().z(), 0.5 * 1.5 * SdfImportOptions{}.stand_in_size_m.z(), 1e-9);
  ASSERT_EQ(missing, std::vector<std::string>{"model://forest/house_1/meshes/house_1.dae"});
  ASSERT_EQ(w.cylinders.size(), 1u);
  EXPECT_TRUE(w.cylinders[0].center_m.isApprox(Vec3(-5, 5, 1)));
  EXPECT_EQ(w.cylinders[0].radius_m, 0.3);
  ASSERT_EQ(w.meshes.size(), 1u);  // model://props/meshes/cube.obj found beside the world file
  EXPECT_EQ(w.meshes[0].scale, Vec3(2, 2, 2));
  EXPECT_EQ(w.meshes[0].mesh->triangles.size(), 12u);
}

TEST(SdfImport, MeshDirsAreSearched) {
  SdfImportOptions options;
  options.mesh_dirs = {DataFile("props/meshes")};
  options.stand_in_size_m = Vec3(1, 1, 1);
  std::vector<std::string> missing;
  // The crate URI also resolves by file name in an extra folder; the house still does not.
  const WorldSpec w = LoadSdfWorld(DataFile("small.world"), options, &missing);
  EXPECT_EQ(w.meshes.size(), 1u);
  EXPECT_EQ(missing.size(), 1u);
  EXPECT_TRUE(w.boxes[1].half_extents_m.isApprox(Vec3::Constant(0.75)));
}

TEST(SdfImport, IncludedModelsFromAModelFolder) {
  SdfImportOptions options;
  options.mesh_dirs = {DataFile("models")};
  const WorldSpec w = LoadSdfWorld(DataFile("small_include.world"), options);
  ASSERT_EQ(w.cylinders.size(), 2u);
  EXPECT_EQ(w.cylinders[0].name, "post_a");  // <name> of the include...
  EXPECT_EQ(w.cylinders[1].name, "post");    // ... or the model's own
  EXPECT_TRUE(w.cylinders[0].center_m.isApprox(Vec3(3, 4, 0.75)));
  EXPECT_TRUE(w.cylinders[1].center_m.isApprox(Vec3(-2, 1, 0.75)));
  ASSERT_EQ(w.meshes.size(), 2u);  // the sign mesh, model://post/meshes/sign.obj, shared
  EXPECT_EQ(w.meshes[0].mesh, w.meshes[1].mesh);
  EXPECT_TRUE(w.meshes[0].T_world_mesh.translation().isApprox(Vec3(3, 4, 1.3)));
  try {
    LoadSdfWorld(DataFile("small_include.world"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("small_include.world:5: included model 'model://post' not found"), std::string::npos) << e.what();
  }
}

void ExpectRoom(const WorldSpec& w) {
  EXPECT_EQ(w.bounds.min_m, Vec2(-1, -2));
  EXPECT_EQ(w.bounds.max_m, Vec2(4, 2));  // 10 x 8 pixels of 0.5 m
  GroundTruthOptions options;
  options.cell_size_m = 0.25;
  options.inflation_radius_m = 0.0;
  const OccupancyGrid2 grid = RasterizeObstacles(w, options);
  // Pixel (x, y) from the top covers x in -1 + 0.5 [x, x+1), y in 2 - 0.5 [y+1, y).
  auto pixel = [](int x, int y) { return Vec2(-1 + 0.5 * (x + 0.5), 2 - 0.5 * (y + 0.5)); };
  EXPECT_TRUE(grid.BlockedAt(pixel(0, 3)));   // border
  EXPECT_TRUE(grid.BlockedAt(pixel(5, 2)));   // interior wall, rows 1-4
  EXPECT_FALSE(grid.BlockedAt(pixel(5, 5)));  // below it
  EXPECT_TRUE(grid.BlockedAt(pixel(2, 6)));   // unknown pixel blocks
  EXPECT_FALSE(grid.BlockedAt(pixel(3, 6)));
  double volume = 0.0;
  for (const BoxObstacle& b : w.boxes) volume += 8 * b.half_extents_m.prod();
  const int blocked_pixels = 2 * 10 + 2 * 6 + 4 + 1;
  EXPECT_NEAR(volume, blocked_pixels * 0.25 * 2.0, 1e-9);  // each blocked pixel once, 2 m high
}

TEST(RosMap, PgmAndPngGiveTheSameWalls) {
  ExpectRoom(LoadWorld(DataFile("room.yaml"), 1));
  ExpectRoom(LoadWorld(DataFile("room_png.yaml"), 1));
}

TEST(RosMap, WallHeightIsAnOption) {
  const WorldSpec w = LoadRosMap(DataFile("room.yaml"), OccupancyExtrusionOptions{0.5});
  for (const BoxObstacle& b : w.boxes) EXPECT_DOUBLE_EQ(b.half_extents_m.z(), 0.25);
}

TEST(MovingAi, MapAndScenario) {
  MovingAiOptions options;
  options.cell_size_m = 2.0;
  const WorldSpec w = LoadMovingAiMap(DataFile("tiny.map"), options);
  EXPECT_EQ(w.bounds.max_m, Vec2(14, 10));
  // Scenario line 1: start (1, 1) -> goal (5, 1); line 2: goal (1, 3). Row 0 is the top row.
  EXPECT_EQ(w.start.position_m, Vec2(3, 7));
  ASSERT_EQ(w.goals.size(), 2u);
  EXPECT_EQ(w.goals[0], Vec2(11, 7));
  EXPECT_EQ(w.goals[1], Vec2(3, 3));
  GroundTruthOptions gt;
  gt.inflation_radius_m = 0.0;
  const OccupancyGrid2 grid = RasterizeObstacles(w, gt);
  EXPECT_TRUE(grid.BlockedAt(Vec2(9, 3)));   // the tree 'T' at (4, 3)
  EXPECT_TRUE(grid.BlockedAt(Vec2(7, 5)));   // '@' at (3, 2)
  EXPECT_FALSE(grid.BlockedAt(Vec2(7, 3)));  // '.' at (3, 3)
}

TEST(MovingAi, ScenarioGoalsCanBeCapped) {
  MovingAiOptions options;
  options.scenarios.max_goals = 1;
  EXPECT_EQ(LoadMovingAiMap(DataFile("tiny.map"), options).goals.size(), 1u);
}

/// The InputError message of f(), or "" when it does not throw.
template <class F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MovingAi, ScenarioIndexIsAOneGoalTask) {
  MovingAiOptions options;
  options.scenarios.index = 1;  // line 2: start (5, 1) -> goal (1, 3)
  const WorldSpec w = LoadMovingAiMap(DataFile("tiny.map"), options);
  EXPECT_EQ(w.start.position_m, Vec2(5.5, 3.5));
  ASSERT_EQ(w.goals.size(), 1u);
  EXPECT_EQ(w.goals[0], Vec2(1.5, 1.5));
  options.scenarios.index = 2;
  const std::string error = ErrorOf([&] { LoadMovingAiMap(DataFile("tiny.map"), options); });
  EXPECT_NE(error.find("scenario index 2 is out of range"), std::string::npos) << error;
  EXPECT_NE(error.find("tiny.map.scen' has 2 scenarios (indices 0..1)"), std::string::npos) << error;
}

TEST(RosMap, ReadsMrpbConfigBesideTheMap) {
  const std::vector<Scenario> tests = ReadMrpbConfig(DataFile("mrpb_room/config.txt"));
  ASSERT_EQ(tests.size(), 2u);
  EXPECT_EQ(tests[1].start.position_m, Vec2(2.75, -0.5));
  EXPECT_DOUBLE_EQ(tests[1].start.yaw_rad, 3.142);
  EXPECT_EQ(tests[1].goal, Vec2(0.5, -0.5));
  // By default, as a .scen: the first test's start, then every test's goal in sequence.
  const WorldSpec w = LoadWorld(DataFile("mrpb_room/map.yaml"), 1);
  EXPECT_EQ(w.start.position_m, Vec2(0.5, 0.5));
  EXPECT_DOUBLE_EQ(w.start.yaw_rad, 1.571);
  ASSERT_EQ(w.goals.size(), 2u);
  EXPECT_EQ(w.goals[0], Vec2(2.75, 0.5));
  EXPECT_EQ(w.goals[1], Vec2(0.5, -0.5));
  const ScenarioFileInfo info = FindScenarios(DataFile("mrpb_room/map.yaml"));
  EXPECT_EQ(info.count, 2u);
  EXPECT_EQ(info.file.filename(), "config.txt");
  EXPECT_EQ(FindScenarios(DataFile("room.yaml")).count, 0u);  // no config.txt beside it
  EXPECT_TRUE(FindScenarios(DataFile("room.yaml")).file.empty());
  EXPECT_EQ(FindScenarios(DataFile("tiny.map")).count, 2u);
}

TEST(RosMap, ScaleMultipliesResolutionOriginAndScenarios) {
  RosMapOptions options;
  options.scale = 2.0;
  options.scenarios.index = 1;
  const WorldSpec w = LoadRosMap(DataFile("mrpb_room/map.yaml"), options);
  EXPECT_EQ(w.bounds.min_m, Vec2(-2, -4));
  EXPECT_EQ(w.bounds.max_m, Vec2(8, 4));
  EXPECT_EQ(w.start.position_m, Vec2(5.5, -1));
  ASSERT_EQ(w.goals.size(), 1u);
  EXPECT_EQ(w.goals[0], Vec2(1, -1));
  // The same through a world file's base_options.
  const WorldSpec f = LoadWorld(DataFile("mrpb_room_scaled.yaml"), 1);
  EXPECT_EQ(f.name, "scaled room");
  EXPECT_EQ(f.bounds.max_m, Vec2(8, 4));
  EXPECT_EQ(f.start.position_m, Vec2(5.5, -1));
  ASSERT_EQ(f.goals.size(), 1u);
  options.scale = 0.0;
  EXPECT_NE(ErrorOf([&] { LoadRosMap(DataFile("mrpb_room/map.yaml"), options); }).find("scale must be a positive number"),
            std::string::npos);
}

TEST(RosMap, ScenarioIndexOutOfRangeNamesTheFileAndTheCount) {
  RosMapOptions options;
  options.scenarios.index = 5;
  const std::string error = ErrorOf([&] { LoadRosMap(DataFile("mrpb_room/map.yaml"), options); });
  EXPECT_NE(error.find("scenario index 5 is out of range"), std::string::npos) << error;
  EXPECT_NE(error.find("config.txt' has 2 scenarios (indices 0..1)"), std::string::npos) << error;
  const std::string none = ErrorOf([&] { LoadRosMap(DataFile("room.yaml"), options); });
  EXPECT_NE(none.find("has no scenario file"), std::string::npos) << none;
}

TEST(RosMap, BadMrpbConfigNamesTheLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fpas_mrpb_config_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& text) {
    std::ofstream(dir / "config.txt") << text;
    return ErrorOf([&] { ReadMrpbConfig(dir / "config.txt"); });
  };
  EXPECT_NE(write("<arg name=\"initial_pose_x\" default=\"1\"/>\n<arg name=\"initial_pose_y\" default=\"x\"/>\n")
                .find("config.txt':2: 'initial_pose_y' has the value 'x', not a finite number"),
            std::string::npos);
  EXPECT_NE(write("<arg name=\"speed\" default=\"1\"/>\n").find(":1: unknown pose 'speed'"), std::string::npos);
  EXPECT_NE(write("<arg name=\"goal_pose_x\" default=\"1\"/>\n").find("the last test is incomplete"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(RosMap, WorldFileScenarioIndexErrorsNameTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fpas_scenario_index_test";
  std::filesystem::create_directories(dir);
  const auto error = [&](const std::string& index) {
    std::ofstream(dir / "w.yaml") << "base: " << DataFile("mrpb_room/map.yaml") << "\nbase_options: {scenario_index: " << index << "}\n";
    return ErrorOf([&] { LoadWorld((dir / "w.yaml").string(), 1); });
  };
  EXPECT_NE(error("9").find("w.yaml:1: base: scenario index 9 is out of range: '"), std::string::npos) << error("9");
  EXPECT_NE(error("9").find("config.txt' has 2 scenarios"), std::string::npos);
  EXPECT_NE(error("-1").find("w.yaml:2: base_options.scenario_index must be >= 0"), std::string::npos) << error("-1");
  EXPECT_EQ(error("1"), "");
  std::filesystem::remove_all(dir);
}

/// MRPB's own maze with its config.txt, read in place from ../shared (skipped where it is absent).
TEST(RosMap, MrpbMazeAtTwiceItsResolution) {
  const std::string map = std::string(FPAS_SHARED_DIR) + "/data/external/mrpb/maze/map.yaml";
  if (!std::filesystem::exists(map)) GTEST_SKIP() << "MRPB data not found at " << map << " (../shared is absent)";
  EXPECT_EQ(FindScenarios(map).count, 3u);
  RosMapOptions options;
  options.scale = 2.0;
  options.scenarios.index = 2;  // Test 3: (-5.800, 4.611, -3.142) -> (0.561, -12.723)
  const WorldSpec w = LoadRosMap(map, options);
  EXPECT_EQ(w.bounds.min_m, Vec2(-38, -38));
  EXPECT_NEAR(w.bounds.max_m.x(), 38.0, 1e-9);
  EXPECT_TRUE(w.start.position_m.isApprox(Vec2(-11.6, 9.222)));
  EXPECT_DOUBLE_EQ(w.start.yaw_rad, -3.142);
  ASSERT_EQ(w.goals.size(), 1u);
  EXPECT_TRUE(w.goals[0].isApprox(Vec2(1.122, -25.446)));
  options.scenarios.index = 3;
  EXPECT_NE(ErrorOf([&] { LoadRosMap(map, options); }).find("maze/config.txt' has 3 scenarios (indices 0..2)"),
            std::string::npos);
}

}  // namespace
}  // namespace fpas::worlds
