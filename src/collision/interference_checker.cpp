#include <fcl/fcl.h>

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
  const CollisionShape* shape = nullptr;
  double bounding_radius_m = 0;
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
      slot.X_B_Shape = X_B_Body[slot.body] * slot.shape->X_BodyShape;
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
      slot.shape = &shape;
      slot.bounding_radius_m = BoundingRadius(shape);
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
  const double sphere = SphereClearance(k);
  if (sphere >= wanted_m) return sphere;
  return std::max(sphere, SignedDistance(k) - kClearanceSlack_m);
}

PairVerdict InterferenceChecker::Check(int k) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  PairVerdict v;
  const bool boxes = a.shape->type == CollisionShape::Type::kBox && b.shape->type == CollisionShape::Type::kBox;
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
        a.X_B_Shape, 0.5 * a.shape->box_size_m, b.X_B_Shape, 0.5 * b.shape->box_size_m);
    v.triangle_checked = true;
    v.triangle_interferes = t.interferes();
    v.contained = t.a_inside_b || t.b_inside_a;
  }
  v.interferes = (v.fcl_checked && v.fcl_interferes) || (v.triangle_checked && v.triangle_interferes);
  return v;
}

}  // namespace swz
