// SPDX-License-Identifier: BSD-3-Clause
// The proven lower bound on sigma_min of a 3 x 3 matrix against a long-double SVD of the same doubles,
// at random matrices and nearly singular ones (condition 1e2 .. 1e14), where the eigenvalues of J^T J in
// double precision (the bound used before) are noise: issue 31.
#include "margins/sigma_min_bound.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace swz::margins {
namespace {

using Matrix3l = Eigen::Matrix<long double, 3, 3>;

/// sigma_min of the doubles of J, in long double (64-bit mantissa: 2^11 times finer than double).
long double SigmaMinLongDouble(const Eigen::Matrix3d& J) {
  const Matrix3l A = J.cast<long double>();
  return Eigen::JacobiSVD<Matrix3l>(A).singularValues()(2);
}

/// A random rotation from a random quaternion.
Matrix3l RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaternion<long double> q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

/// U diag(s) V^T with random U, V, rounded to double.
Eigen::Matrix3d WithSingularValues(std::mt19937_64& rng, long double s1, long double s2, long double s3) {
  const Matrix3l S = Eigen::Matrix<long double, 3, 1>(s1, s2, s3).asDiagonal();
  return (RandomRotation(rng) * S * RandomRotation(rng).transpose()).cast<double>();
}

TEST(SigmaMinBound, NeverAboveTheLongDoubleSvdAndTightNearASingularity) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> scale(0.05, 2.0);
  int tested = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double cond = std::pow(10.0, 2 + (trial % 13));  // 1e2 .. 1e14
    const long double s1 = scale(rng);
    const long double s2 = s1 * std::uniform_real_distribution<double>(0.01, 1.0)(rng);
    const Eigen::Matrix3d J = WithSingularValues(rng, s1, s2, s1 / cond);
    const long double exact = SigmaMinLongDouble(J);
    // The SVD's own error, about 1e-18 of s1, is the tolerance of the comparison.
    const long double svd_error = 64 * std::numeric_limits<long double>::epsilon() * s1;
    const double bound = SigmaMinLowerBound(J);
    ASSERT_LE(static_cast<long double>(bound), exact + svd_error)
        << "trial " << trial << " cond " << cond << ": bound " << bound << " above sigma_min "
        << static_cast<double>(exact);
    if (exact > 1e3 * svd_error && cond <= 1e10) {
      // Within sqrt(3) of sigma_min (|adj J|_F <= sqrt(3) s1 s2), and near a singularity within
      // 1 - 1 / sqrt(1 + s3^2/s2^2 + s3^2/s1^2) <= (s3/s2)^2 of it, plus the determinant's rounding bound
      // (relative: about 16 u cond).
      const long double rounding = 1e-9L + 100 * std::numeric_limits<double>::epsilon() * cond;
      EXPECT_GE(static_cast<long double>(bound), exact / std::sqrt(3.0L) * (1 - rounding)) << trial;
      if (exact < 1e-4L * s2) {
        const long double gap = (exact / s2) * (exact / s2);
        EXPECT_GE(static_cast<long double>(bound), exact * (1 - rounding - gap)) << trial;
      }
      ++tested;
    }
  }
  EXPECT_GT(tested, 2000);
}

TEST(SigmaMinBound, TheOldEigenvalueEstimateWasNoBoundThere) {
  // The estimate this bound replaced: sqrt of the smallest eigenvalue of J^T J (closed form), times
  // 0.999. At condition 1e12 it is far above sigma_min; the proven bound is not.
  std::mt19937_64 rng(7);
  int above = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d J = WithSingularValues(rng, 1.0L, 0.5L, 1e-12L);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(J.transpose() * J, Eigen::EigenvaluesOnly);
    const double old_estimate = 0.999 * std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));
    const long double exact = SigmaMinLongDouble(J);
    if (old_estimate > 1.01 * static_cast<double>(exact)) ++above;
    EXPECT_LE(static_cast<long double>(SigmaMinLowerBound(J)), exact * (1 + 1e-6L));
  }
  EXPECT_GT(above, 100) << "the closed-form eigenvalue was expected to be noise at condition 1e12";
}

TEST(SigmaMinBound, SingularZeroAndNonFiniteGiveZero) {
  EXPECT_EQ(SigmaMinLowerBound(Eigen::Matrix3d::Zero()), 0);
  Eigen::Matrix3d rank2;
  rank2 << 1, 2, 3, 4, 5, 6, 7, 8, 9;  // exactly singular
  EXPECT_EQ(SigmaMinLowerBound(rank2), 0);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 2) = std::nan("");
  EXPECT_EQ(SigmaMinLowerBound(nan), 0);
  // The identity: sigma_min 1; the bound is 2 |det| / |J|_F^2 = 2/3 there (|det| / |adj|_F = 1/sqrt 3).
  EXPECT_NEAR(SigmaMinLowerBound(Eigen::Matrix3d::Identity()), 2.0 / 3, 1e-11);
  EXPECT_LE(SigmaMinLowerBound(Eigen::Matrix3d::Identity()), 2.0 / 3);
  // Diagonal: |det| / |adj|_F = 1e-6 / sqrt(1e-12 + 1e-12 + 1) for diag(1, 1, 1e-6).
  const Eigen::Matrix3d d = Eigen::Vector3d(1, 1, 1e-6).asDiagonal();
  EXPECT_LE(SigmaMinLowerBound(d), 1e-6);
  EXPECT_GE(SigmaMinLowerBound(d), 1e-6 * (1 - 1e-9));
}

}  // namespace
}  // namespace swz::margins
