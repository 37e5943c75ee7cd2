// SPDX-License-Identifier: BSD-3-Clause
#include "geometry/exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace swz::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

thread_local detail::PredicateCounts t_counts;

constexpr double kEpsilon = 0x1p-53;  // unit roundoff of double
/// Shewchuk's error bound constants (orient3d: (7 + 56 eps) eps, orient2d: (3 + 16 eps) eps), doubled.
constexpr double kOrient3DBound = 2 * (7 + 56 * kEpsilon) * kEpsilon;
constexpr double kOrient2DBound = 2 * (3 + 16 * kEpsilon) * kEpsilon;
/// The filter runs only when every coordinate difference is at most this in magnitude: no product of
/// three then overflows, and an underflowed product of two, times a third factor, errs by less than
/// kUnderflowSlack in all.
constexpr double kMaxDifference = 0x1p300;
constexpr double kUnderflowSlack = 0x1p-700;

int Sign(CGAL::Orientation o) {
  return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
}

bool InFilterRange(double x) {
  return std::abs(x) <= kMaxDifference;
}  // false for NaN, inf

}  // namespace

Orient3DPlane::Orient3DPlane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
    : a_(a), b_(b), c_(c) {
  ux_ = b.x() - a.x(), uy_ = b.y() - a.y(), uz_ = b.z() - a.z();
  vx_ = c.x() - a.x(), vy_ = c.y() - a.y(), vz_ = c.z() - a.z();
  in_range_ = InFilterRange(ux_) && InFilterRange(uy_) && InFilterRange(uz_) && InFilterRange(vx_) &&
              InFilterRange(vy_) && InFilterRange(vz_);
  uyvz_ = uy_ * vz_, uzvy_ = uz_ * vy_, uzvx_ = uz_ * vx_, uxvz_ = ux_ * vz_, uxvy_ = ux_ * vy_,
  uyvx_ = uy_ * vx_;
}

int Orient3DPlane::Side(const Eigen::Vector3d& d) const {
  const double wx = d.x() - a_.x(), wy = d.y() - a_.y(), wz = d.z() - a_.z();
  if (in_range_ && InFilterRange(wx) && InFilterRange(wy) && InFilterRange(wz)) {
    // (u x v) . w, and its permanent (the same sum with every product taken in absolute value).
    const double det = (uyvz_ - uzvy_) * wx + (uzvx_ - uxvz_) * wy + (uxvy_ - uyvx_) * wz;
    const double permanent = (std::abs(uyvz_) + std::abs(uzvy_)) * std::abs(wx) +
                             (std::abs(uzvx_) + std::abs(uxvz_)) * std::abs(wy) +
                             (std::abs(uxvy_) + std::abs(uyvx_)) * std::abs(wz);
    const double bound = kOrient3DBound * permanent + kUnderflowSlack;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    // Exactly zero when every one of the six products has a factor that is exactly zero (a difference
    // of equal coordinates): common for aligned boxes and coplanar faces, and decided without CGAL.
    if (permanent == 0 && (uy_ == 0 || vz_ == 0 || wx == 0) && (uz_ == 0 || vy_ == 0 || wx == 0) &&
        (uz_ == 0 || vx_ == 0 || wy == 0) && (ux_ == 0 || vz_ == 0 || wy == 0) &&
        (ux_ == 0 || vy_ == 0 || wz == 0) && (uy_ == 0 || vx_ == 0 || wz == 0)) {
      return 0;
    }
  }
  ++t_counts.exact;
  return Sign(
      CGAL::orientation(Kernel::Point_3(a_.x(), a_.y(), a_.z()), Kernel::Point_3(b_.x(), b_.y(), b_.z()),
                        Kernel::Point_3(c_.x(), c_.y(), c_.z()), Kernel::Point_3(d.x(), d.y(), d.z())));
}

int Orient2DSign(double ax, double ay, double bx, double by, double cx, double cy) {
  const double ux = bx - ax, uy = by - ay, vx = cx - ax, vy = cy - ay;
  if (InFilterRange(ux) && InFilterRange(uy) && InFilterRange(vx) && InFilterRange(vy)) {
    const double left = ux * vy, right = uy * vx;
    const double det = left - right;
    const double bound = kOrient2DBound * (std::abs(left) + std::abs(right)) + kUnderflowSlack;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if ((ux == 0 || vy == 0) && (uy == 0 || vx == 0)) return 0;  // both products exactly zero
  }
  ++t_counts.exact;
  return Sign(CGAL::orientation(Kernel::Point_2(ax, ay), Kernel::Point_2(bx, by), Kernel::Point_2(cx, cy)));
}

namespace detail {
PredicateCounts PredicateCountsOfThisThread() {
  return t_counts;
}
}  // namespace detail

}  // namespace swz::geometry
