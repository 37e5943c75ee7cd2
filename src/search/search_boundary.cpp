// SPDX-License-Identifier: BSD-3-Clause
// SearchSliceBoundary (slice_boundary.h): a star polygon per level, its vertices from one ray per
// direction, its sectors' triangles proven by polar cells.
#include "swz/slice_boundary.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/parallel_for.h"
#include "search/cell_proof.h"
#include "search/cell_refiner.h"
#include "search/level_order.h"
#include "search/polar_cells.h"
#include "search/proof_constants.h"
#include "search/prover_searches.h"
#include "search/search_methods.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

using search::CellGeometry;
using search::PolarCell;
using search::RayMarcher;
using search::RayOutcome;

// As the slice cover (search_cover.cpp), the constants of search/proof_constants.h: vertices are proven
// up to r_upper - kGoalFraction tolerance; witness rays bisect to tolerance / kWitnessBisectionFraction;
// cells below tolerance / kFloorFraction stay unproven, below tolerance / kWitnessRayFraction they send a
// ray along their bisector.
using search::kFloorFraction;
using search::kGoalFraction;
using search::kSafeZeroTolerances;
using search::kWitnessBisectionFraction;
using search::kWitnessRayFraction;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// One level's polygon while it is proven: the vertices' goals (what the cells prove) and the rays'
/// witnesses.
class StarPolygon {
 public:
  StarPolygon(std::vector<SliceRadius>* vertices, double tolerance_rad)
      : v_(*vertices), tolerance_rad_(tolerance_rad) {
    // The sectors' sides, as the cells have them (polar_cells.h): u_[k] starts sector k, u_[n] ends the
    // last one (just past vertex 0's direction u_[0]).
    const int n = static_cast<int>(v_.size());
    for (int k = 0; k <= n; ++k) u_.push_back(search::SideDirection(search::SectorStartRad(k, n)));
    goal_.resize(v_.size());
  }
  int size() const { return static_cast<int>(v_.size()); }
  /// After the rays: each vertex's goal below its witness (the cap when its ray found no failure).
  void SetGoalsFromWitnesses() {
    for (size_t k = 0; k < v_.size(); ++k) {
      goal_[k] = v_[k].limit == LimitKind::kNone
                     ? v_[k].upper_rad
                     : std::max(0.0, v_[k].upper_rad - kGoalFraction * tolerance_rad_);
    }
  }
  double goal(int k) const { return goal_[k]; }
  /// The tilt at which direction `dir` (unit, in sector k) leaves sector k's triangle: where it meets the
  /// chord (at a side, the vertex itself).
  double ChordAt(int k, const Eigen::Vector2d& dir) const {
    const int j = (k + 1) % size();
    if (dir == u_[k]) return goal_[k];
    if (dir == u_[k + 1]) return goal_[j];
    const Eigen::Vector2d a = goal_[k] * u_[k], b = goal_[j] * u_[j], ab = b - a;
    const double den = Cross(dir, ab);
    if (goal_[k] == 0 || goal_[j] == 0 || den == 0) return std::min(goal_[k], goal_[j]);
    return std::max(0.0, Cross(a, ab) / den);
  }
  /// The farthest tilt of the triangle over the cell's directions: at one of its sides (along a line,
  /// the tilt 1 / cos of the angle to its foot is largest at an end of any interval of directions),
  /// rounded up. The cells prove the triangle up to Need and the polygon claims all of it, so a Need
  /// below the exact chord (ChordAt's nearest rounding, from a difference of rounded vertices) would
  /// leave a sliver of the claim unproven; one above only proves a little more. From the cell's angles,
  /// the claim's own (the vectors are the angles' roundings: polar_cells.h), by ChordTiltUpRad.
  double Need(int k, const PolarCell& cell) const {
    return std::max(ChordUpAt(k, cell.w0), ChordUpAt(k, cell.w1));
  }
  /// The chord's tilt at direction `w_rad` of sector k (SectorStartRad(k) <= w <= SectorStartRad(k + 1)),
  /// rounded up (ChordTiltUpRad). The angles' differences are exact (Sterbenz: w within a factor 2 of
  /// both ends, or an end at 0) but for the last sector's, which ends at 2 pi (vertex 0): 2 pi - w is
  /// 2 kPi - w (exact) plus what 2 pi exceeds 2 kPi by, one rounding.
  double ChordUpAt(int k, double w_rad) const {
    const int n = size(), j = (k + 1) % n;
    const double w_end = search::SectorStartRad(k + 1, n);
    const double to_end = w_rad == w_end ? 0.0 : (k + 1 < n ? w_end - w_rad : AngleToTwoPiRad(w_rad));
    return ChordTiltUpRad(goal_[k], goal_[j], w_rad - search::SectorStartRad(k, n), to_end);
  }
  /// Pulls sector k's chord to at most `target_rad` on direction `dir` (radii only fall, so a cell proven
  /// stays proven): by lowering one vertex, or both in proportion, whichever keeps the larger triangle.
  void LowerTo(int k, const Eigen::Vector2d& dir, double target_rad) {
    const int j = (k + 1) % size();
    const double now = ChordAt(k, dir);
    if (!(now > target_rad)) return;
    const double target = std::max(0.0, target_rad);
    // On a vertex's own ray only that vertex needs to move.
    if (dir == u_[k] || dir == u_[k + 1]) {
      double& r = dir == u_[k] ? goal_[k] : goal_[j];
      r = std::min(r, target);
      return;
    }
    const double scale = now > 0 ? target / now : 0.0;
    double best_a = goal_[k] * scale, best_b = goal_[j] * scale;
    const Eigen::Vector2d t = target * dir;
    // One vertex moved along its ray, the other kept: the chord through the kept vertex and t.
    const auto moved = [&](const Eigen::Vector2d& u_move, double r_move, const Eigen::Vector2d& kept) {
      const Eigen::Vector2d along = t - kept;
      const double den = Cross(u_move, along);
      if (den == 0) return -1.0;
      const double r = Cross(kept, along) / den;  // r u_move = kept + s along, crossed with along
      return r >= 0 && r <= r_move ? r : -1.0;
    };
    // The option that keeps the smaller vertex largest (a spike between two rays is cut at its own
    // vertex, not by digging into its neighbour), then the larger triangle.
    const auto better = [&](double a, double b) {
      const double m = std::min(a, b), best_m = std::min(best_a, best_b);
      return m > best_m || (m == best_m && a * b > best_a * best_b);
    };
    const double a_only = moved(u_[k], goal_[k], goal_[j] * u_[j]);
    if (a_only >= 0 && better(a_only, goal_[j])) best_a = a_only, best_b = goal_[j];
    const double b_only = moved(u_[j], goal_[j], goal_[k] * u_[k]);
    if (b_only >= 0 && better(goal_[k], b_only)) best_a = goal_[k], best_b = b_only;
    goal_[k] = std::min(goal_[k], best_a);
    goal_[j] = std::min(goal_[j], best_b);
    // Rounding may leave the chord a hair above the target: then in proportion, once more.
    const double after = ChordAt(k, dir);
    if (after > target && after > 0) {
      goal_[k] *= target / after;
      goal_[j] *= target / after;
    }
  }
  /// The proven vertices.
  void Finish() {
    for (size_t k = 0; k < v_.size(); ++k) v_[k].radius_rad = goal_[k];
  }
  double max_upper() const {
    double m = 0;
    for (const SliceRadius& r : v_) m = std::max(m, r.upper_rad);
    return m;
  }

