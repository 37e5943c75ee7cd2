// SPDX-License-Identifier: BSD-3-Clause
// The Devillers-Guigue triangle test against an exact oracle (CGAL), and the box interference test of
// the paper (Sec. 3.3.2) against separating-axis tests written here.
//
// Oracle: CGAL's Exact_predicates_inexact_constructions_kernel. do_intersect on Triangle_3, Segment_3
// and Point_3 pairs uses predicates only, and EPICK's predicates are exact on double input, so the
// oracle is exact for the doubles we pass. CGAL requires non-degenerate triangles and segments (the
// precondition is not checked in Release builds), so degenerate triangles go to it as the Segment_3 or
// Point_3 they span. CGAL's own triangle test also follows Devillers & Guigue; as a second, independent
// oracle for proper pairs we use "some edge of one meets the other" with CGAL's segment-triangle test.
#include "collision/tri_tri_intersect.h"

#include "geometry/exact_predicates.h"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace swz::collision {
namespace {

using geometry::Orient2DSign;
using geometry::Orient3DSign;

using detail::Leaf;
using Eigen::Vector3d;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = K::Point_3;
using CgalSegment = K::Segment_3;
using CgalTriangle = K::Triangle_3;

CgalPoint ToCgal(const Vector3d& p) {
  return CgalPoint(p.x(), p.y(), p.z());
}

/// A triangle as CGAL may take it: a proper triangle (size 3), a segment [a, b] (2) or a point a (1).
struct OracleShape {
  int size;
  CgalPoint a, b, c;
};

OracleShape OracleShapeOf(const Triangle& t) {
  const CgalPoint a = ToCgal(t[0]), b = ToCgal(t[1]), c = ToCgal(t[2]);
  if (!CGAL::collinear(a, b, c)) return {3, a, b, c};
  if (a == b && b == c) return {1, a, a, a};
  // The segment between the two points that have the third between them.
  if (CGAL::collinear_are_ordered_along_line(a, c, b)) return {2, a, b, b};
  if (CGAL::collinear_are_ordered_along_line(b, a, c)) return {2, b, c, c};
  return {2, a, c, c};
}

bool OracleIntersect(const Triangle& p, const Triangle& q) {
  OracleShape s = OracleShapeOf(p), t = OracleShapeOf(q);
  if (s.size < t.size) std::swap(s, t);
  if (s.size == 3) {
    const CgalTriangle ts(s.a, s.b, s.c);
    if (t.size == 3) return CGAL::do_intersect(ts, CgalTriangle(t.a, t.b, t.c));
    if (t.size == 2) return CGAL::do_intersect(ts, CgalSegment(t.a, t.b));
    return CGAL::do_intersect(ts, t.a);
  }
  if (s.size == 2) {
    const CgalSegment ss(s.a, s.b);
    if (t.size == 2) return CGAL::do_intersect(ss, CgalSegment(t.a, t.b));
    return CGAL::do_intersect(ss, t.a);
  }
  return s.a == t.a;
}

/// Second oracle, for two proper triangles: closed triangles meet iff an edge of one meets the other
/// (the intersection, a segment or convex polygon, has its extreme points on edges).
bool EdgeOracleIntersect(const Triangle& p, const Triangle& q) {
  const CgalTriangle tp(ToCgal(p[0]), ToCgal(p[1]), ToCgal(p[2])),
      tq(ToCgal(q[0]), ToCgal(q[1]), ToCgal(q[2]));
  for (int i = 0; i < 3; ++i) {
    if (CGAL::do_intersect(CgalSegment(ToCgal(p[i]), ToCgal(p[(i + 1) % 3])), tq)) return true;
    if (CGAL::do_intersect(CgalSegment(ToCgal(q[i]), ToCgal(q[(i + 1) % 3])), tp)) return true;
  }
  return false;
}

bool IsProper(const Triangle& t) {
  return OracleShapeOf(t).size == 3;
}

std::string Describe(const Triangle& t) {
  std::ostringstream s;
  s.precision(17);
  for (const Vector3d& v : t) s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ") ";
  return s.str();
}

/// The 6 orderings of a triangle's vertices.
std::array<Triangle, 6> Orderings(const Triangle& t) {
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  std::array<Triangle, 6> out;
  for (int i = 0; i < 6; ++i) out[i] = {t[kPerm[i][0]], t[kPerm[i][1]], t[kPerm[i][2]]};
  return out;
}

/// How many of the 72 calls (36 vertex orderings, both argument orders) disagree with `expected`.
int PermutationMismatches(const Triangle& p, const Triangle& q, bool expected) {
  int mismatches = 0;
  for (const Triangle& a : Orderings(p)) {
    for (const Triangle& b : Orderings(q)) {
      if (TrianglesIntersect(a, b) != expected) ++mismatches;
      if (TrianglesIntersect(b, a) != expected) ++mismatches;
    }
  }
  return mismatches;
}

/// Counts where calls end while alive (this thread only).
class ScopedTally {
 public:
  ScopedTally() { detail::SetLeafTally(&tally_); }
  ~ScopedTally() { detail::SetLeafTally(nullptr); }
  ScopedTally(const ScopedTally&) = delete;
  ScopedTally& operator=(const ScopedTally&) = delete;
  std::uint64_t Hits(Leaf leaf, bool verdict) const {
    return tally_.hits[static_cast<int>(leaf)][verdict ? 1 : 0];
  }
  std::string Table() const {
    std::ostringstream s;
    for (int i = 0; i < detail::kNumLeaves; ++i) {
      s << "  " << detail::LeafName(static_cast<Leaf>(i)) << ": false " << tally_.hits[i][0] << ", true "
        << tally_.hits[i][1] << "\n";
    }
    return s.str();
  }

 private:
  detail::LeafTally tally_;
};

// -------------------------------------------------------------------------------------------------
// Random pairs.

class PairSampler {
 public:
  explicit PairSampler(std::uint64_t seed) : rng_(seed) {}

  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  /// A multiple of 1/denominator in [lo, hi] (exact in double).
  double Grid(double lo, double hi, int denominator) {
    return Int(static_cast<int>(std::ceil(lo * denominator)),
               static_cast<int>(std::floor(hi * denominator))) /
           static_cast<double>(denominator);
  }
  Vector3d GridPoint(double lo, double hi, int denominator) {
    return Vector3d(Grid(lo, hi, denominator), Grid(lo, hi, denominator), Grid(lo, hi, denominator));
  }

  /// Vertices uniform in the unit cube (not exact arithmetic, but general position).
  Triangle UnitCube() {
    Triangle t;
    for (Vector3d& v : t) v = Vector3d(Uniform(0, 1), Uniform(0, 1), Uniform(0, 1));
    return t;
  }
  Triangle OnGrid(double lo, double hi, int denominator) {
    return {GridPoint(lo, hi, denominator), GridPoint(lo, hi, denominator), GridPoint(lo, hi, denominator)};
  }

  /// A plane x_axis = d - a x_u - b x_v with small integers a, b (exact on the grid), and a sampler of
  /// its points whose free coordinates are multiples of 1/denominator in [-1, 1].
  struct Plane {
    int axis, a, b;
    double d;
  };
  Plane RandomPlane() { return {Int(0, 2), Int(-2, 2), Int(-2, 2), Grid(-1, 1, 16)}; }
  Vector3d PointOnPlane(const Plane& plane, int denominator) {
    const double u = Grid(-1, 1, denominator), v = Grid(-1, 1, denominator);
    Vector3d p;
    p[(plane.axis + 1) % 3] = u;
    p[(plane.axis + 2) % 3] = v;
    p[plane.axis] = plane.d - plane.a * u - plane.b * v;
    return p;
  }
  Triangle OnPlane(const Plane& plane, int denominator) {
    return {PointOnPlane(plane, denominator), PointOnPlane(plane, denominator),
            PointOnPlane(plane, denominator)};
  }

