// SPDX-License-Identifier: BSD-3-Clause
// Angle constants and conversions. Internally every angle is in radians.
#pragma once

namespace swz {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double DegToRad(double deg) {
  return deg * (kPi / 180.0);
}
inline constexpr double RadToDeg(double rad) {
  return rad * (180.0 / kPi);
}
/// An area of tilts, rad^2 -> deg^2 (and so a volume in (alpha, beta, z), rad^2 m -> deg^2 m).
inline constexpr double Rad2ToDeg2(double rad2) {
  return rad2 * (180.0 / kPi) * (180.0 / kPi);
}

}  // namespace swz