 private:
  std::vector<SliceRadius>& v_;
  double tolerance_rad_;
  std::vector<Eigen::Vector2d> u_;  // n + 1 sides
  std::vector<double> goal_;
};

/// The policy of a level's sector cells (search/cell_refiner.h): the cells of sector k cover its triangle
/// of the star polygon; a failure or an unproven cell pulls the chord below it.
class SectorCells {
 public:
  struct Cell {
    PolarCell cell;
    int k;
  };

  SectorCells(RayMarcher& marcher, PoseEvaluator& evaluator, const kinematics::CellProver& prover,
              ConstraintLevel level, double tolerance_rad, StarPolygon* star)
      : marcher_(marcher),
        evaluator_(evaluator),
        prover_(prover),
        level_(level),
        tolerance_rad_(tolerance_rad),
        star_(*star),
        bound_(star->max_upper()),
        bisection_(tolerance_rad / kWitnessBisectionFraction),
        floor_size_(tolerance_rad / kFloorFraction),
        witness_ray_size_(tolerance_rad / kWitnessRayFraction),
        safe_zero_size_(std::max(kSafeZeroTolerances * tolerance_rad, evaluator.options().angle_step_rad)) {}

  double FloorRad() const { return floor_size_; }

  search::Prepared Prepare(const Cell& c, CellGeometry* g, CellGeometry* split, search::CellPair<Cell>*) {
    const double need = star_.Need(c.k, c.cell);
    if (c.cell.t0 >= need) return search::Prepared::kNotNeeded;
    evaluator_.SetRadiusBound(bound_);
    *g = search::Geometry(c.cell, std::min(c.cell.t1, need));
    *split = *g;
    return search::Prepared::kProve;
  }
  PoseVerdict Centre(const Cell&, const CellGeometry& g) {
    return evaluator_.Evaluate(g.centre.x(), g.centre.y(), level_);
  }
  bool DiskHolds(const Cell&, const CellGeometry& g, const PoseVerdict& centre) const {
    return g.HeldBy(centre.safe_radius_rad);
  }
  bool ProveWhole(const Cell& c, const CellGeometry& g, bool* radially) {
    return search::ProveCellWhole(prover_, evaluator_, level_, c.cell, g, 0, radially);
  }
  void Proven(const Cell&, const CellGeometry&) {}
  /// A failing pose in the triangle: the chord is pulled below it and the cell looked at again (a failure
  /// nearer the centre on this ray shows in the cell's inner half then; the vertices' witnesses come from
  /// their own rays).
  search::CentreFailed Failed(const Cell& c, const CellGeometry& g, const PoseVerdict&) {
    const double tc = 0.5 * (c.cell.t0 + g.t1);
    if (tc - kGoalFraction * tolerance_rad_ < star_.ChordAt(c.k, g.uc)) {
      LowerBelow(c.k, g.uc, tc);
      return search::CentreFailed::kRetry;
    }
    return search::CentreFailed::kSplit;
  }
  bool SplitHeave(const Cell&, const CellGeometry&, const PoseVerdict&, double,
                  search::CellPair<Cell>*) const {
    return false;
  }
  /// A safe radius of 0 at a valid pose: a rate bound is infinite about it (tilts near the yaw's branch
  /// cut) or the margin is used up; smaller cells help only so far.
  bool Stuck(const Cell&, const CellGeometry&, const PoseVerdict& centre, double size) const {
    return centre.ok && centre.safe_radius_rad <= 0 && size <= safe_zero_size_;
  }
  /// Unproven at the floor: the triangle ends before the cell.
  void Unproven(const Cell& c, const CellGeometry&) {
    star_.LowerTo(c.k, c.cell.u0, c.cell.t0);
    star_.LowerTo(c.k, c.cell.u1, c.cell.t0);
  }
  /// Near a boundary that no vertex explains (the region bends inwards between two rays).
  bool WitnessRay(const Cell& c, const CellGeometry& g, const PoseVerdict& centre, double size) {
    if (!(centre.ok && size <= witness_ray_size_ && 2 * size > witness_ray_size_)) return false;
    const double chord = star_.ChordAt(c.k, g.uc);
    const RayOutcome o = marcher_.March(g.wc, chord + tolerance_rad_, level_, bisection_, bound_);
    if (o.fail_rad - kGoalFraction * tolerance_rad_ < chord) {
      LowerBelow(c.k, g.uc, o.fail_rad);
      return true;
    }
    return false;
  }
  void Split(const Cell&, const CellGeometry&) {}