  /// Collapses t into a segment (a vertex moved onto the line of the other two: between them, onto one
  /// of them, or beyond) or a point, in shuffled order; it stays on t's plane. Exact on dyadic grids.
  Triangle Degenerate(Triangle t) {
    switch (Int(0, 3)) {
      case 0: t[2] = 0.5 * (t[0] + t[1]); break;         // segment, third point inside
      case 1: t[1] = t[0]; break;                        // segment with a repeated vertex
      case 2: t[2] = t[0] + 2.0 * (t[1] - t[0]); break;  // segment, t[1] in the middle
      default:
        t[1] = t[0];
        t[2] = t[0];
        break;  // point
    }
    std::shuffle(t.begin(), t.end(), rng_);
    return t;
  }
  bool Chance(double p) { return Uniform(0, 1) < p; }
  Vector3d Direction() {
    std::normal_distribution<double> gauss;
    return Vector3d(gauss(rng_), gauss(rng_), gauss(rng_)).normalized();
  }

 private:
  std::mt19937_64 rng_;
};

struct Corpus {
  std::vector<std::pair<Triangle, Triangle>> pairs;
  std::vector<std::string> kinds;
};

Corpus MakeCorpus() {
  PairSampler s(20240611);
  Corpus c;
  auto add = [&](const char* kind, const Triangle& p, const Triangle& q) {
    c.pairs.emplace_back(p, q);
    c.kinds.emplace_back(kind);
  };
  // General position: vertices uniform in the unit cube. The second triangle, scaled by 0.35 to 1.4
  // (mixed scales), is centred near a random point of the first so that about half of the pairs meet.
  for (int i = 0; i < 40000; ++i) {
    const Triangle p = s.UnitCube();
    Triangle q = s.UnitCube();
    const double u = s.Uniform(0, 1), v = s.Uniform(0, 1 - u);
    const Vector3d centre = p[0] + u * (p[1] - p[0]) + v * (p[2] - p[0]) +
                            Vector3d(s.Uniform(-0.1, 0.1), s.Uniform(-0.1, 0.1), s.Uniform(-0.1, 0.1));
    const double scale = std::exp2(s.Uniform(-1.5, 0.5));
    for (Vector3d& w : q) w = centre + scale * (w - Vector3d::Constant(0.5));
    add("unit cube", p, q);
  }
  // Exact grids: 1/16 in [0, 1] (touching is rare) and {0, 1/2, 1} (coincident vertices, shared edges,
  // coplanar and collinear triples are frequent).
  for (int i = 0; i < 20000; ++i) add("grid 1/16", s.OnGrid(0, 1, 16), s.OnGrid(0, 1, 16));
  for (int i = 0; i < 20000; ++i) add("grid 1/2", s.OnGrid(0, 1, 2), s.OnGrid(0, 1, 2));
  // Coplanar pairs on a random plane, free coordinates on a 1/16 or 1/2 grid (exact).
  for (int i = 0; i < 30000; ++i) {
    const PairSampler::Plane plane = s.RandomPlane();
    const int den = (i % 2 == 0) ? 16 : 2;
    add(den == 16 ? "coplanar 1/16" : "coplanar 1/2", s.OnPlane(plane, den), s.OnPlane(plane, den));
  }
  // Degenerate triangles (segments, points), against proper or degenerate ones, coplanar or not.
  for (int i = 0; i < 12000; ++i) {
    const bool coplanar = s.Chance(0.5);
    const int den = s.Chance(0.5) ? 16 : 2;
    Triangle p, q;
    if (coplanar) {
      const PairSampler::Plane plane = s.RandomPlane();
      p = s.OnPlane(plane, den);
      q = s.OnPlane(plane, den);
    } else {
      p = s.OnGrid(0, 1, den);
      q = s.OnGrid(0, 1, den);
    }
    q = s.Degenerate(q);
    if (s.Chance(0.3)) p = s.Degenerate(p);
    add(coplanar ? "degenerate coplanar" : "degenerate", p, q);
  }
  // Segments (and points) on one line: overlapping, touching at an end, or apart.
  for (int i = 0; i < 3000; ++i) {
    const Vector3d origin = s.GridPoint(-1, 1, 16), direction = s.GridPoint(-1, 1, 4);
    auto on_line = [&] {
      return Triangle{origin + s.Grid(-2, 2, 2) * direction, origin + s.Grid(-2, 2, 2) * direction,
                      origin + s.Grid(-2, 2, 2) * direction};
    };
    add("collinear", on_line(), on_line());
  }
  return c;
}

TEST(TrianglesIntersect, RandomPairsAgreeWithExactOracleAndReachEveryLeaf) {
  const Corpus corpus = MakeCorpus();
  ScopedTally tally;
  int agreements = 0, intersecting = 0, edge_oracle_checked = 0;
  std::vector<std::string> failures;
  std::map<std::string, std::pair<int, int>> by_kind;  // kind -> (pairs, intersecting)
  for (std::size_t i = 0; i < corpus.pairs.size(); ++i) {
    const auto& [p, q] = corpus.pairs[i];
    const bool oracle = OracleIntersect(p, q);
    if (IsProper(p) && IsProper(q)) {
      ++edge_oracle_checked;
      ASSERT_EQ(EdgeOracleIntersect(p, q), oracle)
          << "CGAL oracles disagree: " << Describe(p) << "| " << Describe(q);
    }
    const bool ours = TrianglesIntersect(p, q);
    const bool swapped = TrianglesIntersect(q, p);
    if (ours == oracle && swapped == oracle) {
      ++agreements;
    } else if (failures.size() < 10) {
      failures.push_back(corpus.kinds[i] + ": " + Describe(p) + "| " + Describe(q) + " oracle " +
                         (oracle ? "true" : "false"));
    }
    if (oracle) ++intersecting;
    ++by_kind[corpus.kinds[i]].first;
    by_kind[corpus.kinds[i]].second += oracle ? 1 : 0;
  }
  const int total = static_cast<int>(corpus.pairs.size());
  std::ostringstream failure_list;
  for (const std::string& f : failures) failure_list << "  " << f << "\n";
  EXPECT_EQ(agreements, total) << failure_list.str();
  EXPECT_GE(total, 100000);
  // Both verdicts are well represented.
  EXPECT_GT(intersecting, total * 3 / 10);
  EXPECT_GT(total - intersecting, total * 3 / 10);
  for (const auto& [kind, counts] : by_kind) {
    std::cout << kind << ": " << counts.first << " pairs, " << counts.second << " intersecting\n";
  }
  std::cout << "random pairs: " << total
            << ", agreeing with the oracle (both argument orders): " << agreements
            << ", intersecting: " << intersecting
            << ", also checked by the edge oracle: " << edge_oracle_checked << "\nleaves reached:\n"
            << tally.Table();

  // Every leaf is reached with every verdict it can give. The flat-projection fallback needs inexact
  // input (see FlatProjectionFallback); the other single-verdict leaves are listed here.
  const std::vector<std::pair<Leaf, bool>> only = {{Leaf::kSeparatedByPlaneOfP, false},
                                                   {Leaf::kSeparatedByPlaneOfQ, false},
                                                   {Leaf::kP1InsideT2, true},
                                                   {Leaf::kEdgeQ1R1Out, false},
                                                   {Leaf::kEdgeR1CwOfP2, false},
                                                   {Leaf::kEdgeR1BetweenP2R2, true},
                                                   {Leaf::kVertexQ1BeyondQ2R2CcwOfQ2, false},
                                                   {Leaf::kVertexQ1R1BeyondR2P2, false},
                                                   {Leaf::kSegmentSegmentSkew, false},
                                                   {Leaf::kSegmentTriangleSameSide, false}};
  for (int i = 0; i < detail::kNumLeaves; ++i) {
    const Leaf leaf = static_cast<Leaf>(i);
    if (leaf == Leaf::kCoplanarFlatProjection) continue;
    const auto single =
        std::find_if(only.begin(), only.end(), [&](const auto& e) { return e.first == leaf; });
    for (const bool verdict : {false, true}) {
      const bool possible = single == only.end() || single->second == verdict;
      if (possible) {
        EXPECT_GT(tally.Hits(leaf, verdict), 0u) << detail::LeafName(leaf) << " never returned " << verdict;
      } else {
        EXPECT_EQ(tally.Hits(leaf, verdict), 0u) << detail::LeafName(leaf) << " returned " << verdict;
      }
    }
  }
}

// -------------------------------------------------------------------------------------------------
// Constructed cases, small integer coordinates (exact), under all 36 orderings and both argument orders.

struct Case {
  const char* name;
  Triangle p, q;
  bool expected;
};

Vector3d V(double x, double y, double z) {
  return Vector3d(x, y, z);
}

constexpr double kQuarterTurn = 1.5707963267948966;  // pi / 2, rad

const Triangle kP = {V(0, 0, 0), V(4, 0, 0), V(0, 4, 0)};  // in z = 0, legs along x and y

std::vector<Case> ConstructedCases() {
  return {
      {"coplanar overlapping", kP, {V(1, 1, 0), V(5, 1, 0), V(1, 5, 0)}, true},
      {"coplanar disjoint", kP, {V(3, 3, 0), V(6, 3, 0), V(3, 6, 0)}, false},
      {"coplanar disjoint, vertex near hypotenuse", kP, {V(2, 3, 0), V(6, 6, 0), V(9, 2, 0)}, false},
      {"coplanar one inside the other", kP, {V(1, 1, 0), V(2, 1, 0), V(1, 2, 0)}, true},
      {"coplanar equal", kP, kP, true},
      {"coplanar star, no vertex inside",
       {V(0, 0, 0), V(6, 0, 0), V(3, 6, 0)},
       {V(0, 4, 0), V(6, 4, 0), V(3, -2, 0)},
       true},
      {"coplanar sharing an edge", kP, {V(4, 0, 0), V(0, 4, 0), V(4, 4, 0)}, true},
      {"coplanar sharing a vertex", kP, {V(0, 0, 0), V(-3, 0, 0), V(0, -3, 0)}, true},
      {"coplanar vertex on edge", kP, {V(2, 0, 0), V(3, -2, 0), V(1, -2, 0)}, true},
      {"coplanar collinear edges overlapping", kP, {V(2, 0, 0), V(6, 0, 0), V(4, -3, 0)}, true},
      {"coplanar collinear edges apart", kP, {V(5, 0, 0), V(8, 0, 0), V(6, -3, 0)}, false},
      {"coplanar erratum case (vertex region, P2 in T1)",
       {V(16, 0, 0), V(0, 16, 0), V(0, 0, 0)},
       {V(-4, -4, 0), V(100, 16, 0), V(8, -1, 0)},
       true},
      {"sharing an edge, planes apart", kP, {V(0, 0, 0), V(4, 0, 0), V(0, 0, 4)}, true},
      {"sharing a vertex only", kP, {V(0, 0, 0), V(-1, -1, 3), V(-2, 1, 5)}, true},
      {"vertex touching the face interior", kP, {V(1, 1, 0), V(1, 1, 3), V(2, 0, 3)}, true},
      {"vertex just above the face", kP, {V(1, 1, 1), V(1, 1, 3), V(2, 0, 3)}, false},
      {"edge crossing edge at a point", kP, {V(2, -2, 2), V(2, 2, -2), V(2, -2, -2)}, true},
      {"edge passing an edge", kP, {V(2, -3, 2), V(2, 1, -2), V(2, -3, -2)}, false},
      {"piercing", kP, {V(1, 1, -2), V(2, 1, 2), V(1, 2, 2)}, true},
      {"piercing each other",
       {V(0, 0, 0), V(4, 0, 0), V(0, 0, 4)},
       {V(1, -1, 1), V(1, 3, 1), V(3, 1, -2)},
       true},
      {"planes crossing, triangles apart", kP, {V(5, 5, -2), V(6, 5, 2), V(5, 6, 2)}, false},
      {"edge in the other's plane, outside", kP, {V(3, 3, 0), V(5, 1, 0), V(4, 2, 3)}, false},
      {"edge in the other's plane, crossing it", kP, {V(1, 1, 0), V(5, 1, 0), V(3, 1, 3)}, true},
      {"parallel planes", kP, {V(0, 0, 1), V(4, 0, 1), V(0, 4, 1)}, false},
      // Degenerate second triangle.
      {"segment piercing", kP, {V(1, 1, -1), V(1, 1, 1), V(1, 1, 0)}, true},
      {"segment missing", kP, {V(5, 5, -1), V(5, 5, 1), V(5, 5, 0)}, false},
      {"segment ending on the face", kP, {V(1, 1, 0), V(1, 1, 2), V(1, 1, 1)}, true},
      {"segment ending above the face", kP, {V(1, 1, 1), V(1, 1, 2), V(1, 1, 1)}, false},
      {"segment coplanar, touching the hypotenuse", kP, {V(2, 2, 0), V(6, 6, 0), V(4, 4, 0)}, true},
      {"segment coplanar, crossing", kP, {V(-1, 1, 0), V(5, 1, 0), V(5, 1, 0)}, true},
      {"segment coplanar, outside", kP, {V(3, 3, 0), V(5, 5, 0), V(4, 4, 0)}, false},
      {"segment coplanar, inside", kP, {V(1, 1, 0), V(2, 1, 0), V(1, 1, 0)}, true},
      {"point on the face", kP, {V(1, 1, 0), V(1, 1, 0), V(1, 1, 0)}, true},
      {"point on an edge", kP, {V(2, 2, 0), V(2, 2, 0), V(2, 2, 0)}, true},
      {"point at a vertex", kP, {V(4, 0, 0), V(4, 0, 0), V(4, 0, 0)}, true},
      {"point off the plane", kP, {V(1, 1, 1), V(1, 1, 1), V(1, 1, 1)}, false},
      {"point in the plane, outside", kP, {V(3, 3, 0), V(3, 3, 0), V(3, 3, 0)}, false},
      // Both degenerate.
      {"segments crossing", {V(0, 0, 0), V(2, 2, 2), V(1, 1, 1)}, {V(0, 2, 0), V(2, 0, 2), V(2, 0, 2)}, true},
      {"segments skew", {V(0, 0, 0), V(2, 2, 0), V(1, 1, 0)}, {V(0, 2, 1), V(2, 0, 1), V(2, 0, 1)}, false},
      {"segments coplanar apart",
       {V(0, 0, 0), V(2, 2, 0), V(1, 1, 0)},
       {V(3, 0, 0), V(4, 1, 0), V(4, 1, 0)},
       false},
      {"segments touching at an end",
       {V(0, 0, 0), V(2, 2, 0), V(1, 1, 0)},
       {V(2, 2, 0), V(4, 1, 0), V(4, 1, 0)},
       true},
      {"segments T-touching",
       {V(0, 0, 0), V(2, 2, 0), V(1, 1, 0)},
       {V(1, 1, 0), V(3, -1, 0), V(3, -1, 0)},
       true},
      {"segments collinear overlapping",
       {V(0, 0, 0), V(2, 2, 2), V(0, 0, 0)},
       {V(1, 1, 1), V(3, 3, 3), V(1, 1, 1)},
       true},
      {"segments collinear touching",
       {V(0, 0, 0), V(2, 2, 2), V(0, 0, 0)},
       {V(2, 2, 2), V(3, 3, 3), V(3, 3, 3)},
       true},
      {"segments collinear apart",
       {V(0, 0, 0), V(1, 1, 1), V(0, 0, 0)},
       {V(2, 2, 2), V(3, 3, 3), V(3, 3, 3)},
       false},
      {"segments parallel",
       {V(0, 0, 0), V(2, 2, 2), V(0, 0, 0)},
       {V(1, 0, 0), V(3, 2, 2), V(1, 0, 0)},
       false},
      {"point on segment", {V(0, 0, 0), V(2, 4, 6), V(2, 4, 6)}, {V(1, 2, 3), V(1, 2, 3), V(1, 2, 3)}, true},
      {"point beyond segment end",
       {V(0, 0, 0), V(2, 4, 6), V(2, 4, 6)},
       {V(3, 6, 9), V(3, 6, 9), V(3, 6, 9)},
       false},
      {"point off segment line",
       {V(0, 0, 0), V(2, 4, 6), V(2, 4, 6)},
       {V(1, 2, 4), V(1, 2, 4), V(1, 2, 4)},
       false},
      {"equal points", {V(1, 2, 3), V(1, 2, 3), V(1, 2, 3)}, {V(1, 2, 3), V(1, 2, 3), V(1, 2, 3)}, true},
      {"distinct points", {V(1, 2, 3), V(1, 2, 3), V(1, 2, 3)}, {V(1, 2, 4), V(1, 2, 4), V(1, 2, 4)}, false},
  };
}

TEST(TrianglesIntersect, ConstructedCasesUnderAllOrderings) {
  for (const Case& c : ConstructedCases()) {
    EXPECT_EQ(OracleIntersect(c.p, c.q), c.expected)
        << c.name << ": the oracle disagrees with the expectation";
    EXPECT_EQ(PermutationMismatches(c.p, c.q, c.expected), 0) << c.name;
  }
}

TEST(TrianglesIntersect, PaperErratumCaseReachesTheCorrectedBranch) {
  // With T2 = (P2, Q2, R2) = ((16,0), (0,16), (0,0)) and T1 = (p1, q1, r1) as below, p1 lies in the
  // vertex region of R2 and q1 in T2's wedge at R2, cw of ray p1P2. T1 contains P2 while r1 lies
  // beyond line R2P2: the printed tree's test of r1 against R2P2 would answer "disjoint".
  const Triangle t2 = {V(16, 0, 0), V(0, 16, 0), V(0, 0, 0)};
  const Triangle t1 = {V(-4, -4, 0), V(100, 16, 0), V(8, -1, 0)};
  ScopedTally tally;
  EXPECT_TRUE(TrianglesIntersect(t1, t2));
  EXPECT_EQ(tally.Hits(Leaf::kVertexQ1InWedgeCwOfP2, true), 1u) << tally.Table();
  EXPECT_TRUE(OracleIntersect(t1, t2));
}

TEST(TrianglesIntersect, NearlyCoplanarAgreesWithOracle) {
  // Coplanar integer configurations with one vertex of the second triangle lifted by a tiny power of
  // two: every determinant term carries exactly one such z factor, so double arithmetic stays exact.
  int cases = 0, intersecting = 0;
  for (const Case& c : ConstructedCases()) {
    if (!IsProper(c.p) || !IsProper(c.q)) continue;
    bool coplanar = true;
    for (const Triangle* t : {&c.p, &c.q}) {
      for (const Vector3d& v : *t) coplanar = coplanar && v.z() == 0;
    }
    if (!coplanar) continue;
    for (const double eps : {std::ldexp(1.0, -30), -std::ldexp(1.0, -30), std::ldexp(1.0, -60)}) {
      for (int lifted = 0; lifted < 3; ++lifted) {
        Triangle q = c.q;
        q[lifted].z() += eps;
        const bool oracle = OracleIntersect(c.p, q);
        ++cases;
        intersecting += oracle ? 1 : 0;
        EXPECT_EQ(PermutationMismatches(c.p, q, oracle), 0)
            << c.name << ", vertex " << lifted << " lifted by " << eps;
      }
    }
  }
  std::cout << "nearly coplanar: " << cases << " lifted cases (x72 orderings), " << intersecting
            << " intersecting\n";
  EXPECT_GT(cases, 50);
  EXPECT_GT(intersecting, 0);
  EXPECT_LT(intersecting, cases);
}

TEST(TrianglesIntersect, FlatProjectionLeafIsUnreachableWithExactPredicates) {
  // With rounded predicates these tiny triangles were taken as coplanar with p although they are not,
  // and the projection of p came out flat. The exact predicates see them as they are.
  const Triangle p = {V(0, 0, 0), V(1, 0, 0), V(0, 0, 1e-150)};
  const Triangle touching = {V(0, 0, 0), V(1e-100, 0, 0), V(0, 1e-100, 0)};
  const Triangle apart = {V(-2e-100, 0, 0), V(-1e-100, 0, 0), V(-2e-100, 1e-100, 0)};
  ScopedTally tally;
  EXPECT_EQ(PermutationMismatches(p, touching, OracleIntersect(p, touching)), 0);
  EXPECT_EQ(PermutationMismatches(p, apart, OracleIntersect(p, apart)), 0);
  EXPECT_TRUE(OracleIntersect(p, touching));
  EXPECT_FALSE(OracleIntersect(p, apart));
  EXPECT_EQ(
      tally.Hits(Leaf::kCoplanarFlatProjection, true) + tally.Hits(Leaf::kCoplanarFlatProjection, false), 0u);
}

// -------------------------------------------------------------------------------------------------
// Exactness: public cases that break Devillers-Guigue in doubles, and adversarial families, against CGAL's
// exact answer, in all 72 orderings.

/// Every pair of faces of a mesh (rows of V, triangles as index triples), all orderings.
int MeshPairMismatches(const std::vector<Vector3d>& v, const std::vector<std::array<int, 3>>& f, int* pairs) {
  int mismatches = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    for (size_t j = i + 1; j < f.size(); ++j) {
      const Triangle a = {v[f[i][0]], v[f[i][1]], v[f[i][2]]}, b = {v[f[j][0]], v[f[j][1]], v[f[j][2]]};
      mismatches += PermutationMismatches(a, b, OracleIntersect(a, b));
      ++*pairs;
    }
  }
  return mismatches;
}

