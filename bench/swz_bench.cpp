// SPDX-License-Identifier: BSD-3-Clause
// Per-piece costs of a safe-working-zone run on the shipped robot (robots/3rrs_iztech.urdf + .srdf):
// one pose of kinematics and singularities, the joint angles and joint limits, the collision list by FCL
// and by the triangle test, one whole slice by each search method, and swz::SafeZone's queries.
//
// The per-pose benchmarks cycle through a fixed set of kNumPoses random reachable poses (seed 1, heave
// uniform in [|l - r|, l + r], roll/pitch uniform in a 30 deg disk), so branch prediction and caches see
// a realistic mix rather than one pose. Run:
//   build-bench/bench/swz_bench --benchmark_min_time=0.2
// Default runs take well under a minute; BM_Slice/scan runs a single iteration (it is the slow baseline).
//
// DoNotOptimize is only given const values: with GCC 12 and benchmark 1.7.1, the non-const overload
// (asm "+m,r") on a double left 0 in SliceResult::s3.radius_rad (cf. google/benchmark#903).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "collision/tri_tri_intersect.h"
#include "geometry/exact_predicates.h"
#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/motion_bounds.h"
#include "swz/pose_sampling.h"
#include "swz/region_shapes.h"
#include "swz/robot_loader.h"
#include "swz/safe_zone.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "swz/srdf_loader.h"

namespace swz {
namespace {

constexpr int kNumPoses = 64;
constexpr unsigned kSeed = 1;
constexpr double kMaxTiltDeg = 30;
constexpr double kSliceZ_m = 0.9;
constexpr double kAngleStepDeg = 0.125;
const WorkingMode kMode{Branch::kOut, Branch::kOut, Branch::kOut};

/// Everything the benchmarks share, built once on first use (outside any timed region).
struct Context {
  RobotModel model;
  std::vector<PoseSolution> poses;  ///< Reachable, solved with joint angles.
  std::vector<std::array<Eigen::Isometry3d, kNumBodies>> body_poses;  ///< BodyPoses of each pose.
  std::vector<ShapePair> pairs;
  PlatformSpeedTable speeds;

