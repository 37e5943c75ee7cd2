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

}  // namespace swz