TEST(ExactPredicates, SignsEqualCgalsOnDegenerateAndNearlyDegenerateInput) {
  // The predicates themselves, not only the verdicts built on them: d on plane abc as rounded, then
  // nudged by 0..4 ulps; exact zeros from aligned integer grids; scales 1e-300 .. 1e300.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::uniform_int_distribution<int> grid(-3, 3), ulps(-4, 4);
  int mismatches = 0, zeros = 0, cases = 0;
  for (int n = 0; n < 200000; ++n, ++cases) {
    const double scale = n % 4 == 3 ? std::pow(10.0, -300 + 600 * unit(rng)) : 1.0;
    Vector3d a, b, c, d;
    if (n % 4 == 0) {  // integer grid: many exact zeros (aligned faces)
      auto g = [&]() {
        const double x = grid(rng), y = grid(rng), z = grid(rng);
        return Vector3d(x, y, z);
      };
      a = g(), b = g(), c = g(), d = g();
    } else {
      auto r = [&]() {
        const double x = sym(rng), y = sym(rng), z = sym(rng);
        return Vector3d(scale * x, scale * y, scale * z);
      };
      a = r(), b = r(), c = r();
      const double u = sym(rng), v = sym(rng);
      d = a + u * (b - a) + v * (c - a);
      for (int k = 0; k < 3; ++k) {
        for (int m = ulps(rng); m != 0; m += m > 0 ? -1 : 1)
          d[k] = std::nextafter(d[k], m > 0 ? HUGE_VAL : -HUGE_VAL);
      }
    }
    const int exact3 = static_cast<int>(CGAL::orientation(ToCgal(a), ToCgal(b), ToCgal(c), ToCgal(d)));
    const int exact2 = static_cast<int>(
        CGAL::orientation(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()), K::Point_2(d.x(), d.y())));
    mismatches += Orient3DSign(a, b, c, d) != exact3;
    mismatches += Orient2DSign(a.x(), a.y(), b.x(), b.y(), d.x(), d.y()) != exact2;
    zeros += exact3 == 0;
  }
  std::cout << "predicates: " << cases << " cases, " << zeros << " exactly coplanar, " << mismatches
            << " mismatches\n";
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(zeros, 1000);
}

