// SPDX-License-Identifier: BSD-3-Clause
// Meshes: reading (every format the robots may use), closedness, volume, containment, convexity, and
// the shipped meshes of the Izmir robot.
#include "swz/mesh_reader.h"

#include <gtest/gtest.h>

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include <unistd.h>

#include "input_error_matchers.h"
#include "swz/error.h"
#include "test_robots.h"

namespace swz {
namespace {

namespace fs = std::filesystem;

/// The closed cube [0, side]^3 as 8 corners and 12 outward triangles.
void Cube(double side, std::vector<Eigen::Vector3d>* v, std::vector<std::array<int, 3>>* f) {
  v->clear();
  for (int c = 0; c < 8; ++c) v->emplace_back(c & 1 ? side : 0, c & 2 ? side : 0, c & 4 ? side : 0);
  *f = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
}

/// Writes the cube through assimp's exporter in `format_id` (one mesh, identity root).
void ExportCube(double side, const std::string& format_id, const std::string& path) {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  Cube(side, &v, &f);
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMaterials = 1;
  auto* mesh = new aiMesh();
  mesh->mMaterialIndex = 0;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(v.size());
  mesh->mVertices = new aiVector3D[v.size()];
  for (size_t i = 0; i < v.size(); ++i)
    mesh->mVertices[i] =
        aiVector3D(static_cast<float>(v[i].x()), static_cast<float>(v[i].y()), static_cast<float>(v[i].z()));
  mesh->mNumFaces = static_cast<unsigned>(f.size());
  mesh->mFaces = new aiFace[f.size()];
  for (size_t i = 0; i < f.size(); ++i) {
    mesh->mFaces[i].mNumIndices = 3;
    mesh->mFaces[i].mIndices = new unsigned[3]{static_cast<unsigned>(f[i][0]), static_cast<unsigned>(f[i][1]),
                                               static_cast<unsigned>(f[i][2])};
  }
  scene.mMeshes = new aiMesh* [1] { mesh };
  scene.mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(&scene, format_id, path), AI_SUCCESS) << exporter.GetErrorString();
}

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swz_mesh_files_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(MeshFiles, EveryFormatReadsTheSameClosedCube) {
  for (const auto& [format, name] :
       std::vector<std::pair<std::string, std::string>>{{"stl", "cube.stl"},
                                                        {"stlb", "cube_binary.stl"},
                                                        {"obj", "cube.obj"},
                                                        {"collada", "cube.dae"},
                                                        {"ply", "cube.ply"}}) {
    SCOPED_TRACE(name);
    ExportCube(0.25, format, Path(name));
    const auto mesh = LoadTriangleMesh(Path(name));
    EXPECT_EQ(mesh->vertices_S.size(), 8u);  // STL's repeated corners merged
    EXPECT_EQ(mesh->triangles.size(), 12u);
    EXPECT_TRUE(mesh->closed()) << mesh->closed_defect;
    EXPECT_EQ(mesh->orientation, 1);
    EXPECT_TRUE(mesh->convex);
    EXPECT_EQ(mesh->shell_seed_vertices.size(), 1u);
    EXPECT_NEAR(MeshVolume_m3(*mesh), 0.25 * 0.25 * 0.25, 1e-12);
    // Scaled, and mirrored (the orientation is kept by flipping the triangles).
    EXPECT_NEAR(MeshVolume_m3(*LoadTriangleMesh(Path(name), {2, 3, 4})), 24 * 0.015625, 1e-12);
    const auto mirrored = LoadTriangleMesh(Path(name), {-1, 1, 1});
    EXPECT_EQ(mirrored->orientation, 1);
    EXPECT_TRUE(MeshContainsPoint(*mirrored, {-0.1, 0.1, 0.1}));
  }
}

TEST_F(MeshFiles, TriangleCountsAreEstimatedBeforeReading) {
  ExportCube(0.25, "stlb", Path("cube_binary.stl"));
  ExportCube(0.25, "ply", Path("cube.ply"));
  ExportCube(0.25, "stl", Path("cube.stl"));
  EXPECT_EQ(EstimateMeshTriangles(Path("cube_binary.stl")), 12u);  // binary STL: the header's count
  EXPECT_EQ(EstimateMeshTriangles(Path("cube.ply")), 12u);         // PLY: "element face 12"
  EXPECT_EQ(EstimateMeshTriangles(Path("cube.stl")), 12u);         // ASCII STL: its facets counted
  EXPECT_EQ(EstimateMeshTriangles(Path("none.stl")), 0u);
  // A binary STL of exactly the limit loads unasked, one triangle more is refused (sparse files: the
  // estimate reads the header and the size only).
  for (const size_t n : {kMaxMeshTrianglesUnasked, kMaxMeshTrianglesUnasked + 1}) {
    const std::string path = Path("big" + std::to_string(n) + ".stl");
    {
      std::ofstream out(path, std::ios::binary);
      const char header[80] = {};
      out.write(header, sizeof header);
      const auto count = static_cast<std::uint32_t>(n);
      out.write(reinterpret_cast<const char*>(&count), sizeof count);
    }
    fs::resize_file(path, 84 + 50 * static_cast<std::uintmax_t>(n));
    EXPECT_EQ(EstimateMeshTriangles(path), n);
    if (n == kMaxMeshTrianglesUnasked) {
      EXPECT_NO_THROW(CheckMeshLoadEstimate(path));
    } else {
      EXPECT_TRUE(test::ThrowsInputError([&] { CheckMeshLoadEstimate(path); },
                                         "big2000001.stl: about 2000001 triangles, about 2.0 GB to load "
                                         "\\(above 2000000\\); give --yes"));
    }
  }
}

/// A COLLADA file, as CAD tools write them, with one triangle (0,0,0), (1,0,0), (0,2,3) in file units.
std::string ColladaTriangle(const std::string& unit_m, const std::string& up_axis) {
  return R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="u" meter=")" +
         unit_m + R"("/><up_axis>)" + up_axis + R"(</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 2 3</float_array><technique_common>
<accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/>
<param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><translate>0 0 1</translate>
<instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

TEST_F(MeshFiles, ColladaUnitAppliedUpAxisNot) {
  // As in RViz and MoveIt: the unit scales the file's coordinates, the up axis does not turn them, and
  // node transforms inside the file place its meshes.
  for (const std::string up : {"Y_UP", "Z_UP", "X_UP"}) {
    SCOPED_TRACE(up);
    std::ofstream(Path("t.dae")) << ColladaTriangle("0.001", up);
    const auto mesh = LoadTriangleMesh(Path("t.dae"));
    ASSERT_EQ(mesh->vertices_S.size(), 3u);
    EXPECT_TRUE(mesh->vertices_S[0].isApprox(Eigen::Vector3d(0, 0, 0.001)));
    EXPECT_TRUE(mesh->vertices_S[1].isApprox(Eigen::Vector3d(0.001, 0, 0.001)));
    EXPECT_TRUE(mesh->vertices_S[2].isApprox(Eigen::Vector3d(0, 0.002, 0.004)));
    EXPECT_FALSE(mesh->closed());  // one triangle bounds nothing
  }
}

TEST_F(MeshFiles, UnreadableFilesNameThePath) {
  std::ofstream(Path("empty.stl")) << "solid x\nendsolid x\n";
  std::ofstream(Path("junk.obj")) << "\x01\x02 not a mesh";
  EXPECT_TRUE(
      test::ThrowsInputError([&] { LoadTriangleMesh(Path("empty.stl")); },
                             "empty\\.stl: (mesh has no triangles|cannot read mesh \\(assimp: .*\\))$"));
  EXPECT_TRUE(
      test::ThrowsInputError([&] { LoadTriangleMesh(Path("junk.obj")); },
                             "junk\\.obj: (mesh has no triangles|cannot read mesh \\(assimp: .*\\))$"));
  EXPECT_TRUE(test::ThrowsInputError([&] { LoadTriangleMesh(Path("missing.stl")); },
                                     "missing\\.stl: cannot read mesh"));
  ExportCube(1.0, "stl", Path("cube.stl"));
  EXPECT_TRUE(test::ThrowsInputError(
      [&] {
        LoadTriangleMesh(Path("cube.stl"), {1, 0, 1});
      },
      "scale must be finite"));
  // fuzz_mesh_reader's finding: assimp's PLY reader never returns on a header without "end_header" (the
  // test would hang, and ctest time it out, if the check went).
  std::ofstream(Path("no_end.ply")) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                       "property float y\nproperty float z\nelement face 1\n"
                                       "property list uchar int vertex_indices\nend_headep\n0 0 0\n1 0 0\n"
                                       "0 1 0\n3 0 1 2\n";
  EXPECT_TRUE(test::ThrowsInputError([&] { LoadTriangleMesh(Path("no_end.ply")); },
                                     "no_end\\.ply: not a PLY mesh \\(no end_header line"));
  // The second finding: faces that do not match the mesh's primitive types made assimp's triangulation
  // abort the process (ai_assert); they are checked before it runs.
  std::ofstream(Path("bad_faces.ply")) << "ply\n"
                                          "format ascii 1.0\n"
                                          "element vertex 4\n"
                                          "property float x\n"
                                          "property float y\n"
                                          "property flodt z\n"
                                          "element face 4\n"
                                          "property list uchar int vertex_indices\n"
                                          "end_header\n"
                                          "0 0 0\n"
                                          "1 0 0\n"
                                          "0 1 0\n"
                                          "0 0 1\n"
                                          "<up_axis>Y_UP</up_axis>\n"
                                          "3 1 2 3\n"
                                          "";
  EXPECT_TRUE(
      test::ThrowsInputError([&] { LoadTriangleMesh(Path("bad_faces.ply")); }, "bad_faces\\.ply: mesh 0"));
  // A polygon of 2000 corners (triangulating one of 355,555 took minutes): refused.
  {
    std::ofstream obj(Path("huge_face.obj"));
    for (int k = 0; k < 2000; ++k)
      obj << "v " << std::cos(k * 0.00314) << " " << std::sin(k * 0.00314) << " 0\n";
    obj << "f";
    for (int k = 1; k <= 2000; ++k) obj << " " << k;
    obj << "\n";
  }
  EXPECT_TRUE(test::ThrowsInputError([&] { LoadTriangleMesh(Path("huge_face.obj")); },
                                     "huge_face\\.obj: mesh 0 face 0 has 2000 corners, more than 1024"));
  // The third: a COLLADA index list with a byte that is not part of a number hung assimp's reader.
  std::string dae = ColladaTriangle("1", "Z_UP");
  dae.replace(dae.find("<p>0 1 2"), 8, "<p>0 1\xff 2");
  std::ofstream(Path("bad_index.dae")) << dae;
  EXPECT_TRUE(test::ThrowsInputError(
      [&] { LoadTriangleMesh(Path("bad_index.dae")); },
      "bad_index\\.dae:[0-9]+: a <p> list holds a character that is not part of an index"));
  // The fifth: a PLY header that assimp's PLY reader answers with a free() of memory it had not
  // allocated (glibc aborts the process). No check before assimp: the reader runs in a child process
  // when asked (the CLI does; in-process this file would end the test), and its crash is one line
  // (tests/io/isolated_read_test.cpp tests the child on its own).
  {
    std::ifstream seed(test::SourcePath("tests/fuzz/corpus/mesh_reader/regression_ply_bad_free"),
                       std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(seed)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1u);
    std::ofstream(Path("bad_free.ply"), std::ios::binary) << bytes.substr(1);  // byte 0 picks the format
  }
  // (What the reader does with it depends on the allocator: glibc aborts, under AddressSanitizer it
  // reports the bad free, or the free goes unnoticed and the reader fails later; each is one line.)
  EXPECT_TRUE(test::ThrowsInputError(
      [&] {
        LoadTriangleMesh(Path("bad_free.ply"), Eigen::Vector3d::Ones(), MeshReaderIsolation::kChildProcess);
      },
      "^.*bad_free\\.ply: cannot read mesh \\((the mesh reader crashed: "
      "SIG[A-Z]+(: .*)?|the mesh reader failed with exit code 1(: .*)?|assimp: .*)\\)$"));
}

TEST_F(MeshFiles, ColladaAccessorsStayInsideTheirArrays) {
  // fuzz_mesh_reader's fourth finding: assimp 5.2 reads an accessor's values at offset + k * stride
  // without checking the array's length, so an accessor reaching past its array read past a heap buffer
  // (SIGSEGV). Each accessor is checked first; files at the limit load.
  const auto with = [](const std::string& from, const std::string& to) {
    std::string dae = ColladaTriangle("1", "Z_UP");
    dae.replace(dae.find(from), from.size(), to);
    return dae;
  };
  const std::string accessor = R"(<accessor source="#pa" count="3" stride="3">)";
  struct Case {
    std::string name, from, to, refusal;  // refusal "" : loads
  };
  const std::vector<Case> cases = {
      {"stride6", accessor, R"(<accessor source="#pa" count="3" stride="6">)",
       "count 3, stride 6, offset 0, 3 params; the array holds 9 values"},
      {"count4", accessor, R"(<accessor source="#pa" count="4" stride="3">)", "count 4, stride 3"},
      {"offset1", accessor, R"(<accessor source="#pa" count="3" stride="3" offset="1">)", "offset 1"},
      {"stride2", accessor, R"(<accessor source="#pa" count="3" stride="2">)", "stride 2"},
      {"huge", accessor, R"(<accessor source="#pa" count="18446744073709551615" stride="3">)",
       "count 18446744073709551615"},
      {"negative", accessor, R"(<accessor source="#pa" count="3" stride="-3">)",
       "<accessor> stride=\"-3\" is not a non-negative integer"},
      {"offset_at_limit", R"(<float_array id="pa" count="9">0 0 0)",
       R"(<float_array id="pa" count="10">7 0 0 0)", ""},
      {"not_xml", "</COLLADA>", "</COLLADA", "not well-formed XML"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::string dae = with(c.from, c.to);
    if (c.name == "offset_at_limit") {
      dae.replace(dae.find(accessor), accessor.size(),
                  R"(<accessor source="#pa" count="3" stride="3" offset="1">)");
    }
    const std::string path = Path(c.name + ".dae");
    std::ofstream(path) << dae;
    if (c.refusal.empty()) {
      const auto mesh = LoadTriangleMesh(path);
      ASSERT_EQ(mesh->vertices_S.size(), 3u);
      EXPECT_TRUE(mesh->vertices_S[2].isApprox(Eigen::Vector3d(0, 2, 4)));  // 0 2 3, moved up by the node
    } else {
      std::string pattern = c.name + "\\.dae:[0-9]+: .*";
      for (const char ch : c.refusal) {
        if (std::strchr("()[]{}.*+?^$|\\", ch)) pattern += '\\';
        pattern += ch;
      }
      EXPECT_TRUE(test::ThrowsInputError([&] { LoadTriangleMesh(path); }, pattern));
    }
  }
}

TEST(TriangleMesh, OpenOrInconsistentSurfacesAreNotSolids) {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  Cube(1, &v, &f);
  auto open = f;
  open.pop_back();
  const auto hole = MakeTriangleMesh(v, open, "hole.stl");
  EXPECT_FALSE(hole->closed());
  EXPECT_NE(hole->closed_defect.find("used by 1 triangle"), std::string::npos) << hole->closed_defect;
  EXPECT_TRUE(
      test::ThrowsInputError([&] { MeshVolume_m3(*hole); }, "^hole\\.stl: mesh is not closed \\(edge .*"));
  auto flipped = f;
  std::swap(flipped[3][1], flipped[3][2]);
  EXPECT_NE(MakeTriangleMesh(v, flipped, "f.stl")->closed_defect.find("not consistently oriented"),
            std::string::npos);
  // Inward-facing throughout is a solid all the same.
  auto inward = f;
  for (auto& t : inward) std::swap(t[1], t[2]);
  const auto in = MakeTriangleMesh(v, inward, "in.stl");
  EXPECT_TRUE(in->closed());
  EXPECT_EQ(in->orientation, -1);
  EXPECT_NEAR(MeshVolume_m3(*in), 1, 1e-15);
  EXPECT_NEAR(WindingNumber(*in, {0.5, 0.5, 0.5}), 1, 1e-12);
  EXPECT_TRUE(test::ThrowsInputError(
      [&] {
        MakeTriangleMesh(v, {{0, 1, 8}}, "bad.stl");
      },
      "index 8 out of range"));
}

TEST(TriangleMesh, TwoShellsHaveTwoSeeds) {
  std::vector<Eigen::Vector3d> v, w;
  std::vector<std::array<int, 3>> f, g;
  Cube(1, &v, &f);
  Cube(1, &w, &g);
  for (auto& p : w) p += Eigen::Vector3d(3, 0, 0);
  for (auto& t : g) t = {t[0] + 8, t[1] + 8, t[2] + 8};
  v.insert(v.end(), w.begin(), w.end());
  f.insert(f.end(), g.begin(), g.end());
  const auto two = MakeTriangleMesh(v, f, "two.stl");
  EXPECT_TRUE(two->closed());
  EXPECT_EQ(two->shell_seed_vertices.size(), 2u);
  EXPECT_FALSE(two->convex);
  EXPECT_NEAR(MeshVolume_m3(*two), 2, 1e-15);
}

/// Is (y, z) in the I-section of the shipped passive link? (The exact oracle for its winding number.)
struct ISection {
  double w, h, tf, tw;
  bool Contains(double y, double z) const {
    if (std::abs(y) > w / 2 || std::abs(z) > h / 2) return false;
    return std::abs(z) >= h / 2 - tf || std::abs(y) <= tw / 2;
  }
};

TEST(ShippedMeshes, ClosedOutwardAndInsideTheirBoxes) {
  for (const auto& entry : fs::directory_iterator(test::SourcePath("meshes"))) {
    SCOPED_TRACE(entry.path().string());
    const auto mesh = LoadTriangleMesh(entry.path().string());
    EXPECT_TRUE(mesh->closed()) << mesh->closed_defect;
    EXPECT_EQ(mesh->orientation, 1);
    EXPECT_EQ(mesh->shell_seed_vertices.size(), 1u);
    EXPECT_GT(MeshVolume_m3(*mesh), 0);
  }
}

TEST(ShippedMeshes, PassiveLinkWindingNumberMatchesTheISection) {
  const auto mesh =
      LoadTriangleMesh(test::SourcePath("meshes/passive_link_i_section.stl"), {1e-3, 1e-3, 1e-3});
  EXPECT_FALSE(mesh->convex);
  // Its section from its vertices: flange width, depth; flange and web thickness from the distinct |y|, |z|.
  std::set<double> ys, zs;
  double length = 0;
  for (const auto& v : mesh->vertices_S) {
    ys.insert(std::abs(v.y()));
    zs.insert(std::abs(v.z()));
    length = std::max(length, 2 * std::abs(v.x()));
  }
  ASSERT_EQ(ys.size(), 2u);
  ASSERT_EQ(zs.size(), 2u);
  const ISection section{2 * *ys.rbegin(), 2 * *zs.rbegin(), *zs.rbegin() - *zs.begin(), 2 * *ys.begin()};
  const double area = 2 * section.w * section.tf + (section.h - 2 * section.tf) * section.tw;
  EXPECT_NEAR(MeshVolume_m3(*mesh), area * length, 1e-9 * area * length);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d p(u(rng) * length, u(rng) * section.w * 1.2 * 1.4, u(rng) * section.h * 1.4);
    const bool expected = std::abs(p.x()) <= length / 2 && section.Contains(p.y(), p.z());
    // Away from the surface only (within 1e-6 m the answer may go either way).
    const double margin =
        std::min({std::abs(std::abs(p.x()) - length / 2), std::abs(std::abs(p.y()) - section.w / 2),
                  std::abs(std::abs(p.y()) - section.tw / 2), std::abs(std::abs(p.z()) - section.h / 2),
                  std::abs(std::abs(p.z()) - (section.h / 2 - section.tf))});
    if (margin < 1e-6) continue;
    EXPECT_EQ(MeshContainsPoint(*mesh, p), expected) << p.transpose();
    const double w = WindingNumber(*mesh, p);
    EXPECT_NEAR(w, expected ? 1.0 : 0.0, 1e-9);
    inside += expected;
  }
  EXPECT_GT(inside, 200);  // the sample does probe the inside
}

}  // namespace
}  // namespace swz
