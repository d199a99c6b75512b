// Meshes through assimp: any format it reads, node hierarchies flattened,
// triangulated, with normals (generated when the file has none).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <dlfcn.h>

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

// The file holding this code: the program, the Python module or libmrknee.so
// (dladdr, not /proc/self/exe, which is python3 for the module).
static fs::path codeFile() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&builtInMeshDir), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : p;
}

// Found relative to the file of the code, never through a compiled-in path, so
// that an installed mrknee does not depend on the checkout it was built from
// (issue 27). The build tree holds a copy at build/share/mrknee/meshes
// (viz/CMakeLists.txt), an install at PREFIX/share/mrknee/meshes.
std::string builtInMeshDir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("MRKNEE_MESH_DIR")) candidates.emplace_back(env);
  const fs::path file = codeFile();
  if (!file.empty()) {
    const fs::path dir = file.parent_path();
    const fs::path share = "share/mrknee/meshes";
    candidates.push_back(dir / ".." / share);              // PREFIX/bin/mrknee, PREFIX/lib/libmrknee.so; build/tests/, build/bench/
    candidates.push_back(dir / "../../../.." / share);     // PREFIX/lib/python3/dist-packages/mrknee/_mrknee.so
    candidates.push_back(dir / share);                     // build/mrknee
    candidates.push_back(dir / "../.." / share);           // build/python/mrknee/_mrknee.so
  }
  std::string tried;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c / "thigh.obj")) return c.lexically_normal().string();
    tried += " " + c.lexically_normal().string();
  }
  throw BadInput("the built-in meshes (thigh.obj, ...) are not in any of:" + tried +
                 "; set MRKNEE_MESH_DIR to the viz/meshes folder of the source");
}

}  // namespace mrknee::viz
