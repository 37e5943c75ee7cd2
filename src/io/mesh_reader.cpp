// SPDX-License-Identifier: BSD-3-Clause
// Mesh files read through assimp (swz/mesh_reader.h): the formats' own checks before assimp reads a file,
// the read in the caller's process or, when asked, in a child process (io/isolated_read.h), identical
// positions merged, the file's unit applied.
#include "swz/mesh_reader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "geometry/position_hash.h"
#include "io/file_extension.h"
#include "io/input_limits.h"
#include "io/isolated_read.h"
#include "io/mesh_face_count.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

bool IsCollada(const std::string& path) {
  return LowercaseExtension(path) == ".dae";
}

/// Calls `visit` on every element of `doc` in document order, without recursion.
template <typename Visit>
void ForEachElement(const tinyxml2::XMLDocument& doc, Visit visit) {
  const tinyxml2::XMLElement* e = doc.FirstChildElement();
  while (e != nullptr) {
    visit(*e);
    if (const tinyxml2::XMLElement* child = e->FirstChildElement()) {
      e = child;
      continue;
    }
    while (e != nullptr && e->NextSiblingElement() == nullptr) {
      const tinyxml2::XMLNode* parent = e->Parent();
      e = parent ? parent->ToElement() : nullptr;
    }
    if (e != nullptr) e = e->NextSiblingElement();
  }
}

/// An unsigned attribute of `e` (`fallback` when absent); refuses one that is not a non-negative integer.
std::uint64_t UnsignedAttribute(const tinyxml2::XMLElement& e, const char* name, std::uint64_t fallback,
                                const std::string& path) {
  const char* text = e.Attribute(name);
  if (text == nullptr) return fallback;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0' || errno == ERANGE || text[0] == '-') {
    std::string shown;  // printable, and short: the message is one line
    for (const char* c = text; *c != '\0' && shown.size() < 40; ++c) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(*c));
      shown += std::isprint(static_cast<unsigned char>(*c)) ? std::string(1, *c) : std::string(hex);
    }
    throw InputError(path + ":" + std::to_string(e.GetLineNum()) + ": <" + e.Name() + "> " + name + "=\"" +
                     shown + "\" is not a non-negative integer");
  }
  return value;
}

/// assimp 5.2's COLLADA reader does not return on an index list holding a byte that is not part of a
/// number (fuzz_mesh_reader finding): the text of every index list (<p>, <h>, <vcount>, <v>, <int_array>)
/// must be digits, signs and white space, and of every <float_array> that and '.', 'e', 'E', "NaN", "INF".
void CheckColladaList(const tinyxml2::XMLElement& e, const std::string& path) {
  const std::string name = e.Name();
  const bool floats = name == "float_array";
  if (!floats && name != "p" && name != "h" && name != "vcount" && name != "v" && name != "int_array") return;
  for (const tinyxml2::XMLNode* n = e.FirstChild(); n != nullptr; n = n->NextSibling()) {
    const tinyxml2::XMLText* text = n->ToText();
    if (text == nullptr || text->Value() == nullptr) continue;
    for (const char* c = text->Value(); *c != '\0'; ++c) {
      const bool ok = std::isdigit(static_cast<unsigned char>(*c)) || *c == ' ' || *c == '\t' || *c == '\n' ||
                      *c == '\r' || *c == '-' || *c == '+' ||
                      (floats && (*c == '.' || *c == 'e' || *c == 'E' || *c == 'N' || *c == 'a' ||
                                  *c == 'I' || *c == 'F'));
      if (!ok) {
        throw InputError(path + ":" + std::to_string(e.GetLineNum()) + ": a <" + name +
                         "> list holds a character that is not part of " +
                         (floats ? "a number" : "an index"));
      }
    }
  }
}

/// What the checks of a COLLADA file found that the mesh reader needs.
struct ColladaFacts {
  double unit_m = 1;  ///< the <asset><unit meter="..."> (1 when absent)
};

