// SPDX-License-Identifier: BSD-3-Clause
// Reads a 3-RRS from URDF (urdfdom) and derives the RobotModel. The accepted representation and every
// rule checked here are documented in robots/README.md; keep the two in step.
#include "swz/urdf_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "io/input_limits.h"
#include "io/ros_package.h"
#include "io/urdf_schema.h"
#include "io/utf8_text.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/mesh_reader.h"

namespace swz {
namespace {

namespace fs = std::filesystem;

constexpr double kLengthTolM = kMinDimensionM;  ///< Equal lengths, in-plane distances.
constexpr double kAngleTolRad = 1e-6;           ///< Equal azimuths, parallel axes.
constexpr double kZeroAxisNorm = 1e-12;

// ---------------------------------------------------------------------------------------------------
// Formatting for messages.

std::string Num(double x) {
  if (x == 0) x = 0;  // no "-0"
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string Deg(double rad) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", rad * 180.0 / kPi);
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) {
  return "(" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + ")";
}

std::string Q(const std::string& name) {
  return "'" + name + "'";
}

std::string QuotedList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + Q(n);
  return out;
}

std::string TypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

bool IsRevolute(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
}

/// Wraps an angle to (-pi, pi].
double WrapPi(double a) {
  double w = std::remainder(a, 2 * kPi);
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

/// Wraps an angle to [0, 2 pi).
double Wrap2Pi(double a) {
  double w = std::fmod(a, 2 * kPi);
  if (w < 0) w += 2 * kPi;
  if (w >= 2 * kPi) w = 0;  // a tiny negative angle rounds up to 2 pi
  return w;
}

// ---------------------------------------------------------------------------------------------------
// urdfdom parsing with console_bridge silenced.

/// Collects console_bridge's warnings and errors instead of printing them. One static instance:
/// console_bridge keeps a pointer to the last-but-one handler, which therefore must outlive every load.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

/// Installs `handler` for the scope; restores the previous handler and log level.
class ScopedOutputHandler {
 public:
  explicit ScopedOutputHandler(CapturingOutputHandler* handler)
      : previous_level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(handler);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  }
  ~ScopedOutputHandler() {
    console_bridge::setLogLevel(previous_level_);
    console_bridge::restorePreviousOutputHandler();
  }
  ScopedOutputHandler(const ScopedOutputHandler&) = delete;
  ScopedOutputHandler& operator=(const ScopedOutputHandler&) = delete;

 private:
  console_bridge::LogLevel previous_level_;
};

std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& xml, const std::string& source) {
  // console_bridge's handler is process-wide: serialise our loads.
  static std::mutex mutex;
  static CapturingOutputHandler* const handler = new CapturingOutputHandler;  // never destroyed
  std::lock_guard<std::mutex> lock(mutex);
  handler->errors.clear();
  urdf::ModelInterfaceSharedPtr model;
  {
    ScopedOutputHandler scoped(handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler->errors.push_back(e.what());
      model.reset();
    }
  }
  // urdfdom logs an error and goes on where it drops a malformed element (a <collision> whose box size
  // does not parse empties its link's collision list): a model with anything logged is refused, since
  // what was dropped would make the robot smaller and its zone larger.
  if (!model || !handler->errors.empty()) {
    std::string reason;
    for (const std::string& e : handler->errors) reason += (reason.empty() ? "" : "; ") + OneLine(e);
    if (reason.empty()) reason = "urdfdom gave no reason";
    throw InputError(source + ": not valid URDF: " + reason);
  }
  return model;
}

// ---------------------------------------------------------------------------------------------------
// The loader proper.

using JointPtr = urdf::JointSharedPtr;
using LinkPtr = urdf::LinkSharedPtr;

/// Per body: where each of its links sits in the body frame.
using LinkPoses = std::map<std::string, Eigen::Isometry3d>;

class Loader {
 public:
  Loader(urdf::ModelInterfaceSharedPtr model, std::string source, fs::path base_dir,
         const RobotLoadOptions& options, UrdfShapeCounts xml_counts)
      : model_(std::move(model)),
        source_(std::move(source)),
        base_dir_(std::move(base_dir)),
        options_(options),
        xml_counts_(std::move(xml_counts)) {}

  RobotModel Load();

 private:
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

