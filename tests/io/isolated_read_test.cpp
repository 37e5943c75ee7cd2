// SPDX-License-Identifier: BSD-3-Clause
// The mesh reader's child process: whatever the reader does (returns, throws, crashes, hangs, exits),
// the caller gets the triangles bit for bit or one InputError naming the file, and swz goes on.
#include "io/isolated_read.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

#include "input_error_matchers.h"
#include "swz/error.h"

namespace swz {
namespace {

TEST(IsolatedRead, TrianglesComeBackBitForBit) {
  TriangleSoup sent(1000);
  for (size_t t = 0; t < sent.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      sent[t][k] = Eigen::Vector3d(std::nextafter(0.1 * static_cast<double>(t), 1.0), -0.0,
                                   std::numeric_limits<double>::min() * k);
    }
  }
  sent[7][1].x() = std::numeric_limits<double>::denorm_min();
  const TriangleSoup received = ReadTrianglesInChild(
      "m.stl", [&] { return sent; }, 30);
  ASSERT_EQ(received.size(), sent.size());
  for (size_t t = 0; t < sent.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(std::memcmp(&received[t][k][c], &sent[t][k][c], sizeof(double)), 0) << t << " " << k;
      }
    }
  }
  EXPECT_TRUE(ReadTrianglesInChild(
                  "empty.stl", [] { return TriangleSoup(); }, 30)
                  .empty());
}

TEST(IsolatedRead, EveryWayTheReaderCanFailIsOneInputError) {
  // An InputError keeps its message; anything else names the file.
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "a.stl", []() -> TriangleSoup { throw InputError("a.stl: bad facet 3"); }, 30);
      },
      "^a\\.stl: bad facet 3$"));
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "b.obj", []() -> TriangleSoup { throw std::runtime_error("vector::reserve"); }, 30);
      },
      "^b\\.obj: cannot read mesh \\(vector::reserve\\)$"));
  // A crash (assimp 5.2's COLLADA reader read past an array, its PLY reader freed what it had not
  // allocated: fuzz_mesh_reader findings).
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "c.dae",
            []() -> TriangleSoup {
              std::raise(SIGSEGV);
              return {};
            },
            30);
      },
      // (Under AddressSanitizer its SEGV handler reports the crash and exits with 1.)
      "^c\\.dae: cannot read mesh \\(the mesh reader (crashed: SIGSEGV|failed with exit code 1)(: .*)?\\)$"));
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "d.ply", []() -> TriangleSoup { std::abort(); }, 30);
      },
      "^d\\.ply: cannot read mesh \\(the mesh reader crashed: SIGABRT(: .*)?\\)$"));
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "e.stl", []() -> TriangleSoup { std::_Exit(7); }, 30);
      },
      "^e\\.stl: cannot read mesh \\(the mesh reader failed with exit code 7\\)$"));
  // A hang (assimp's PLY reader on a header without end_header, its COLLADA reader on a stray byte):
  // killed at the deadline.
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "f.ply",
            []() -> TriangleSoup {
              for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
            },
            0.3);
      },
      "^f\\.ply: cannot read mesh \\(the mesh reader did not finish in 0\\.3 s; SWZ_MESH_READ_TIMEOUT_S "
      "sets"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  // What a dying reader prints (glibc: "free(): invalid pointer") is in the message, not on swz's stderr.
  EXPECT_TRUE(test::ThrowsInputError(
      [] {
        ReadTrianglesInChild(
            "h.ply",
            []() -> TriangleSoup {
              std::fputs("some progress\nfree(): invalid pointer\n", stderr);
              std::fflush(stderr);
              std::abort();
            },
            30);
      },
      "^h\\.ply: cannot read mesh \\(the mesh reader crashed: SIGABRT: free\\(\\): invalid pointer\\)$"));
  // And the caller goes on: the next read works.
  EXPECT_EQ(ReadTrianglesInChild(
                "g.stl", [] { return TriangleSoup(2); }, 30)
                .size(),
            2u);
}

TEST(IsolatedRead, DeadlineGrowsWithTheFileAndTheEnvironmentSetsIt) {
  ::unsetenv("SWZ_MESH_READ_TIMEOUT_S");
  EXPECT_EQ(MeshReadDeadline_s(0), 20);
  EXPECT_EQ(MeshReadDeadline_s(50'000'000), 120);
  ::setenv("SWZ_MESH_READ_TIMEOUT_S", "2.5", 1);
  EXPECT_EQ(MeshReadDeadline_s(50'000'000), 2.5);
  for (const char* bad : {"0", "-1", "ten", "nan", "1s"}) {
    ::setenv("SWZ_MESH_READ_TIMEOUT_S", bad, 1);
    EXPECT_TRUE(
        test::ThrowsInputError([] { MeshReadDeadline_s(0); },
                               "^SWZ_MESH_READ_TIMEOUT_S=\".*\" is not a positive number of seconds$"))
        << bad;
  }
  ::unsetenv("SWZ_MESH_READ_TIMEOUT_S");
}

}  // namespace
}  // namespace swz