 private:
  /// A failing pose at tilt t on direction `dir` of sector k: the chord is pulled kGoalFraction tolerance
  /// below it (a chord closer to the boundary than that would take cells far below the tolerance).
  void LowerBelow(int k, const Eigen::Vector2d& dir, double t_fail) {
    star_.LowerTo(k, dir, t_fail - kGoalFraction * tolerance_rad_);
  }

  RayMarcher& marcher_;
  PoseEvaluator& evaluator_;
  const kinematics::CellProver& prover_;
  ConstraintLevel level_;
  double tolerance_rad_;
  StarPolygon& star_;
  double bound_, bisection_, floor_size_, witness_ray_size_, safe_zero_size_;
};

/// One level: rays give each vertex a witness (a failing pose on its ray), then the sectors' triangles
/// are covered by cells. `vertices` hold the caps (and the previous level's witnesses) on entry.
void ProveStar(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level, double tolerance_rad,
               double z_m, std::vector<SliceRadius>* vertices) {
  StarPolygon star(vertices, tolerance_rad);
  const int n = star.size();
  const double bisection = tolerance_rad / kWitnessBisectionFraction;
  std::vector<SliceRadius>& v = *vertices;
  for (int k = 0; k < n; ++k) {
    const double w = 2 * kPi * k / n;
    RayOutcome o;
    // Next to the previous direction's witness (neighbouring rays fail at nearly the same tilt); a
    // march from the centre when there is none. The cells find any nearer failure.
    if (k > 0 && v[k - 1].limit != LimitKind::kNone && v[k].upper_rad > 0) {
      o = marcher.Bracket(w, v[k - 1].upper_rad, v[k].upper_rad, tolerance_rad, level, bisection, 0);
    } else {
      o = marcher.March(w, v[k].upper_rad, level, bisection);
    }
    if (o.fail_rad < v[k].upper_rad) {
      v[k].upper_rad = o.fail_rad;
      search::RecordLimitingPose(w, o, z_m, &v[k]);
    }
  }
  star.SetGoalsFromWitnesses();
  const double bound = star.max_upper();
  const kinematics::CellProver prover(evaluator.model(), evaluator.options().mode,
                                      evaluator.options().joint_margin_rad,
                                      evaluator.options().singularity_margin);
  SectorCells cells(marcher, evaluator, prover, level, tolerance_rad, &star);
  std::vector<SectorCells::Cell> first;  // sector 0 last (looked at first)
  for (int k = n - 1; k >= 0; --k) {
    const int j = (k + 1) % n;
    first.push_back({search::Sector(k, n, 0, std::max(star.goal(k), star.goal(j))), k});
  }
  search::RefineCells(cells, first);
  star.Finish();
  // A vertex that its sectors pulled lower than its witness by more than the tolerance: the first failure
  // on its ray instead (at or beyond the proven vertex), so that r_upper says how far that ray reaches.
  for (int k = 0; k < n; ++k) {
    if (!(v[k].upper_rad - v[k].radius_rad > tolerance_rad)) continue;
    const double w = 2 * kPi * k / n;
    const RayOutcome o = marcher.March(w, v[k].upper_rad, level, bisection, bound, v[k].radius_rad);
    if (o.fail_rad < v[k].upper_rad) {
      v[k].upper_rad = o.fail_rad;
      search::RecordLimitingPose(w, o, z_m, &v[k]);
    }
  }
}