  void CheckSingleParents() const;
  Eigen::Isometry3d ToIsometry(const urdf::Pose& pose, const std::string& what) const;
  Eigen::Vector3d UnitAxis(const urdf::Joint& joint) const;
  void CheckFinite(const Eigen::Vector3d& v, const std::string& what) const;
  RevoluteJointModel ToRevolute(const urdf::Joint& joint) const;
  std::vector<JointPtr> SortedChildJoints(const urdf::Link& link) const;
  LinkPtr ChildLink(const urdf::Joint& joint) const;

  /// Adds `link` (posed X_BodyLink in the body) and every link fixed to it to `body`. Moving joints are
  /// allowed only at the body's defining link (the caller validates those).
  void FoldFixed(const LinkPtr& link, const Eigen::Isometry3d& X_BodyLink, BodyModel* body,
                 LinkPoses* poses) const;
  void AddShapes(const urdf::Link& link, const Eigen::Isometry3d& X_BodyLink, BodyModel* body) const;
  /// One <collision> or <visual> geometry, posed in the body frame; meshes are read (assimp).
  mutable std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>>
      mesh_cache_;
  CollisionShape ReadShape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& link_name,
                           int index, const Eigen::Isometry3d& X_BodyLink, const std::string& element) const;
  std::string ResolveMesh(const std::string& filename, const std::string& element) const;
  /// The folder of each package a package:// URI named (empty: not found), found once per load.
  mutable std::map<std::string, fs::path> package_roots_;

  /// The moving (non-fixed) child joints of a body's defining link.
  std::vector<JointPtr> MovingChildJoints(const urdf::Link& link) const;
  /// The leaf of the chain of fixed joints that hangs from the passive link.
  LinkPtr BallLink(const LinkPtr& passive_link) const;

  urdf::ModelInterfaceSharedPtr model_;
  std::string source_;
  fs::path base_dir_;
  RobotLoadOptions options_;
  UrdfShapeCounts xml_counts_;  ///< <collision> and <visual> elements per link, as the XML has them.
};

void Loader::CheckSingleParents() const {
  // urdfdom accepts a link that is the child of two joints (the last joint by name wins): refuse it.
  std::map<std::string, std::vector<std::string>> parents_of;
  for (const auto& [name, joint] : model_->joints_) parents_of[joint->child_link_name].push_back(name);
  for (const auto& [link, joints] : parents_of) {
    if (joints.size() > 1) {
      Fail("link " + Q(link) + " is the child of several joints (" + QuotedList(joints) +
           "); closed loops must be cut, the ball joints written as frame pairs (see robots/README.md)");
    }
  }
}

