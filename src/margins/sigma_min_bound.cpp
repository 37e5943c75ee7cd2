// SPDX-License-Identifier: BSD-3-Clause
#include "margins/sigma_min_bound.h"

#ifdef __FAST_MATH__
#error "swz's proofs need IEEE 754 arithmetic: build without -ffast-math (and -Ofast)"
#endif

#include <algorithm>
#include <cmath>
#include <limits>

namespace swz::margins {

double SigmaMinLowerBound(const Eigen::Matrix3d& J) {
  if (!J.allFinite()) return 0;
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  constexpr double kRelative = 1e-12;
  // Cofactor (i, j): the 2 x 2 minor of the rows and columns other than i and j, signed.
  double adj_sq_hi = 0;  // sum of (|cofactor| + its rounding bound)^2
  double det_row0 = 0;   // cofactor expansion along row 0
  double permanent = 0;  // sum of |J_0j| (|ad| + |bc|): the permanent of |J|
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
      // The cyclic order of rows and columns gives the cofactor's sign already.
      const double ad = J(r0, c0) * J(r1, c1), bc = J(r0, c1) * J(r1, c0);
      const double cofactor = ad - bc;
      const double magnitude = std::abs(ad) + std::abs(bc);
      const double hi = std::abs(cofactor) + 3 * u * magnitude;
      adj_sq_hi += hi * hi;
      if (i == 0) {
        det_row0 += J(0, j) * cofactor;
        permanent += std::abs(J(0, j)) * magnitude;
      }
    }
  }
  const double det_lo = (std::abs(det_row0) - 16 * u * permanent) * (1 - kRelative);
  if (!(det_lo > 0)) return 0;
  const double adj_hi = std::sqrt(adj_sq_hi) * (1 + kRelative);
  const double frobenius_sq_hi = J.squaredNorm() * (1 + kRelative);
  const double by_adjugate = det_lo / adj_hi;
  const double by_frobenius = 2 * det_lo / frobenius_sq_hi;
  return std::max(by_adjugate, by_frobenius) * (1 - kRelative);
}

}  // namespace swz::margins
