// SPDX-License-Identifier: BSD-3-Clause
#include "cli/inspect/pose_json.h"

#include <cmath>
#include <utility>

#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/singularity.h"

namespace swz::cli {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json Mat(const Eigen::Matrix3d& m) {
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

}  // namespace

nlohmann::json PoseJson(const RobotModel& model, const PoseSolution& s, const PoseMargins& margins) {
  nlohmann::json j;
  j["pose"] = {{"alpha_deg", RadToDeg(s.pose.alpha_rad)},
               {"beta_deg", RadToDeg(s.pose.beta_rad)},
               {"z_m", s.pose.z_m}};
  j["branch"] = WorkingModeName(s.mode);
  j["reachable"] = s.reachable;
  // The verdict at S3 (pose_margins.h): safe or not, and why.
  const PoseVerdict& verdict = margins.verdict;
  j["verdict"] = {
      {"safe", verdict.ok},
      {"limit", verdict.ok ? nlohmann::json(nullptr) : nlohmann::json(LimitKindName(verdict.limit))},
      {"leg", verdict.leg >= 0 ? nlohmann::json(verdict.leg + 1) : nlohmann::json(nullptr)},
      {"element", verdict.element},
      {"s2_centre_m6", margins.s2_centre_m6},
      {"leg_margin_m", margins.leg_margin_m},
      {"s2_sigma_min_m2", margins.s2_sigma_min_m2}};

  if (!s.parasitic_ok) {
    j["reason"] = "cos(alpha) + cos(beta) <= 0: parasitic yaw undefined";
    return j;
  }
  j["parasitic"] = {
      {"p_x_m", s.p_BoPo_B.x()}, {"p_y_m", s.p_BoPo_B.y()}, {"gamma_deg", RadToDeg(s.gamma_rad)}};
  j["R_BP"] = Mat(s.R_BP);
  nlohmann::json legs = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    const LegSolution& leg = s.legs[i];
    nlohmann::json lj = {{"leg", i + 1},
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
  j["S1_m6"] = LossSingularity(model, s);
  j["S2_m6"] = GainSingularity(model, s);
  const auto X_B_Body = BodyPoses(model, s);
  // The pose as the URDF's joint vector, for URDF consumers (KDL, Pinocchio, urdf-loader, RViz's joint
  // states): each revolute joint's position, and the floating joint's value relative to its <origin>
  // (X_B_P = X_origin * X(xyz, quaternion)), so that the URDF chains close every loop.
  {
    nlohmann::json revolute = nlohmann::json::array();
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
  nlohmann::json shapes = nlohmann::json::array();
  for (int b = 0; b < kNumBodies; ++b) {
    for (const CollisionShape& shape : model.bodies[b].shapes) {
      const Eigen::Isometry3d X_B_Shape = X_B_Body[b] * shape.X_BodyShape;
      nlohmann::json sj = {{"link", shape.link_name},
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
          nlohmann::json vertices = nlohmann::json::array(), triangles = nlohmann::json::array();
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
  nlohmann::json joints = nlohmann::json::array();
  auto degrees_or_null = [](double rad) {
    return std::isfinite(rad) ? nlohmann::json(RadToDeg(rad)) : nlohmann::json();
  };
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
                      {"within_limits", state.margin_rad >= 0}});
  }
  j["joint_limits"] = joints;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairMargin& p : margins.pairs) {
    // The proven bound, FCL's values under FCL's name (not bounds: FCL #508), a box pair's exact depth.
    const double depth_m = p.distances.penetration_depth_m;
    nlohmann::json pj = {
        {"pair", p.pair},
        {"collide", p.verdict.fcl_interferes},
        {"clearance_lower_bound_m", p.clearance_lower_bound_m},
        {"fcl_distance_m", p.distances.fcl_distance_m},
        {"fcl_contact_depth_m", p.distances.fcl_contact_depth_m},
        {"penetration_depth_m", std::isnan(depth_m) ? nlohmann::json() : nlohmann::json(depth_m)}};
    if (p.verdict.triangle_checked) {
      pj["triangle_test_collide"] = p.verdict.triangle_interferes;
      pj["contained"] = p.verdict.contained;
    }
    pairs.push_back(pj);
  }
  j["collision_pairs"] = pairs;
  j["srdf"] = model.srdf_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(model.srdf_path);
  j["interference_free"] = margins.interference_free;
  j["joints_within_limits"] = margins.joints_within_limits;
  j["S3"] = (margins.interference_free && margins.joints_within_limits) ? 0 : 1;
  return j;
}

nlohmann::json PoseReport(const RobotModel& model, const PlatformPose& pose, const PoseCheckOptions& options,
                          PoseMargins* margins) {
  PoseEvaluator evaluator(model, options);
  evaluator.SetSlice(pose.z_m);
  evaluator.SetRadiusBound(std::hypot(pose.alpha_rad, pose.beta_rad));
  PoseMargins inspected = evaluator.Inspect(pose.alpha_rad, pose.beta_rad);
  nlohmann::json report = PoseJson(model, SolvePose(model, pose, options.mode), inspected);
  if (margins) *margins = std::move(inspected);
  return report;
}

}  // namespace swz::cli