Eigen::Isometry3d Loader::ToIsometry(const urdf::Pose& pose, const std::string& what) const {
  const Eigen::Vector3d p(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Vector4d q(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w);
  if (!p.allFinite() || !q.allFinite()) Fail(what + ": origin is not finite");
  if (q.norm() < 1e-9) Fail(what + ": origin rotation is degenerate");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Vector3d Loader::UnitAxis(const urdf::Joint& joint) const {
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!axis.allFinite()) Fail("joint " + Q(joint.name) + ": axis is not finite");
  // Scaled by its largest component first: the norm of (0, -1e200, 0) overflows, and Eigen's
  // normalized() would then return (0, 0, 0). After the scaling the norm is in [1, sqrt 3].
  const double largest = axis.cwiseAbs().maxCoeff();
  if (!(largest > 0)) Fail("joint " + Q(joint.name) + ": axis is zero");
  const Eigen::Vector3d scaled = axis / largest;
  if (largest * scaled.norm() < kZeroAxisNorm) Fail("joint " + Q(joint.name) + ": axis is zero");
  const Eigen::Vector3d unit = scaled / scaled.norm();
  if (!unit.allFinite() || std::abs(unit.norm() - 1) > 1e-12) {
    Fail("joint " + Q(joint.name) + ": axis " + Vec(axis) + " does not normalise");
  }
  return unit;
}

void Loader::CheckFinite(const Eigen::Vector3d& v, const std::string& what) const {
  if (!v.allFinite()) Fail(what + " is not finite");
}

RevoluteJointModel Loader::ToRevolute(const urdf::Joint& joint) const {
  RevoluteJointModel out;
  out.name = joint.name;
  out.X_ParentJoint = ToIsometry(joint.parent_to_joint_origin_transform, "joint " + Q(joint.name));
  out.axis_J = UnitAxis(joint);
  if (joint.limits && std::isfinite(joint.limits->velocity) && joint.limits->velocity > 0) {
    out.velocity_rad_s = joint.limits->velocity;
  }
  if (joint.type == urdf::Joint::REVOLUTE) {
    if (!joint.limits) Fail("joint " + Q(joint.name) + ": revolute joint has no <limit>");
    out.has_limits = true;
    out.lower_rad = joint.limits->lower;
    out.upper_rad = joint.limits->upper;
    if (!std::isfinite(out.lower_rad) || !std::isfinite(out.upper_rad)) {
      Fail("joint " + Q(joint.name) + ": limits are not finite");
    }
    if (out.lower_rad > out.upper_rad) {
      Fail("joint " + Q(joint.name) + ": lower limit " + Num(out.lower_rad) + " rad > upper limit " +
           Num(out.upper_rad) + " rad");
    }
  }
  return out;
}

std::vector<JointPtr> Loader::SortedChildJoints(const urdf::Link& link) const {
  std::vector<JointPtr> joints = link.child_joints;
  std::sort(joints.begin(), joints.end(),
            [](const JointPtr& a, const JointPtr& b) { return a->name < b->name; });
  return joints;
}

LinkPtr Loader::ChildLink(const urdf::Joint& joint) const {
  LinkPtr link;
  model_->getLink(joint.child_link_name, link);
  if (!link) Fail("joint " + Q(joint.name) + ": child link " + Q(joint.child_link_name) + " not found");
  return link;
}

std::vector<JointPtr> Loader::MovingChildJoints(const urdf::Link& link) const {
  std::vector<JointPtr> out;
  for (const JointPtr& j : SortedChildJoints(link)) {
    if (j->type != urdf::Joint::FIXED) out.push_back(j);
  }
  return out;
}

void Loader::FoldFixed(const LinkPtr& link, const Eigen::Isometry3d& X_BodyLink, BodyModel* body,
                       LinkPoses* poses) const {
  const bool is_body_link = body->link_names.empty();
  body->link_names.push_back(link->name);
  (*poses)[link->name] = X_BodyLink;
  AddShapes(*link, X_BodyLink, body);
  for (const JointPtr& j : SortedChildJoints(*link)) {
    if (j->type == urdf::Joint::FIXED) {
      const Eigen::Isometry3d X_LinkChild =
          ToIsometry(j->parent_to_joint_origin_transform, "joint " + Q(j->name));
      const Eigen::Isometry3d X_BodyChild = X_BodyLink * X_LinkChild;
      CheckFinite(X_BodyChild.translation(), "joint " + Q(j->name) + ": composed origin");
      FoldFixed(ChildLink(*j), X_BodyChild, body, poses);
    } else if (!is_body_link) {
      Fail("joint " + Q(j->name) + " has type " + TypeName(j->type) + " but its parent " + Q(link->name) +
           " is fixed to " + Q(body->name) + "; a 3-RRS has no other moving joints");
    }
  }
}

void Loader::AddShapes(const urdf::Link& link, const Eigen::Isometry3d& X_BodyLink, BodyModel* body) const {
  // Every shape the XML has, or none of the robot: urdfdom drops elements it cannot read.
  const auto count = [](const std::map<std::string, int>& counts, const std::string& name) {
    const auto it = counts.find(name);
    return it == counts.end() ? 0 : it->second;
  };
  for (const auto& [kind, counts, read] :
       {std::make_tuple("collision", &xml_counts_.collisions, link.collision_array.size()),
        std::make_tuple("visual", &xml_counts_.visuals, link.visual_array.size())}) {
    const int in_xml = count(*counts, link.name);
    if (static_cast<size_t>(in_xml) != read) {
      Fail("link " + Q(link.name) + ": urdfdom read " + std::to_string(read) + " of its " +
           std::to_string(in_xml) + " <" + kind + "> elements");
    }
  }
  for (size_t k = 0; k < link.collision_array.size(); ++k) {
    const urdf::CollisionSharedPtr& c = link.collision_array[k];
    const std::string element = "link " + Q(link.name) + " collision " + std::to_string(k);
    if (!c || !c->geometry) Fail(element + ": no geometry");
    body->shapes.push_back(
        ReadShape(*c->geometry, c->origin, link.name, static_cast<int>(k), X_BodyLink, element));
  }
  for (size_t k = 0; k < link.visual_array.size(); ++k) {
    const urdf::VisualSharedPtr& v = link.visual_array[k];
    const std::string element = "link " + Q(link.name) + " visual " + std::to_string(k);
    if (!v || !v->geometry) Fail(element + ": no geometry");
    body->visuals.push_back(
        ReadShape(*v->geometry, v->origin, link.name, static_cast<int>(k), X_BodyLink, element));
  }
}

CollisionShape Loader::ReadShape(const urdf::Geometry& g, const urdf::Pose& origin,
                                 const std::string& link_name, int index, const Eigen::Isometry3d& X_BodyLink,
                                 const std::string& element) const {
  CollisionShape s;
  s.link_name = link_name;
  s.index_in_link = index;
  s.X_BodyShape = X_BodyLink * ToIsometry(origin, element);
  CheckFinite(s.X_BodyShape.translation(), element + ": composed origin");
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      s.type = CollisionShape::Type::kBox;
      s.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (!s.box_size_m.allFinite() || (s.box_size_m.array() <= 0).any()) {
        Fail(element + ": box size must be positive, got " + Vec(s.box_size_m));
      }
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(g);
      s.type = CollisionShape::Type::kCylinder;
      s.radius_m = cyl.radius;
      s.length_m = cyl.length;
      if (!(s.radius_m > 0) || !(s.length_m > 0) || !std::isfinite(s.radius_m) ||
          !std::isfinite(s.length_m)) {
        Fail(element + ": cylinder radius and length must be positive, got " + Num(s.radius_m) + ", " +
             Num(s.length_m));
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sph = static_cast<const urdf::Sphere&>(g);
      s.type = CollisionShape::Type::kSphere;
      s.radius_m = sph.radius;
      if (!(s.radius_m > 0) || !std::isfinite(s.radius_m)) {
        Fail(element + ": sphere radius must be positive, got " + Num(s.radius_m));
      }
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      s.type = CollisionShape::Type::kMesh;
      s.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (!s.mesh_scale.allFinite() || (s.mesh_scale.array() == 0).any()) {
        Fail(element + ": mesh scale must be finite and non-zero, got " + Vec(s.mesh_scale));
      }
      CheckUtf8(mesh.filename, source_ + ": " + element + ": mesh filename");
      s.mesh_uri = mesh.filename;
      s.mesh_path = ResolveMesh(mesh.filename, element);
      // A file used by several elements (say <visual> and <collision>) at one scale is read once.
      auto& cached = mesh_cache_[{s.mesh_path, {s.mesh_scale.x(), s.mesh_scale.y(), s.mesh_scale.z()}}];
      try {
        if (!cached) {
          if (!options_.allow_large_meshes) CheckMeshLoadEstimate(s.mesh_path);
          cached = LoadTriangleMesh(s.mesh_path, s.mesh_scale, options_.mesh_reader);
        }
      } catch (const InputError& e) {
        Fail(element + ": " + e.what());
      }
      s.mesh = cached;
      break;
    }
    default: Fail(element + ": unknown geometry type");
  }
  return s;
}

