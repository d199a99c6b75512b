// Meshes through assimp: any format it reads, node hierarchies flattened,
// triangulated, with normals (generated when the file has none).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "viz/lazy_libs.h"  // assimp, opened on first use (its C API)
#include "viz/viz.h"

namespace mrknee::viz {

namespace fs = std::filesystem;

TriangleMesh loadMesh(const std::string& path, const Eigen::Affine3d& transform) {
  if (!fs::is_regular_file(path)) throw BadInput(path + ": no such mesh file");
  // PreTransformVertices applies the node transforms of CAD assemblies; the
  // normals are smoothed below 60 deg (assimp's default crease angle is 175).
  aiPropertyStore* props = aiCreatePropertyStore();
  aiSetImportPropertyFloat(props, AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);
  const aiScene* scene = aiImportFileExWithProperties(
      path.c_str(), aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals | aiProcess_SortByPType,
      nullptr, props);
  aiReleasePropertyStore(props);
  struct Release {
    const aiScene* s;
    ~Release() {
      if (s) aiReleaseImport(s);
    }
  } release{scene};
  if (!scene || !scene->mRootNode) throw BadInput(path + ": cannot read the mesh: " + aiGetErrorString());
  TriangleMesh out;
  const Eigen::Matrix3d normal_map = transform.linear().inverse().transpose();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines are not drawn
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D& v = mesh->mVertices[face.mIndices[k]];
        out.positions.push_back((transform * Vec3(v.x, v.y, v.z)).cast<float>());
        Vec3 n = mesh->HasNormals() ? Vec3(mesh->mNormals[face.mIndices[k]].x, mesh->mNormals[face.mIndices[k]].y,
                                           mesh->mNormals[face.mIndices[k]].z)
                                    : Vec3::UnitZ();
        n = normal_map * n;
        out.normals.push_back((n.norm() > 0 ? n.normalized() : Vec3::UnitZ()).cast<float>());
      }
    }
  }
  if (out.positions.empty()) throw BadInput(path + ": the mesh has no triangles");
  return out;
}

std::string builtInMeshDir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("MRKNEE_MESH_DIR")) candidates.emplace_back(env);
#ifdef MRKNEE_SOURCE_MESH_DIR
  candidates.emplace_back(MRKNEE_SOURCE_MESH_DIR);  // the source tree this program was built from
#endif
  // An installed program: PREFIX/bin/mrknee and PREFIX/share/mrknee/meshes.
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    const fs::path bin = fs::path(std::string(exe, static_cast<size_t>(n))).parent_path();
    candidates.push_back(bin / "../share/mrknee/meshes");
    candidates.push_back(bin / "meshes");
  }
  std::string tried;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c / "thigh.obj")) return c.lexically_normal().string();
    tried += " " + c.string();
  }
  throw BadInput("the built-in meshes (thigh.obj, ...) are not in any of:" + tried +
                 "; set MRKNEE_MESH_DIR to the viz/meshes folder of the source");
}

}  // namespace mrknee::viz