/// Checks a COLLADA file before assimp reads it, and reads its unit.
///
/// - Its size and nesting are within kColladaLimits (assimp's reader recurses per <node> level).
/// - It is well-formed XML.
/// - Its number lists hold only numbers (CheckColladaList).
/// - Every <accessor> stays inside the array it names: assimp 5.2 reads an accessor's element k at
///   offset + k * stride + (the position of its X/Y/Z, R/G/B/A or S/T/P param), up to 4 values, without
///   checking the array's length, so count * stride past the array's end is a read past a heap buffer
///   (SIGSEGV, fuzz_mesh_reader finding). Required: offset + (count - 1) * stride + max(params, 1) <= the
///   array's count, and stride >= params.
///
/// The unit: assimp applies it, and the turn of the up axis to +Y, in the root node's transform, which
/// is dropped (see LoadTriangleMesh); so the unit is read here, as MoveIt's geometric_shapes does.
ColladaFacts CheckCollada(const std::string& path) {
  CheckFileSize(path, kColladaLimits);
  std::string xml;
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    xml = text.str();
  }
  CheckXmlLimits(xml, path, kColladaLimits);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": not well-formed XML (" +
                     doc.ErrorName() + ")");
  }
  xml = std::string();  // the document holds its own copy

  std::unordered_map<std::string, std::uint64_t> array_count;  // id -> count, of every *_array
  std::vector<const tinyxml2::XMLElement*> accessors;
  ForEachElement(doc, [&](const tinyxml2::XMLElement& e) {
    CheckColladaList(e, path);
    const std::string name = e.Name();
    if (name.size() > 6 && name.compare(name.size() - 6, 6, "_array") == 0 && e.Attribute("id") != nullptr) {
      array_count[e.Attribute("id")] = UnsignedAttribute(e, "count", 0, path);
    } else if (name == "accessor") {
      accessors.push_back(&e);
    }
  });
  for (const tinyxml2::XMLElement* accessor : accessors) {
    const char* source = accessor->Attribute("source");
    if (source == nullptr || source[0] != '#') continue;  // the reader refuses it
    const auto array = array_count.find(source + 1);
    if (array == array_count.end()) continue;  // the reader refuses it
    const std::uint64_t count = UnsignedAttribute(*accessor, "count", 0, path);
    const std::uint64_t stride = UnsignedAttribute(*accessor, "stride", 1, path);
    const std::uint64_t offset = UnsignedAttribute(*accessor, "offset", 0, path);
    std::uint64_t params = 0;
    for (const tinyxml2::XMLElement* p = accessor->FirstChildElement("param"); p != nullptr;
         p = p->NextSiblingElement("param")) {
      ++params;
    }
    // In long double: count * stride of two 64-bit attributes would wrap in 64 bits.
    const long double last_read = static_cast<long double>(offset) +
                                  static_cast<long double>(count == 0 ? 0 : count - 1) * stride +
                                  static_cast<long double>(std::max<std::uint64_t>(params, 1));
    if (count > 0 && (stride < params || last_read > static_cast<long double>(array->second))) {
      throw InputError(path + ":" + std::to_string(accessor->GetLineNum()) + ": <accessor source=\"" +
                       source + "\"> reads past its array (count " + std::to_string(count) + ", stride " +
                       std::to_string(stride) + ", offset " + std::to_string(offset) + ", " +
                       std::to_string(params) + " params; the array holds " + std::to_string(array->second) +
                       " values)");
    }
  }

  ColladaFacts facts;
  const tinyxml2::XMLElement* root = doc.FirstChildElement("COLLADA");
  const tinyxml2::XMLElement* asset = root ? root->FirstChildElement("asset") : nullptr;
  const tinyxml2::XMLElement* unit = asset ? asset->FirstChildElement("unit") : nullptr;
  double metres = 1;
  if (unit && unit->QueryDoubleAttribute("meter", &metres) == tinyxml2::XML_SUCCESS &&
      std::isfinite(metres) && metres > 0) {
    facts.unit_m = metres;
  }
  return facts;
}