std::string Loader::ResolveMesh(const std::string& filename, const std::string& element) const {
  // Rule (robots/README.md): package://NAME/REST resolves in the package NAME, found as ROS finds it
  // (FindRosPackage: the package.xml above the URDF, ROS_PACKAGE_PATH, a folder named NAME above it);
  // file:///abs and absolute paths are taken as they are; any other path is relative to the URDF's folder.
  if (filename.empty()) Fail(element + ": mesh filename is empty");
  fs::path base = fs::absolute(base_dir_).lexically_normal();
  if (base.filename().empty()) base = base.parent_path();  // "dir/" and "." name the folder itself
  const std::string kPackage = "package://", kFile = "file://";
  fs::path path;
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(kPackage.size());
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) {
      Fail(element + ": mesh " + Q(filename) + " is not of the form package://NAME/PATH");
    }
    const std::string package = rest.substr(0, slash);
    auto cached = package_roots_.find(package);
    if (cached == package_roots_.end()) {
      const char* ros_package_path = std::getenv("ROS_PACKAGE_PATH");
      cached = package_roots_
                   .emplace(package, FindRosPackage(package, base, ros_package_path ? ros_package_path : ""))
                   .first;
    }
    if (cached->second.empty()) {
      Fail(element + ": mesh " + Q(filename) + ": package " + Q(package) +
           " not found (no package.xml named it in the URDF's folder or above, nor in ROS_PACKAGE_PATH, "
           "and no folder of that name above the URDF)");
    }
    path = cached->second / rest.substr(slash + 1);
  } else if (filename.rfind(kFile, 0) == 0) {
    path = filename.substr(kFile.size());
    if (!path.is_absolute()) Fail(element + ": mesh " + Q(filename) + " is not an absolute file:// URI");
  } else if (fs::path(filename).is_absolute()) {
    path = filename;
  } else {
    path = base / filename;
  }
  path = path.lexically_normal();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const std::string named = element + ": mesh file " + Q(path.string()) + " (from " + Q(filename) + ")";
  if (status.type() == fs::file_type::not_found) Fail(named + " does not exist");
  if (ec) Fail(named + " cannot be read: " + ec.message());
  if (status.type() == fs::file_type::directory) Fail(named + " is a folder, not a mesh file");
  if (status.type() != fs::file_type::regular) {
    Fail(named + " is not a regular file (a device, FIFO or socket); a mesh must be a file");
  }
  return path.string();
}