TEST(TrianglesIntersectExact, PublicCasesFromBugThreads) {
  int pairs = 0, mismatches = 0;
  // libigl issue #2381: a twice-subdivided triangle (coplanar faces sharing edges and vertices) in which
  // fast_find_self_intersections reported 5 intersecting pairs of non-adjacent faces (there are none).
  const std::vector<Vector3d> v2381 = {V(0.280039012432098, 0.82766300439834595, 0.46377500891685502),
                                       V(0.33890101313590998, 0.78804200887680098, 0.48812699317932101),
                                       V(0.31805300712585399, 0.76836401224136397, 0.49308800697326699),
                                       V(0.30947001278400399, 0.80785250663757346, 0.47595100104808802),
                                       V(0.299046009778976, 0.79801350831985496, 0.47843150794506101),
                                       V(0.32847701013088199, 0.77820301055908248, 0.490607500076294),
                                       V(0.29475451260805097, 0.81775775551795971, 0.46986300498247152),
                                       V(0.28954251110553697, 0.81283825635910045, 0.47110325843095802),
                                       V(0.32418551295995701, 0.79794725775718722, 0.48203899711370451),
                                       V(0.33368901163339598, 0.78312250971794173, 0.48936724662780751),
                                       V(0.30854950845241502, 0.78318876028060946, 0.485759757459164),
                                       V(0.32326500862836799, 0.77328351140022322, 0.4918477535247805),
                                       V(0.30425801128148999, 0.80293300747871421, 0.47719125449657451),
                                       V(0.31897351145744302, 0.79302775859832797, 0.48327925056219101),
                                       V(0.31376150995492902, 0.78810825943946872, 0.4845195040106775)};
  const std::vector<std::array<int, 3>> f2381 = {
      {2, 11, 10}, {1, 8, 9},  {0, 7, 6},  {3, 12, 13}, {5, 14, 11},  {3, 13, 8}, {4, 12, 7}, {4, 14, 12},
      {4, 10, 14}, {5, 9, 13}, {3, 6, 12}, {5, 13, 14}, {14, 10, 11}, {13, 9, 8}, {12, 6, 7}, {14, 13, 12}};
  mismatches += MeshPairMismatches(v2381, f2381, &pairs);
  // libigl PR #2382 ("breaks Devillers' code in doubles"): two faces, a false positive.
  const std::vector<Vector3d> v2382 = {V(0.39234799146652199, 0.38443601131439198, 0.44744500517845198),
                                       V(0.38924700021743752, 0.385637506842613, 0.45762349665164948),
                                       V(0.38700349628925301, 0.38789276033639897, 0.45634675025939975),
                                       V(0.39079749584197976, 0.38503675907850249, 0.45253425091505073),
                                       V(0.38769650459289529, 0.38623825460672351, 0.46271274238824822),
                                       V(0.39279749989509577, 0.37299175560474374, 0.45553924888372399)};
  mismatches += MeshPairMismatches(v2382, {{0, 3, 2}, {1, 5, 4}}, &pairs);
  // benardp/contours issue #1 (the code the paper cites): disjoint, reported intersecting.
  const Triangle c1 = {V(12.3015, -0.253368, 5.49101), V(18.6765, -2.55337, 4.91756),
                       V(12.3015, -2.55337, 4.91756)};
  const Triangle c2 = {V(-11.9885, -0.253368, 5.49101), V(1.61448, -0.253368, 5.49101),
                       V(1.61448, -2.55337, 4.91756)};
  EXPECT_FALSE(OracleIntersect(c1, c2));
  mismatches += PermutationMismatches(c1, c2, false);
  ++pairs;
  // llnl/axom issue #152: coplanar triangles sharing a vertex, 6 of 36 orderings wrong there.
  const Triangle a1 = {V(76.648, 54.6752, 15.0012), V(76.648, 54.6752, 14.5542), V(76.582, 54.6752, 14.7879)};
  const Triangle a2 = {V(76.6252, 54.6752, 14.892), V(76.582, 54.6752, 14.7879),
                       V(76.5617, 54.6752, 14.7929)};
  EXPECT_TRUE(OracleIntersect(a1, a2));
  mismatches += PermutationMismatches(a1, a2, true);
  ++pairs;
  // BrunoLevy/geogram issue #10: nearly coplanar, disjoint.
  const Triangle g1 = {V(1898.68, 775, 1158.48), V(2000, 775, 1166.7), V(1898.68, 675, 1148.6)};
  const Triangle g2 = {V(1966.41, 675, 1163.79), V(1971.63, 675, 1166.95), V(1967.56, 684.554, 1166.67)};
  mismatches += PermutationMismatches(g1, g2, OracleIntersect(g1, g2));
  ++pairs;
  // erich666/jgt-code issue #10 (Guigue's own code): faces sharing an edge, and one off the plane.
  const Vector3d A(-2.000000000000000000000000e+02, -7.661661997582373651027865e+00,
                   1.107006972331142975463081e+02);
  const Vector3d B(-2.000000000000000000000000e+02, -1.532332399516475796019677e+01,
                   1.214013944662285808817614e+02);
  const Vector3d C(-2.000000000000000000000000e+02, -1.041705198583709623960658e+01,
                   1.221265882878931563482183e+02);
  const Vector3d E(-2.000147534839701108921872e+02, -5.208525992918542790732772e+00,
                   1.110632941439465781741092e+02);
  mismatches += PermutationMismatches({A, B, C}, {B, E, C}, OracleIntersect({A, B, C}, {B, E, C}));
  ++pairs;
  EXPECT_EQ(mismatches, 0) << "over " << pairs << " pairs x 72 orderings";
  std::cout << "public cases: " << pairs << " pairs x 72 orderings, " << mismatches << " mismatches\n";
}

