// Gazebo SDF worlds (the subset AEDE uses) through tinyxml2.

#include <tinyxml2.h>

#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"

namespace fpas::worlds {

namespace {

class SdfReader {
 public:
  SdfReader(const std::filesystem::path& path, const SdfImportOptions& options, std::vector<std::string>* missing)
      : path_(path), options_(options), missing_(missing) {}

  WorldSpec Read() {
    tinyxml2::XMLDocument doc;
    if (!std::filesystem::is_regular_file(path_)) throw InputError("SDF world '" + path_.string() + "' does not exist");
    if (doc.LoadFile(path_.c_str()) != tinyxml2::XML_SUCCESS) {
      throw InputError(path_.string() + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + doc.ErrorStr());
    }
    const tinyxml2::XMLElement* sdf = doc.FirstChildElement("sdf");
    const tinyxml2::XMLElement* xml_world = sdf ? sdf->FirstChildElement("world") : nullptr;
    if (xml_world == nullptr) throw InputError(path_.string() + ": no <sdf><world> element");

    // The saved state (poses after the user moved models in Gazebo) overrides the model poses.
    std::map<std::string, Eigen::Isometry3d> state_poses;
    for (const auto* state = xml_world->FirstChildElement("state"); state; state = state->NextSiblingElement("state")) {
      for (const auto* m = state->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
        if (const auto* pose = m->FirstChildElement("pose"); pose && m->Attribute("name")) {
          state_poses[m->Attribute("name")] = ParsePose(pose);
        }
      }
    }

    world_.name = path_.stem().string();
    world_.description = "Gazebo world " + path_.filename().string();
    auto pose_of = [&](const std::string& name, const tinyxml2::XMLElement* pose) {
      const auto it = state_poses.find(name);
      return it != state_poses.end() ? it->second : ParsePose(pose);
    };
    for (const auto* model = xml_world->FirstChildElement("model"); model; model = model->NextSiblingElement("model")) {
      const std::string name = model->Attribute("name") ? model->Attribute("name") : "model";
      AddModel(*model, name, pose_of(name, model->FirstChildElement("pose")));
    }
    // <include><uri>model://NAME</uri>: NAME/model.sdf in the world's folder or a mesh folder.
    for (const auto* include = xml_world->FirstChildElement("include"); include; include = include->NextSiblingElement("include")) {
      const auto* uri = include->FirstChildElement("uri");
      if (uri == nullptr || uri->GetText() == nullptr) throw InputError(Where(include) + ": <include> needs <uri>");
      tinyxml2::XMLDocument model_doc;
      const std::filesystem::path model_file = FindModel(uri->GetText(), include);
      if (model_doc.LoadFile(model_file.c_str()) != tinyxml2::XML_SUCCESS) {
        throw InputError(model_file.string() + ":" + std::to_string(model_doc.ErrorLineNum()) + ": malformed XML: " + model_doc.ErrorStr());
      }
      const auto* sdf_root = model_doc.FirstChildElement("sdf");
      const auto* model = sdf_root ? sdf_root->FirstChildElement("model") : nullptr;
      if (model == nullptr) throw InputError(model_file.string() + ": no <sdf><model> element");
      const auto* name_element = include->FirstChildElement("name");
      const std::string name = name_element && name_element->GetText() ? name_element->GetText()
                               : model->Attribute("name")                ? model->Attribute("name")
                                                                         : "model";
      AddModel(*model, name, pose_of(name, include->FirstChildElement("pose")) * ParsePose(model->FirstChildElement("pose")));
    }
    FinishBounds();
    return std::move(world_);
  }

 private:
  /// A model's <collision> geometry, which is what the physics and the LiDAR (Bullet) must see.
  /// <visual> is not read: a WorldSpec holds one geometry, which the renderer draws too. In AEDE's
  /// forest.world they never differ (the trees' visuals are the Branch and Bark submeshes of the
  /// very mesh their collision uses, the walls' are the same boxes, the houses' the same mesh).
  void AddModel(const tinyxml2::XMLElement& model, const std::string& name, const Eigen::Isometry3d& T_world_model) {
    for (const auto* link = model.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
      const Eigen::Isometry3d T_world_link = T_world_model * ParsePose(link->FirstChildElement("pose"));
      for (const auto* col = link->FirstChildElement("collision"); col; col = col->NextSiblingElement("collision")) {
        const auto* geometry = col->FirstChildElement("geometry");
        if (geometry != nullptr) AddGeometry(name, T_world_link * ParsePose(col->FirstChildElement("pose")), *geometry);
      }
    }
  }