LinkPtr Loader::BallLink(const LinkPtr& passive_link) const {
  std::vector<JointPtr> fixed;
  for (const JointPtr& j : SortedChildJoints(*passive_link)) {
    if (j->type == urdf::Joint::FIXED) fixed.push_back(j);
  }
  if (fixed.empty()) {
    Fail("passive link " + Q(passive_link->name) +
         " has no fixed child link to mark the ball centre (e.g. 'leg1_ball' in robots/README.md)");
  }
  if (fixed.size() > 1) {
    std::vector<std::string> names;
    for (const JointPtr& j : fixed) names.push_back(j->child_link_name);
    Fail("passive link " + Q(passive_link->name) + " has several fixed child links (" + QuotedList(names) +
         "); exactly one chain of fixed joints must lead to the ball centre");
  }
  LinkPtr link = ChildLink(*fixed.front());
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() > 1) {
      Fail("the ball-centre chain of passive link " + Q(passive_link->name) + " branches at link " +
           Q(link->name) + "; it must be a single chain of fixed joints");
    }
    link = ChildLink(*link->child_joints.front());
  }
  return link;
}

RobotModel Loader::Load() {
  CheckSingleParents();
  // Names end up in JSON (summary.json, state lines), which holds only UTF-8: refused here, not after the
  // computation. And the number of shapes, before any mesh is read.
  CheckUtf8(model_->getName(), source_ + ": robot name");
  std::size_t shapes = 0;
  for (const auto& [name, link] : model_->links_) {
    CheckUtf8(name, source_ + ": link name");
    if (link) shapes += link->collision_array.size();
  }
  for (const auto& [name, joint] : model_->joints_) CheckUtf8(name, source_ + ": joint name");
  if (shapes > static_cast<std::size_t>(kMaxCollisionShapes)) {
    Fail(std::to_string(shapes) + " collision elements, above the limit of " +
         std::to_string(kMaxCollisionShapes));
  }
  RobotModel robot;
  robot.name = model_->getName();
  robot.source_path = source_;

  const LinkPtr root = std::const_pointer_cast<urdf::Link>(model_->getRoot());
  if (!root) Fail("no root link");
  const std::string& base_name = root->name;

  // The base's moving joints: three legs and one floating platform.
  std::vector<JointPtr> active_joints, floating_joints;
  for (const JointPtr& j : MovingChildJoints(*root)) {
    if (IsRevolute(*j)) {
      active_joints.push_back(j);
    } else if (j->type == urdf::Joint::FLOATING) {
      floating_joints.push_back(j);
    } else {
      Fail("joint " + Q(j->name) + " has type " + TypeName(j->type) +
           "; a leg needs revolute or continuous joints");
    }
  }
  if (active_joints.size() != 3) {
    Fail("expected 3 legs (revolute joints from " + Q(base_name) + "), found " +
         std::to_string(active_joints.size()));
  }
  if (floating_joints.empty()) {
    Fail("no floating joint from " + Q(base_name) + " to free the platform (see robots/README.md)");
  }
  if (floating_joints.size() > 1) {
    std::vector<std::string> names;
    for (const JointPtr& j : floating_joints) names.push_back(j->name);
    Fail("several floating joints from " + Q(base_name) + " (" + QuotedList(names) +
         "); expected one, for the platform");
  }
  robot.platform_joint = floating_joints.front()->name;
  robot.X_B_PlatformJointOrigin = ToIsometry(floating_joints.front()->parent_to_joint_origin_transform,
                                             "joint " + Q(robot.platform_joint));

  // Bodies: the base, then per leg the active and passive bodies, then the platform.
  std::array<LinkPoses, kNumBodies> poses;
  {
    BodyModel& body = robot.bodies[static_cast<int>(BodyId::kBase)];
    body.name = base_name;
    FoldFixed(root, Eigen::Isometry3d::Identity(), &body, &poses[0]);
  }
  std::array<LinkPtr, 3> passive_links;
  for (int i = 0; i < 3; ++i) {
    const urdf::Joint& aj = *active_joints[i];
    LegModel& leg = robot.legs[i];
    leg.active = ToRevolute(aj);
    const LinkPtr active_link = ChildLink(aj);
    {
      BodyModel& body = robot.bodies[static_cast<int>(ActiveBody(i))];
      body.name = active_link->name;
      FoldFixed(active_link, Eigen::Isometry3d::Identity(), &body, &poses[static_cast<int>(ActiveBody(i))]);
    }
    std::vector<JointPtr> passive_joints;
    for (const JointPtr& j : MovingChildJoints(*active_link)) {
      if (!IsRevolute(*j)) {
        Fail("joint " + Q(j->name) + " has type " + TypeName(j->type) +
             "; a leg needs revolute or continuous joints");
      }
      passive_joints.push_back(j);
    }
    if (passive_joints.size() != 1) {
      std::vector<std::string> names;
      for (const JointPtr& j : passive_joints) names.push_back(j->name);
      Fail("active link " + Q(active_link->name) + " of joint " + Q(aj.name) + " has " +
           std::to_string(passive_joints.size()) + " revolute child joints" +
           (names.empty() ? std::string() : " (" + QuotedList(names) + ")") +
           "; expected exactly one, the passive joint");
    }
    const urdf::Joint& pj = *passive_joints.front();
    leg.passive = ToRevolute(pj);
    passive_links[i] = ChildLink(pj);
    {
      BodyModel& body = robot.bodies[static_cast<int>(PassiveBody(i))];
      body.name = passive_links[i]->name;
      FoldFixed(passive_links[i], Eigen::Isometry3d::Identity(), &body,
                &poses[static_cast<int>(PassiveBody(i))]);
      for (const JointPtr& j : MovingChildJoints(*passive_links[i])) {
        Fail("joint " + Q(j->name) + " has type " + TypeName(j->type) + " and hangs from passive link " +
             Q(passive_links[i]->name) + "; an RRS leg has two revolute joints and ends in a ball");
      }
    }
  }
  const LinkPtr platform_link = ChildLink(*floating_joints.front());
  {
    BodyModel& body = robot.bodies[static_cast<int>(BodyId::kPlatform)];
    body.name = platform_link->name;
    FoldFixed(platform_link, Eigen::Isometry3d::Identity(), &body,
              &poses[static_cast<int>(BodyId::kPlatform)]);
    for (const JointPtr& j : MovingChildJoints(*platform_link)) {
      Fail("joint " + Q(j->name) + " has type " + TypeName(j->type) + " and hangs from platform link " +
           Q(platform_link->name) + "; the platform carries only fixed frames");
    }
  }

  // Leg geometry, at zero joint values, in B.
  std::array<double, 3> b{}, l{}, r{}, height{};
  for (int i = 0; i < 3; ++i) {
    LegModel& leg = robot.legs[i];
    const std::string aq = "joint " + Q(leg.active.name);
    const std::string pq = "joint " + Q(leg.passive.name);
    const Eigen::Isometry3d X_BA = leg.active.X_ParentJoint * leg.passive.X_ParentJoint;
    const LinkPtr ball = BallLink(passive_links[i]);
    leg.ball_link = ball->name;
    leg.X_PassiveBall = poses[static_cast<int>(PassiveBody(i))].at(ball->name);
    const Eigen::Vector3d p_BoBi = leg.active.X_ParentJoint.translation();
    const Eigen::Vector3d p_BoAi = X_BA.translation();
    const Eigen::Vector3d p_BoPi = (X_BA * leg.X_PassiveBall).translation();
    CheckFinite(p_BoAi, pq + ": knee position");
    CheckFinite(p_BoPi, "link " + Q(ball->name) + ": ball position");

    b[i] = std::hypot(p_BoBi.x(), p_BoBi.y());
    if (!(b[i] > kLengthTolM)) Fail(aq + ": lies on the central axis (b = " + Num(b[i]) + ")");
    leg.SetAzimuth(Wrap2Pi(std::atan2(p_BoBi.y(), p_BoBi.x())));
    leg.p_BoBi_B = p_BoBi;
    height[i] = p_BoBi.z();
    const Eigen::Vector3d n = leg.normal_B();

    const Eigen::Vector3d axis_active_B = leg.active.X_ParentJoint.linear() * leg.active.axis_J;
    const Eigen::Vector3d axis_passive_B = X_BA.linear() * leg.passive.axis_J;
    if (axis_active_B.cross(n).norm() >= kAngleTolRad) {
      Fail(aq + ": axis " + Vec(axis_active_B) +
           " (in the base frame) is not parallel to the leg-plane normal " + Vec(n));
    }
    if (axis_passive_B.cross(n).norm() >= kAngleTolRad) {
      Fail(pq + ": axis " + Vec(axis_passive_B) +
           " (in the base frame, at zero) is not parallel to the leg-plane normal " + Vec(n));
    }
    const double knee_off = n.dot(p_BoAi), ball_off = n.dot(p_BoPi);
    if (std::abs(knee_off) >= kLengthTolM) {
      Fail(pq + ": knee is " + Num(knee_off) + " m off the plane of leg " + Q(leg.active.name));
    }
    if (std::abs(ball_off) >= kLengthTolM) {
      Fail("link " + Q(ball->name) + ": ball centre is " + Num(ball_off) + " m off the plane of leg " +
           Q(leg.active.name));
    }
    // The lengths from the translations in the links' own frames: equal to |BA| and |AP|, but free of
    // the rounding of the joint origins' rotations (a shipped URDF turns them by its home angles), so
    // that a slice on a reach boundary (z = r - l at a = b) is decided by the dimensions as written.
    l[i] = leg.passive.X_ParentJoint.translation().norm();
    r[i] = leg.X_PassiveBall.translation().norm();
    if (!(l[i] > kLengthTolM)) Fail(pq + ": knee coincides with the active joint (l = " + Num(l[i]) + ")");
    if (!(r[i] > kLengthTolM)) {
      Fail("link " + Q(ball->name) + ": ball centre coincides with the knee (r = " + Num(r[i]) + ")");
    }
  }

  // Azimuths 120 deg apart, as a set.
  {
    std::array<double, 3> psi{};
    for (int i = 0; i < 3; ++i) psi[i] = robot.legs[i].azimuth_rad();
    std::array<double, 3> s = psi;
    std::sort(s.begin(), s.end());
    const double gaps[3] = {s[1] - s[0], s[2] - s[1], 2 * kPi - (s[2] - s[0])};
    for (double g : gaps) {
      if (std::abs(g - 2 * kPi / 3) >= kAngleTolRad) {
        Fail("legs are not 120 deg apart (azimuths " + Deg(psi[0]) + ", " + Deg(psi[1]) + ", " + Deg(psi[2]) +
             " deg)");
      }
    }
  }
  auto check_equal = [&](const std::array<double, 3>& v, const std::string& what, const std::string& sym) {
    for (int i = 1; i < 3; ++i) {
      if (std::abs(v[i] - v[0]) >= kLengthTolM) {
        Fail(what + " differ: " + sym + " = " + Num(v[0]) + " (" + robot.legs[0].active.name + ") vs " +
             Num(v[i]) + " (" + robot.legs[i].active.name + ")");
      }
    }
    return (v[0] + v[1] + v[2]) / 3;
  };
  robot.base_radius_m = check_equal(b, "base radii", "b");
  robot.base_joint_height_m = check_equal(height, "active joint heights", "z");
  robot.active_length_m = check_equal(l, "leg lengths", "l");
  robot.passive_length_m = check_equal(r, "passive lengths", "r");

  // Platform sockets, paired with the legs by azimuth.
  std::array<double, 3> a{}, ball_height{};
  const LinkPoses& platform_poses = poses[static_cast<int>(BodyId::kPlatform)];
  for (int i = 0; i < 3; ++i) {
    LegModel& leg = robot.legs[i];
    std::vector<std::string> found;
    for (const auto& [name, X_PS] : platform_poses) {
      const Eigen::Vector3d p = X_PS.translation();
      const double radial = std::hypot(p.x(), p.y());
      if (!(radial > kLengthTolM)) continue;
      if (std::abs(WrapPi(std::atan2(p.y(), p.x()) - leg.azimuth_rad())) < kAngleTolRad)
        found.push_back(name);
    }
    if (found.empty()) {
      Fail("no platform socket for leg " + Q(leg.active.name) + ": expected a link fixed to " +
           Q(platform_link->name) + " at azimuth " + Deg(leg.azimuth_rad()) + " deg");
    }
    if (found.size() > 1) {
      Fail("several platform sockets for leg " + Q(leg.active.name) + " at azimuth " +
           Deg(leg.azimuth_rad()) + " deg (" + QuotedList(found) + "); expected exactly one");
    }
    leg.socket_link = found.front();
    leg.X_PlatformSocket = platform_poses.at(leg.socket_link);
    const Eigen::Vector3d p = leg.X_PlatformSocket.translation();
    a[i] = std::hypot(p.x(), p.y());
    ball_height[i] = p.z();
  }
  robot.platform_radius_m = check_equal(a, "platform radii", "a");
  robot.platform_ball_height_m = check_equal(ball_height, "socket heights", "z");
  // Dimensions SolvePose rounds within the proof's allowance (robot_model.h: kMaxDimensionRatio); the
  // element named is leg 1's of the larger term: its socket (a, h_p) or its active joint (b, h_b).
  if (const std::string excess = DimensionRatioExcess(robot); !excess.empty()) {
    const double socket = std::abs(robot.platform_radius_m) + std::abs(robot.platform_ball_height_m);
    const double active = std::abs(robot.base_radius_m) + std::abs(robot.base_joint_height_m);
    Fail((socket >= active ? "link " + Q(robot.legs[0].socket_link)
                           : "joint " + Q(robot.legs[0].active.name)) +
         ": " + excess);
  }

  // One robot (issue 31): the point kinematics and the cell enclosures use the averages above with each
  // leg's azimuth, normal and socket; the joint chain (link poses, ball cones, joint values) each leg's
  // transforms, and the enclosures turn the links about the leg-plane normal n exactly. Every leg
  // accepted above (within kLengthTolM and kAngleTolRad) is rewritten onto the symmetric robot of the
  // averages, its azimuth onto leg 0's 120-deg pattern (the parasitic motion's closed form needs it), its
  // axes onto +-n: the idealisation the loader already makes for the legs' planarity (robots/README.md).
  // A quantity within kRoundingKept of its symmetric value (the shipped robots', ~1e-15) is kept as
  // written, bit for bit.
  constexpr double kRoundingKept = 1e-14;
  CanonicaliseLegs(&robot, kRoundingKept);
  for (LegModel& leg : robot.legs) {
    const Eigen::Isometry3d X_BA = leg.active.X_ParentJoint * leg.passive.X_ParentJoint;
    const Eigen::Vector3d BA = X_BA.translation() - leg.p_BoBi_B;
    const Eigen::Vector3d AP = (X_BA * leg.X_PassiveBall).translation() - X_BA.translation();
    const Eigen::Vector3d u = leg.radial_B(), n = leg.normal_B();
    const Eigen::Vector3d axis_active_B = leg.active.X_ParentJoint.linear() * leg.active.axis_J;
    const Eigen::Vector3d axis_passive_B = X_BA.linear() * leg.passive.axis_J;
    // A rotation about +n takes u towards -Z, i.e. decreases theta.
    leg.theta_at_zero_rad = std::atan2(BA.z(), u.dot(BA));
    leg.theta_sign = axis_active_B.dot(n) > 0 ? -1.0 : 1.0;
    const double phi_at_zero = std::atan2(AP.z(), u.dot(AP));
    leg.phi_rel_at_zero_rad = WrapPi(phi_at_zero - leg.theta_at_zero_rad);
    leg.phi_rel_sign = axis_passive_B.dot(n) > 0 ? -1.0 : 1.0;
  }
  return robot;
}

}  // namespace

RobotModel LoadRobotModelFromString(const std::string& urdf_xml, const std::string& source_name,
                                    const std::string& base_dir, const RobotLoadOptions& options) {
  CheckXmlLimits(urdf_xml, source_name, kRobotXmlLimits);  // before TinyXML recurses into it
  urdf::ModelInterfaceSharedPtr model = ParseUrdf(urdf_xml, source_name);
  UrdfShapeCounts xml_counts = CheckUrdfSchema(urdf_xml, source_name);
  Loader loader(std::move(model), source_name, base_dir.empty() ? "." : base_dir, options,
                std::move(xml_counts));
  return loader.Load();
}

RobotModel LoadRobotModel(const std::string& urdf_path, const RobotLoadOptions& options) {
  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(urdf_path, ec)) in.open(urdf_path, std::ios::binary);
  if (!in.is_open() || !in) throw InputError(urdf_path + ": cannot read file");
  CheckFileSize(urdf_path, kRobotXmlLimits);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(urdf_path + ": cannot read file");
  fs::path dir = fs::path(urdf_path).parent_path();
  if (dir.empty()) dir = ".";
  return LoadRobotModelFromString(text.str(), urdf_path, dir.string(), options);
}

}  // namespace swz
