// SPDX-License-Identifier: BSD-3-Clause
// Limits every file input meets before it reaches a parser: its size, how deep its elements nest, and
// (XML) how many elements it has. urdfdom's XML parser (TinyXML) and assimp's COLLADA reader recurse
// once per nesting level, so a hostile or broken file nested tens of thousands deep would crash them
// (stack overflow); these checks refuse it first, in one line naming the file and line. The limits are
// far above what real files need and are listed in docs/bad_input.md.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace swz {

struct TextLimits {
  const char* what;          ///< The kind of file, for messages ("URDF/SRDF", "COLLADA mesh", "JSON").
  std::size_t max_bytes;     ///< Largest file.
  int max_depth;             ///< Deepest nesting of elements (XML) or of arrays and objects (JSON).
  std::size_t max_elements;  ///< Most XML elements (not used for JSON).
  /// Most attributes on one XML element: TinyXML looks each new attribute up among the element's
  /// others, so 80,000 on one element took 80 s to parse (not used for JSON).
  std::size_t max_attributes = 256;
  /// Whether a DOCTYPE with an internal subset is refused: TinyXML, urdfdom's parser, skips none of it
  /// and then finds no root element.
  bool refuse_internal_subset = false;
  /// Whether the text must be valid UTF-8: urdfdom's TinyXML skips a multi-byte sequence by its lead
  /// byte's length, past the end of a text cut inside one (a heap over-read, fuzz finding), and the
  /// names it reads reach JSON and CSV.
  bool require_utf8 = false;
};

/// URDF and SRDF files: 32 MiB, 64 levels (a URDF needs 6), a million elements.
inline constexpr TextLimits kRobotXmlLimits{"URDF/SRDF", std::size_t{32} << 20, 64, 1000000, 256, true, true};
/// COLLADA (.dae) meshes: 2 GiB (the triangle limit of meshes applies too), 256 levels of nodes,
/// 50 million elements.
inline constexpr TextLimits kColladaLimits{"COLLADA mesh", std::size_t{2} << 30, 256, 50000000};
/// JSON inputs (sweep spec, a run's summary.json, each state or journal line): 256 MiB, 64 levels.
inline constexpr TextLimits kJsonLimits{"JSON", std::size_t{256} << 20, 64, 0};

/// Refuses (InputError "SOURCE:LINE: ...") XML text that is larger, nested deeper, has more elements or
/// more attributes on one element than `limits`; text in UTF-16 or UTF-32 (TinyXML reads only UTF-8)
/// or with a NUL byte; and, where `limits` says so, a DOCTYPE with an internal subset or text that is not
/// valid UTF-8.
/// Comments, CDATA and processing instructions are skipped; the text need not be well-formed (the
/// parser says what else is wrong).
void CheckXmlLimits(std::string_view xml, const std::string& source, const TextLimits& limits);

/// `xml` with every processing instruction (<?target ...?>) but a leading XML declaration turned into
/// spaces (line breaks kept, so line numbers hold). They are valid XML that swz has no use for, and
/// TinyXML-2 refuses them after the declaration. Comments and CDATA are left as they are.
std::string BlankProcessingInstructions(std::string_view xml);

/// Refuses (InputError "SOURCE:LINE: ...") JSON text larger or nested deeper than `limits`.
void CheckJsonLimits(std::string_view json, const std::string& source, const TextLimits& limits);

/// Refuses (InputError naming `path`) a regular file larger than `limits` before it is read; a missing
/// file passes (the reader says it cannot be read).
void CheckFileSize(const std::string& path, const TextLimits& limits);

}  // namespace swz
