// The fpas YAML world file (format in docs/worlds.md).

#include <algorithm>
#include <cmath>
#include <map>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"
#include "fpas/worlds/procedural.h"
#include "fpas/worlds/registry.h"
#include "image.h"
#include "yaml_util.h"

namespace fpas::worlds {

namespace {

class WorldFileReader {
 public:
  WorldFileReader(const std::filesystem::path& path, std::uint64_t seed) : file_(path), seed_(seed) {}

  WorldSpec Read() {
    const YAML::Node& root = file_.root();
    file_.CheckKeys(root, {"name", "description", "base", "base_options", "bounds", "terrain", "boxes", "cylinders", "meshes", "start", "goals"},
                    "the world file");
    WorldSpec world;
    if (root["base"]) world = Base(root);
    world.name = file_.Get<std::string>(root, "name", file_.path().stem().string(), "world");
    world.description = file_.Get<std::string>(root, "description", world.description.empty() ? "world file " + file_.path().filename().string() : world.description, "world");
    if (const YAML::Node b = root["bounds"]) {
      file_.CheckKeys(b, {"min", "max"}, "bounds");
      world.bounds = {Vector2(b, "min", "bounds"), Vector2(b, "max", "bounds")};
      if (const std::string problem = BoundsProblem(world.bounds); !problem.empty()) file_.Fail(b, "bounds " + problem);
    }
    if (const YAML::Node t = root["terrain"]) {
      world.terrain = Terrain(t, world);
    } else if (!root["base"]) {
      RequireBounds(root, world);
      world.terrain = HeightGrid::Flat(world.bounds, 5.0);
    }
    RequireBounds(root, world);
    for (const YAML::Node& b : Sequence(root, "boxes")) world.boxes.push_back(Box(b, world.boxes.size()));
    for (const YAML::Node& c : Sequence(root, "cylinders")) world.cylinders.push_back(Cylinder(c, world.cylinders.size()));
    for (const YAML::Node& m : Sequence(root, "meshes")) world.meshes.push_back(Mesh(m, world.meshes.size()));
    if (const YAML::Node s = root["start"]) {
      file_.CheckKeys(s, {"position", "yaw"}, "start");
      world.start = Pose2{Vector2(s, "position", "start"), file_.Get<double>(s, "yaw", 0.0, "start")};
    } else if (!root["base"]) {
      world.start = Pose2{0.5 * (world.bounds.min_m + world.bounds.max_m), 0.0};
    }
    if (const YAML::Node g = root["goals"]) {
      if (!g.IsSequence()) file_.Fail(g, "'goals' must be a list of [x, y]");
      world.goals.clear();
      for (std::size_t k = 0; k < g.size(); ++k) world.goals.push_back(Vec(g[k], 2, "goals[" + std::to_string(k) + "]").head<2>());
    }
    return world;
  }

 private:
  void RequireBounds(const YAML::Node& root, const WorldSpec& world) const {
    if ((world.bounds.Size().array() <= 0.0).any()) {
      file_.Fail(root, "missing field 'bounds' (needed unless 'base' or a heightmap terrain gives the extent)");
    }
  }

  WorldSpec Base(const YAML::Node& root) {
    const std::string base = file_.Require<std::string>(root, "base", "world");
    WorldFileOptions options;
    if (const YAML::Node o = root["base_options"]) {
      file_.CheckKeys(o, {"wall_height", "cell_size", "scale", "mesh_dirs", "scenario", "scenario_index", "max_scenario_goals"},
                      "base_options");
      options.extrusion.wall_height_m = PositiveOr(o, "wall_height", options.extrusion.wall_height_m, "base_options");
      options.map_cell_m = PositiveOr(o, "cell_size", options.map_cell_m, "base_options");
      options.ros_map_scale = PositiveOr(o, "scale", options.ros_map_scale, "base_options");
      options.scenarios.max_goals = file_.Get<std::size_t>(o, "max_scenario_goals", options.scenarios.max_goals, "base_options");
      if (const YAML::Node i = o["scenario_index"]) {
        const long long index = file_.As<long long>(i, "base_options.scenario_index");
        if (index < 0) file_.Fail(i, "base_options.scenario_index must be >= 0 (0 is the first scenario), not " + std::to_string(index));
        options.scenarios.index = static_cast<std::size_t>(index);
      }
      if (o["scenario"]) options.scenario_file = file_.PathField(o, "scenario", "base_options");
      for (const std::string& d : file_.Get<std::vector<std::string>>(o, "mesh_dirs", {}, "base_options")) {
        options.sdf.mesh_dirs.push_back(std::filesystem::path(d).is_absolute() ? std::filesystem::path(d) : file_.path().parent_path() / d);
      }
    }
    // A base is a built-in name or a file relative to this one.
    const std::filesystem::path as_path(base);
    const bool is_file = as_path.has_extension() || as_path.has_parent_path();
    const std::string target = is_file && as_path.is_relative() ? (file_.path().parent_path() / as_path).string() : base;
    try {
      return LoadWorldUnchecked(target, seed_, options);
    } catch (const InputError& e) {
      file_.Fail(root["base"], std::string("base: ") + e.what());
    }
  }