  /// Folders searched for URIs: the world file's own, then the user's mesh folders.
  std::vector<std::filesystem::path> SearchDirs() const {
    std::vector<std::filesystem::path> dirs = {path_.parent_path()};
    dirs.insert(dirs.end(), options_.mesh_dirs.begin(), options_.mesh_dirs.end());
    return dirs;
  }

  /// model://a/b or file://a/b or a/b -> a/b.
  static std::filesystem::path UriPath(std::string uri) {
    for (const char* scheme : {"model://", "file://"}) {
      if (uri.rfind(scheme, 0) == 0) uri = uri.substr(std::string(scheme).size());
    }
    return uri;
  }

  std::filesystem::path FindModel(const std::string& uri, const tinyxml2::XMLElement* include) const {
    const std::filesystem::path rel = UriPath(uri);
    for (const auto& dir : SearchDirs()) {
      const std::filesystem::path candidate = (rel.is_absolute() ? rel : dir / rel) / "model.sdf";
      if (std::filesystem::is_regular_file(candidate)) return candidate;
    }
    throw InputError(Where(include) + ": included model '" + uri + "' not found (no model.sdf under " +
                     std::to_string(SearchDirs().size()) + " folder(s); add one with --mesh-dir)");
  }

  std::string Where(const tinyxml2::XMLElement* e) const { return path_.string() + ":" + std::to_string(e->GetLineNum()); }

  std::vector<double> Numbers(const tinyxml2::XMLElement* e, std::size_t count) const {
    std::vector<double> values;
    std::istringstream in(e && e->GetText() ? e->GetText() : "");
    double v;
    while (in >> v) values.push_back(v);
    if (values.size() != count || !in.eof()) {
      throw InputError(Where(e) + ": <" + e->Name() + "> needs " + std::to_string(count) + " numbers");
    }
    return values;
  }

  /// The numbers of a required child element (<box><size>, <cylinder><radius>, ...).
  std::vector<double> ChildNumbers(const tinyxml2::XMLElement* parent, const char* child, std::size_t count) const {
    const auto* e = parent->FirstChildElement(child);
    if (e == nullptr) throw InputError(Where(parent) + ": <" + parent->Name() + "> needs <" + child + ">");
    return Numbers(e, count);
  }

  double Number(const tinyxml2::XMLElement* parent, const char* child) const { return ChildNumbers(parent, child, 1)[0]; }

  Eigen::Isometry3d ParsePose(const tinyxml2::XMLElement* pose) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (pose == nullptr) return T;
    const std::vector<double> v = Numbers(pose, 6);
    T.translation() = Vec3(v[0], v[1], v[2]);
    T.linear() = (Eigen::AngleAxisd(v[5], Vec3::UnitZ()) * Eigen::AngleAxisd(v[4], Vec3::UnitY()) *
                  Eigen::AngleAxisd(v[3], Vec3::UnitX())).toRotationMatrix();
    return T;
  }

  void AddBox(const std::string& name, const Eigen::Isometry3d& T_world_box, const Vec3& size_m) {
    BoxObstacle box;
    box.T_world_box = T_world_box;
    box.half_extents_m = 0.5 * size_m;
    box.name = name;
    world_.boxes.push_back(box);
  }