/// The double nearest to the point of barycentric coordinates (u, v, 1 - u - v) of t.
Vector3d RoundedBarycentric(const Triangle& t, double u, double v) {
  return u * t[0] + v * t[1] + (1 - u - v) * t[2];
}

TEST(TrianglesIntersectExact, AdversarialFamiliesAgreeWithCgalInEveryOrder) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::uniform_int_distribution<int> pick(0, 2);
  auto random_point = [&](double scale) {
    const double x = sym(rng), y = sym(rng), z = sym(rng);
    return Vector3d(scale * x, scale * y, scale * z);
  };
  auto random_triangle = [&](double scale) {
    return Triangle{random_point(scale), random_point(scale), random_point(scale)};
  };
  std::map<std::string, std::array<int, 3>> tally;  // family -> pairs, intersecting, mismatches
  auto check = [&](const std::string& family, const Triangle& p, const Triangle& q, bool all_orderings) {
    const bool expected = OracleIntersect(p, q);
    int mismatches = 0;
    if (all_orderings) {
      mismatches = PermutationMismatches(p, q, expected);
    } else {
      const auto op = Orderings(p), oq = Orderings(q);
      const Triangle& a = op[pick(rng) * 2 % 6];
      const Triangle& b = oq[pick(rng)];
      mismatches = (TrianglesIntersect(a, b) != expected) + (TrianglesIntersect(b, a) != expected);
    }
    auto& t = tally[family];
    ++t[0];
    t[1] += expected;
    t[2] += mismatches;
    if (mismatches > 0 && t[2] == mismatches) {
      ADD_FAILURE() << family << ": " << Describe(p) << "| " << Describe(q) << " expected " << expected;
    }
  };
  int n = 0;
  // 1. A vertex of q rounded onto p's face (barycentric, inside, on an edge, at a vertex), q random.
  for (int i = 0; i < 30000; ++i, ++n) {
    const Triangle p = random_triangle(1);
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const int where = i % 4;  // interior, edge v = 0, edge u + v = 1, vertex
    if (where == 1) v = 0;
    if (where == 2) v = 1 - u;
    if (where == 3) u = 1, v = 0;
    Triangle q = random_triangle(1);
    q[0] = RoundedBarycentric(p, u, v);
    check("vertex rounded onto face/edge/vertex", p, q, n % 10 == 0);
  }
  // 2. Nearly coplanar: q in p's plane, one vertex lifted by a relative offset of 1e-18 .. 1e-12.
  for (int i = 0; i < 30000; ++i, ++n) {
    const Triangle p = random_triangle(1);
    const Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    Triangle q;
    for (int k = 0; k < 3; ++k) q[k] = RoundedBarycentric(p, 1.6 * sym(rng), 1.6 * sym(rng));
    const double offset = std::pow(10.0, -18 + 6 * unit(rng)) * (i % 2 ? 1 : -1);
    q[pick(rng)] += offset * normal;
    check("nearly coplanar, offset 1e-18..1e-12", p, q, n % 10 == 0);
  }
  // 3. Coplanar as doubles: both in the plane z = c (c random), or sharing an edge or a vertex (mesh faces).
  for (int i = 0; i < 20000; ++i, ++n) {
    Triangle p = random_triangle(1), q = random_triangle(1);
    if (i % 3 == 0) {
      const double c = sym(rng);
      for (Vector3d& x : p) x.z() = c;
      for (Vector3d& x : q) x.z() = c;
    } else if (i % 3 == 1) {
      q[0] = p[1];
      q[1] = p[0];  // shared edge, opposite orientation as in a mesh
    } else {
      q[0] = p[pick(rng)];  // shared vertex
    }
    check("coplanar / shared edge / shared vertex", p, q, n % 10 == 0);
  }
  // 4. Huge and tiny coordinates: scales 1e-300 .. 1e300, with vertices rounded onto the other's edges.
  for (int i = 0; i < 20000; ++i, ++n) {
    const double scale = std::pow(10.0, -300 + 600 * unit(rng));
    const Triangle p = random_triangle(scale);
    Triangle q = random_triangle(scale);
    if (i % 2) q[0] = RoundedBarycentric(p, unit(rng), 0);
    check("huge and tiny (1e-300..1e300)", p, q, n % 10 == 0);
  }
  // 5. Degenerate triangles: collinear as rounded, repeated vertices, against triangles and each other.
  for (int i = 0; i < 10000; ++i, ++n) {
    const Triangle p = random_triangle(1);
    Triangle q;
    const Vector3d a = RoundedBarycentric(p, unit(rng), 0), b = RoundedBarycentric(p, 0, unit(rng));
    q = {a, b, (i % 2) ? a : 0.5 * (a + b)};
    check("degenerate (segments, points)", p, q, n % 10 == 0);
  }
  int mismatches = 0, pairs = 0;
  for (const auto& [family, t] : tally) {
    std::cout << family << ": " << t[0] << " pairs, " << t[1] << " intersecting, " << t[2] << " mismatches\n";
    EXPECT_GT(t[1], 0) << family << " never intersects";
    EXPECT_LT(t[1], t[0]) << family << " always intersects";
    mismatches += t[2];
    pairs += t[0];
  }
  const geometry::detail::PredicateCounts counts = geometry::detail::PredicateCountsOfThisThread();
  std::cout << "adversarial: " << pairs << " pairs (one in ten in all 72 orderings), " << mismatches
            << " mismatches; exact fallbacks of the orientation predicates: " << counts.exact << "\n";
  EXPECT_GE(pairs, 100000);
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(counts.exact, 0u);  // the families do reach the exact fallback
}