  std::vector<YAML::Node> Sequence(const YAML::Node& root, const char* key) const {
    std::vector<YAML::Node> out;
    const YAML::Node s = root[key];
    if (!s) return out;
    if (!s.IsSequence()) file_.Fail(s, std::string("'") + key + "' must be a list");
    for (const auto& item : s) out.push_back(item);
    return out;
  }

  Eigen::VectorXd Vec(const YAML::Node& node, std::size_t n, const std::string& field) const {
    const std::vector<double> v = file_.As<std::vector<double>>(node, field);
    if (v.size() != n) file_.Fail(node, "field '" + field + "' needs " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(v[k])) file_.Fail(node, "field '" + field + "' has a value that is not finite (value: " + YamlFile::Dump(node) + ")");
      out[static_cast<Eigen::Index>(k)] = v[k];
    }
    return out;
  }
  Vec2 Vector2(const YAML::Node& map, const char* key, const std::string& ctx) const {
    if (!map[key]) file_.Fail(map, ctx + ": missing field '" + key + "'");
    return Vec(map[key], 2, ctx + "." + key);
  }
  Vec3 Vector3(const YAML::Node& map, const char* key, const std::string& ctx) const {
    if (!map[key]) file_.Fail(map, ctx + ": missing field '" + key + "'");
    return Vec(map[key], 3, ctx + "." + key);
  }