  void AddGeometry(const std::string& name, const Eigen::Isometry3d& T, const tinyxml2::XMLElement& geometry) {
    if (const auto* box = geometry.FirstChildElement("box")) {
      const std::vector<double> s = ChildNumbers(box, "size", 3);
      AddBox(name, T, Vec3(s[0], s[1], s[2]));
    } else if (const auto* cyl = geometry.FirstChildElement("cylinder")) {
      const double radius = Number(cyl, "radius"), length = Number(cyl, "length");
      if (std::abs(T.linear()(2, 2) - 1.0) < 1e-6) {
        world_.cylinders.push_back({T.translation(), radius, length, name});
      } else {
        AddBox(name, T, Vec3(2 * radius, 2 * radius, length));  // tilted: bounding box stand-in
      }
    } else if (const auto* sphere = geometry.FirstChildElement("sphere")) {
      const double radius = Number(sphere, "radius");
      world_.cylinders.push_back({T.translation(), radius, 2 * radius, name});
    } else if (const auto* plane = geometry.FirstChildElement("plane")) {
      const std::vector<double> s = ChildNumbers(plane, "size", 2);
      const Vec2 c = T.translation().head<2>();
      Bounds2 b{c - 0.5 * Vec2(s[0], s[1]), c + 0.5 * Vec2(s[0], s[1])};
      plane_ = b;
      plane_z_m_ = T.translation().z();
    } else if (const auto* mesh = geometry.FirstChildElement("mesh")) {
      const auto* uri = mesh->FirstChildElement("uri");
      if (uri == nullptr || uri->GetText() == nullptr) throw InputError(Where(mesh) + ": <mesh> needs <uri>");
      Vec3 scale = Vec3::Ones();
      if (const auto* s = mesh->FirstChildElement("scale")) {
        const std::vector<double> v = Numbers(s, 3);
        scale = Vec3(v[0], v[1], v[2]);
      }
      std::shared_ptr<const TriangleMesh> loaded;
      try {
        loaded = Mesh(uri->GetText());
      } catch (const InputError& e) {
        throw InputError(Where(mesh) + ": model '" + name + "': " + e.what());
      }
      if (loaded) {
        world_.meshes.push_back({loaded, T, scale, name});
      } else {
        Eigen::Isometry3d T_box = T;
        const Vec3 size = options_.stand_in_size_m.cwiseProduct(scale);
        T_box.translate(Vec3(0, 0, 0.5 * size.z()));  // stands on the model's origin
        AddBox(name + " (stand-in)", T_box, size);
      }
    } else {
      const auto* kind = geometry.FirstChildElement();
      std::cerr << "fpas: warning: " << Where(&geometry) << ": geometry <" << (kind ? kind->Name() : "?")
                << "> of model '" << name << "' is not supported; skipped\n";
    }
  }

  /// Loads a mesh URI once (many models share one file); nullptr when it cannot be found.
  std::shared_ptr<const TriangleMesh> Mesh(const std::string& uri) {
    if (auto it = meshes_.find(uri); it != meshes_.end()) return it->second;
    const std::vector<std::filesystem::path> dirs = SearchDirs();
    std::shared_ptr<const TriangleMesh> mesh;
    const std::filesystem::path rel_path = UriPath(uri);
    for (const auto& dir : dirs) {
      for (const std::filesystem::path& candidate : {rel_path.is_absolute() ? rel_path : dir / rel_path, dir / rel_path.filename()}) {
        if (!mesh && std::filesystem::is_regular_file(candidate)) mesh = LoadTriangleMesh(candidate);
      }
    }
    if (!mesh) {
      std::cerr << "fpas: warning: " << path_.string() << ": mesh '" << uri << "' not found (searched "
                << dirs.size() << " folder(s)); using a stand-in box\n";
      if (missing_ != nullptr) missing_->push_back(uri);
    }
    meshes_[uri] = mesh;
    return mesh;
  }

  void FinishBounds() {
    if (plane_) {
      world_.bounds = *plane_;
    } else {
      Eigen::AlignedBox2d box;
      for (const auto& b : world_.boxes) box.extend(b.T_world_box.translation().head<2>());
      for (const auto& c : world_.cylinders) box.extend(c.center_m.head<2>());
      for (const auto& m : world_.meshes) box.extend(m.T_world_mesh.translation().head<2>());
      if (box.isEmpty()) throw InputError(path_.string() + ": the world has no ground plane and no obstacles");
      world_.bounds = {box.min() - Vec2::Constant(10.0), box.max() + Vec2::Constant(10.0)};
    }
    if (const std::string problem = BoundsProblem(world_.bounds); !problem.empty()) {
      throw InputError(path_.string() + ": the world's bounds (" + (plane_ ? "its ground plane's size" : "its models' extent + 10 m") +
                       ") " + problem);
    }
    world_.terrain = HeightGrid::Flat(world_.bounds, 5.0);
    std::fill(world_.terrain.heights_m.begin(), world_.terrain.heights_m.end(), static_cast<float>(plane_z_m_));
    // Gazebo (and AEDE) spawn the vehicle at the origin.
    world_.start = Pose2{world_.bounds.Contains(Vec2::Zero()) ? Vec2::Zero() : Vec2(0.5 * (world_.bounds.min_m + world_.bounds.max_m)), 0.0};
  }

  std::filesystem::path path_;
  const SdfImportOptions& options_;
  std::vector<std::string>* missing_;
  WorldSpec world_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
  std::optional<Bounds2> plane_;
  double plane_z_m_ = 0.0;
};

}  // namespace

WorldSpec LoadSdfWorld(const std::filesystem::path& path, const SdfImportOptions& options,
                       std::vector<std::string>* missing_meshes) {
  return SdfReader(path, options, missing_meshes).Read();
}

}  // namespace fpas::worlds
