// SPDX-License-Identifier: BSD-3-Clause
#include "io/mesh_face_count.h"

#include <string>
#include <vector>

namespace swz {
namespace {

/// Calls on_line(first word, number of words) for every line of `in`; only the first word's first
/// `kWordPrefix` characters are kept.
template <class OnLine>
void ScanLines(std::istream& in, const OnLine& on_line) {
  constexpr std::size_t kWordPrefix = 8;
  std::vector<char> buffer(std::size_t{1} << 20);
  std::string first;
  std::size_t words = 0;
  bool in_word = false;
  auto end_line = [&]() {
    if (words > 0) on_line(first, words);
    first.clear();
    words = 0;
    in_word = false;
  };
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    for (std::size_t k = 0; k < n; ++k) {
      const char c = buffer[k];
      if (c == '\n' || c == '\r') {
        end_line();
      } else if (c == ' ' || c == '\t') {
        in_word = false;
      } else {
        if (!in_word) ++words;
        in_word = true;
        if (words == 1 && first.size() < kWordPrefix) first += c;
      }
    }
  }
  end_line();
}

}  // namespace

std::size_t CountObjTriangles(std::istream& in) {
  std::size_t triangles = 0;
  ScanLines(in, [&](const std::string& first, std::size_t words) {
    if (first == "f" && words >= 4) triangles += words - 3;  // "f" and n >= 3 references: n - 2
  });
  return triangles;
}

std::size_t CountAsciiStlFacets(std::istream& in) {
  std::size_t facets = 0;
  ScanLines(in, [&](const std::string& first, std::size_t) { facets += first == "facet"; });
  return facets;
}

}  // namespace swz