  /// [x, y, z], [x, y, z, yaw] or [x, y, z, roll, pitch, yaw].
  Eigen::Isometry3d Pose(const YAML::Node& map, const std::string& ctx) const {
    const YAML::Node node = map["pose"];
    if (!node) file_.Fail(map, ctx + ": missing field 'pose'");
    const std::vector<double> v = file_.As<std::vector<double>>(node, ctx + ".pose");
    if (v.size() != 3 && v.size() != 4 && v.size() != 6) file_.Fail(node, ctx + ".pose must be [x, y, z], [x, y, z, yaw] or [x, y, z, roll, pitch, yaw]");
    const Eigen::VectorXd p = Vec(node, v.size(), ctx + ".pose");
    const double roll = v.size() == 6 ? p[3] : 0.0, pitch = v.size() == 6 ? p[4] : 0.0;
    const double yaw = v.size() == 6 ? p[5] : v.size() == 4 ? p[3] : 0.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p.head<3>();
    T.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) * Eigen::AngleAxisd(roll, Vec3::UnitX())).toRotationMatrix();
    return T;
  }

  double Positive(const YAML::Node& map, const char* key, const std::string& ctx) const {
    const double v = file_.Require<double>(map, key, ctx);
    if (!(v > 0.0) || !std::isfinite(v)) file_.Fail(map[key], ctx + "." + key + " must be positive");
    return v;
  }
  double PositiveOr(const YAML::Node& map, const char* key, double fallback, const std::string& ctx) const {
    return map[key] ? Positive(map, key, ctx) : fallback;
  }

  /// A terrain cell too small for the bounds would allocate gigabytes before any check runs.
  double TerrainCell(const YAML::Node& t, double fallback, const WorldSpec& world) const {
    const double cell = PositiveOr(t, "cell", fallback, "terrain");
    const Vec2 n = (world.bounds.Size() / cell).array().ceil() + 1.0;
    if (n.x() * n.y() > static_cast<double>(kMaxTerrainSamples)) {
      file_.Fail(t["cell"] ? t["cell"] : t, "terrain.cell is too small for the bounds (value: " + Number(cell) + " m; more than " +
                                                std::to_string(kMaxTerrainSamples) + " samples)");
    }
    return cell;
  }

  HeightGrid Terrain(const YAML::Node& t, WorldSpec& world) const {
    if (t.IsScalar()) {
      if (t.Scalar() != "flat") file_.Fail(t, "terrain must be 'flat' or a map with 'type: flat | heightmap | noise'");
      RequireBounds(file_.root(), world);
      return HeightGrid::Flat(world.bounds, 5.0);
    }
    file_.RequireMap(t, "terrain");
    const std::string type = file_.Require<std::string>(t, "type", "terrain");
    if (type == "flat") {
      file_.CheckKeys(t, {"type", "height", "cell"}, "terrain (flat)");
      RequireBounds(file_.root(), world);
      HeightGrid grid = HeightGrid::Flat(world.bounds, TerrainCell(t, 5.0, world));
      std::fill(grid.heights_m.begin(), grid.heights_m.end(), static_cast<float>(file_.Get<double>(t, "height", 0.0, "terrain")));
      return grid;
    }
    if (type == "noise") {
      file_.CheckKeys(t, {"type", "cell", "amplitude", "wavelength", "octaves"}, "terrain (noise)");
      RequireBounds(file_.root(), world);
      NoiseTerrainOptions o;
      o.cell_size_m = TerrainCell(t, o.cell_size_m, world);
      o.amplitude_m = file_.Get<double>(t, "amplitude", o.amplitude_m, "terrain");
      if (!(o.amplitude_m >= 0.0 && o.amplitude_m <= kMaxNoiseAmplitude_m)) {
        file_.Fail(t["amplitude"] ? t["amplitude"] : t, "terrain.amplitude must be from 0 to " + Number(kMaxNoiseAmplitude_m) + " m (value: " +
                                       Number(o.amplitude_m) + ")");
      }
      o.wavelength_m = PositiveOr(t, "wavelength", o.wavelength_m, "terrain");
      const double octaves = file_.Get<double>(t, "octaves", o.octaves, "terrain");
      // Each octave halves the wavelength: below the cell it adds only aliasing noise, and its
      // lattice grows four-fold (1e9 octaves took minutes and gigabytes).
      const double finest = std::max(1.0, std::floor(std::log2(o.wavelength_m / o.cell_size_m)) + 1.0);
      if (!(octaves >= 1.0 && octaves <= finest) || octaves != std::floor(octaves)) {
        // The default octave count can fail too (a wavelength under two cells): the node may be absent.
        file_.Fail(t["octaves"] ? t["octaves"] : t, "terrain.octaves must be a whole number from 1 to " + Number(finest) +
                                     " (the finest octave's wavelength, wavelength / 2^(octaves - 1), at least one cell; value: " +
                                     Number(octaves) + ")");
      }
      o.octaves = static_cast<int>(octaves);
      try {
        return MakeNoiseTerrain(world.bounds, o, seed_);
      } catch (const InputError& e) {
        file_.Fail(t, e.what());
      }
    }
    if (type == "heightmap") {
      file_.CheckKeys(t, {"type", "image", "cell", "height_scale", "height_offset", "origin"}, "terrain (heightmap)");
      const std::filesystem::path image_path = file_.PathField(t, "image", "terrain");
      GrayImage image;
      try {
        image = LoadGrayImage(image_path, {}, kMaxTerrainSamples);
      } catch (const InputError& e) {
        file_.Fail(t["image"], std::string("terrain.image: ") + e.what());
      }
      if (image.width < 2 || image.height < 2) file_.Fail(t["image"], "terrain.image needs at least 2 x 2 pixels");
      HeightGrid grid;
      grid.cell_size_m = PositiveOr(t, "cell", 1.0, "terrain");
      grid.cols = image.width;
      grid.rows = image.height;
      const bool has_bounds = (world.bounds.Size().array() > 0.0).all();
      grid.origin_m = t["origin"] ? Vector2(t, "origin", "terrain") : has_bounds ? world.bounds.min_m : Vec2::Zero();
      const double scale = file_.Get<double>(t, "height_scale", 1.0, "terrain"), offset = file_.Get<double>(t, "height_offset", 0.0, "terrain");
      grid.heights_m.resize(static_cast<std::size_t>(grid.cols) * grid.rows);
      for (int row = 0; row < grid.rows; ++row) {
        for (int col = 0; col < grid.cols; ++col) {
          // Image row 0 is the north (max y) edge; white = offset + scale.
          grid.heights_m[static_cast<std::size_t>(row) * grid.cols + col] =
              static_cast<float>(offset + scale * image.At(col, image.height - 1 - row) / 255.0);
        }
      }
      if (!has_bounds) {
        world.bounds = {grid.origin_m, grid.origin_m + grid.Extent()};
        if (const std::string problem = BoundsProblem(world.bounds); !problem.empty()) {
          file_.Fail(t, "the bounds the heightmap gives, " + problem);
        }
      }
      return grid;
    }
    file_.Fail(t["type"], "terrain.type must be flat, heightmap or noise (got '" + type + "')");
  }

  BoxObstacle Box(const YAML::Node& b, std::size_t k) const {
    const std::string ctx = "boxes[" + std::to_string(k) + "]";
    file_.CheckKeys(b, {"pose", "size", "name"}, ctx);
    BoxObstacle box;
    box.T_world_box = Pose(b, ctx);
    box.half_extents_m = 0.5 * Vector3(b, "size", ctx);
    if ((box.half_extents_m.array() <= 0.0).any()) file_.Fail(b["size"], ctx + ".size must be positive");
    box.name = file_.Get<std::string>(b, "name", ctx, ctx);
    return box;
  }

  CylinderObstacle Cylinder(const YAML::Node& c, std::size_t k) const {
    const std::string ctx = "cylinders[" + std::to_string(k) + "]";
    file_.CheckKeys(c, {"center", "radius", "height", "name"}, ctx);
    return {Vector3(c, "center", ctx), Positive(c, "radius", ctx), Positive(c, "height", ctx), file_.Get<std::string>(c, "name", ctx, ctx)};
  }

  MeshInstance Mesh(const YAML::Node& m, std::size_t k) {
    const std::string ctx = "meshes[" + std::to_string(k) + "]";
    file_.CheckKeys(m, {"file", "pose", "scale", "name"}, ctx);
    MeshInstance instance;
    const std::filesystem::path mesh_path = file_.PathField(m, "file", ctx);
    try {
      auto it = meshes_.find(mesh_path.string());
      instance.mesh = it != meshes_.end() ? it->second : (meshes_[mesh_path.string()] = LoadTriangleMesh(mesh_path));
    } catch (const InputError& e) {
      file_.Fail(m["file"], ctx + ".file: " + e.what());
    }
    instance.T_world_mesh = m["pose"] ? Pose(m, ctx) : Eigen::Isometry3d::Identity();
    if (const YAML::Node s = m["scale"]) {
      instance.scale = s.IsScalar() ? Vec3::Constant(file_.As<double>(s, ctx + ".scale")) : Vec3(Vec(s, 3, ctx + ".scale"));
      if ((instance.scale.array() == 0.0).any()) file_.Fail(s, ctx + ".scale must be non-zero");
    }
    instance.name = file_.Get<std::string>(m, "name", mesh_path.stem().string(), ctx);
    return instance;
  }

  YamlFile file_;
  std::uint64_t seed_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace

WorldSpec LoadYamlWorld(const std::filesystem::path& path, std::uint64_t world_seed) {
  // World files being read, outermost first: a `base:` chain that returns to one is a cycle.
  thread_local std::vector<std::filesystem::path> reading;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path);
  if (std::find(reading.begin(), reading.end(), canonical) != reading.end()) {
    throw InputError("world file '" + path.string() + "' is its own base (the 'base:' chain loops)");
  }
  reading.push_back(canonical);
  struct Pop {
    ~Pop() { reading.pop_back(); }
  } pop;
  return WorldFileReader(path, world_seed).Read();
}

}  // namespace fpas::worlds
