// libFuzzer target: the mesh reader (assimp through swz::LoadTriangleMesh, then the project's own
// processing: vertex merging, closedness, orientation, convex hull, volume, winding number). The first
// byte picks the format: 's' STL, 'o' OBJ, 'p' PLY, 'd' COLLADA (.dae); any other byte: STL. The rest
// is the file's bytes, written to a scratch file with that extension.
// Expected outcomes: a mesh, or swz::InputError. Findings: a crash, a hang (libFuzzer's -timeout), a
// sanitizer report, any other exception, or a mesh that breaks TriangleMesh's invariants (non-finite
// vertex, index out of range, a closed mesh without a positive finite volume or a hull).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fuzz_checks.h"
#include "swz/error.h"
#include "swz/triangle_mesh.h"

namespace {

using swz::fuzz::Finite;
using swz::fuzz::Require;

/// A scratch folder of this process, made once.
const std::string& ScratchDir() {
  static const std::string dir = [] {
    char pattern[] = "/tmp/swz_fuzz_mesh_XXXXXX";
    const char* made = ::mkdtemp(pattern);
    if (made == nullptr) std::abort();
    return std::string(made);
  }();
  return dir;
}

const char* Extension(char format) {
  switch (format) {
    case 'o': return ".obj";
    case 'p': return ".ply";
    case 'd': return ".dae";
    default: return ".stl";
  }
}

void CheckMesh(const swz::TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices_S.size());
  Require(!mesh.triangles.empty(), "a mesh without triangles was accepted");
  for (const Eigen::Vector3d& v : mesh.vertices_S) Require(Finite(v), "non-finite vertex");
  for (const auto& t : mesh.triangles) {
    for (const int k : t) Require(k >= 0 && k < n, "triangle index out of range");
  }
  if (!mesh.closed()) return;
  Require(mesh.orientation == 1 || mesh.orientation == -1, "closed mesh without an orientation");
  const double volume = swz::MeshVolume_m3(mesh);
  Require(Finite(volume) && volume > 0, "closed mesh without a positive finite volume");
  Require(mesh.hull_vertices_S.size() >= 4 && !mesh.hull_triangles.empty(), "closed mesh without a hull");
  const int h = static_cast<int>(mesh.hull_vertices_S.size());
  for (const auto& t : mesh.hull_triangles) {
    for (const int k : t) Require(k >= 0 && k < h, "hull index out of range");
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices_S) centroid += v;
  centroid /= n;
  const double w = swz::WindingNumber(mesh, centroid);
  Require(!std::isnan(w), "NaN winding number");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string path = ScratchDir() + "/mesh" + Extension(static_cast<char>(data[0]));
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data) + 1, static_cast<std::streamsize>(size - 1));
    if (!out) std::abort();
  }
  try {
    CheckMesh(*swz::LoadTriangleMesh(path));
    CheckMesh(*swz::LoadTriangleMesh(path, Eigen::Vector3d(-1e-3, 2, 1)));  // mirrored, scaled
  } catch (const swz::InputError&) {
    // The expected outcome for bad input.
  }
  std::remove(path.c_str());
  return 0;
}
