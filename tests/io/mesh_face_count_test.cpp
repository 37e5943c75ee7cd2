// SPDX-License-Identifier: BSD-3-Clause
// The mesh load estimate counts OBJ and ASCII STL faces instead of guessing from the size (issue 37,
// item 14): an OBJ face "f 1 2 3" is 8 bytes, not 50.
#include "io/mesh_face_count.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "swz/mesh_reader.h"

namespace swz {
namespace {

TEST(MeshFaceCount, ObjFacesAreCountedAndPolygonsFanned) {
  std::istringstream obj(
      "# c\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n  f 1/1 2/2 3/3 4/4\r\nf 1 2\nfo 1 2 3\nvt 1 2\nf 1 "
      "2 3");
  EXPECT_EQ(CountObjTriangles(obj), 1u + 2u + 1u);
}

TEST(MeshFaceCount, AsciiStlFacetsAreCounted) {
  std::istringstream stl(
      "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
      "   vertex 0 1 0\n  endloop\n endfacet\nfacet normal 0 0 1\nendfacet\nendsolid s\n");
  EXPECT_EQ(CountAsciiStlFacets(stl), 2u);
}

TEST(MeshFaceCount, ASmallObjOfManyTinyFacesIsEstimatedAtItsRealCount) {
  const std::string path = (std::filesystem::temp_directory_path() / "swz_tiny_faces_test.obj").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int k = 0; k < 300000; ++k) out << "f 1 2 3\n";
  }
  // 2.4 MB: 48,000 triangles at 50 bytes a face, 300,000 in fact.
  EXPECT_EQ(EstimateMeshTriangles(path), 300000u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swz