// -------------------------------------------------------------------------------------------------
// Boxes.

Eigen::Isometry3d Pose(const Eigen::Matrix3d& R_WB, const Vector3d& p_WoBo_W) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_WB;
  X.translation() = p_WoBo_W;
  return X;
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  return Pose(Eigen::Matrix3d::Identity(), V(x, y, z));
}

/// The 24 rotations that map the coordinate axes to coordinate axes (entries 0, +-1: exact).
std::vector<Eigen::Matrix3d> AxisRotations() {
  std::vector<Eigen::Matrix3d> out;
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (const auto& perm : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      for (int col = 0; col < 3; ++col) R(perm[col], col) = (signs >> col & 1) ? -1 : 1;
      if (R.determinant() > 0) out.push_back(R);
    }
  }
  return out;
}

/// Separating-axis test of two oriented boxes: the smallest overlap of their projections over the 15
/// candidate axes (negative: separated by at least that much along some axis).
double SatOverlap(const Eigen::Isometry3d& X_WA, const Vector3d& half_a, const Eigen::Isometry3d& X_WB,
                  const Vector3d& half_b) {
  const Eigen::Matrix3d A = X_WA.linear(), B = X_WB.linear();
  std::vector<Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(A.col(i));
    axes.push_back(B.col(i));
    for (int j = 0; j < 3; ++j) {
      const Vector3d c = A.col(i).cross(B.col(j));
      if (c.norm() > 1e-6) axes.push_back(c.normalized());
    }
  }
  const Vector3d d = X_WB.translation() - X_WA.translation();
  double min_overlap = INFINITY;
  for (const Vector3d& L : axes) {
    double r_a = 0, r_b = 0;
    for (int i = 0; i < 3; ++i) {
      r_a += half_a[i] * std::abs(L.dot(A.col(i)));
      r_b += half_b[i] * std::abs(L.dot(B.col(i)));
    }
    min_overlap = std::min(min_overlap, r_a + r_b - std::abs(L.dot(d)));
  }
  return min_overlap;
}

/// How far inside box (X_WB, half_b) the corners of box A are: min over corners and axes of
/// half_b - |p_B| (negative: some corner is outside by at least that much).
double CornersInsideDepth(const Eigen::Isometry3d& X_WA, const Vector3d& half_a,
                          const Eigen::Isometry3d& X_WB, const Vector3d& half_b) {
  double depth = INFINITY;
  for (int i = 0; i < 8; ++i) {
    const Vector3d p_A((i & 1) ? half_a.x() : -half_a.x(), (i & 2) ? half_a.y() : -half_a.y(),
                       (i & 4) ? half_a.z() : -half_a.z());
    const Vector3d p_B = X_WB.inverse() * (X_WA * p_A);
    depth = std::min(depth, (half_b - p_B.cwiseAbs()).minCoeff());
  }
  return depth;
}

