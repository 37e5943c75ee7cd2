// SPDX-License-Identifier: BSD-3-Clause
// Where the mesh reader runs (swz/mesh_reader.h, MeshReaderIsolation): the library's default does not
// fork (safe in a multi-threaded host), the CLI's child process is asked for, and both read the same
// triangles, bit for bit.
#include <gtest/gtest.h>
#include <pthread.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swz/mesh_reader.h"
#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

/// Every fork() of this process, counted by a pthread_atfork handler (it runs in the parent after
/// each fork, whoever calls it): independent of the code under test.
std::atomic<int> forks_seen{0};

void CountFork() {
  forks_seen.fetch_add(1);
}

int ForksSoFar() {
  static const bool registered = [] {
    ::pthread_atfork(nullptr, &CountFork, nullptr);
    return true;
  }();
  (void)registered;
  return forks_seen.load();
}

/// The same mesh: the same vertices (every bit of every coordinate) and triangles.
void ExpectBitIdentical(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.vertices_S.size(), b.vertices_S.size());
  ASSERT_FALSE(a.vertices_S.empty());
  EXPECT_EQ(
      std::memcmp(a.vertices_S.data(), b.vertices_S.data(), a.vertices_S.size() * sizeof a.vertices_S[0]), 0);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.closed_defect, b.closed_defect);
  EXPECT_EQ(a.orientation, b.orientation);
}

TEST(MeshReaderIsolation, TheLibraryReadsInProcessAndBothWaysGiveTheSameTriangles) {
  int meshes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("meshes"))) {
    if (entry.path().extension() != ".stl") continue;
    SCOPED_TRACE(entry.path().string());
    ++meshes;
    for (const Eigen::Vector3d& scale : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1e-3, 2e-3, 1e-3)}) {
      const int before = ForksSoFar();
      const auto in_process = LoadTriangleMesh(entry.path().string(), scale);  // the default
      EXPECT_EQ(ForksSoFar(), before) << "the library's default forked";
      const auto in_child =
          LoadTriangleMesh(entry.path().string(), scale, MeshReaderIsolation::kChildProcess);
      EXPECT_EQ(ForksSoFar(), before + 1) << "the child process was asked for (and the counter must see it)";
      ExpectBitIdentical(*in_process, *in_child);
    }
  }
  EXPECT_GE(meshes, 5);
}

TEST(MeshReaderIsolation, LoadRobotDoesNotForkUnlessAsked) {
  const std::string urdf = test::SourcePath("robots/3rrs_iztech_mesh.urdf");
  int before = ForksSoFar();
  const RobotModel library = LoadRobot(urdf);  // RobotLoadOptions' default
  EXPECT_EQ(ForksSoFar(), before) << "LoadRobot's default forked";

  RobotLoadOptions isolated;
  isolated.mesh_reader = MeshReaderIsolation::kChildProcess;
  before = ForksSoFar();
  const RobotModel cli = LoadRobot(urdf, "", isolated);
  // One child per mesh file read (a file used at one scale by several elements is read once).
  std::map<std::string, int> files;
  std::vector<std::pair<const TriangleMesh*, const TriangleMesh*>> pairs;
  for (int b = 0; b < kNumBodies; ++b) {
    for (const bool visual : {false, true}) {
      const auto& mine = visual ? library.bodies[b].visuals : library.bodies[b].shapes;
      const auto& theirs = visual ? cli.bodies[b].visuals : cli.bodies[b].shapes;
      ASSERT_EQ(mine.size(), theirs.size());
      for (std::size_t s = 0; s < mine.size(); ++s) {
        if (!mine[s].mesh) continue;
        files[mine[s].mesh_path] += 1;
        pairs.emplace_back(mine[s].mesh.get(), theirs[s].mesh.get());
      }
    }
  }
  EXPECT_GE(files.size(), 5u);
  EXPECT_GE(ForksSoFar() - before, static_cast<int>(files.size()));
  for (const auto& [mine, theirs] : pairs) ExpectBitIdentical(*mine, *theirs);
}

}  // namespace
}  // namespace swz
