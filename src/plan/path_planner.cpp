// SPDX-License-Identifier: BSD-3-Clause
#include "swz/path_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>

#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/heave_proofs.h"
#include "swz/swz_run.h"

#ifdef SWZ_WITH_OMPL
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

namespace swz {
namespace {

/// The pose verdict at S3 and the segment proof, on one evaluator (single-threaded).
class ProvenChecks {
 public:
  ProvenChecks(const RobotModel& model, const PlanOptions& options)
      : options_(options), speeds_(model), evaluator_(model, options.check, &speeds_) {}

  PoseVerdict Verdict(const PlatformPose& x) {
    evaluator_.SetSlice(x.z_m);
    evaluator_.SetRadiusBound(std::hypot(x.alpha_rad, x.beta_rad));
    return evaluator_.Evaluate(x.alpha_rad, x.beta_rad, ConstraintLevel::kS3);
  }
  bool InOneSolid(const PlatformPose& a, const PlatformPose& b) const {
    for (const ConvexSolid& solid : options_.solids) {
      if (solid.Contains(a) && solid.Contains(b)) return true;
    }
    return false;
  }
  SegmentProof Prove(const PlatformPose& a, const PlatformPose& b) {
    return ProveSegment(evaluator_, ConstraintLevel::kS3, a, b, options_.proof_floor_rad,
                        options_.proof_floor_m);
  }
  /// The motion validator's answer: inside a solid, or proven by the segment proof.
  bool MotionProven(const PlatformPose& a, const PlatformPose& b) {
    return InOneSolid(a, b) || Prove(a, b).outcome == SegmentProof::Outcome::kProvenSafe;
  }

 private:
  const PlanOptions& options_;
  PlatformSpeedTable speeds_;
  PoseEvaluator evaluator_;
};

double CpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double ChainLength(const std::vector<PlatformPose>& poses, double scale) {
  double length = 0;
  for (size_t k = 0; k + 1 < poses.size(); ++k) length += PlanDistance(poses[k], poses[k + 1], scale);
  return length;
}

#ifdef SWZ_WITH_OMPL
namespace ob = ompl::base;
namespace og = ompl::geometric;

PlatformPose ToPose(const ob::State* s, double scale) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2] * scale};
}

/// Every motion is accepted only when proven; the variant with a last valid state answers from the
/// start state (a true lower bound on how far the motion is proven).
class ProvenMotionValidator : public ob::MotionValidator {
 public:
  ProvenMotionValidator(const ob::SpaceInformationPtr& si, ProvenChecks* checks, double scale)
      : ob::MotionValidator(si), checks_(checks), scale_(scale) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = checks_->MotionProven(ToPose(s1, scale_), ToPose(s2, scale_));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    if (last.first != nullptr) si_->copyState(last.first, s1);
    last.second = 0;
    return false;
  }

 private:
  ProvenChecks* checks_;
  double scale_;
};

std::vector<PlatformPose> ToPoses(const og::PathGeometric& path, double scale) {
  std::vector<PlatformPose> poses;
  for (unsigned k = 0; k < path.getStateCount(); ++k) poses.push_back(ToPose(path.getState(k), scale));
  return poses;
}

