// SPDX-License-Identifier: BSD-3-Clause
// The exact oracle of the clearance tests (swz_clearance_tests): CGAL::Polytope_distance_d with an exact
// number type (Gmpzf) on point sets placed in doubles, the exact distance of their convex hulls; and the
// poses those tests place shapes at.
#pragma once

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/Polytope_distance_d.h>
#include <CGAL/Polytope_distance_d_traits_3.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace swz::test {

/// The exact squared distance of the convex hulls of two point sets, as numerator / denominator.
class ExactDistance {
 public:
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Number = CGAL::Gmpzf;

  ExactDistance(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q) {
    using Traits = CGAL::Polytope_distance_d_traits_3<Kernel, Number, double>;
    std::vector<Kernel::Point_3> cp, cq;
    for (const Eigen::Vector3d& v : p) cp.emplace_back(v.x(), v.y(), v.z());
    for (const Eigen::Vector3d& v : q) cq.emplace_back(v.x(), v.y(), v.z());
    const CGAL::Polytope_distance_d<Traits> pd(cp.begin(), cp.end(), cq.begin(), cq.end());
    numerator_ = pd.squared_distance_numerator();
    denominator_ = pd.squared_distance_denominator();
    EXPECT_GT(CGAL::sign(denominator_), 0);
  }
  /// Is bound_a_m + bound_b_m (summed exactly) at most the exact distance?
  bool BoundHolds(double bound_a_m, double bound_b_m = 0) const {
    const Number bound = Number(bound_a_m) + Number(bound_b_m);
    if (CGAL::sign(bound) <= 0) return true;
    return bound * bound * denominator_ <= numerator_;
  }
  double distance_m() const { return std::sqrt(CGAL::to_double(numerator_) / CGAL::to_double(denominator_)); }

 private:
  Number numerator_, denominator_;
};

/// The pose with rotation R and translation p.
inline Eigen::Isometry3d At(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

/// A random rotation (a normalised random quaternion).
inline Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
}

}  // namespace swz::test
