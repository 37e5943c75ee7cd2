// SPDX-License-Identifier: BSD-3-Clause
// Polar cells (search/polar_cells.h) as the two proofs read them: the whole-cell proofs enclose a cell's
// angles [t0, t1] x [w0, w1], the disk proofs its corners from the sides' vectors. Over tilings of the
// disk (the first sectors split at random, in radius and in direction): neighbours share each side's
// angle and vector bit for bit; every exact point of a cell (long double trigonometry of its angles) is
// inside the disk that HeldBy asks for; and poses one ulp past every shared edge, and just below
// direction 0, lie in a cell in angle terms and in that cell's disk.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "search/polar_cells.h"

namespace swz::search {
namespace {

const long double kTwoPiL = 2 * std::acos(-1.0L);

/// A tiling of the disk of radius t1 by `sectors` first sectors split at random `splits` times.
std::vector<PolarCell> RandomTiling(int sectors, double t1, int splits, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<PolarCell> cells = FirstSectors(sectors, t1);
  for (int i = 0; i < splits; ++i) {
    const size_t k = std::uniform_int_distribution<size_t>(0, cells.size() - 1)(rng);
    const PolarCell cell = cells[k];
    const auto halves = HalvesAlong(cell, Geometry(cell, cell.t1), rng() % 2 == 0);
    cells[k] = halves[0];
    cells.push_back(halves[1]);
  }
  return cells;
}

/// The exact polar coordinates of a pose (alpha, beta): tilt and direction in [0, 2 pi).
struct Polar {
  long double t, w;
};
Polar PolarOf(double alpha, double beta) {
  long double w = std::atan2(static_cast<long double>(beta), static_cast<long double>(alpha));
  if (w < 0) w += kTwoPiL;
  return {std::hypot(static_cast<long double>(alpha), static_cast<long double>(beta)), w};
}

/// The pose is in the cell as its angles (what the whole-cell proofs enclose).
bool InAngles(const PolarCell& c, const Polar& p) {
  return c.t0 <= p.t && p.t <= c.t1 && c.w0 <= p.w && p.w <= c.w1;
}

/// The pose is in the disk about the cell's computed centre of the radius HeldBy compares against.
bool InDisk(const PolarCell& c, long double alpha, long double beta) {
  const CellGeometry g = Geometry(c, c.t1);
  return std::hypot(alpha - g.centre.x(), beta - g.centre.y()) <= static_cast<long double>(g.ReachUp());
}

TEST(PolarCells, NeighboursShareEachSideBitForBit) {
  for (const int sectors : {3, 32, 64}) {
    const std::vector<PolarCell> cells = RandomTiling(sectors, 0.6, 3000, 1);
    int shared = 0;
    for (const PolarCell& a : cells) {
      // A side's vector is its angle's, wherever it was made.
      ASSERT_EQ(a.u0, SideDirection(a.w0));
      ASSERT_EQ(a.u1, SideDirection(a.w1));
      for (const PolarCell& b : cells) {
        if (a.w1 == b.w0) {
          ASSERT_EQ(a.u1, b.u0);
          ++shared;
        }
      }
    }
    EXPECT_GT(shared, static_cast<int>(cells.size()));
  }
}

TEST(PolarCells, EveryExactPointOfACellIsInsideTheDiskHeldByAsks) {
  for (const int sectors : {3, 32, 64}) {
    for (const double t1 : {1e-3, 0.6, 2.2}) {
      for (const PolarCell& c : RandomTiling(sectors, t1, 3000, 2)) {
        // The farthest points are corners; the sides' and arcs' midpoints too.
        for (const long double t :
             {static_cast<long double>(c.t0), static_cast<long double>(c.t1), 0.5L * c.t0 + 0.5L * c.t1}) {
          for (const long double w :
               {static_cast<long double>(c.w0), static_cast<long double>(c.w1), 0.5L * c.w0 + 0.5L * c.w1}) {
            ASSERT_TRUE(InDisk(c, t * std::cos(w), t * std::sin(w)))
                << "t " << static_cast<double>(t) << " w " << static_cast<double>(w) << " of [" << c.t0
                << ", " << c.t1 << "] x [" << c.w0 << ", " << c.w1 << "]";
          }
        }
      }
    }
  }
}

TEST(PolarCells, PosesOneUlpPastEverySharedEdgeAreInACellAndItsDisk) {
  for (const int sectors : {3, 32, 64}) {
    const std::vector<PolarCell> cells = RandomTiling(sectors, 0.6, 1500, 3);
    const auto covered = [&](double alpha, double beta) {
      const Polar p = PolarOf(alpha, beta);
      for (const PolarCell& c : cells) {
        if (InAngles(c, p) && InDisk(c, alpha, beta)) return true;
      }
      return false;
    };
    for (const PolarCell& c : cells) {
      for (const double w : {c.w0, c.w1}) {
        for (const double t : {c.t0, 0.5 * (c.t0 + c.t1), c.t1}) {
          // Across the side at w: one ulp of direction either way, and the pose one ulp either way of it.
          for (const double wp : {std::nextafter(w, -1.0), w, std::nextafter(w, 7.0)}) {
            const double alpha = t * std::cos(wp), beta = t * std::sin(wp);
            for (const double a : {std::nextafter(alpha, -1.0), alpha, std::nextafter(alpha, 1.0)}) {
              for (const double b : {std::nextafter(beta, -1.0), beta, std::nextafter(beta, 1.0)}) {
                if (std::hypot(a, b) > 0.6 * (1 - 1e-12)) continue;  // past the disk's rim
                ASSERT_TRUE(covered(a, b)) << "(" << a << ", " << b << ") by the side at w = " << w;
              }
            }
          }
        }
        // Across the arcs at t0 and t1 (radial neighbours), one ulp of tilt either way.
        for (const double t : {c.t0, c.t1}) {
          for (const double tp : {std::nextafter(t, -1.0), std::nextafter(t, 1.0)}) {
            if (tp < 0 || tp > 0.6 * (1 - 1e-12)) continue;
            const double wm = 0.5 * (c.w0 + c.w1);
            ASSERT_TRUE(covered(tp * std::cos(wm), tp * std::sin(wm))) << "tilt " << tp << " at w " << wm;
          }
        }
      }
    }
    // Just below direction 0, between the last sector's end and sector 0's start: 2 kPi is below 2 pi.
    for (const double beta : {-1e-300, -1e-17, -std::nextafter(0.0, 1.0)}) {
      EXPECT_TRUE(covered(0.3, beta)) << "beta " << beta;
    }
  }
}

TEST(PolarCells, TheSectorsCoverTheWholeTurn) {
  for (const int sectors : {3, 32, 64}) {
    EXPECT_EQ(SectorStartRad(0, sectors), 0.0);
    EXPECT_GT(static_cast<long double>(SectorStartRad(sectors, sectors)), kTwoPiL);
    for (int j = 0; j < sectors; ++j) {
      const PolarCell s = Sector(j, sectors, 0, 1);
      EXPECT_LT(s.w0, s.w1);
      EXPECT_EQ(s.w1, Sector((j + 1) % sectors, sectors, 0, 1).w0 + (j + 1 == sectors ? s.w1 : 0.0));
    }
  }
}

}  // namespace
}  // namespace swz::search