std::vector<PlatformPose> PlanWithOmpl(ProvenChecks& checks, const PlanOptions& options,
                                       const PlanBounds& box, const PlatformPose& from,
                                       const PlatformPose& to, PlanLeg* leg) {
  const double scale = options.heave_scale_m;
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, -box.tilt_max_rad);
  bounds.setHigh(0, box.tilt_max_rad);
  bounds.setLow(1, -box.tilt_max_rad);
  bounds.setHigh(1, box.tilt_max_rad);
  bounds.setLow(2, box.z_lo_m / scale);
  bounds.setHigh(2, box.z_hi_m / scale);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&checks, scale](const ob::State* s) { return checks.Verdict(ToPose(s, scale)).ok; });
  si->setMotionValidator(std::make_shared<ProvenMotionValidator>(si, &checks, scale));
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = from.alpha_rad;
  start[1] = from.beta_rad;
  start[2] = from.z_m / scale;
  goal[0] = to.alpha_rad;
  goal[1] = to.beta_rad;
  goal[2] = to.z_m / scale;
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(0));  // never satisfied: RRT* runs its iterations
  const auto problem = [&]() {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    pdef->setOptimizationObjective(objective);
    return pdef;
  };
  const double wall_start = ompl::time::seconds(ompl::time::now().time_since_epoch());
  const auto remaining = [&]() {
    return options.time_budget_s - (ompl::time::seconds(ompl::time::now().time_since_epoch()) - wall_start);
  };
  // RRT-Connect: a first path.
  auto first_pdef = problem();
  auto connect = std::make_shared<og::RRTConnect>(si);
  connect->setRange(options.range);
  connect->setProblemDefinition(first_pdef);
  connect->setup();
  const ob::PlannerStatus first = connect->solve(ob::timedPlannerTerminationCondition(options.time_budget_s));
  if (first != ob::PlannerStatus::EXACT_SOLUTION || !first_pdef->hasExactSolution()) return {};
  og::PathGeometric best = *first_pdef->getSolutionPath()->as<og::PathGeometric>();
  leg->first_path_length = best.length();
  // RRT*: an asymptotically optimal path, for a stated number of iterations (within what is left of the
  // budget).
  if (options.optimize_iterations > 0 && remaining() > 0) {
    auto pdef = problem();
    auto star = std::make_shared<og::RRTstar>(si);
    star->setRange(options.range);
    star->setProblemDefinition(pdef);
    star->setup();
    ob::IterationTerminationCondition iterations(static_cast<unsigned>(options.optimize_iterations));
    const double budget = remaining();
    const double before = ompl::time::seconds(ompl::time::now().time_since_epoch());
    const ob::PlannerStatus status = star->solve(ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(budget), ob::PlannerTerminationCondition(iterations)));
    const double spent = ompl::time::seconds(ompl::time::now().time_since_epoch()) - before;
    leg->time_budget_reached = spent >= budget;
    if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
      const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      if (path.length() < best.length()) best = path;
    }
  }
  // Shortcuts: every new edge goes through the motion validator (proven), every new vertex through the
  // validity checker. Deterministic: no time limit, the simplifier's own generator.
  if (options.simplify) {
    og::PathSimplifier simplifier(si);
    simplifier.reduceVertices(best);
    simplifier.shortcutPath(best);
    simplifier.reduceVertices(best);
  }
  std::vector<PlatformPose> poses = ToPoses(best, scale);
  poses.front() = from;  // exactly the stops (the states hold z / L)
  poses.back() = to;
  return poses;
}
#endif

std::string PoseText(const PlatformPose& x) {
  char text[120];
  std::snprintf(text, sizeof text, "(%.6g deg, %.6g deg, %.6g m)", RadToDeg(x.alpha_rad),
                RadToDeg(x.beta_rad), x.z_m);
  return text;
}

}  // namespace

bool PlannerAvailable() {
#ifdef SWZ_WITH_OMPL
  return true;
#else
  return false;
#endif
}

double PlanDistance(const PlatformPose& a, const PlatformPose& b, double heave_scale_m) {
  return std::sqrt((a.alpha_rad - b.alpha_rad) * (a.alpha_rad - b.alpha_rad) +
                   (a.beta_rad - b.beta_rad) * (a.beta_rad - b.beta_rad) +
                   (a.z_m - b.z_m) * (a.z_m - b.z_m) / (heave_scale_m * heave_scale_m));
}

PlanBounds RobotPlanBounds(const RobotModel& model, const PoseCheckOptions& check) {
  PlanOptions options;
  options.check = check;
  ProvenChecks checks(model, options);
  const HeaveReach reach = ReachableHeaves(model);
  double z_lo = HUGE_VAL, z_hi = -HUGE_VAL;
  for (double z = reach.lowest_m; z <= reach.highest_m; z += 0.005) {
    if (checks.Verdict({0, 0, z}).ok) {
      z_lo = std::min(z_lo, z);
      z_hi = std::max(z_hi, z);
    }
  }
  PlanBounds bounds;
  if (!(z_lo <= z_hi)) return bounds;  // nothing safe on the axis: an empty box
  bounds.z_lo_m = z_lo - 0.02;
  bounds.z_hi_m = z_hi + 0.02;
  double tilt = 0;
  const double step = DegToRad(2);
  for (int h = 0; h < 5; ++h) {
    const double z = z_lo + (z_hi - z_lo) * (h + 0.5) / 5;
    for (int d = 0; d < 8; ++d) {
      const double w = 2 * kPi * d / 8;
      for (double t = step; t < DegToRad(89); t += step) {
        if (!checks.Verdict({t * std::cos(w), t * std::sin(w), z}).ok) break;
        tilt = std::max(tilt, t);
      }
    }
  }
  bounds.tilt_max_rad = std::min(tilt + DegToRad(10), DegToRad(89));
  return bounds;
}

