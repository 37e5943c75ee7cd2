#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>

#include "collision/tri_tri_intersect.h"
#include "swz/error.h"
#include "swz/interference.h"

namespace swz {

const char* CollisionBackendName(CollisionBackend backend) {
  switch (backend) {
    case CollisionBackend::kFcl: return "fcl";
    case CollisionBackend::kTriangle: return "triangle";
    case CollisionBackend::kBoth: return "both";
  }
  return "unknown";
}

CollisionBackend ParseCollisionBackend(const std::string& text, const std::string& option) {
  if (text == "fcl") return CollisionBackend::kFcl;
  if (text == "triangle") return CollisionBackend::kTriangle;
  if (text == "both") return CollisionBackend::kBoth;
  throw InputError(option + ": unknown collision method '" + text + "' (expected fcl, triangle or both)");
}

namespace {

/// Radius of the sphere about the shape frame origin that contains the shape.
double BoundingRadius(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::kBox: return 0.5 * s.box_size_m.norm();
    case CollisionShape::Type::kCylinder: return std::hypot(s.radius_m, 0.5 * s.length_m);
    case CollisionShape::Type::kSphere: return s.radius_m;
    case CollisionShape::Type::kMesh: break;
  }
  throw InputError("link '" + s.link_name + "': mesh collision geometry is not supported yet");
}

/// A capsule containing the shape: the segment +-half_length along `axis` (shape frame) and a radius.
struct Capsule {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double half_length_m = 0;
  double radius_m = 0;
};

Capsule BoundingCapsule(const CollisionShape& s) {
  Capsule c;
  switch (s.type) {
    case CollisionShape::Type::kBox: {
      // Along the longest edge; every point of the box is within the other two half-edges' diagonal.
      Eigen::Index longest = 0;
      const Eigen::Vector3d half = 0.5 * s.box_size_m;
      half.maxCoeff(&longest);
      c.axis = Eigen::Vector3d::Unit(longest);
      c.half_length_m = half[longest];
      c.radius_m = std::sqrt(half.squaredNorm() - half[longest] * half[longest]);
      return c;
    }
    case CollisionShape::Type::kCylinder:
      c.axis = Eigen::Vector3d::UnitZ();
      c.half_length_m = 0.5 * s.length_m;
      c.radius_m = s.radius_m;
      return c;
    case CollisionShape::Type::kSphere: c.radius_m = s.radius_m; return c;
    case CollisionShape::Type::kMesh: break;
  }
  throw InputError("link '" + s.link_name + "': mesh collision geometry is not supported yet");
}

/// Distance between the segments p0 + s d0 and p1 + t d1, s, t in [-1, 1] (closest points, clamped).
double SegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& d0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& d1) {
  const Eigen::Vector3d w = p0 - p1;
  const double a = d0.squaredNorm(), b = d0.dot(d1), c = d1.squaredNorm(), d = d0.dot(w), e = d1.dot(w);
  auto clamp = [](double x) { return std::clamp(x, -1.0, 1.0); };
  double s = 0, t = 0;
  const double denominator = a * c - b * b;
  if (a <= 1e-300 && c <= 1e-300) return w.norm();
  if (a <= 1e-300) {
    t = clamp(e / c);
  } else if (c <= 1e-300) {
    s = clamp(-d / a);
  } else {
    s = denominator > 1e-12 * a * c ? clamp((b * e - c * d) / denominator) : 0.0;
    t = (b * s + e) / c;
    if (t < -1 || t > 1) {
      t = clamp(t);
      s = clamp((b * t - d) / a);
    }
  }
  return (w + s * d0 - t * d1).norm();
}

std::shared_ptr<fcl::CollisionGeometryd> MakeGeometry(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::kBox:
      return std::make_shared<fcl::Boxd>(s.box_size_m.x(), s.box_size_m.y(), s.box_size_m.z());
    case CollisionShape::Type::kCylinder: return std::make_shared<fcl::Cylinderd>(s.radius_m, s.length_m);
    case CollisionShape::Type::kSphere: return std::make_shared<fcl::Sphered>(s.radius_m);
    case CollisionShape::Type::kMesh: break;
  }
  throw InputError("link '" + s.link_name + "': mesh collision geometry is not supported yet");
}

struct ShapeSlot {
  int body = 0;
  CollisionShape shape;  ///< A copy: the checker does not depend on the model outliving it.
  double bounding_radius_m = 0;
  Capsule capsule;
  std::unique_ptr<fcl::CollisionObjectd> object;
  Eigen::Isometry3d X_B_Shape = Eigen::Isometry3d::Identity();
  bool pose_stale = true;  ///< X_B_Shape not yet computed for the current body poses.
  bool fcl_stale = true;   ///< FCL transform and AABB not yet updated for the current poses.
};

}  // namespace

