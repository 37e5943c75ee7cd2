// SPDX-License-Identifier: BSD-3-Clause
// Counting the triangles of a text mesh without reading it into memory: what the mesh load estimate
// (CheckMeshLoadEstimate) needs to be true for any file, since an OBJ face "f 1 2 3" is 8 bytes and a
// size-based guess would let a small file load gigabytes.
#pragma once

#include <cstddef>
#include <istream>

namespace swz {

/// Triangles of an OBJ: each face line ("f" then n vertex references, at the start of a line after
/// blanks) gives n - 2 (a polygon is fanned). Reads in 1 MiB chunks: memory does not grow with the file.
std::size_t CountObjTriangles(std::istream& in);

/// Triangles of an ASCII STL: the lines that start (after blanks) with "facet".
std::size_t CountAsciiStlFacets(std::istream& in);

}  // namespace swz
