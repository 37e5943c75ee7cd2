// SPDX-License-Identifier: BSD-3-Clause
#include "swz/motion_bounds.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <deque>
#include <mutex>
#include <utility>
#include <vector>

#include "kinematics/cell_enclosure.h"
#include "kinematics/interval.h"
#include "swz/angles.h"
#include "swz/kinematics.h"

namespace swz {
namespace {

using kinematics::Affine;
using kinematics::Interval;

constexpr double kTableStepRad = DegToRad(1.0);
constexpr int kTableSize = 181;  // 0 .. 180 deg

/// Table index of a radius: 0 for the single pose alpha = beta = 0 (radius <= 0), else whole degrees
/// rounded up, at least 1, with a slack of 1e-9 deg so that DegToRad(k) maps to k whatever the rounding;
/// kTableSize and above beyond the table, NaN for a NaN radius (callers treat both as unbounded).
double TableIndex(double radius_rad) {
  if (radius_rad <= 0) return 0;
  const double k = std::ceil(radius_rad / kTableStepRad - 1e-9);
  return k < 1 ? 1 : k;
}

/// Outer radius of the disk entry k >= 1 covers. TableIndex maps r to k or below only when the computed
/// r / kTableStepRad is at most k + 1e-9 (plus the subtraction's rounding), so r <= (k + 2e-9)
/// kTableStepRad (k <= 180: the division's relative 1.1e-16 is below 2e-14 there); 1e-8 deg covers that.
double CoveredRadius(int k) {
  return (k + 1e-8) * kTableStepRad;
}

/// A polar cell r in [r0, r1], omega in [w0, w1] (rad): alpha = r cos(omega), beta = r sin(omega).
struct PolarCell {
  double r0, r1, w0, w1;
  /// The longer of the radial and the (outer) arc extent, rad.
  double Extent() const { return std::max(r1 - r0, r1 * (w1 - w0)); }
  /// The two halves along the longer extent; they share the midpoint double, so they cover the cell.
  std::array<PolarCell, 2> Halves() const {
    if (r1 - r0 >= r1 * (w1 - w0)) {
      const double r = 0.5 * (r0 + r1);
      return {PolarCell{r0, r, w0, w1}, PolarCell{r, r1, w0, w1}};
    }
    const double w = 0.5 * (w0 + w1);
    return {PolarCell{r0, r1, w0, w}, PolarCell{r0, r1, w, w1}};
  }
};

/// Stopping rule of RefinedRingBound: refine a cell while one of its bounds exceeds
/// max(floor, (1 + relative) best + absolute), best the largest value found so far in the disk, down to
/// cells of extent min_extent_rad or a budget of max_cells cells per ring.
struct Refinement {
  double relative = 0, absolute = 0, min_extent_rad = 0;
  int max_cells = 0;
};

/// What a cell's evaluation gives: upper bounds of the N rates over the cell R x W (polar coordinates,
/// +infinity where unknown), lower estimates of their values at its centre (0 where unknown), and
/// whether the rates are undefined at the centre (gamma's branch cut; then the ring's bounds are
/// +infinity).
template <size_t N>
struct CellBounds {
  std::array<double, N> upper, at_centre;
  bool undefined_at_centre = false;
  CellBounds() {
    upper.fill(HUGE_VAL);
    at_centre.fill(0.0);
  }
};

/// Points of the outer circle at which the rates are evaluated first, to start the refinement with a
/// good estimate of their maxima (it only saves splits).
constexpr int kSeedPoints = 64;

/// Upper bounds of N rates over the ring r in [r0, r1], omega in [w0, w1], each at least floor[n]; all
/// +infinity when a rate may be undefined at a point of the ring. The ring is cut first into `arcs` equal
/// arcs; `bound(R, W)` gives a cell's CellBounds.
///
/// Proof: the cells kept always cover the ring (a split replaces a cell by two halves that cover it), so
/// the largest of their upper bounds bounds every rate on the ring, whatever the refinement did. The
/// centre values only decide where to refine and when to stop, so neither they nor the budget affect
/// the soundness. They are lower bounds (up to their own rounding) of values the rates take on the ring,
/// so when the refinement stops on its tolerance (not on the budget or the extent), each result is at
/// most max(floor, (1 + relative) M + absolute), M the rate's maximum over the ring.
template <size_t N, class Bound>
std::array<double, N> RefinedRingBound(double r0, double r1, double w0, double w1, int arcs,
                                       const std::array<double, N>& floor, const Refinement& rule,
                                       Bound&& bound) {
  struct Scored {
    PolarCell cell;
    std::array<double, N> upper;
  };
  std::array<double, N> best{};
  bool undefined = false;
  auto note = [&](const CellBounds<N>& b) {
    undefined = undefined || b.undefined_at_centre;
    for (size_t n = 0; n < N; ++n) {
      if (b.at_centre[n] < HUGE_VAL) best[n] = std::max(best[n], b.at_centre[n]);
    }
  };
  for (int j = 0; j < kSeedPoints; ++j) {
    const double w = w0 + (w1 - w0) * (j + 0.5) / kSeedPoints;
    note(bound(Interval(r1), Interval(w)));
  }
  std::vector<Scored> cells, next;
  auto add = [&](const PolarCell& c, std::vector<Scored>* to) {
    CellBounds<N> b = bound(Interval(c.r0, c.r1), Interval(c.w0, c.w1));
    note(b);
    for (double& u : b.upper) u = std::isnan(u) ? HUGE_VAL : u;  // never expected; a NaN bounds nothing
    to->push_back({c, b.upper});
  };
  for (int j = 0; j < arcs && !undefined; ++j) {
    const double lo = w0 + (w1 - w0) * j / arcs, hi = j + 1 == arcs ? w1 : w0 + (w1 - w0) * (j + 1) / arcs;
    add(PolarCell{r0, r1, lo, hi}, &cells);
  }
  // A cell within its target stays within (the targets only grow): it is settled, only its bound kept.
  std::array<double, N> result = floor;
  int count = arcs;
  while (!cells.empty() && !undefined) {
    std::array<double, N> target;
    for (size_t n = 0; n < N; ++n) {
      target[n] = std::max(floor[n], (1 + rule.relative) * best[n] + rule.absolute);
    }
    next.clear();
    for (const Scored& s : cells) {
      bool above = false;
      for (size_t n = 0; n < N; ++n) above = above || !(s.upper[n] <= target[n]);
      if (above && s.cell.Extent() > rule.min_extent_rad && count < rule.max_cells) {
        for (const PolarCell& half : s.cell.Halves()) add(half, &next);
        count += 2;
      } else {
        for (size_t n = 0; n < N; ++n) result[n] = std::max(result[n], s.upper[n]);
      }
    }
    cells.swap(next);
  }
  if (undefined) result.fill(HUGE_VAL);
  return result;
}

/// Initial arcs of a ring of outer radius r1 over the angle `turn`: about 4 deg of arc each, at least 4.
int InitialArcs(double turn, double r1) {
  return std::max(4, static_cast<int>(std::ceil(turn * r1 / (4 * kTableStepRad))));
}

// The rates below are affine forms over a cell (kinematics/interval.h): a form's range bounds the rate
// over the cell, and its centre value estimates the rate at the cell's centre.

/// A lower bound of a form's value at the cell's centre (e1 = e2 = 0).
double AtCentre(const Affine& x) {
  return kinematics::Down(x.c - x.err);
}

using Trig = kinematics::PolarTrig;

/// For a cell where gamma may be undefined: whether it is undefined at the cell's centre (up to the
/// rounding of one pose's enclosure).
bool YawUndefinedAtCentre(const Interval& R, const Interval& W) {
  Affine cos_sum;
  return !Trig(Interval(0.5 * (R.lo + R.hi)), Interval(0.5 * (W.lo + W.hi))).YawDefined(&cos_sum);
}

/// D = (cos a + cos b)^2 + sin^2 a sin^2 b, the denominator of grad gamma (closed form in the header).
Affine YawDenominator(const Trig& t, const Affine& cos_sum) {
  return Sqr(cos_sum) + Sqr(t.sa * t.sb);
}

/// |grad gamma| over a cell where gamma is defined.
Affine YawGradientNorm(const Trig& t, const Affine& cos_sum) {
  return Abs(1 + t.ca * t.cb) * Sqrt(Sqr(t.sa) + Sqr(t.sb)) / YawDenominator(t, cos_sum);
}

/// Refinement of the yaw table: within 0.1% (relative) of the gradient's maximum, or 1e-4 rad/rad
/// (G enters the rates as 1 + G).
constexpr Refinement kYawRefinement{1e-3, 1e-4, 1e-6, 100000};

CellBounds<1> YawCell(const Interval& R, const Interval& W) {
  CellBounds<1> b;
  Affine cos_sum;
  const Trig t(R, W);
  if (!t.YawDefined(&cos_sum)) {
    b.undefined_at_centre = YawUndefinedAtCentre(R, W);
    return b;
  }
  const Affine norm = YawGradientNorm(t, cos_sum);
  b.upper[0] = norm.Range().hi;
  b.at_centre[0] = AtCentre(norm);
  return b;
}

std::array<double, kTableSize> BuildYawRateTable() {
  std::array<double, kTableSize> table{};
  table[0] = 0;  // grad gamma = 0 at alpha = beta = 0 (the closed form's numerator)
  // |grad gamma| is even in alpha and in beta and symmetric in (alpha, beta), as is the disk, so the
  // octant 0 <= omega <= pi/4 suffices (its end widened past kPi / 4, which is below pi / 4).
  const double octant = kPi / 4 * (1 + 1e-12);
  for (int k = 1; k < kTableSize; ++k) {
    const double r0 = (k - 1) * kTableStepRad, r1 = CoveredRadius(k);
    table[k] = RefinedRingBound<1>(r0, r1, 0.0, octant, InitialArcs(octant, r1), {table[k - 1]},
                                   kYawRefinement, YawCell)[0];
    if (!std::isfinite(table[k])) {
      std::fill(table.begin() + k, table.end(), HUGE_VAL);
      break;
    }
  }
  return table;
}

}  // namespace

double ParasiticYawRateBound(double radius_rad) {
  static const std::array<double, kTableSize> table = BuildYawRateTable();
  const double k = TableIndex(radius_rad);
  if (!(k < kTableSize)) return HUGE_VAL;
  return table[static_cast<size_t>(k)];
}

namespace {

/// KneeSine's factors: l + r and l - r, each a rounded value and its exact error (Knuth's TwoSum), and
/// the divisor 2 l r rounded up.
struct KneeSineConstants {
  double sum = 0, sum_err = 0, diff = 0, diff_err = 0, divisor = 0;
  explicit KneeSineConstants(const RobotModel& model) {
    const double l = model.active_length_m, r = model.passive_length_m;
    auto two_sum = [](double a, double b, double* err) {
      const double s = a + b, bb = s - a;
      *err = (a - (s - bb)) + (b - bb);
      return s;
    };
    sum = two_sum(l, r, &sum_err);
    diff = two_sum(l, -r, &diff_err);
    divisor = kinematics::Up(2 * l * r);
  }
  /// (2 l r sin)^2 at d, rounded down: Heron's product of four factors, each a lower bound of its exact
  /// value; 0 where the knee is folded or stretched or d is NaN.
  double SquaredDown(double d_m) const {
    using kinematics::Down;
    // The four factors: l + r - d, d - |l - r|, d + |l - r|, l + r + d (|l - r| = diff + diff_err when
    // diff >= 0, -(diff + diff_err) otherwise).
    const double stretched = Down(Down(sum - d_m) + sum_err);
    const double folded = diff >= 0 ? Down(Down(d_m - diff) - diff_err) : Down(Down(d_m + diff) + diff_err);
    if (!(folded > 0 && stretched > 0)) return 0.0;
    const double abs_diff_err = diff >= 0 ? diff_err : -diff_err;
    const double opened = Down(Down(d_m + std::abs(diff)) + abs_diff_err);
    const double spread = Down(Down(sum + d_m) + sum_err);
    const double product = Down(Down(Down(folded * opened) * stretched) * spread);
    return product > 0 ? product : 0.0;
  }
  /// The sine from SquaredDown's product, rounded down. Non-decreasing in the product (sqrt, the division
  /// by a constant and Down each round a non-decreasing operation), so the sine of the smallest product is
  /// the smallest sine, bit for bit (MinKneeSine).
  double SineDown(double product) const {
    using kinematics::Down;
    return std::max(0.0, Down(Down(std::sqrt(product)) / divisor));
  }
};

}  // namespace

double KneeSine(const RobotModel& model, double d_m) {
  // sin of the knee angle of the triangle (l, r, d): 1 - cos^2 = (1 - c)(1 + c), each factor a product of
  // differences of the sides (Heron's form), so no cancellation near a stretched or folded knee where
  // sqrt(1 - c^2) loses every digit. Outward-rounded: every operation after the exact ones is moved down
  // (Down, a margin above its rounding; the divisor up), so the result is a lower bound of the exact
  // sine at this d whatever the rounding, without an allowance (tested at 1e-14 from both ends).
  // Rule: d at or beyond |l - r| or l + r (a folded or stretched knee) and a NaN d give 0, the value that
  // makes every rate bound built on it unbounded (conservative), never NaN.
  // l + r and l - r rounded lose the digits that d's distance to them keeps: each is carried as a rounded
  // value plus its exact error (Knuth's TwoSum), and d minus the rounded value is exact (Sterbenz) where
  // it matters, next to it; there Down costs 4 ulp of a small difference, not of l + r.
  const KneeSineConstants k(model);
  return k.SineDown(k.SquaredDown(d_m));
}

double MinKneeSine(const RobotModel& model, const double* d_m, int count) {
  // One square root and one division for all: the sine is non-decreasing in Heron's product
  // (KneeSineConstants::SineDown), so this is min_i KneeSine(model, d_m[i]) exactly.
  const KneeSineConstants k(model);
  double product = HUGE_VAL;
  for (int i = 0; i < count; ++i) product = std::min(product, k.SquaredDown(d_m[i]));
  return count > 0 ? k.SineDown(product) : HUGE_VAL;
}

namespace {

/// rate * reach rounded up, with 0 for a body without shapes even when the rate is unbounded.
double Speed(double rate, double reach_m) {
  return reach_m > 0 ? kinematics::Up(rate * reach_m) : 0.0;
}

using Vec3 = std::array<Affine, 3>;

Affine Dot(const Vec3& u, const Vec3& v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

/// The largest singular value of a 3 x 2 matrix [u v], sqrt(h + sqrt(d^2 + F^2)), from its Gram matrix
/// [E F; F G]: h = (E + G) / 2, d = (E - G) / 2 (the larger eigenvalue is h + sqrt(d^2 + F^2)).
struct SpectralNorm {
  Affine h, d, F, norm;
  SpectralNorm() = default;
  SpectralNorm(const Vec3& u, const Vec3& v) {
    const Affine E = Dot(u, u), G = Dot(v, v);
    h = (E + G) * 0.5;
    d = (E - G) * 0.5;
    F = Dot(u, v);
    norm = Sqrt(h + Sqrt(Sqr(d) + Sqr(F)));
  }
};

/// Upper bound of the norm over the cell: the smaller of its form's range and of
/// sqrt(h + sqrt(d^2 + F^2)) evaluated in intervals on the ranges of h, d and F (which stays tight
/// where the two singular values meet, there the inner sqrt's argument reaches 0 and its form falls back
/// to an interval).
double UpperBound(const SpectralNorm& s) {
  const Interval by_parts = Sqrt(s.h.Range() + Sqrt(Sqr(s.d.Range()) + Sqr(s.F.Range())));
  return std::min(s.norm.Range().hi, by_parts.hi);
}

/// A lower estimate of the norm at the cell's centre, from its form and from its parts' forms.
double AtCentre(const SpectralNorm& s) {
  const double d = std::max(0.0, std::abs(s.d.c) - s.d.err), F = std::max(0.0, std::abs(s.F.c) - s.F.err);
  const double by_parts = std::sqrt(std::max(0.0, AtCentre(s.h) + std::hypot(d, F)));
  return std::max(AtCentre(s.norm), by_parts);
}

/// What a platform speed table depends on: the sockets q_j (X_PlatformSocket, in P) and the legs'
/// normals n_j (in B).
struct PlatformGeometry {
  std::array<Eigen::Vector3d, 3> q, n;
  PlatformGeometry() = default;
  explicit PlatformGeometry(const RobotModel& model) {
    for (int j = 0; j < 3; ++j) {
      q[j] = model.legs[j].X_PlatformSocket.translation();
      n[j] = model.legs[j].normal_B();
    }
  }
  bool operator==(const PlatformGeometry& other) const { return q == other.q && n == other.n; }
};

/// Speeds of the three ball centres (0..2) and of the platform origin (3) for unit-speed motion in
/// (alpha, beta), over a cell where gamma is defined (derivation in the header), computed in the frame
/// R_Z(-gamma) B, which leaves them unchanged: there d s_i / dx = gamma_x e_z x m_i + M_x q_i with
/// m_i = M q_i, and d p / dx = -(2/3) sum_j n'_j (n'_j . d s_j / dx) (z row 0), n'_j = R_Z(-gamma) n_j.
std::array<SpectralNorm, 4> PlatformSpeeds(const PlatformGeometry& g, const Trig& t, const Affine& cos_sum) {
  // gamma's gradient, and cos, sin of gamma = atan(tan_gamma).
  const Affine common = (1 + t.ca * t.cb) / YawDenominator(t, cos_sum);
  const Affine g_a = -(t.sb * common), g_b = -(t.sa * common);
  const Affine tan_gamma = -(t.sa * t.sb) / cos_sum;
  const Affine cg = 1 / Sqrt(1 + Sqr(tan_gamma)), sg = tan_gamma * cg;
  std::array<Vec3, 3> ds_a, ds_b;
  for (int i = 0; i < 3; ++i) {
    // R_Y(alpha) q = (m0, q_y, u), m = R_X(beta) (m0, q_y, u); M_alpha q = R_X(beta) (e_y x R_Y(alpha) q)
    // = (u, sin b m0, -cos b m0) and M_beta q = e_x x m = (0, -m2, m1).
    const Eigen::Vector3d& q = g.q[i];
    const Affine m0 = t.ca * q.x() + t.sa * q.z(), u = t.ca * q.z() - t.sa * q.x();
    const Affine m1 = t.cb * q.y() - t.sb * u, m2 = t.sb * q.y() + t.cb * u;
    ds_a[i] = {u - g_a * m1, (t.sb + g_a) * m0, -(t.cb * m0)};
    ds_b[i] = {-(g_b * m1), g_b * m0 - m2, m1};
  }
  // Parasitic translation p_xy = -(2/3) sum n_j (n_j . s_j), p_z = z fixed.
  const Interval two_thirds = Interval(2.0) / 3.0;  // an enclosure of the real 2/3
  Vec3 dp_a{0.0, 0.0, 0.0}, dp_b{0.0, 0.0, 0.0};
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d& n = g.n[j];
    const Vec3 n_j{cg * n.x() + sg * n.y(), cg * n.y() - sg * n.x(), n.z()};
    const Affine along_a = Dot(n_j, ds_a[j]) * two_thirds, along_b = Dot(n_j, ds_b[j]) * two_thirds;
    for (int r = 0; r < 2; ++r) {
      dp_a[r] = dp_a[r] - n_j[r] * along_a;
      dp_b[r] = dp_b[r] - n_j[r] * along_b;
    }
  }
  std::array<SpectralNorm, 4> speeds;
  for (int i = 0; i < 3; ++i) {
    Vec3 v_a, v_b;
    for (int r = 0; r < 3; ++r) {
      v_a[r] = dp_a[r] + ds_a[i][r];
      v_b[r] = dp_b[r] + ds_b[i][r];
    }
    speeds[i] = SpectralNorm(v_a, v_b);
  }
  speeds[3] = SpectralNorm(dp_a, dp_b);
  return speeds;
}

/// Refinement of the platform table: within 0.5% (relative) of a speed's maximum, or 1e-3 |q| m/rad
/// (|q| the sockets' largest distance from the platform origin; the speeds enter the rates next to
/// |Omega| |q|).
Refinement SpeedRefinement(const PlatformGeometry& g) {
  const double q = std::max({g.q[0].norm(), g.q[1].norm(), g.q[2].norm()});
  return {5e-3, 1e-3 * q, 1e-6, 100000};
}

/// A cell's bounds on the fastest ball centre (0) and on the platform origin (1).
CellBounds<2> PlatformCell(const PlatformGeometry& g, const Interval& R, const Interval& W) {
  CellBounds<2> b;
  Affine cos_sum;
  const Trig t(R, W);
  if (!t.YawDefined(&cos_sum)) {
    b.undefined_at_centre = YawUndefinedAtCentre(R, W);
    return b;
  }
  const std::array<SpectralNorm, 4> speeds = PlatformSpeeds(g, t, cos_sum);
  b.upper = {std::max({UpperBound(speeds[0]), UpperBound(speeds[1]), UpperBound(speeds[2])}),
             UpperBound(speeds[3])};
  b.at_centre = {std::max({AtCentre(speeds[0]), AtCentre(speeds[1]), AtCentre(speeds[2])}),
                 AtCentre(speeds[3])};
  return b;
}

/// A geometry's two tables (m/rad per degree of disk radius, as in PlatformSpeedTable).
struct SpeedTables {
  std::vector<double> ball_m, origin_m;
};

/// The tables of a geometry, computed on the cells of the file comment.
SpeedTables BuildSpeedTables(const PlatformGeometry& g) {
  SpeedTables t;
  t.ball_m.assign(kTableSize, HUGE_VAL);
  t.origin_m.assign(kTableSize, HUGE_VAL);
  // Entry 0: the speeds at the single pose alpha = beta = 0 (the point cell).
  const CellBounds<2> at_zero = PlatformCell(g, Interval(0.0), Interval(0.0));
  t.ball_m[0] = at_zero.upper[0];
  t.origin_m[0] = at_zero.upper[1];
  const double turn = 2 * kPi * (1 + 1e-12);  // past 2 pi (kPi is below pi)
  const Refinement rule = SpeedRefinement(g);
  auto cell = [&](const Interval& R, const Interval& W) { return PlatformCell(g, R, W); };
  for (int k = 1; k < kTableSize; ++k) {
    const double r0 = (k - 1) * kTableStepRad, r1 = CoveredRadius(k);
    const std::array<double, 2> speeds = RefinedRingBound<2>(
        r0, r1, 0.0, turn, InitialArcs(turn, r1), {t.ball_m[k - 1], t.origin_m[k - 1]}, rule, cell);
    if (!std::isfinite(speeds[0]) || !std::isfinite(speeds[1])) break;
    t.ball_m[k] = speeds[0];
    t.origin_m[k] = speeds[1];
  }
  return t;
}

/// BuildSpeedTables, memoised for the process's most recent geometries (a pure function: a run's
/// results never depend on what the process computed before).
SpeedTables MemoisedSpeedTables(const PlatformGeometry& g) {
  static std::mutex mutex;
  static std::deque<std::pair<PlatformGeometry, SpeedTables>> memo;
  constexpr size_t kMemoised = 8;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [geometry, tables] : memo) {
      if (geometry == g) return tables;
    }
  }
  SpeedTables tables = BuildSpeedTables(g);
  const std::lock_guard<std::mutex> lock(mutex);
  memo.emplace_back(g, tables);
  if (memo.size() > kMemoised) memo.pop_front();
  return tables;
}