struct InterferenceChecker::Impl {
  std::vector<ShapeSlot> slots;
  std::array<int, kNumBodies> first_slot{};  ///< Slot index of each body's first shape.
  std::array<Eigen::Isometry3d, kNumBodies> X_B_Body;

  /// The slot with its world pose up to date (computed on first use after SetBodyPoses).
  ShapeSlot& Slot(int body, int shape) {
    ShapeSlot& slot = slots[first_slot[body] + shape];
    if (slot.pose_stale) {
      slot.X_B_Shape = X_B_Body[slot.body] * slot.shape.X_BodyShape;
      slot.pose_stale = false;
    }
    return slot;
  }

  fcl::CollisionObjectd& Fcl(ShapeSlot& slot) {
    if (slot.fcl_stale) {
      // FCL caches each object's AABB: it must be recomputed after every move.
      slot.object->setTransform(slot.X_B_Shape.linear(), slot.X_B_Shape.translation());
      slot.object->computeAABB();
      slot.fcl_stale = false;
    }
    return *slot.object;
  }
};

InterferenceChecker::InterferenceChecker(const RobotModel& model, CollisionBackend backend)
    : impl_(std::make_unique<Impl>()), backend_(backend), pairs_(CollisionShapePairs(model)) {
  for (int b = 0; b < kNumBodies; ++b) {
    impl_->first_slot[b] = static_cast<int>(impl_->slots.size());
    double reach = 0;
    for (const CollisionShape& shape : model.bodies[b].shapes) {
      ShapeSlot slot;
      slot.body = b;
      slot.shape = shape;
      slot.bounding_radius_m = BoundingRadius(shape);
      slot.capsule = BoundingCapsule(shape);
      slot.object = std::make_unique<fcl::CollisionObjectd>(MakeGeometry(shape));
      reach = std::max(reach, shape.X_BodyShape.translation().norm() + slot.bounding_radius_m);
      impl_->slots.push_back(std::move(slot));
    }
    body_reach_m_[b] = reach;
  }
}

InterferenceChecker::~InterferenceChecker() = default;

void InterferenceChecker::SetBodyPoses(const std::array<Eigen::Isometry3d, kNumBodies>& X_B_Body) {
  impl_->X_B_Body = X_B_Body;
  for (ShapeSlot& slot : impl_->slots) slot.pose_stale = slot.fcl_stale = true;
}

double InterferenceChecker::SphereClearance(int k) const {
  const ShapePair& p = pairs_[k];
  const ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  const ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  return (a.X_B_Shape.translation() - b.X_B_Shape.translation()).norm() - a.bounding_radius_m -
         b.bounding_radius_m;
}

double InterferenceChecker::BoundingClearance(int k) const {
  const ShapePair& p = pairs_[k];
  const ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  const ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  const Eigen::Vector3d d = a.X_B_Shape.translation() - b.X_B_Shape.translation();
  const double sphere = d.norm() - a.bounding_radius_m - b.bounding_radius_m;
  const double capsule =
      SegmentDistance(a.X_B_Shape.translation(), a.X_B_Shape.linear() * (a.capsule.half_length_m * a.capsule.axis),
                      b.X_B_Shape.translation(), b.X_B_Shape.linear() * (b.capsule.half_length_m * b.capsule.axis)) -
      a.capsule.radius_m - b.capsule.radius_m;
  return std::max(sphere, capsule);
}

double InterferenceChecker::SignedDistance(int k) {
  const ShapePair& p = pairs_[k];
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  return fcl::distance(&impl_->Fcl(impl_->Slot(p.body_a, p.shape_a)),
                       &impl_->Fcl(impl_->Slot(p.body_b, p.shape_b)), request, result);
}

double InterferenceChecker::ClearanceLowerBound(int k, double wanted_m) {
  const double bound = BoundingClearance(k);
  if (bound >= wanted_m) return bound;
  return std::max(bound, SignedDistance(k) - kClearanceSlack_m);
}

PairVerdict InterferenceChecker::Check(int k) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  PairVerdict v;
  const bool boxes = a.shape.type == CollisionShape::Type::kBox && b.shape.type == CollisionShape::Type::kBox;
  const bool use_triangles = boxes && backend_ != CollisionBackend::kFcl;
  if (backend_ != CollisionBackend::kTriangle || !use_triangles) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&impl_->Fcl(a), &impl_->Fcl(b), request, result);
    v.fcl_checked = true;
    v.fcl_interferes = result.isCollision();
  }
  if (use_triangles) {
    const collision::BoxPairVerdict t = collision::BoxesInterfereByTriangles(
        a.X_B_Shape, 0.5 * a.shape.box_size_m, b.X_B_Shape, 0.5 * b.shape.box_size_m);
    v.triangle_checked = true;
    v.triangle_interferes = t.interferes();
    v.contained = t.a_inside_b || t.b_inside_a;
  }
  v.interferes = (v.fcl_checked && v.fcl_interferes) || (v.triangle_checked && v.triangle_interferes);
  return v;
}

}  // namespace swz