/// Every vertex of a level at radius 0 for a reason at the centre.
std::vector<SliceRadius> AtCentre(int n, LimitKind limit, int leg, const std::string& element, double z_m) {
  SliceRadius r;
  r.limit = limit;
  r.limiting_leg = leg;
  r.limiting_element = element;
  r.limiting_pose = {0, 0, z_m};
  return std::vector<SliceRadius>(static_cast<size_t>(n), r);
}

}  // namespace

SliceBoundary SearchSliceBoundary(PoseEvaluator& evaluator, double z_m, const SliceSearchOptions& options,
                                  int directions) {
  if (options.method != SearchMethod::kCover) {
    throw InputError("boundary: needs the cover method (the baselines prove nothing between their rays)");
  }
  if (directions < kMinBoundaryDirections || directions > kMaxBoundaryDirections) {
    throw InputError("boundary: the number of directions must be in " +
                     std::to_string(kMinBoundaryDirections) + ".." + std::to_string(kMaxBoundaryDirections) +
                     ", got " + std::to_string(directions));
  }
  std::vector<SliceBoundary> one(1);
  SliceBoundary& b = one[0];
  b.z_m = z_m;
  for (int k = 0; k < directions; ++k) b.direction_rad.push_back(2 * kPi * k / directions);
  evaluator.SetSlice(z_m);
  const long long before = evaluator.evaluations();
  b.centre_reachable = evaluator.centre_reachable();
  if (!b.centre_reachable) {
    b.s1 = AtCentre(directions, LimitKind::kCentreUnreachable, evaluator.centre_failing_leg(), "", z_m);
    b.s2 = b.s1;
    if (options.include_s3) b.s3 = b.s1;
    b.pose_evaluations = 1;
    return b;
  }
  RayMarcher marcher(options, &evaluator);
  SliceRadius cap;
  cap.radius_rad = cap.upper_rad = options.max_radius_rad;
  b.s1.assign(static_cast<size_t>(directions), cap);
  // The levels in their order (search/level_order.h), each polygon from the previous one's vertices.
  search::SearchLevels(
      &one, {true}, options.include_s3,
      [&](ConstraintLevel level, const std::vector<bool>& in) {
        if (in[0])
          ProveStar(marcher, evaluator, level, options.tolerance_rad, z_m, &search::LevelOf(b, level));
      },
      [&](size_t) {
        if (evaluator.s2_at_centre_m6() != 0) return false;
        b.s2 = AtCentre(directions, LimitKind::kCentreSingular, -1, "", z_m);
        if (options.include_s3) b.s3 = b.s2;
        return true;
      },
      [&](std::vector<bool>* in) {
        evaluator.SetRadiusBound(0);
        const PoseVerdict at_centre = evaluator.Evaluate(0, 0, ConstraintLevel::kS3);
        if (!at_centre.ok)
          b.s3 = AtCentre(directions, at_centre.limit, at_centre.leg, at_centre.element, z_m);
        (*in)[0] = at_centre.ok;
      });
  b.pose_evaluations = 1 + evaluator.evaluations() - before;
  return b;
}

std::vector<SliceBoundary> SearchSliceBoundaries(const RobotModel& model, const SliceSearchOptions& options,
                                                 const PlatformSpeedTable* speeds,
                                                 const std::vector<double>& z_m, int directions, int threads,
                                                 const std::atomic<bool>* stop,
                                                 const std::function<void(size_t)>& on_slice) {
  std::vector<SliceBoundary> slices(z_m.size());
  PoseCheckOptions check = PoseCheckOptionsFor(options);
  check.stop = stop;
  ParallelFor(
      static_cast<int>(z_m.size()), threads, [&]() { return PoseEvaluator(model, check, speeds); },
      [&](PoseEvaluator& evaluator, int k) {
        slices[static_cast<size_t>(k)] =
            SearchSliceBoundary(evaluator, z_m[static_cast<size_t>(k)], options, directions);
        if (on_slice) on_slice(static_cast<size_t>(k));
      },
      [stop]() { return stop != nullptr && stop->load(); });
  // Stopped before a slice was started: no slice in hand saw the flag, so say it here.
  if (stop != nullptr && stop->load()) throw SearchStopped();
  return slices;
}

}  // namespace swz
