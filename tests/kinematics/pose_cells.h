// SPDX-License-Identifier: BSD-3-Clause
// Cells of poses for the tests of the whole-cell enclosures (cell_enclosure_test, cell_body_poses_test):
// random cells of many sizes, the same cells scaled in tilt with heave, and degenerate ones (at the
// centre, on the axes and the diagonal, tilts of 1e-6 deg, heave ranges of zero width, one-ulp cells);
// and the poses of a cell to check an enclosure at (corners, edge midpoints, random interior points).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "kinematics/cell_enclosure.h"
#include "swz/angles.h"
#include "swz/kinematics.h"

namespace swz::test {

using kinematics::Interval;
using kinematics::PoseCell;

struct CellCase {
  PoseCell cell;
  const char* kind;
};

/// Random cells of sizes from 1e-7 to 0.3 rad and heave ranges up to 5 mm, and degenerate ones.
inline std::vector<CellCase> Cells(unsigned seed, int random_cells) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const double t_sizes[] = {1e-7, 1e-4, 1e-2, 0.1, 0.3};
  const double w_sizes[] = {1e-7, 1e-4, 1e-2, 0.1, 0.5};
  const double z_sizes[] = {0, 1e-4, 5e-3};
  std::vector<CellCase> cells;
  for (int n = 0; n < random_cells; ++n) {
    const double t0 = DegToRad(50) * unit(rng), w0 = 2 * kPi * unit(rng), z0 = 0.15 + 1.3 * unit(rng);
    const double dt = t_sizes[rng() % 5], dw = w_sizes[rng() % 5], dz = z_sizes[rng() % 3];
    cells.push_back({{Interval(t0, t0 + dt), Interval(w0, w0 + dw), Interval(z0, z0 + dz)}, "random"});
    // The same cell scaled with heave about a reference inside or beside its range (s(z) from 0.8 to
    // 1.25 over 5 mm at the largest rate).
    const double scales[] = {-40, -3, 2, 45};
    const double z_ref = z0 + (n % 3 - 0.5) * dz;
    cells.push_back(
        {{Interval(t0, t0 + dt), Interval(w0, w0 + dw), Interval(z0, z0 + dz), scales[n % 4], z_ref},
         "scaled"});
  }
  for (const double z : {0.3, 0.6, 0.9, 1.2}) {
    for (const double w : {0.0, kPi / 2, kPi, 3 * kPi / 2, kPi / 4}) {
      // At the centre, on the axes and the diagonal, tiny tilts, one-ulp cells.
      cells.push_back({{Interval(0, DegToRad(1)), Interval(w, w + 0.1), Interval(z)}, "centre"});
      cells.push_back({{Interval(0, DegToRad(1e-6)), Interval(w, w + 1e-3), Interval(z, z + 1e-4)}, "tiny"});
      cells.push_back({{Interval(DegToRad(20), DegToRad(20.5)), Interval(w), Interval(z)}, "axis"});
      const double t = DegToRad(15);
      cells.push_back(
          {{Interval(t, std::nextafter(t, 1.0)), Interval(w, std::nextafter(w + 1e-9, 9.0)), Interval(z)},
           "ulp"});
    }
  }
  return cells;
}

/// Poses of the cell: its corners, edge midpoints and random interior points.
inline std::vector<PlatformPose> Samples(const PoseCell& c, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<PlatformPose> poses;
  auto add = [&](double ft, double fw, double fz) {
    const double w = c.w.lo + fw * (c.w.hi - c.w.lo), z = c.z.lo + fz * (c.z.hi - c.z.lo);
    const double t = (c.t.lo + ft * (c.t.hi - c.t.lo)) * (1 + c.scale_per_m * (z - c.z_ref_m));
    poses.push_back({t * std::cos(w), t * std::sin(w), z});
  };
  for (const double ft : {0.0, 0.5, 1.0}) {
    for (const double fw : {0.0, 0.5, 1.0}) {
      for (const double fz : {0.0, 1.0}) add(ft, fw, fz);
    }
  }
  for (int n = 0; n < 12; ++n) add(unit(*rng), unit(*rng), unit(*rng));
  return poses;
}

}  // namespace swz::test
