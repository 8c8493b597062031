// Every kind of bad input gives a clear InputError naming the file, line and field.

#include <gtest/gtest.h>

#include <fstream>

#include "fpas/common/error.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"
#include "test_data.h"

namespace fpas::worlds {
namespace {

using testing::DataFile;

/// Writes a world file into the test's temporary folder (next to copies of the data it needs).
std::string WriteWorld(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fpas_bad_input";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(DataFile("cube.obj"), dir / "cube.obj", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(DataFile("no_triangles.obj"), dir / "no_triangles.obj", std::filesystem::copy_options::overwrite_existing);
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadWorld(path, 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

void ExpectError(const std::string& path, const std::string& fragment) {
  const std::string message = ErrorOf(path);
  EXPECT_NE(message.find(fragment), std::string::npos) << "message: " << message << "\nexpected: " << fragment;
}

const std::string kBounds = "bounds: {min: [0, 0], max: [10, 10]}\n";

TEST(BadInput, MalformedYamlGivesFileAndLine) {
  const std::string path = WriteWorld("syntax.yaml", kBounds + "goals: [[1, 2]\nstart: {position: [1, 1]}\n");
  ExpectError(path, path + ":3:");
  ExpectError(path, "malformed YAML");
}

TEST(BadInput, UnknownKeyNamedWithLine) {
  const std::string path = WriteWorld("unknown.yaml", kBounds + "boxes:\n  - {pose: [1, 1, 1], size: [1, 1, 1], colour: red}\n");
  ExpectError(path, path + ":3: unknown key 'colour' in boxes[0] (allowed: pose, size, name)");
  ExpectError(WriteWorld("unknown_top.yaml", kBounds + "gaols: [[1, 1]]\n"), ":2: unknown key 'gaols' in the world file");
}

TEST(BadInput, WrongTypeNamesTheField) {
  ExpectError(WriteWorld("type.yaml", kBounds + "cylinders:\n  - {center: [1, 1, 1], radius: wide, height: 1}\n"),
              ":3: field 'cylinders[0].radius' has the wrong type (value: wide)");
  ExpectError(WriteWorld("count.yaml", kBounds + "boxes:\n  - {pose: [1, 1], size: [1, 1, 1]}\n"),
              "boxes[0].pose must be [x, y, z], [x, y, z, yaw] or [x, y, z, roll, pitch, yaw]");
  ExpectError(WriteWorld("nobounds.yaml", "goals: [[1, 1]]\n"), "missing field 'bounds'");
}

TEST(BadInput, MissingMeshAndImage) {
  ExpectError(WriteWorld("nomesh.yaml", kBounds + "meshes:\n  - {file: trees/oak.dae, pose: [5, 5, 0]}\n"),
              ":3: meshes[0].file: mesh '");
  ExpectError(WriteWorld("nomesh.yaml", kBounds + "meshes:\n  - {file: trees/oak.dae, pose: [5, 5, 0]}\n"), "oak.dae' does not exist");
  ExpectError(WriteWorld("noimage.yaml", "terrain: {type: heightmap, image: hills.png}\n"), "hills.png' does not exist");
  ExpectError(WriteWorld("ros.yaml", "image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"), "missing.pgm' does not exist");
  ExpectError("/nonexistent/forest.world", "world file '/nonexistent/forest.world' does not exist");
}

TEST(BadInput, MeshWithNoTriangles) {
  ExpectError(WriteWorld("empty.yaml", kBounds + "meshes:\n  - {file: no_triangles.obj}\n"), "no_triangles.obj' has no triangles");
  ExpectError(DataFile("no_triangles.obj"), "no_triangles.obj' has no triangles");
  ExpectError(WriteWorld("empty_mesh.world", "<sdf><world><model name='m'><link name='l'><collision name='c'>\n"
                                             "<geometry><mesh><uri>no_triangles.obj</uri></mesh></geometry>\n"
                                             "</collision></link></model></world></sdf>\n"),
              "empty_mesh.world:2: model 'm': mesh '");
}

TEST(BadInput, StartOrGoalInsideAnObstacleOrOutside) {
  const std::string box = "boxes:\n  - {pose: [5, 5, 1], size: [2, 2, 2]}\n";
  ExpectError(WriteWorld("goal_in.yaml", kBounds + box + "start: {position: [1, 1]}\ngoals: [[8, 8], [5, 5.5]]\n"),
              "goal 2 (5, 5.5) lies inside an obstacle");
  ExpectError(WriteWorld("start_in.yaml", kBounds + box + "start: {position: [4.5, 5]}\n"), "the start (4.5, 5) lies inside an obstacle");
  // Deep inside a closed mesh (a 3 m crate), far from its faces.
  ExpectError(WriteWorld("in_mesh.yaml", kBounds + "meshes:\n  - {file: cube.obj, pose: [5, 5, 0.5], scale: 3}\n"
                                                   "start: {position: [1, 1]}\ngoals: [[5.2, 4.9]]\n"),
              "goal 1 (5.2, 4.9) lies inside an obstacle");
  ExpectError(WriteWorld("goal_out.yaml", kBounds + "start: {position: [1, 1]}\ngoals: [[8, 8], [1, 1], [12, 3]]\n"),
              "goal 3 (12, 3) lies outside the bounds");
}

TEST(BadInput, ObstaclesOutOfScaleWithTheBounds) {
  // 1e30 aborted inside Bullet's broadphase; 1e9 covered start and goals unnoticed.
  const std::string start = "start: {position: [1, 1]}\ngoals: [[8, 8]]\n";
  ExpectError(WriteWorld("huge_box.yaml", kBounds + "boxes:\n  - {pose: [5, 5, 1], size: [1e30, 2, 2]}\n" + start),
              "box 0 ('boxes[0]'): size 1e+30 m at (5, 5, 1) is out of scale with the bounds");
  ExpectError(WriteWorld("big_box.yaml", kBounds + "boxes:\n  - {pose: [5, 5, 1], size: [1e9, 1e9, 2]}\n" + start),
              "size 1e+09 m");
  ExpectError(WriteWorld("huge_cylinder.yaml", kBounds + "cylinders:\n  - {center: [5, 5, 1], radius: 1e30, height: 2}\n" + start),
              "cylinder 0");
  ExpectError(WriteWorld("far_box.yaml", kBounds + "boxes:\n  - {pose: [1e7, 5, 1], size: [1, 1, 1]}\n" + start),
              "at (1e+07, 5, 1) is out of scale");
  ExpectError(WriteWorld("huge_mesh.yaml", kBounds + "meshes:\n  - {file: cube.obj, pose: [5, 5, 0.5], scale: 2e8}\n" + start),
              "mesh instance 0");
}

TEST(BadInput, UnreachableGoalIsNamed) {
  // Loads (the goal is free), but ground truth says which goal cannot be reached.
  const std::string wall = "boxes:\n  - {pose: [5, 5, 1], size: [0.2, 10, 2]}\n";
  const WorldSpec w = LoadWorld(WriteWorld("unreachable.yaml", kBounds + wall + "start: {position: [1, 1]}\ngoals: [[3, 3], [8, 8]]\n"), 1);
  const GroundTruth t = ComputeGroundTruth(w);
  EXPECT_FALSE(t.all_reachable);
  EXPECT_TRUE(t.legs[0].problem.empty());
  EXPECT_EQ(t.legs[1].problem, "goal 2 (8, 8) cannot be reached from goal 1 even with full knowledge of the world");
}

TEST(BadInput, BaseCycleAndHugeGrids) {
  WriteWorld("cycle_b.yaml", "base: cycle_a.yaml\n");
  ExpectError(WriteWorld("cycle_a.yaml", "base: cycle_b.yaml\n"), "cycle_a.yaml' is its own base (the 'base:' chain loops)");
  ExpectError(WriteWorld("fine.yaml", kBounds + "terrain: {type: noise, cell: 0.001}\n"),
              ":2: terrain.cell is too small for the bounds (value: 0.001 m; more than 4000000 samples)");
  GroundTruthOptions tiny_cells;
  tiny_cells.cell_size_m = 0.001;
  EXPECT_THROW(ComputeGroundTruth(MakeBuiltinWorld("forest", 1), tiny_cells), InputError);
}

TEST(BadInput, BadMapFiles) {
  ExpectError(WriteWorld("short.map", "type octile\nheight 3\nwidth 4\nmap\n....\n..\n"), "short.map:6: map row has 2 cells, the header's width is 4");
  ExpectError(WriteWorld("header.map", "type octile\nheigth 3\nwidth 4\nmap\n"), "header.map:2: unknown header line");
  ExpectError(WriteWorld("broken.world", "<sdf><world><model name='a'>\n</world></sdf>\n"), "broken.world:");
  ExpectError(WriteWorld("pose.world", "<sdf><world><model name='a'><pose>1 2 3</pose></model></world></sdf>\n"),
              "pose.world:1: <pose> needs 6 numbers");
  ExpectError(WriteWorld("thing.xyz", "hello\n"), "unknown extension '.xyz'");
  ExpectError(WriteWorld("thresh.yaml", "image: room.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.9\n"),
              "thresh.yaml:1: thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  ExpectError(WriteWorld("ros_key.yaml", "image: room.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegat: 1\n"),
              "ros_key.yaml:4: unknown key 'negat' in ROS map");
  ExpectError("atlantis", "unknown world 'atlantis'; built-in worlds: forest, forest-small, forest-large, tunnel, garage, flat");
}

TEST(BadInput, DuplicateKeysAreErrorsInEveryMap) {
  ExpectError(WriteWorld("dup.yaml", kBounds + "goals: [[1, 2]]\nbounds: {min: [0, 0], max: [20, 20]}\n"),
              "dup.yaml:3: duplicate key 'bounds' (first given on line 1)");
  ExpectError(WriteWorld("dup_nested.yaml", "bounds: {min: [0, 0], max: [10, 10], max: [20, 20]}\ngoals: [[1, 2]]\n"),
              "dup_nested.yaml:1: duplicate key 'max'");
  ExpectError(WriteWorld("dup_box.yaml", kBounds + "boxes: [{pose: [5, 5, 1], size: [1, 1, 2], size: [2, 2, 2]}]\n"),
              "duplicate key 'size'");
  ExpectError(WriteWorld("typo.yaml", kBounds + "cylindres: []\n"), "unknown key 'cylindres' in the world file (did you mean 'cylinders'?)");
}

TEST(BadInput, MovingAiMapsAreReadStrictly) {
  ExpectError(WriteWorld("giant.map", "type octile\nheight 10000\nwidth 10000\nmap\n....\n"),
              "giant.map:4: a map of 10000 x 10000 cells is more than the limit of 16777216 cells");
  ExpectError(WriteWorld("wide.map", "type octile\nheight 100000\nwidth 4\nmap\n....\n"),
              "wide.map:2: 'height' must be a whole number of cells from 1 to 65536 (value: '100000')");
  ExpectError(WriteWorld("char.map", "type octile\nheight 2\nwidth 4\nmap\n....\n.?..\n"), "char.map:6: unknown cell character '?' in column 2");
  ExpectError(WriteWorld("extra.map", "type octile\nheight 1\nwidth 4\nmap\n....\n@@@@\n"), "extra.map:6: a row beyond the header's height of 1");
  ExpectError(WriteWorld("negative.map", "type octile\nheight -3\nwidth 4\nmap\n"), "negative.map:2: 'height' must be a whole number");
  ExpectError(WriteWorld("words.map", "type octile\nheight 3 rows\nwidth 4\nmap\n"), "words.map:2: 'height' must be a whole number");
  // Blank lines after the last row are fine.
  EXPECT_EQ(ErrorOf(WriteWorld("blank.map", "type octile\nheight 1\nwidth 4\nmap\n....\n\n\n")), "no error");
}

TEST(BadInput, WorldsBeyondTheLimitsAreRefusedBeforeAllocating) {
  ExpectError(WriteWorld("huge.yaml", "bounds: {min: [-1e7, -1e7], max: [1e7, 1e7]}\ngoals: [[1, 2]]\n"),
              "huge.yaml:1: bounds (-1e+07, -1e+07) .. (1e+07, 1e+07) are 2e+07 x 2e+07 m, more than the limit of 2000 m a side");
  ExpectError(WriteWorld("octaves.yaml", kBounds + "terrain: {type: noise, octaves: 1000000000}\n"), "terrain.octaves must be a whole number from 1 to");
  ExpectError(WriteWorld("octaves_neg.yaml", kBounds + "terrain: {type: noise, octaves: -2}\n"), "value: -2");
  ExpectError(WriteWorld("amplitude.yaml", kBounds + "terrain: {type: noise, amplitude: 1e9}\n"), "terrain.amplitude must be from 0 to 100 m");
  ExpectError(WriteWorld("res.yaml", "image: room.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n"), "res.yaml:2: field 'resolution'");
  ExpectError(WriteWorld("origin.yaml", "image: room.pgm\nresolution: 0.05\norigin: [.nan, 0, 0]\n"), "origin.yaml:3: field 'origin' must be finite");
  ExpectError(WriteWorld("noimage.yaml", "resolution: 0.05\norigin: [0, 0, 0]\n"), "noimage.yaml:1: ROS map: missing field 'image'");
}

}  // namespace
}  // namespace fpas::worlds