TEST(BoxSurfaceTriangles, OutwardAndClosed) {
  const Eigen::Isometry3d X_WB =
      Pose(Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()).toRotationMatrix(), V(0.3, -1.2, 2.0));
  const Vector3d half(0.5, 1.0, 2.0);
  const auto triangles = BoxSurfaceTriangles(X_WB, half);
  Vector3d area_sum = Vector3d::Zero();
  double area = 0;
  for (const Triangle& t : triangles) {
    const Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
    const Vector3d centroid = (t[0] + t[1] + t[2]) / 3;
    EXPECT_GT(n.dot(centroid - X_WB.translation()), 0) << "inward triangle " << Describe(t);
    // Normal along one of the box's axes.
    const Vector3d n_B = X_WB.linear().transpose() * n.normalized();
    EXPECT_NEAR(n_B.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    area_sum += n;
    area += 0.5 * n.norm();
  }
  EXPECT_LT(area_sum.norm(), 1e-12);  // closed surface
  EXPECT_NEAR(area, 8 * (half.x() * half.y() + half.y() * half.z() + half.z() * half.x()), 1e-12);
  EXPECT_THROW(BoxSurfaceTriangles(X_WB, V(1, -1, 1)), std::invalid_argument);
  EXPECT_THROW(BoxesInterfereByTriangles(X_WB, V(1, 1, NAN), X_WB, half), std::invalid_argument);
}

TEST(BoxesInterfereByTriangles, NestedBoxWithACornerJustInsideIsNeverFree) {
  // A small rotated box inside a big one, moved so that its farthest corner lies within 1e-15 (relative)
  // of the big box's face, from inside: the surfaces do not meet, so only the containment step can see
  // the interference, and it rounds (a frame change). Its stated slack must keep it conservative.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> sym(-1, 1);
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(3 * sym(rng), Vector3d(sym(rng), sym(rng), sym(rng)).normalized())
            .toRotationMatrix();
    const Vector3d half_small(0.1, 0.05, 0.02), half_big(1, 1, 1);
    // The small box's extent along +x in W, and a centre that puts its farthest corner at x = 1 - d.
    const double extent_x = (R.cwiseAbs() * half_small).x();
    const double d = std::ldexp(1.0, -54 + static_cast<int>(3 * sym(rng)));  // 2^-56 .. 2^-52
    const Eigen::Isometry3d X_BigSmall = Pose(R, V(1 - d - extent_x, 0.3 * sym(rng), 0.3 * sym(rng)));
    // The pair placed in W by a random rotation, so that every corner is rounded and the frame change
    // of the containment step rounds too.
    const Eigen::Isometry3d X_WBig =
        Pose(Eigen::AngleAxisd(3 * sym(rng), Vector3d(sym(rng), sym(rng), sym(rng)).normalized())
                 .toRotationMatrix(),
             V(sym(rng), sym(rng), sym(rng)));
    const Eigen::Isometry3d X_WSmall = X_WBig * X_BigSmall;
    const BoxPairVerdict a = BoxesInterfereByTriangles(X_WBig, half_big, X_WSmall, half_small);
    const BoxPairVerdict b = BoxesInterfereByTriangles(X_WSmall, half_small, X_WBig, half_big);
    EXPECT_TRUE(a.interferes() && b.interferes()) << "n = " << n << ", d = " << d;
    checked += !a.surfaces_intersect;  // the cases where containment alone decides
  }
  EXPECT_GT(checked, 300);
}

TEST(BoxesInterfereByTriangles, TouchingAndContainedBoxes) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Vector3d unit(1, 1, 1);
  EXPECT_TRUE(BoxesInterfereByTriangles(I, unit, Translation(2, 0, 0), unit).surfaces_intersect);  // faces
  EXPECT_TRUE(BoxesInterfereByTriangles(I, unit, Translation(2, 0.5, 0.5), unit)
                  .surfaces_intersect);  // part of a face
  EXPECT_TRUE(BoxesInterfereByTriangles(I, unit, Translation(2, 2, 0), unit).surfaces_intersect);  // edges
  EXPECT_TRUE(BoxesInterfereByTriangles(I, unit, Translation(2, 2, 2), unit).surfaces_intersect);  // corners
  EXPECT_TRUE(BoxesInterfereByTriangles(I, unit, Translation(2, 1.5, 0), V(1, 0.5, 1)).surfaces_intersect);
  const BoxPairVerdict apart =
      BoxesInterfereByTriangles(I, unit, Translation(2 + std::ldexp(1.0, -40), 0, 0), unit);
  EXPECT_FALSE(apart.interferes());
  EXPECT_FALSE(BoxesInterfereByTriangles(I, unit, Translation(10, 0, 0), unit).interferes());  // pre-check

  const BoxPairVerdict small_in_big =
      BoxesInterfereByTriangles(Translation(0.25, 0, 0), V(0.5, 0.5, 0.5), I, unit);
  EXPECT_FALSE(small_in_big.surfaces_intersect);
  EXPECT_TRUE(small_in_big.a_inside_b);
  EXPECT_FALSE(small_in_big.b_inside_a);
  EXPECT_TRUE(small_in_big.interferes());
  const BoxPairVerdict big_around_small =
      BoxesInterfereByTriangles(I, unit, Translation(0.25, 0, 0), V(0.5, 0.5, 0.5));
  EXPECT_FALSE(big_around_small.a_inside_b);  // A's centre is inside B, but A is not.
  EXPECT_TRUE(big_around_small.b_inside_a);
  // Inside, flush with a face: the surfaces touch.
  const BoxPairVerdict flush = BoxesInterfereByTriangles(Translation(0.5, 0, 0), V(0.5, 0.5, 0.5), I, unit);
  EXPECT_TRUE(flush.surfaces_intersect);
  EXPECT_FALSE(flush.a_inside_b);
}

