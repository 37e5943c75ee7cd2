// SPDX-License-Identifier: BSD-3-Clause
// Convex solids in (alpha, beta, z) inside the safe working zone, fitted on a stack of slices' safe regions
// (slice_boundary.h): inside a convex solid every straight path is safe, so a planner needs no checks. The
// paper's centred cylinder (a disk about alpha = beta = 0 over a heave range) and three that hold more of
// the region: a cylinder along a tilted axis (its disk's centre moves linearly with heave), a centred
// elliptic cylinder, and a prism of one convex polygon. Fitting uses the slices only; certified_shapes.h's
// CertifySolid proves a solid between the slices. Angles in rad, heave in m, volumes in rad^2 m.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "swz/kinematics.h"
#include "swz/region_shapes.h"
#include "swz/slice_search.h"

namespace swz {

enum class SolidKind { kCentredCylinder, kTiltedCylinder, kEllipticCylinder, kConvexPrism };
/// Name in files: "centred_cylinder", "tilted_cylinder", "elliptic_cylinder", "convex_prism".
const char* SolidKindName(SolidKind kind);

/// One solid over the slices first..last of a uniform heave grid (its z range z_min_m..z_max_m, both
/// slices included). Only the fields of its kind are used.
struct ConvexSolid {
  SolidKind kind = SolidKind::kCentredCylinder;
  int first = 0, last = 0;
  double z_min_m = 0, z_max_m = 0;
  /// Cylinders: the disk's radius; the tilted one's centre (alpha, beta) at z_min_m and at z_max_m
  /// (zero for the centred one).
  double radius_rad = 0;
  Eigen::Vector2d axis_lo_rad = Eigen::Vector2d::Zero(), axis_hi_rad = Eigen::Vector2d::Zero();
  CentredEllipse ellipse;  ///< Elliptic cylinder.
  /// Prism: a convex star polygon about alpha = beta = 0, vertex k at direction 2 pi k / N.
  std::vector<SliceRadius> polygon;

  double height_m() const { return z_max_m - z_min_m; }
  /// The cross-section's area (rad^2), the same at every heave.
  double AreaRad2() const;
  double VolumeRad2M() const { return AreaRad2() * height_m(); }
  /// The cross-section's centre at heave z (m): the tilted axis there, else 0.
  Eigen::Vector2d CentreAt(double z_m) const;
  /// The largest distance from the centre to the cross-section's boundary over the directions w0..w1.
  double MaxRadiusRad(double w0_rad, double w1_rad) const;
  /// Whether the pose lies in the closed solid.
  bool Contains(const PlatformPose& pose) const;
  /// The solid scaled about its centre (axis) by `scale` in (alpha, beta); its heave range kept.
  ConvexSolid Scaled(double scale) const;
};

/// The largest-volume solid of each kind under the slices' S3 regions (`regions[i]` the star polygon of
/// slice z_m[i], all with the same directions; a slice whose centre is unreachable has zero radii), over
/// ranges of at least two slices: each cross-section lies inside every spanned slice's polygon (exactly:
/// inside the polygon of the per-direction minimum over the range, which lies in each). In kind order;
/// a kind is left out when no range holds a solid of positive volume.
/// - centred cylinder: exact (LargestVolumeCylinder on the polygons' centred disks);
/// - convex prism: exact over ranges, the range's polygon's scaled hull (LargestScaledHull);
/// - elliptic cylinder: the range's LargestCentredEllipse, ranges tried by decreasing area bound;
/// - tilted cylinder: the axis ends searched by a pattern search from the centred axis, ranges tried by
///   decreasing bound (the smallest off-centre disk of the range).
/// Precondition: z_m increasing, one region per slice.
std::vector<ConvexSolid> FitConvexSolids(const std::vector<double>& z_m,
                                         const std::vector<std::vector<SliceRadius>>& regions);

/// Per direction the smallest radius over regions[first..last].
std::vector<SliceRadius> RangeMinimum(const std::vector<std::vector<SliceRadius>>& regions, int first,
                                      int last);

}  // namespace swz