/// The platform's shape: the sockets divided by rho = |q_0| and snapped to multiples of 2^-40, the
/// normals unchanged. Platforms that differ only by their scale (a design sweep's a, with the sockets at
/// height 0; b, l and r leave the sockets) have the same shape up to 1e-15, so the same snapped shape
/// (but for a coordinate within 1e-15 of a half-step, which only costs a second table).
PlatformGeometry Shape(const PlatformGeometry& g, double rho) {
  PlatformGeometry shape = g;
  const double step = std::ldexp(1.0, -40);
  for (Eigen::Vector3d& q : shape.q) {
    for (int r = 0; r < 3; ++r) q[r] = std::nearbyint(q[r] / rho / step) * step;
  }
  return shape;
}

}  // namespace

PlatformSpeedTable::PlatformSpeedTable(const RobotModel& model) {
  using kinematics::Up;
  const PlatformGeometry geometry(model);
  const double rho = geometry.q[0].norm();
  if (!(rho > 0 && std::isfinite(rho))) {  // a socket at the platform origin: no shape to scale
    SpeedTables tables = BuildSpeedTables(geometry);
    ball_speed_m_ = std::move(tables.ball_m);
    origin_speed_m_ = std::move(tables.origin_m);
    return;
  }
  // The tables of the shape, scaled by rho. Proof: at a fixed (alpha, beta) the ball centres and the
  // origin are linear in the sockets (s_j = R_BP q_j, p_xy = -(2/3) sum n_j (n_j . s_j), R_BP and gamma
  // independent of them), so are their Jacobians: with q_j = rho q^_j + delta_j, J(Q) = rho J(Q^) +
  // J(Delta), and the largest singular value is subadditive. J(Delta)'s is bounded as in the file
  // comment with |Omega| <= 1 + G_k (G_k = ParasiticYawRateBound(k deg)): |d(R_BP delta_i)| <=
  // (1 + G_k) delta, |d p(Delta)| <= c (1 + G_k) delta, c >= (2/3) sum_j |n_j|^2, delta >= max |delta_j|
  // (the computed one plus 8 DBL_EPSILON (|q_j| + rho |q^_j|), above its rounding; about 1e-12 rho by the
  // snapping). So entry k is rho T^_k + (1 + c) (1 + G_k) delta for the ball centres and
  // rho T^_k + c (1 + G_k) delta for the origin, each rounded up (Up).
  const PlatformGeometry shape = Shape(geometry, rho);
  const SpeedTables unit = MemoisedSpeedTables(shape);
  double delta = 0, normals = 0;
  for (int j = 0; j < 3; ++j) {
    const double slack = 8 * DBL_EPSILON * (geometry.q[j].norm() + rho * shape.q[j].norm());
    delta = std::max(delta, (geometry.q[j] - rho * shape.q[j]).norm() + slack);
    normals += geometry.n[j].squaredNorm();
  }
  delta = Up(delta);
  const double c = Up(Up(normals) * 0.67);  // 0.67 > 2/3
  ball_speed_m_.assign(kTableSize, HUGE_VAL);
  origin_speed_m_.assign(kTableSize, HUGE_VAL);
  for (int k = 0; k < kTableSize; ++k) {
    if (!std::isfinite(unit.ball_m[k]) || !std::isfinite(unit.origin_m[k])) break;
    const double spin = Up(1 + ParasiticYawRateBound(DegToRad(k)));
    ball_speed_m_[k] = Up(Up(rho * unit.ball_m[k]) + Up(Up(Up(1 + c) * spin) * delta));
    origin_speed_m_[k] = Up(Up(rho * unit.origin_m[k]) + Up(Up(c * spin) * delta));
  }
}