/// assimp 5.2's PLY reader never returns on a header without its "end_header" line (found by
/// fuzz_mesh_reader): a file that starts as PLY must have one within its first MiB.
void CheckPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 20, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.compare(0, 3, "ply") != 0) return;
  for (size_t at = head.find("end_header"); at != std::string::npos; at = head.find("end_header", at + 1)) {
    const bool line_start = at > 0 && head[at - 1] == '\n';
    const size_t end = at + 10;
    const bool line_end = end < head.size() && (head[end] == '\n' || head[end] == '\r');
    if (line_start && line_end) return;
  }
  throw InputError(path + ": not a PLY mesh (no end_header line in its first MiB)");
}

/// The most corners a mesh face (a polygon, before triangulation) may have.
constexpr unsigned kMaxFaceCorners = 1024;

/// Refuses a scene whose faces assimp's post-processing cannot take: an empty face, a face of more than
/// kMaxFaceCorners corners, an index past the mesh's vertices, or faces of a kind the mesh's primitive
/// types do not list.
void CheckFaces(const aiScene& scene, const std::string& path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr) {
        throw InputError(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) +
                         " has no vertices");
      }
      // Triangulating a polygon costs O(n^2): one of 355,555 corners (a PLY list count gone wrong) took
      // minutes (fuzz_mesh_reader finding). CAD polygons have a handful.
      if (face.mNumIndices > kMaxFaceCorners) {
        throw InputError(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) + " has " +
                         std::to_string(face.mNumIndices) + " corners, more than " +
                         std::to_string(kMaxFaceCorners));
      }
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices || mesh.mVertices == nullptr) {
          throw InputError(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) +
                           " names a vertex it does not have");
        }
      }
      types |= face.mNumIndices == 1   ? aiPrimitiveType_POINT
               : face.mNumIndices == 2 ? aiPrimitiveType_LINE
               : face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE
                                       : aiPrimitiveType_POLYGON;
    }
    if (types != mesh.mPrimitiveTypes) {
      throw InputError(path + ": mesh " + std::to_string(m) + ": its faces do not match its primitive types");
    }
  }
}

/// Collects the triangles of `node` and its children, placed by the node transforms below `node` (its
/// own transform X_ParentNode is replaced by `X_FileNode`).
void CollectTriangles(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_FileNode,
                      TriangleSoup* out) {
  const aiMatrix4x4& X = X_FileNode;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no solid
      std::array<Eigen::Vector3d, 3> t;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D v = X * mesh.mVertices[face.mIndices[k]];
        t[k] = Eigen::Vector3d(v.x, v.y, v.z);
      }
      out->push_back(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    CollectTriangles(scene, *node.mChildren[c], X * node.mChildren[c]->mTransformation, out);
  }
}

/// The mesh file's triangles as assimp reads them, in file units, placed by the file's node transforms.
/// Runs in the caller's process, or in the mesh reader's child process (ReadTrianglesInChild).
TriangleSoup ReadTrianglesWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const auto refuse_unread = [&] {
    std::string reason = importer.GetErrorString();
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    throw InputError(path + ": cannot read mesh (assimp: " + (reason.empty() ? "unknown error" : reason) +
                     ")");
  };
  // Read first, check the faces, then triangulate: assimp 5.2's triangulation aborts the process
  // (ai_assert) on a mesh whose faces do not match its primitive types (fuzz_mesh_reader finding).
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene == nullptr || scene->mRootNode == nullptr) refuse_unread();
  CheckFaces(*scene, path);
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) refuse_unread();
  TriangleSoup soup;
  // The root node's transform is dropped: for COLLADA it holds assimp's turn of the file's up axis to
  // +Y, which ROS tools (RViz, MoveIt) do not apply either (a mesh's coordinates are the link's), and
  // the file's <unit>, which is applied by the caller.
  CollectTriangles(*scene, *scene->mRootNode, aiMatrix4x4(), &soup);
  if (soup.empty()) throw InputError(path + ": mesh has no triangles");
  return soup;
}

}  // namespace