TEST(BoxesInterfereByTriangles, FortyFiveDegrees) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Vector3d unit(1, 1, 1);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(kQuarterTurn / 2, Vector3d::UnitZ()).toRotationMatrix();
  // B's vertical edge reaches x = c - sqrt(2); A's face is x = 1.
  for (const double gap : {1e-3, -1e-3}) {
    const Eigen::Isometry3d X_WB = Pose(Rz, V(1 + std::sqrt(2.0) + gap, 0, 0));
    EXPECT_EQ(BoxesInterfereByTriangles(I, unit, X_WB, unit).interferes(), gap < 0) << gap;
    EXPECT_EQ(SatOverlap(I, unit, X_WB, unit) > 0, gap < 0);
  }
  // A box turned 45 degrees about x and about a diagonal, at several offsets, against the SAT.
  const Eigen::Matrix3d rotations[] = {
      Eigen::AngleAxisd(kQuarterTurn / 2, Vector3d::UnitX()).toRotationMatrix(),
      Eigen::AngleAxisd(kQuarterTurn / 2, V(1, 1, 1).normalized()).toRotationMatrix()};
  int checked = 0;
  for (const Eigen::Matrix3d& R : rotations) {
    for (double x = 0; x <= 4; x += 0.125) {
      const Eigen::Isometry3d X_WB = Pose(R, V(x, 0.3, -0.2));
      const double overlap = SatOverlap(I, unit, X_WB, V(1, 0.5, 0.25));
      if (std::abs(overlap) < 1e-9) continue;
      ++checked;
      EXPECT_EQ(BoxesInterfereByTriangles(I, unit, X_WB, V(1, 0.5, 0.25)).interferes(), overlap > 0) << x;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(BoxesInterfereByTriangles, AxisAlignedIntegerBoxesExactly) {
  // Boxes turned by the 24 axis rotations stay axis-aligned, and with half-integer data every
  // coordinate is exact: the oracle is interval overlap, closed, on the three axes.
  PairSampler s(7);
  const std::vector<Eigen::Matrix3d> rotations = AxisRotations();
  ASSERT_EQ(rotations.size(), 24u);
  int interfering = 0, contained = 0, touching = 0;
  const int n = 6000;
  for (int k = 0; k < n; ++k) {
    const bool nested = k % 4 == 0;  // a large box and a small one near its centre
    const double big_lo = nested ? 2 : 0.5, big_hi = nested ? 4 : 2, small_hi = nested ? 1 : 2;
    const Vector3d half_a(s.Grid(big_lo, big_hi, 2), s.Grid(big_lo, big_hi, 2), s.Grid(big_lo, big_hi, 2));
    const Vector3d half_b(s.Grid(0.5, small_hi, 2), s.Grid(0.5, small_hi, 2), s.Grid(0.5, small_hi, 2));
    const Eigen::Isometry3d X_WA = Pose(rotations[s.Int(0, 23)], s.GridPoint(-2, 2, 2));
    const Eigen::Isometry3d X_WB = Pose(rotations[s.Int(0, 23)], X_WA.translation() + s.GridPoint(-3, 3, 2));
    const Vector3d ext_a = X_WA.linear().cwiseAbs() * half_a, ext_b = X_WB.linear().cwiseAbs() * half_b;
    const Vector3d lo_a = X_WA.translation() - ext_a, hi_a = X_WA.translation() + ext_a;
    const Vector3d lo_b = X_WB.translation() - ext_b, hi_b = X_WB.translation() + ext_b;
    const bool overlap = (lo_a.array() <= hi_b.array()).all() && (lo_b.array() <= hi_a.array()).all();
    const bool a_in_b = (lo_b.array() < lo_a.array()).all() && (hi_a.array() < hi_b.array()).all();
    const bool b_in_a = (lo_a.array() < lo_b.array()).all() && (hi_b.array() < hi_a.array()).all();
    const bool touch =
        overlap && ((lo_a.array() == hi_b.array()).any() || (lo_b.array() == hi_a.array()).any());
    const BoxPairVerdict v = BoxesInterfereByTriangles(X_WA, half_a, X_WB, half_b);
    ASSERT_EQ(v.interferes(), overlap) << k;
    ASSERT_EQ(v.surfaces_intersect, overlap && !a_in_b && !b_in_a) << k;
    ASSERT_EQ(v.a_inside_b, a_in_b) << k;
    ASSERT_EQ(v.b_inside_a, b_in_a) << k;
    interfering += overlap;
    contained += a_in_b || b_in_a;
    touching += touch;
  }
  std::cout << "axis-aligned boxes: " << n << " pairs, " << interfering << " interfering, " << contained
            << " contained, " << touching << " touching\n";
  EXPECT_GT(interfering, n / 4);
  EXPECT_LT(interfering, n * 3 / 4);
  EXPECT_GT(contained, 50);
  EXPECT_GT(touching, 200);
}

TEST(BoxesInterfereByTriangles, RandomRotatedBoxesAgreeWithSeparatingAxes) {
  PairSampler s(11);
  std::normal_distribution<double> gauss;
  std::mt19937_64 rng(12);
  auto random_rotation = [&] {
    return Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized().toRotationMatrix();
  };
  const double margin = 1e-9;
  int checked = 0, interfering = 0, contained = 0;
  for (int k = 0; k < 20000; ++k) {
    const bool nested = k % 5 == 0;  // a small box near the centre of a large one
    const Vector3d half_a = nested ? Vector3d(s.Uniform(1, 2), s.Uniform(1, 2), s.Uniform(1, 2))
                                   : Vector3d(s.Uniform(0.1, 1), s.Uniform(0.1, 1), s.Uniform(0.1, 1));
    const Vector3d half_b = nested
                                ? Vector3d(s.Uniform(0.05, 0.6), s.Uniform(0.05, 0.6), s.Uniform(0.05, 0.6))
                                : Vector3d(s.Uniform(0.1, 1), s.Uniform(0.1, 1), s.Uniform(0.1, 1));
    const Eigen::Isometry3d X_WA = Pose(random_rotation(), s.GridPoint(-1, 1, 64));
    const Vector3d direction = Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Isometry3d X_WB =
        Pose(random_rotation(), X_WA.translation() + direction * s.Uniform(0, nested ? 1.5 : 2.5));
    // Swap roles half of the time so that B-inside-A and A-inside-B both occur.
    const bool swap = k % 2 == 1;
    const Eigen::Isometry3d& X1 = swap ? X_WB : X_WA;
    const Eigen::Isometry3d& X2 = swap ? X_WA : X_WB;
    const Vector3d& h1 = swap ? half_b : half_a;
    const Vector3d& h2 = swap ? half_a : half_b;

    const double overlap = SatOverlap(X1, h1, X2, h2);
    if (std::abs(overlap) < margin) continue;
    const double in12 = CornersInsideDepth(X1, h1, X2, h2), in21 = CornersInsideDepth(X2, h2, X1, h1);
    if (std::abs(in12) < margin || std::abs(in21) < margin) continue;
    ++checked;
    const BoxPairVerdict v = BoxesInterfereByTriangles(X1, h1, X2, h2);
    ASSERT_EQ(v.interferes(), overlap > 0) << k;
    ASSERT_EQ(v.a_inside_b, in12 > 0) << k;
    ASSERT_EQ(v.b_inside_a, in21 > 0) << k;
    interfering += overlap > 0;
    contained += (in12 > 0) || (in21 > 0);
  }
  std::cout << "rotated boxes: " << checked << " pairs outside the margin, " << interfering
            << " interfering, " << contained << " contained\n";
  EXPECT_GT(checked, 19000);
  EXPECT_GT(interfering, checked / 4);
  EXPECT_LT(interfering, checked * 3 / 4);
  EXPECT_GT(contained, 500);
}

TEST(TriangleSetsIntersect, MatchesBoxSurfacesAndIgnoresContainment) {
  PairSampler s(5);
  const Vector3d half_a(0.5, 0.8, 0.3), half_b(0.7, 0.2, 0.6);
  const auto local_a = BoxSurfaceTriangles(Eigen::Isometry3d::Identity(), half_a);
  const auto local_b = BoxSurfaceTriangles(Eigen::Isometry3d::Identity(), half_b);
  const std::vector<Triangle> mesh_a(local_a.begin(), local_a.end()), mesh_b(local_b.begin(), local_b.end());
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Isometry3d X_WA =
        Pose(Eigen::AngleAxisd(s.Uniform(0, 6.3), s.Direction()).toRotationMatrix(), s.GridPoint(-1, 1, 8));
    const Eigen::Isometry3d X_WB =
        Pose(Eigen::AngleAxisd(s.Uniform(0, 6.3), s.Direction()).toRotationMatrix(), s.GridPoint(-1, 1, 8));
    const bool sets = TriangleSetsIntersect(mesh_a, X_WA, mesh_b, X_WB);
    ASSERT_EQ(sets, BoxesInterfereByTriangles(X_WA, half_a, X_WB, half_b).surfaces_intersect) << k;
    hits += sets;
  }
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const auto inner = BoxSurfaceTriangles(I, V(0.1, 0.1, 0.1));
  EXPECT_FALSE(TriangleSetsIntersect(std::vector<Triangle>(inner.begin(), inner.end()), I, mesh_a, I));
  EXPECT_FALSE(TriangleSetsIntersect({}, I, mesh_a, I));
}

}  // namespace
}  // namespace swz::collision
