// SPDX-License-Identifier: BSD-3-Clause
#include "results/pose_report.h"

#include <cmath>
#include <string>
#include <utility>

#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/singularity.h"

namespace swz {
namespace {

nlohmann::ordered_json Vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::ordered_json Mat(const Eigen::Matrix3d& m) {
  return {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
}

const char* ReachName(LegReach reach) {
  switch (reach) {
    case LegReach::kOk: return "ok";
    case LegReach::kTooFar: return "too_far";
    case LegReach::kTooNear: return "too_near";
  }
  return "unknown";
}

const char* ShapeTypeName(CollisionShape::Type type) {
  switch (type) {
    case CollisionShape::Type::kBox: return "box";
    case CollisionShape::Type::kCylinder: return "cylinder";
    case CollisionShape::Type::kSphere: return "sphere";
    case CollisionShape::Type::kMesh: return "mesh";
  }
  return "unknown";
}

/// The first level a failing pose's S3 verdict fails (the verdict checks S1, then S2, then S3): 1, 2 or 3;
/// 0 when it holds.
int FirstFailingLevel(const PoseVerdict& verdict) {
  if (verdict.ok) return 0;
  switch (verdict.limit) {
    case LimitKind::kGainSign:
    case LimitKind::kCentreSingular: return 2;
    case LimitKind::kInterference:
    case LimitKind::kJointLimit:
    case LimitKind::kClearanceMargin:
    case LimitKind::kJointMargin: return 3;
    case LimitKind::kSingularityMargin: return verdict.leg >= 0 ? 1 : 2;  // a knee (S1) or sigma_min (S2)
    default: return 1;
  }
}

}  // namespace

nlohmann::ordered_json PoseJson(const RobotModel& model, const PoseSolution& s, const PoseMargins& margins,
                                const PoseJsonOptions& options) {
  using Json = nlohmann::ordered_json;
  Json j;
  // The verdict first (pose_margins.h): safe or not at each level, and why. The levels nest as the slice
  // table's radii: s2_safe includes S1, s3_safe (= safe) includes S2 and is the SWZ's.
  const PoseVerdict& verdict = margins.verdict;
  const int failing = FirstFailingLevel(verdict);
  j["verdict"] = {{"safe", verdict.ok},
                  {"s1_safe", failing == 0 || failing > 1},
                  {"s2_safe", failing == 0 || failing > 2},
                  {"s3_safe", verdict.ok},
                  {"limit", verdict.ok ? Json(nullptr) : Json(LimitKindName(verdict.limit))},
                  {"leg", verdict.leg >= 0 ? Json("leg" + std::to_string(verdict.leg + 1)) : Json(nullptr)},
                  {"element", verdict.element},
                  {"interference_free", s.reachable ? Json(margins.interference_free) : Json(nullptr)},
                  {"joints_within_limits", s.reachable ? Json(margins.joints_within_limits) : Json(nullptr)},
                  {"leg_margin_m", margins.leg_margin_m},
                  {"s2_centre_m6", margins.s2_centre_m6},
                  {"s2_sigma_min_m2", margins.s2_sigma_min_m2}};
  // The engineering margins (issue 32): each one's smallest value at the pose against its threshold.
  {
    Json smallest_joint = nullptr, smallest_pair = nullptr;
    double joint_rad = HUGE_VAL, clearance_m = HUGE_VAL;
    for (const JointLimitState& state : margins.joints) {
      if (JointHasMarginLimit(state) && state.margin_rad < joint_rad) {
        joint_rad = state.margin_rad;
        smallest_joint = *state.name;
      }
    }
    for (const PairMargin& p : margins.pairs) {
      if (p.clearance_lower_bound_m < clearance_m) {
        clearance_m = p.clearance_lower_bound_m;
        smallest_pair = p.pair;
      }
    }
    j["verdict"]["margins"] = {
        {"clearance_threshold_m", margins.clearance_threshold_m},
        {"smallest_clearance_lower_bound_m", std::isfinite(clearance_m) ? Json(clearance_m) : Json(nullptr)},
        {"smallest_clearance_pair", smallest_pair},
        {"clearance_margins_held", s.reachable ? Json(margins.clearance_margins_held) : Json(nullptr)},
        {"joint_threshold_deg", RadToDeg(margins.joint_threshold_rad)},
        {"smallest_joint_margin_deg", std::isfinite(joint_rad) ? Json(RadToDeg(joint_rad)) : Json(nullptr)},
        {"smallest_joint_margin_joint", smallest_joint},
        {"joint_margins_held", s.reachable ? Json(margins.joint_margins_held) : Json(nullptr)}};
    // The singularity margin (pose_margins.h, SingularityReference): S1's smallest knee sine and S2's
    // sigma_min over sigma_ref, each against the threshold X.
    const SingularityReference& ref = margins.singularity_reference;
    j["verdict"]["margins"]["singularity_threshold"] = margins.singularity_threshold;
    j["verdict"]["margins"]["s1_knee_sine"] = s.reachable ? Json(margins.knee_sine_min) : Json(nullptr);
    j["verdict"]["margins"]["s1_knee_sine_leg"] =
        s.reachable && margins.knee_sine_leg >= 0 ? Json("leg" + std::to_string(margins.knee_sine_leg + 1))
                                                  : Json(nullptr);
    j["verdict"]["margins"]["s1_singularity_margin_held"] =
        s.reachable ? Json(margins.s1_singularity_margin_held) : Json(nullptr);
    const bool s2_known = s.reachable && ref.sigma_min_m2 > 0;
    j["verdict"]["margins"]["s2_sigma_ratio"] = s2_known ? Json(margins.s2_measure) : Json(nullptr);
    j["verdict"]["margins"]["s2_sigma_ratio_lower_bound"] =
        s2_known ? Json(margins.s2_measure_lower_bound) : Json(nullptr);
    j["verdict"]["margins"]["s2_singularity_margin_held"] =
        s.reachable ? Json(margins.s2_singularity_margin_held) : Json(nullptr);
    j["verdict"]["margins"]["singularity_reference"] =
        ref.sigma_min_m2 > 0 ? Json({{"home_z_m", ref.home_z_m}, {"sigma_min_m2", ref.sigma_min_m2}})
                             : Json(nullptr);
  }
  j["pose"] = {{"alpha_deg", RadToDeg(s.pose.alpha_rad)},
               {"beta_deg", RadToDeg(s.pose.beta_rad)},
               {"z_m", s.pose.z_m}};
  j["branch"] = WorkingModeName(s.mode);
  j["robot"] = model.source_path;
  j["srdf"] = model.srdf_path.empty() ? Json(nullptr) : Json(model.srdf_path);
  j["reachable"] = s.reachable;
  if (!s.parasitic_ok) {
    j["reason"] = "cos(alpha) + cos(beta) <= 0: parasitic yaw undefined";
    return j;
  }
  j["parasitic"] = {
      {"p_x_m", s.p_BoPo_B.x()}, {"p_y_m", s.p_BoPo_B.y()}, {"gamma_deg", RadToDeg(s.gamma_rad)}};
  j["R_BP"] = Mat(s.R_BP);
  Json legs = Json::array();
  for (int i = 0; i < 3; ++i) {
    const LegSolution& leg = s.legs[i];
    Json lj = {{"leg", i + 1},
               {"reach", ReachName(leg.reach)},
               {"distance_m", leg.distance_m},
               {"ball_centre_m", Vec(leg.p_BoPi_B)}};
    if (leg.reach == LegReach::kOk) {
      lj["theta_deg"] = RadToDeg(leg.theta_rad);
      lj["phi_deg"] = RadToDeg(leg.phi_rad);
      lj["joints"] = {{{"name", model.legs[i].active.name}, {"value_deg", RadToDeg(leg.q_active_rad)}},
                      {{"name", model.legs[i].passive.name}, {"value_deg", RadToDeg(leg.q_passive_rad)}}};
      lj["knee_m"] = Vec(leg.p_BoAi_B);
    }
    legs.push_back(lj);
  }
  j["legs"] = legs;
  if (!s.reachable) return j;
  // The determinants themselves: zero (not one) is the singularity.
  j["s1_det_m6"] = LossSingularity(model, s);
  j["s2_det_m6"] = GainSingularity(model, s);
  const auto X_B_Body = BodyPoses(model, s);
  // The pose as the URDF's joint vector, for URDF consumers (KDL, Pinocchio, urdf-loader, RViz's joint
  // states): each revolute joint's position, and the floating joint's value relative to its <origin>
  // (X_B_P = X_origin * X(xyz, quaternion)), so that the URDF chains close every loop.
  {
    Json revolute = Json::array();
    for (int i = 0; i < 3; ++i) {
      revolute.push_back({{"name", model.legs[i].active.name}, {"position_rad", s.legs[i].q_active_rad}});
    }
    for (int i = 0; i < 3; ++i) {
      revolute.push_back({{"name", model.legs[i].passive.name}, {"position_rad", s.legs[i].q_passive_rad}});
    }
    const Eigen::Isometry3d X_Origin_P =
        model.X_B_PlatformJointOrigin.inverse() * X_B_Body[static_cast<int>(BodyId::kPlatform)];
    const Eigen::Quaterniond q(X_Origin_P.linear());
    j["urdf_joint_positions"] = {{"revolute", revolute},
                                 {"floating",
                                  {{"name", model.platform_joint},
                                   {"xyz_m", Vec(X_Origin_P.translation())},
                                   {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}};
  }
  Json shapes = Json::array();
  for (int b = 0; b < kNumBodies; ++b) {
    for (const CollisionShape& shape : model.bodies[b].shapes) {
      const Eigen::Isometry3d X_B_Shape = X_B_Body[b] * shape.X_BodyShape;
      Json sj = {{"link", shape.link_name},
                 {"index", shape.index_in_link},
                 {"type", ShapeTypeName(shape.type)},
                 {"centre_m", Vec(X_B_Shape.translation())},
                 {"rotation", Mat(X_B_Shape.linear())}};
      switch (shape.type) {
        case CollisionShape::Type::kBox: sj["half_extents_m"] = Vec(0.5 * shape.box_size_m); break;
        case CollisionShape::Type::kCylinder:
          sj["radius_m"] = shape.radius_m;
          sj["length_m"] = shape.length_m;
          break;
        case CollisionShape::Type::kSphere: sj["radius_m"] = shape.radius_m; break;
        case CollisionShape::Type::kMesh: {
          sj["mesh"] = shape.mesh_path;
          sj["scale"] = Vec(shape.mesh_scale);
          // The surface at the pose (in B, m), for pictures (tools/plot_pose.py).
          Json vertices = Json::array(), triangles = Json::array();
          if (shape.mesh) {
            for (const Eigen::Vector3d& v : shape.mesh->vertices_S) vertices.push_back(Vec(X_B_Shape * v));
            for (const auto& f : shape.mesh->triangles) triangles.push_back({f[0], f[1], f[2]});
          }
          sj["vertices_m"] = vertices;
          sj["triangles"] = triangles;
          break;
        }
      }
      shapes.push_back(sj);
    }
  }
  j["collision_shapes"] = shapes;

  // Joint limits (folded into S3) and every listed pair, as the pose verdict saw them.
  Json joints = Json::array();
  auto degrees_or_null = [](double rad) { return std::isfinite(rad) ? Json(RadToDeg(rad)) : Json(); };
  for (const JointLimitState& state : margins.joints) {
    const char* kind = state.kind == JointKind::kActive
                           ? "active"
                           : (state.kind == JointKind::kPassive ? "passive" : "ball_tilt");
    joints.push_back({{"name", *state.name},
                      {"kind", kind},
                      {"leg", state.leg + 1},
                      {"value_deg", RadToDeg(state.value_rad)},
                      {"lower_deg", degrees_or_null(state.lower_rad)},
                      {"upper_deg", degrees_or_null(state.upper_rad)},
                      {"within_limits", state.margin_rad >= 0},
                      {"margin_deg", degrees_or_null(state.margin_rad)}});
  }
  j["joint_limits"] = joints;
  if (!options.pairs) return j;
  Json pairs = Json::array();
  for (const PairMargin& p : margins.pairs) {
    // The proven bound, FCL's values under FCL's name (not bounds: FCL #508), a box pair's exact depth.
    const double depth_m = p.distances.penetration_depth_m;
    Json pj = {{"pair", p.pair},
               {"collide", p.verdict.fcl_interferes},
               {"clearance_lower_bound_m", p.clearance_lower_bound_m},
               {"fcl_distance_m", p.distances.fcl_distance_m},
               {"fcl_contact_depth_m", p.distances.fcl_contact_depth_m},
               {"penetration_depth_m", std::isnan(depth_m) ? Json() : Json(depth_m)}};
    if (p.verdict.triangle_checked) {
      pj["triangle_test_collide"] = p.verdict.triangle_interferes;
      pj["contained"] = p.verdict.contained;
    }
    pairs.push_back(pj);
  }
  j["collision_pairs"] = pairs;
  return j;
}

nlohmann::ordered_json PoseReport(const RobotModel& model, const PlatformPose& pose,
                                  const PoseCheckOptions& options, PoseMargins* margins,
                                  const PoseJsonOptions& json) {
  PoseMargins inspected = EvaluatePose(model, pose, options).margins;
  nlohmann::ordered_json report = PoseJson(model, SolvePose(model, pose, options.mode), inspected, json);
  if (margins) *margins = std::move(inspected);
  return report;
}

}  // namespace swz