std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::string& path, const Eigen::Vector3d& scale,
                                                     MeshReaderIsolation isolation) {
  if (!scale.allFinite() || (scale.array() == 0).any()) {
    throw InputError(path + ": mesh scale must be finite and non-zero");
  }
  const ColladaFacts collada_facts = IsCollada(path) ? CheckCollada(path) : ColladaFacts{};
  CheckPlyHeader(path);
  TriangleSoup soup;
  if (isolation == MeshReaderIsolation::kChildProcess) {
    // assimp in a child process: a crash or a hang of it on a broken file is one line, not the end.
    std::error_code size_error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, size_error);
    soup = ReadTrianglesInChild(
        path, [&path] { return ReadTrianglesWithAssimp(path); }, MeshReadDeadline_s(size_error ? 0 : bytes));
  } else {
    soup = ReadTrianglesWithAssimp(path);
  }

  const Eigen::Vector3d factor = collada_facts.unit_m * scale;
  const bool mirrored = factor.prod() < 0;

  // Merge identical positions (formats like STL repeat each vertex per triangle); numbered in order of
  // first appearance. Hashed on the coordinates' bits, -0.0 made +0.0 first so that equal values merge.
  std::unordered_map<std::array<double, 3>, int, geometry::PositionBitsHash> index_of;
  index_of.reserve(soup.size() * 2);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(soup.size());
  for (const auto& t : soup) {
    std::array<int, 3> f{};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = t[k].cwiseProduct(factor);
      if (!p.allFinite()) throw InputError(path + ": mesh has a non-finite vertex");
      const auto [it, inserted] =
          index_of.try_emplace({p.x() + 0.0, p.y() + 0.0, p.z() + 0.0}, static_cast<int>(vertices.size()));
      if (inserted) vertices.push_back(p);
      f[k] = it->second;
    }
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;  // a collapsed triangle has no area
    if (mirrored) std::swap(f[1], f[2]);
    triangles.push_back(f);
  }
  return MakeTriangleMesh(std::move(vertices), std::move(triangles), path);
}

std::size_t EstimateMeshTriangles(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  const std::string extension = LowercaseExtension(path);
  if (extension == ".stl") {
    char header[84] = {};
    in.read(header, sizeof header);
    std::uint32_t count = 0;
    std::memcpy(&count, header + 80, sizeof count);
    if (in && bytes == 84 + 50 * static_cast<std::uintmax_t>(count)) return count;  // binary: exact
    in.clear();
    in.seekg(0);
    return CountAsciiStlFacets(in);
  }
  if (extension == ".obj") return CountObjTriangles(in);
  if (extension == ".ply") {  // the header names the face count: "element face N"
    std::string line;
    for (int k = 0; k < 200 && std::getline(in, line); ++k) {
      if (line.rfind("element face ", 0) == 0)
        return static_cast<std::size_t>(std::strtoull(line.c_str() + 13, nullptr, 10));
      if (line.rfind("end_header", 0) == 0) break;
    }
    return static_cast<std::size_t>(bytes / 25);
  }
  return static_cast<std::size_t>(bytes / 40);
}

void CheckMeshLoadEstimate(const std::string& path) {
  const std::size_t triangles = EstimateMeshTriangles(path);
  if (triangles <= kMaxMeshTrianglesUnasked) return;
  char text[160];
  std::snprintf(text, sizeof text, ": about %zu triangles, about %.1f GB to load (above %zu);", triangles,
                static_cast<double>(triangles) * kMeshBytesPerTriangle / 1e9, kMaxMeshTrianglesUnasked);
  throw InputError(path + text + " give --yes to load it anyway, or decimate the mesh");
}

}  // namespace swz
