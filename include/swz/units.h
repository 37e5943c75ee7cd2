// SPDX-License-Identifier: BSD-3-Clause
// Quantities on the command line: bare numbers are metres and degrees; unit suffixes are accepted.
#pragma once

#include <string>

namespace swz {

/// Parses a length: "0.5", "0.5m", "50cm", "0.5mm", "500um" (also "µm"). Returns metres.
/// @throws InputError naming `option` for a malformed, non-finite or non-length value.
double ParseLength(const std::string& text, const std::string& option);

/// Parses an angle: "0.125", "0.125deg", "0.002rad", "2mrad". Returns radians.
/// @throws InputError naming `option` for a malformed, non-finite or non-angle value.
double ParseAngle(const std::string& text, const std::string& option);

/// Parses a dimensionless number: "0.05" (no unit suffix).
/// @throws InputError naming `option` for a malformed or non-finite value or any suffix.
double ParseDimensionless(const std::string& text, const std::string& option);

}  // namespace swz