  Context()
      : model(LoadRobot(std::string(SWZ_SOURCE_DIR) + "/robots/3rrs_iztech.urdf")),
        poses(SampleReachablePoses(model, kMode, kNumPoses, kSeed, DegToRad(kMaxTiltDeg))),
        pairs(CollisionShapePairs(model)),
        speeds(model) {
    if (poses.empty()) {
      std::fprintf(stderr, "swz_bench: no reachable pose sampled\n");
      std::abort();
    }
    for (const PoseSolution& s : poses) body_poses.push_back(BodyPoses(model, s));
  }
};

const Context& Shared() {
  static const Context* const context = [] {
    try {
      return new Context();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "swz_bench: %s\n", e.what());
      std::abort();
    }
  }();
  return *context;
}

/// Time per element (pose, pair...) as a counter: n elements per iteration, shown as seconds per element.
benchmark::Counter PerElement(double n) {
  return benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// ---- Kinematics ---------------------------------------------------------------------------------------

/// One pose of kinematics + S1 + S2: what the search evaluates at every S1/S2 sample.
void BM_PoseKinematics(benchmark::State& state) {
  const Context& c = Shared();
  PoseSolution s;
  size_t i = 0;
  for (auto _ : state) {
    SolvePose(c.model, c.poses[i].pose, kMode, &s, SolveDetail::kPositions);
    const double s1 = s.reachable ? LossSingularity(c.model, s) : 0;
    const double s2 = s.reachable ? GainSingularity(c.model, s) : 0;
    benchmark::DoNotOptimize(s1);
    benchmark::DoNotOptimize(s2);
    if (++i == c.poses.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseKinematics);

/// One pose with joint angles, every body's pose and the 9 joint-limit margins (the S3 joint part).
void BM_PoseKinematicsWithJointAngles(benchmark::State& state) {
  const Context& c = Shared();
  PoseSolution s;
  size_t i = 0;
  for (auto _ : state) {
    SolvePose(c.model, c.poses[i].pose, kMode, &s, SolveDetail::kJointAngles);
    if (s.reachable) {
      const auto X_B_Body = BodyPoses(c.model, s);
      const auto limits = JointLimitStates(c.model, s, X_B_Body);
      benchmark::DoNotOptimize(X_B_Body.data());
      benchmark::DoNotOptimize(limits.data());
    }
    benchmark::ClobberMemory();
    if (++i == c.poses.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseKinematicsWithJointAngles);

// ---- Collision list ----------------------------------------------------------------------------------

/// SetBodyPoses then `query(checker, k)` for every pair k of the collision list, one pose per iteration.
/// `query` returns 1 for a pair that counts as a hit (interferes, or may: a bound <= 0); counter
/// `hits_name` reports the hits per pose.
template <typename Query>
void RunCollisionList(benchmark::State& state, CollisionBackend backend, const char* hits_name, Query query) {
  const Context& c = Shared();
  InterferenceChecker checker(c.model, backend);
  const int num_pairs = static_cast<int>(checker.pairs().size());
  size_t i = 0;
  long long interfering = 0;
  const std::uint64_t exact_before = geometry::detail::PredicateCountsOfThisThread().exact;
  for (auto _ : state) {
    checker.SetBodyPoses(c.body_poses[i]);
    for (int k = 0; k < num_pairs; ++k) interfering += query(checker, k);
    benchmark::ClobberMemory();
    if (++i == c.body_poses.size()) i = 0;
  }
  benchmark::DoNotOptimize(static_cast<const long long&>(interfering));
  state.SetItemsProcessed(state.iterations());
  state.counters["pairs"] = num_pairs;
  state.counters["per_pair"] = PerElement(num_pairs);
  state.counters[hits_name] =
      benchmark::Counter(static_cast<double>(interfering), benchmark::Counter::kAvgIterations);
  // How often the triangle test's orientation predicates needed the exact computation (per pose).
  state.counters["exact_predicates_per_pose"] = benchmark::Counter(
      static_cast<double>(geometry::detail::PredicateCountsOfThisThread().exact - exact_before),
      benchmark::Counter::kAvgIterations);
}

/// One FCL boolean check of the whole collision list.
void BM_FclCollisionList(benchmark::State& state) {
  RunCollisionList(state, CollisionBackend::kFcl, "interfering_per_pose",
                   [](InterferenceChecker& checker, int k) { return checker.Check(k).interferes ? 1 : 0; });
}
BENCHMARK(BM_FclCollisionList);

/// FCL's signed value of every pair (libccd GJK distance, or minus collide()'s contact depth): not a
/// bound (docs/collision.md), for comparison with the proven clearance below.
void BM_FclDistanceList(benchmark::State& state) {
  RunCollisionList(state, CollisionBackend::kFcl, "interfering_per_pose",
                   [](InterferenceChecker& checker, int k) {
                     const double d = checker.FclSignedDistance(k);
                     benchmark::DoNotOptimize(d);
                     return d <= 0 ? 1 : 0;
                   });
}
BENCHMARK(BM_FclDistanceList);

/// The proven clearance lower bound of every pair, as tight as it gets (wanted infinite: every stage
/// that applies; box pairs never reach FCL).
void BM_ClearanceLowerBoundList(benchmark::State& state) {
  RunCollisionList(state, CollisionBackend::kFcl, "may_touch_per_pose",
                   [](InterferenceChecker& checker, int k) {
                     const double d = checker.ClearanceLowerBound(k, HUGE_VAL);
                     benchmark::DoNotOptimize(d);
                     return d <= 0 ? 1 : 0;
                   });
}
BENCHMARK(BM_ClearanceLowerBoundList);

/// The same list by the paper's triangle test (12 x 12 Devillers-Guigue tests per box pair at most).
void BM_TriangleCollisionList(benchmark::State& state) {
  RunCollisionList(state, CollisionBackend::kTriangle, "interfering_per_pose",
                   [](InterferenceChecker& checker, int k) { return checker.Check(k).interferes ? 1 : 0; });
}
BENCHMARK(BM_TriangleCollisionList);

/// The bounding-sphere clearance bound of every pair (the cheap first test of the S3 search).
void BM_SphereClearanceList(benchmark::State& state) {
  RunCollisionList(state, CollisionBackend::kFcl, "spheres_overlapping_per_pose",
                   [](InterferenceChecker& checker, int k) {
                     const double d = checker.SphereClearance(k);
                     benchmark::DoNotOptimize(d);
                     return d <= 0 ? 1 : 0;
                   });
}
BENCHMARK(BM_SphereClearanceList);

/// The private box-box triangle test alone, on the box pairs of the list (no checker bookkeeping).
void BM_BoxesInterfereByTriangles(benchmark::State& state) {
  const Context& c = Shared();
  struct PosedBox {
    Eigen::Isometry3d X_B_Shape;
    Eigen::Vector3d half_m;
  };
  // Per pose, the box pairs of the collision list, posed in B.
  std::vector<std::vector<std::array<PosedBox, 2>>> boxes(c.body_poses.size());
  for (size_t p = 0; p < c.body_poses.size(); ++p) {
    for (const ShapePair& pair : c.pairs) {
      const CollisionShape& a = c.model.bodies[pair.body_a].shapes[pair.shape_a];
      const CollisionShape& b = c.model.bodies[pair.body_b].shapes[pair.shape_b];
      if (a.type != CollisionShape::Type::kBox || b.type != CollisionShape::Type::kBox) continue;
      boxes[p].push_back({PosedBox{c.body_poses[p][pair.body_a] * a.X_BodyShape, 0.5 * a.box_size_m},
                          PosedBox{c.body_poses[p][pair.body_b] * b.X_BodyShape, 0.5 * b.box_size_m}});
    }
  }
  size_t i = 0;
  long long interfering = 0;
  for (auto _ : state) {
    for (const auto& ab : boxes[i]) {
      interfering +=
          collision::BoxesInterfereByTriangles(ab[0].X_B_Shape, ab[0].half_m, ab[1].X_B_Shape, ab[1].half_m)
              .interferes();
    }
    if (++i == boxes.size()) i = 0;
  }
  benchmark::DoNotOptimize(static_cast<const long long&>(interfering));
  const double num_box_pairs = static_cast<double>(boxes[0].size());
  state.counters["box_pairs"] = num_box_pairs;
  state.counters["per_pair"] = PerElement(num_box_pairs);
}
BENCHMARK(BM_BoxesInterfereByTriangles);

// ---- One slice ---------------------------------------------------------------------------------------

/// SearchSlice at z = 0.9 m, 0.125 deg, S1 + S2 + S3 (FCL), with the speed table built once.
void BM_Slice(benchmark::State& state, SearchMethod method) {
  const Context& c = Shared();
  SliceSearchOptions options;
  options.method = method;
  options.mode = kMode;
  options.angle_step_rad = DegToRad(kAngleStepDeg);
  options.include_s3 = true;
  options.collision = CollisionBackend::kFcl;
  long long evaluations = 0;
  SliceResult result;
  for (auto _ : state) {
    result = SearchSlice(c.model, kSliceZ_m, options, &c.speeds);
    evaluations += result.pose_evaluations;
    benchmark::DoNotOptimize(static_cast<const SliceResult&>(result).s3.radius_rad);
  }
  state.counters["pose_evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
  state.counters["per_evaluation"] = PerElement(static_cast<double>(result.pose_evaluations));
  state.counters["r_s1_deg"] = RadToDeg(result.s1.radius_rad);
  state.counters["r_s2_deg"] = RadToDeg(result.s2.radius_rad);
  state.counters["r_s3_deg"] = RadToDeg(result.s3.radius_rad);
  state.SetLabel(std::string("s3: ") + LimitKindName(result.s3.limit) + " " + result.s3.limiting_element);
}
BENCHMARK_CAPTURE(BM_Slice, cover, SearchMethod::kCover)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Slice, rays, SearchMethod::kRays)->Unit(benchmark::kMillisecond);
// The paper's scan: seconds per slice, so a single iteration whatever --benchmark_min_time says.
BENCHMARK_CAPTURE(BM_Slice, scan, SearchMethod::kScan)->Unit(benchmark::kMillisecond)->Iterations(1);

/// Building the per-robot speed table (once per run), for a platform not seen before: the sockets are
/// raised by 10 um more each time, so the process never reuses a table (PlatformSpeedTable).
void BM_PlatformSpeedTable(benchmark::State& state) {
  RobotModel model = Shared().model;
  for (auto _ : state) {
    for (LegModel& leg : model.legs) leg.X_PlatformSocket.translation().z() += 1e-5;
    PlatformSpeedTable table(model);
    benchmark::DoNotOptimize(table.BallSpeed(0.1));
  }
}
BENCHMARK(BM_PlatformSpeedTable)->Unit(benchmark::kMillisecond);

// ---- SafeZone queries (swz/safe_zone.h) ---------------------------------------------------------------

/// The zone of tests/data/safe_zone (the run's cylinder and the boundary's four solids, a 32-direction
/// prism) and the same with its prism resampled on 360 directions (swz boundary's default), and 4096
/// poses of two kinds: uniform in alpha, beta in +-30 deg, z in 0.55..1.05 m (inside and outside mixed),
/// and near the prism's edge (0.97..1.03 of its reach, z in its range), where every solid is asked.
struct ZoneContext {
  std::vector<SafeZone> zones;
  std::vector<std::vector<PlatformPose>> poses;
  ZoneContext() {
    const SafeZone fixture = SafeZone::Load(std::string(SWZ_SOURCE_DIR) + "/tests/data/safe_zone");
    zones.push_back(fixture);
    std::vector<ZoneSolid> solids = fixture.solids();
    const ConvexSolid* prism = nullptr;
    for (ZoneSolid& z : solids) {
      if (z.solid.kind != SolidKind::kConvexPrism) continue;
      std::vector<SliceRadius> fine(360);
      for (int k = 0; k < 360; ++k)
        fine[static_cast<size_t>(k)].radius_rad = StarPolygonRadiusAtRad(z.solid.polygon, 2 * kPi * k / 360);
      z.solid.polygon = fine;
      prism = &z.solid;
    }
    zones.emplace_back(solids, fixture.slice_z_m(), fixture.slice_radius_rad(), fixture.heave_scale_m());
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<PlatformPose> box, edge;
    const double t = DegToRad(30);
    for (int i = 0; i < 4096; ++i) {
      box.push_back({t * (2 * unit(rng) - 1), t * (2 * unit(rng) - 1), 0.55 + 0.5 * unit(rng)});
      const double w = 2 * kPi * unit(rng), r = prism->MaxRadiusRad(w, w) * (0.97 + 0.06 * unit(rng));
      edge.push_back({r * std::cos(w), r * std::sin(w), prism->z_min_m + prism->height_m() * unit(rng)});
    }
    poses = {box, edge};
  }
};

const ZoneContext& SharedZones() {
  static const ZoneContext* const context = [] {
    try {
      return new ZoneContext();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "swz_bench: %s\n", e.what());
      std::abort();
    }
  }();
  return *context;
}

/// SafeZone::Contains; arguments: the zone (0: 32 directions, 1: 360), the poses (0: box, 1: edge).
void BM_SafeZoneContains(benchmark::State& state) {
  const SafeZone& zone = SharedZones().zones[static_cast<size_t>(state.range(0))];
  const std::vector<PlatformPose>& poses = SharedZones().poses[static_cast<size_t>(state.range(1))];
  long inside = 0;
  for (auto _ : state) {
    for (const PlatformPose& p : poses) inside += zone.Contains(p);
    benchmark::ClobberMemory();
  }
  const long total = static_cast<long>(state.iterations()) * static_cast<long>(poses.size());
  const long counted = inside;
  benchmark::DoNotOptimize(counted);
  state.SetItemsProcessed(total);
  state.counters["inside"] = static_cast<double>(inside) / static_cast<double>(total);
}
BENCHMARK(BM_SafeZoneContains)->ArgsProduct({{0, 1}, {0, 1}});

/// SafeZone::Nearest (with the distance), as BM_SafeZoneContains.
void BM_SafeZoneNearest(benchmark::State& state) {
  const SafeZone& zone = SharedZones().zones[static_cast<size_t>(state.range(0))];
  const std::vector<PlatformPose>& poses = SharedZones().poses[static_cast<size_t>(state.range(1))];
  double sum = 0;
  for (auto _ : state) {
    for (const PlatformPose& p : poses) {
      double d = 0;
      const PlatformPose q = zone.Nearest(p, &d);
      sum += d + q.z_m;
    }
    benchmark::ClobberMemory();
  }
  const double checksum = sum;
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(static_cast<long>(state.iterations()) * static_cast<long>(poses.size()));
}
BENCHMARK(BM_SafeZoneNearest)->ArgsProduct({{0, 1}, {0, 1}});

}  // namespace
}  // namespace swz
