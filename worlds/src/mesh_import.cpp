// Triangle meshes through assimp, and a mesh file as a whole world.

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "fpas/common/error.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/importers.h"

namespace fpas::worlds {

namespace {

void CollectNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& T_parent, TriangleMesh& out) {
  const aiMatrix4x4 T = T_parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<std::int32_t>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = T * mesh.mVertices[v];
      out.vertices_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (aiProcess_SortByPType keeps them apart)
      out.triangles.push_back({base + static_cast<std::int32_t>(face.mIndices[0]), base + static_cast<std::int32_t>(face.mIndices[1]),
                               base + static_cast<std::int32_t>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) CollectNode(scene, *node.mChildren[c], T, out);
}

}  // namespace

std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("mesh '" + path.string() + "' does not exist");
  Assimp::Importer importer;
  // Keep the file's geometry as is: triangulate polygons, but do not weld, optimize or flip.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError("mesh '" + path.string() + "' cannot be read: " + importer.GetErrorString());
  }
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = path.string();
  // assimp turns COLLADA into its Y-up convention whatever the file's <up_axis>; fpas (like
  // Gazebo) is Z-up, so rotate back: (x, y, z) -> (x, -z, y). Other formats stay as stored.
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  aiMatrix4x4 T_root;
  if (ext == ".dae") T_root = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
  CollectNode(*scene, *scene->mRootNode, T_root, *mesh);
  if (mesh->triangles.empty()) throw InputError("mesh '" + path.string() + "' has no triangles");
  for (const Eigen::Vector3f& v : mesh->vertices_m) {
    if (!v.allFinite()) throw InputError("mesh '" + path.string() + "' has a vertex that is not finite");
  }
  return mesh;
}

WorldSpec LoadMeshWorld(const std::filesystem::path& path) {
  WorldSpec world;
  world.name = path.stem().string();
  world.description = "mesh " + path.filename().string();
  MeshInstance instance;
  instance.mesh = LoadTriangleMesh(path);
  instance.name = world.name;
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& v : instance.mesh->vertices_m) box.extend(v);
  world.meshes.push_back(instance);
  // A 1 m margin: room to drive around a single object, and a valid extent for a flat wall.
  world.bounds = {box.min().head<2>().cast<double>() - Vec2::Ones(), box.max().head<2>().cast<double>() + Vec2::Ones()};
  if (const std::string problem = BoundsProblem(world.bounds); !problem.empty()) {
    throw InputError("mesh world '" + path.string() + "': its extent + 1 m gives bounds " + problem);
  }
  // Flat ground at the mesh's floor; a mesh world larger than a few hundred metres needs no
  // finer flat terrain than 5 m cells.
  world.terrain = HeightGrid::Flat(world.bounds, 5.0);
  std::fill(world.terrain.heights_m.begin(), world.terrain.heights_m.end(), box.min().z());
  const Vec2 wanted = world.bounds.Contains(Vec2::Zero()) ? Vec2::Zero() : Vec2(0.5 * (world.bounds.min_m + world.bounds.max_m));
  world.start.position_m = NearestFreePoint(world, wanted, {}, /*prefer_enclosed=*/true);
  return world;
}

}  // namespace fpas::worlds
