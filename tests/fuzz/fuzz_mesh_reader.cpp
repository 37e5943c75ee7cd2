// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the mesh reader (assimp through swz::LoadTriangleMesh, then the project's own
// processing: vertex merging, closedness, orientation, convex hull, volume, winding number). The first
// byte picks the format: 's' STL, 'o' OBJ, 'p' PLY, 'd' COLLADA (.dae); any other byte: STL. The rest
// is the file's bytes, written to a scratch file with that extension.
// Expected outcomes: a mesh, or swz::InputError. Findings: a crash, a hang (libFuzzer's -timeout), a
// sanitizer report, any other exception, or a mesh that breaks TriangleMesh's invariants (non-finite
// vertex, index out of range, a closed mesh without a positive finite volume or a hull).
// assimp itself runs in a child process (src/io/isolated_read.h), as the CLI asks: its crashes and hangs are
// expected InputErrors here ("the mesh reader crashed: ..."), and the deadline is 5 s, below libFuzzer's
// -timeout, so that a hang is seen to end in one.
#include <pthread.h>
#include <unistd.h>

#include <csignal>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fuzz_checks.h"
#include "swz/error.h"
#include "swz/mesh_reader.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#include <sanitizer/common_interface_defs.h>
#endif
#endif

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

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SWZ_FUZZ_WITH_ASAN 1
#endif
#endif
/// In the mesh reader's child process: its death is the parent's to report (as an InputError), so
/// libFuzzer's crash handlers, inherited through fork, must not record it as a finding of the fuzzer.
/// (AddressSanitizer still prints its report of the child's error, e.g. an operator new of 52 GB for a
/// PLY face count of 10^21, which a Release build's assimp catches as std::bad_alloc; run_fuzzers.sh
/// counts those reports as contained.)
static void ForgetTheFuzzersHandlers() {
#ifdef SWZ_FUZZ_WITH_ASAN
  __sanitizer_set_death_callback(nullptr);
#endif
  for (const int s : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE}) std::signal(s, SIG_DFL);
}

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  ::setenv("SWZ_MESH_READ_TIMEOUT_S", "5", 0);
  ::pthread_atfork(nullptr, nullptr, ForgetTheFuzzersHandlers);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string path = ScratchDir() + "/mesh" + Extension(static_cast<char>(data[0]));
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data) + 1, static_cast<std::streamsize>(size - 1));
    if (!out) std::abort();
  }
  try {
    // As the command line reads meshes: assimp in a child process.
    constexpr swz::MeshReaderIsolation kChild = swz::MeshReaderIsolation::kChildProcess;
    CheckMesh(*swz::LoadTriangleMesh(path, Eigen::Vector3d::Ones(), kChild));
    CheckMesh(*swz::LoadTriangleMesh(path, Eigen::Vector3d(-1e-3, 2, 1), kChild));  // mirrored, scaled
  } catch (const swz::InputError&) {
    // The expected outcome for bad input.
  }
  std::remove(path.c_str());
  return 0;
}