double PlatformSpeedTable::BallSpeed(double radius_rad) const {
  const double k = TableIndex(radius_rad);
  return k < kTableSize ? ball_speed_m_[static_cast<size_t>(k)] : HUGE_VAL;
}

double PlatformSpeedTable::OriginSpeed(double radius_rad) const {
  const double k = TableIndex(radius_rad);
  return k < kTableSize ? origin_speed_m_[static_cast<size_t>(k)] : HUGE_VAL;
}

MotionRates BoundMotionRates(const RobotModel& model, double radius_rad, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m,
                             const PlatformSpeedTable* speeds) {
  // Every operation is rounded up (Up: a margin above its rounding; a divisor down), so each rate is an
  // upper bound of its closed form's exact value over the disk, without an allowance (the tables'
  // entries and G are proven upper bounds already; a minimum of upper bounds is one).
  using kinematics::Down;
  using kinematics::Up;
  MotionRates m;
  // |s|: the ball centres' largest distance from the platform origin, from the sockets themselves.
  double s = 0;
  for (const LegModel& leg : model.legs) s = std::max(s, Up(leg.X_PlatformSocket.translation().norm()));
  m.angular_speed = Up(1 + ParasiticYawRateBound(radius_rad));
  m.ball_speed_m = Up(Up(3 * s) * m.angular_speed);
  double origin_speed = Up(2 * s * m.angular_speed);  // 2 s exact
  if (speeds) {
    m.ball_speed_m = std::min(m.ball_speed_m, speeds->BallSpeed(radius_rad));
    origin_speed = std::min(origin_speed, speeds->OriginSpeed(radius_rad));
  }
  const double l = model.active_length_m, r = model.passive_length_m;
  m.theta_rate = knee_sine > 0 ? Up(m.ball_speed_m / Down(l * knee_sine)) : HUGE_VAL;
  m.phi_rate = knee_sine > 0 ? Up(m.ball_speed_m / Down(r * knee_sine)) : HUGE_VAL;
  m.body_speed_m[static_cast<int>(BodyId::kBase)] = 0;
  for (int i = 0; i < 3; ++i) {
    m.body_speed_m[static_cast<int>(ActiveBody(i))] =
        Speed(m.theta_rate, reach_m[static_cast<int>(ActiveBody(i))]);
    m.body_speed_m[static_cast<int>(PassiveBody(i))] =
        Up(Up(l * m.theta_rate) + Speed(m.phi_rate, reach_m[static_cast<int>(PassiveBody(i))]));
  }
  m.body_speed_m[static_cast<int>(BodyId::kPlatform)] =
      Up(origin_speed + Up(m.angular_speed * reach_m[static_cast<int>(BodyId::kPlatform)]));
  return m;
}

}  // namespace swz