PlanResult PlanPath(const RobotModel& model, const std::vector<PlatformPose>& stops,
                    const PlanOptions& options) {
  if (stops.size() < 2) throw std::invalid_argument("PlanPath: at least two stops");
  if (!(options.heave_scale_m > 0)) throw std::invalid_argument("PlanPath: heave_scale_m must be positive");
#ifdef SWZ_WITH_OMPL
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(options.seed == 0 ? 1 : options.seed);
#endif
  ProvenChecks checks(model, options);
  for (size_t k = 0; k < stops.size(); ++k) {
    const PoseVerdict v = checks.Verdict(stops[k]);
    if (!v.ok) {
      std::string message =
          "the pose " + PoseText(stops[k]) + " is not safe at S3: " + LimitKindName(v.limit);
      if (!v.element.empty()) message += " (" + v.element + ")";
      throw PlanStopUnsafe(message, static_cast<int>(k), v.limit, v.element);
    }
  }
  // The sampling box, widened to hold every stop.
  PlanBounds box = options.bounds;
  for (const PlatformPose& x : stops) {
    box.tilt_max_rad = std::max({box.tilt_max_rad, std::abs(x.alpha_rad), std::abs(x.beta_rad)});
    box.z_lo_m = std::min(box.z_lo_m, x.z_m);
    box.z_hi_m = std::max(box.z_hi_m, x.z_m);
  }
  PlanResult result;
  result.waypoints.push_back(stops.front());
  for (size_t k = 0; k + 1 < stops.size(); ++k) {
    const PlatformPose &from = stops[k], &to = stops[k + 1];
    const double cpu_start = CpuSeconds();
    PlanLeg leg;
    leg.straight_length = PlanDistance(from, to, options.heave_scale_m);
    std::vector<PlatformPose> poses;
    if (checks.InOneSolid(from, to)) {
      leg.method = "solid";
      poses = {from, to};
    } else if (checks.Prove(from, to).outcome == SegmentProof::Outcome::kProvenSafe) {
      leg.method = "straight";
      poses = {from, to};
    } else {
#ifdef SWZ_WITH_OMPL
      leg.method = "planned";
      poses = PlanWithOmpl(checks, options, box, from, to, &leg);
#else
      throw std::logic_error("swz was built without OMPL: no planner");
#endif
      if (poses.empty()) {
        char message[300];
        std::snprintf(message, sizeof message,
                      "no proven path found from %s to %s within the time budget (%g s); a longer "
                      "--time-budget, another --seed or a via pose may find one",
                      PoseText(from).c_str(), PoseText(to).c_str(), options.time_budget_s);
        throw PlanNotFound(message);
      }
    }
    // Every edge proven again, as the answer states it.
    for (size_t e = 0; e + 1 < poses.size(); ++e) {
      PlanEdge edge;
      edge.from = poses[e];
      edge.to = poses[e + 1];
      if (checks.InOneSolid(edge.from, edge.to)) {
        edge.proof = "solid";
      } else {
        const SegmentProof proof = checks.Prove(edge.from, edge.to);
        edge.verdicts = proof.verdicts;
        edge.proof = "segment";
        if (proof.outcome != SegmentProof::Outcome::kProvenSafe) {
          throw std::logic_error("PlanPath: an edge of the path from " + PoseText(edge.from) + " to " +
                                 PoseText(edge.to) + " is not proven (" + SegmentOutcomeName(proof.outcome) +
                                 ")");
        }
      }
      result.edges.push_back(edge);
      result.waypoints.push_back(edge.to);
    }
    leg.edges = static_cast<int>(poses.size()) - 1;
    leg.length = ChainLength(poses, options.heave_scale_m);
    leg.planning_cpu_s = CpuSeconds() - cpu_start;
    result.length += leg.length;
    result.straight_length += leg.straight_length;
    result.legs.push_back(leg);
  }
  return result;
}

}  // namespace swz
