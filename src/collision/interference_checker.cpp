#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>

#include "collision/tri_tri_intersect.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/triangle_mesh.h"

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

/// The mesh of a kMesh shape, refused unless it bounds a solid (the contract above).
const TriangleMesh& SolidMesh(const CollisionShape& s) {
  if (!s.mesh) throw InputError("link '" + s.link_name + "': mesh '" + s.mesh_path + "' was not loaded");
  if (!s.mesh->closed()) {
    throw InputError(s.mesh->source_path + ": mesh is not closed (" + s.mesh->closed_defect +
                     "); collision meshes must bound a solid (link '" + s.link_name + "')");
  }
  return *s.mesh;
}

/// Centre of the bounding sphere and capsule, in the shape frame: the origin for primitives, the centre
/// of the vertices' bounding box for meshes.
Eigen::Vector3d BoundingCentre_S(const CollisionShape& s) {
  if (s.type != CollisionShape::Type::kMesh) return Eigen::Vector3d::Zero();
  const TriangleMesh& mesh = SolidMesh(s);
  Eigen::Vector3d lo = mesh.vertices_S.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices_S) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 0.5 * (lo + hi);
}

/// Radius of the sphere about `centre_S` that contains the shape.
double BoundingRadius(const CollisionShape& s, const Eigen::Vector3d& centre_S) {
  switch (s.type) {
    case CollisionShape::Type::kBox: return 0.5 * s.box_size_m.norm();
    case CollisionShape::Type::kCylinder: return std::hypot(s.radius_m, 0.5 * s.length_m);
    case CollisionShape::Type::kSphere: return s.radius_m;
    case CollisionShape::Type::kMesh: {
      double r = 0;
      for (const Eigen::Vector3d& v : SolidMesh(s).vertices_S) r = std::max(r, (v - centre_S).norm());
      return r;
    }
  }
  return HUGE_VAL;
}

/// A capsule containing the shape: the segment centre +- half_length along `axis` (shape frame), and a
/// radius.
struct Capsule {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double half_length_m = 0;
  double radius_m = 0;
};

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& axis, double half_length) {
  const double t = std::clamp(p.dot(axis), -half_length, half_length);
  return (p - t * axis).norm();
}

/// The box of a mesh's vertices in its frame, about `centre_S` (half extents, m).
Eigen::Vector3d HullHalfExtents(const CollisionShape& s, const Eigen::Vector3d& centre_S) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : SolidMesh(s).vertices_S) half = half.cwiseMax((v - centre_S).cwiseAbs());
  return half;
}

Capsule BoundingCapsule(const CollisionShape& s, const Eigen::Vector3d& centre_S) {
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
    case CollisionShape::Type::kMesh: {
      // Along the longest side of the vertices' bounding box; the capsule is convex, so holding every
      // vertex it holds the mesh.
      const TriangleMesh& mesh = SolidMesh(s);
      const Eigen::Vector3d half = HullHalfExtents(s, centre_S);
      Eigen::Index longest = 0;
      half.maxCoeff(&longest);
      c.axis = Eigen::Vector3d::Unit(longest);
      c.half_length_m = half[longest];
      for (const Eigen::Vector3d& v : mesh.vertices_S) {
        c.radius_m = std::max(c.radius_m, PointSegmentDistance(v - centre_S, c.axis, c.half_length_m));
      }
      return c;
    }
  }
  return c;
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
    case CollisionShape::Type::kMesh: {
      const TriangleMesh& mesh = SolidMesh(s);
      if (mesh.convex) {
        // A solid to GJK/EPA, as the primitives are.
        auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(mesh.vertices_S);
        auto faces = std::make_shared<std::vector<int>>();
        for (const auto& f : mesh.triangles) {
          if (mesh.orientation > 0) {
            faces->insert(faces->end(), {3, f[0], f[1], f[2]});
          } else {
            faces->insert(faces->end(), {3, f[0], f[2], f[1]});
          }
        }
        return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(mesh.triangles.size()), faces);
      }
      auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(mesh.triangles.size());
      for (const auto& f : mesh.triangles) triangles.emplace_back(f[0], f[1], f[2]);
      bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh.vertices_S.size()));
      bvh->addSubModel(mesh.vertices_S, triangles);
      bvh->endModel();
      return bvh;
    }
  }
  return nullptr;
}

/// The shape's surface triangles in its frame, for the triangle test (boxes and meshes).
std::vector<collision::Triangle> SurfaceTriangles_S(const CollisionShape& s) {
  std::vector<collision::Triangle> out;
  if (s.type == CollisionShape::Type::kBox) {
    const auto box = collision::BoxSurfaceTriangles(Eigen::Isometry3d::Identity(), 0.5 * s.box_size_m);
    out.assign(box.begin(), box.end());
  } else if (s.type == CollisionShape::Type::kMesh) {
    const TriangleMesh& mesh = SolidMesh(s);
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) out.push_back(mesh.Corners(t));
  }
  return out;
}

/// Points on the shape's surface, one on each connected shell, in its frame: if two solids' surfaces do
/// not meet, one solid is inside the other iff one of these points of it lies inside the other.
std::vector<Eigen::Vector3d> ShellPoints_S(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::kBox: return {0.5 * s.box_size_m};
    case CollisionShape::Type::kCylinder: return {Eigen::Vector3d(s.radius_m, 0, 0.5 * s.length_m)};
    case CollisionShape::Type::kSphere: return {Eigen::Vector3d(s.radius_m, 0, 0)};
    case CollisionShape::Type::kMesh: {
      std::vector<Eigen::Vector3d> out;
      const TriangleMesh& mesh = SolidMesh(s);
      for (int v : mesh.shell_seed_vertices) out.push_back(mesh.vertices_S[v]);
      return out;
    }
  }
  return {};
}

/// Is p_S (shape frame) in the closed solid?
bool SolidContains(const CollisionShape& s, const Eigen::Vector3d& p_S) {
  switch (s.type) {
    case CollisionShape::Type::kBox: return (p_S.cwiseAbs().array() <= 0.5 * s.box_size_m.array()).all();
    case CollisionShape::Type::kCylinder:
      return std::hypot(p_S.x(), p_S.y()) <= s.radius_m && std::abs(p_S.z()) <= 0.5 * s.length_m;
    case CollisionShape::Type::kSphere: return p_S.norm() <= s.radius_m;
    case CollisionShape::Type::kMesh: return MeshContainsPoint(*s.mesh, p_S);
  }
  return false;
}

}  // namespace

void CheckCollisionGeometry(const RobotModel& model) {
  for (const BodyModel& body : model.bodies) {
    for (const CollisionShape& shape : body.shapes) {
      if (shape.type == CollisionShape::Type::kMesh) SolidMesh(shape);
    }
  }
}

namespace {

struct ShapeSlot {
  int body = 0;
  CollisionShape shape;  ///< A copy (meshes shared, immutable): the checker does not need the model.
  Eigen::Vector3d bounding_centre_S = Eigen::Vector3d::Zero();  ///< Of the sphere and the capsule.
  double bounding_radius_m = 0;
  Capsule capsule;
  std::vector<collision::Triangle> triangles_S;  ///< Surface, for the triangle test (boxes, meshes).
  std::vector<Eigen::Vector3d> shell_points_S;   ///< See ShellPoints_S.
  /// Meshes: the box of the vertices in the shape frame (centred at bounding_centre_S), as an FCL box:
  /// its distance to the other shape is a cheap lower bound on the mesh's.
  std::unique_ptr<fcl::CollisionObjectd> hull_box;
  std::unique_ptr<fcl::CollisionObjectd> object;
  Eigen::Isometry3d X_B_Shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_B_Centre = Eigen::Vector3d::Zero();  ///< bounding_centre_S in B.
  bool pose_stale = true;  ///< X_B_Shape not yet computed for the current body poses.
  bool fcl_stale = true;   ///< FCL transform and AABB not yet updated for the current poses.
  bool hull_stale = true;  ///< hull_box transform not yet updated.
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
      slot.p_B_Centre = slot.X_B_Shape * slot.bounding_centre_S;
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

  /// The shape for the cheap distance bound: a mesh's hull box, else the shape itself.
  fcl::CollisionObjectd& Hull(ShapeSlot& slot) {
    if (!slot.hull_box) return Fcl(slot);
    if (slot.hull_stale) {
      slot.hull_box->setTransform(slot.X_B_Shape.linear(), slot.p_B_Centre);
      slot.hull_box->computeAABB();
      slot.hull_stale = false;
    }
    return *slot.hull_box;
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
      slot.bounding_centre_S = BoundingCentre_S(shape);
      slot.bounding_radius_m = BoundingRadius(shape, slot.bounding_centre_S);
      slot.capsule = BoundingCapsule(shape, slot.bounding_centre_S);
      slot.triangles_S = SurfaceTriangles_S(shape);
      slot.shell_points_S = ShellPoints_S(shape);
      slot.object = std::make_unique<fcl::CollisionObjectd>(MakeGeometry(shape));
      if (shape.type == CollisionShape::Type::kMesh) {
        const Eigen::Vector3d size = 2 * HullHalfExtents(shape, slot.bounding_centre_S);
        slot.hull_box = std::make_unique<fcl::CollisionObjectd>(
            std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()));
      }
      reach = std::max(reach, (shape.X_BodyShape * slot.bounding_centre_S).norm() + slot.bounding_radius_m);
      impl_->slots.push_back(std::move(slot));
    }
    body_reach_m_[b] = reach;
  }
}

InterferenceChecker::~InterferenceChecker() = default;

void InterferenceChecker::SetBodyPoses(const std::array<Eigen::Isometry3d, kNumBodies>& X_B_Body) {
  impl_->X_B_Body = X_B_Body;
  for (ShapeSlot& slot : impl_->slots) slot.pose_stale = slot.fcl_stale = slot.hull_stale = true;
}

double InterferenceChecker::SphereClearance(int k) const {
  const ShapePair& p = pairs_[k];
  const ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  const ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  return (a.p_B_Centre - b.p_B_Centre).norm() - a.bounding_radius_m - b.bounding_radius_m;
}

double InterferenceChecker::BoundingClearance(int k) const {
  const ShapePair& p = pairs_[k];
  const ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  const ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  const double sphere = (a.p_B_Centre - b.p_B_Centre).norm() - a.bounding_radius_m - b.bounding_radius_m;
  const double capsule =
      SegmentDistance(a.p_B_Centre, a.X_B_Shape.linear() * (a.capsule.half_length_m * a.capsule.axis),
                      b.p_B_Centre, b.X_B_Shape.linear() * (b.capsule.half_length_m * b.capsule.axis)) -
      a.capsule.radius_m - b.capsule.radius_m;
  return std::max(sphere, capsule);
}

namespace {

/// A non-convex mesh: FCL sees only its surface (a BVH of triangles).
/// libccd GJK, iterated to 1e-9 m (FCL's default, 1e-6 m, leaves convex-mesh distances up to ~2e-6 m
/// too large, which would break the lower-bound contract).
fcl::DistanceRequestd DistanceRequest() {
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = 1e-9;
  return request;
}

bool IsSurfaceMesh(const ShapeSlot& s) {
  return s.shape.type == CollisionShape::Type::kMesh && !s.shape.mesh->convex;
}

/// With the surfaces apart: is one solid inside the other? (A shell point of one in the other.)
bool OneInsideOther(const ShapeSlot& a, const ShapeSlot& b) {
  auto some_point_inside = [](const ShapeSlot& inner, const ShapeSlot& outer) {
    for (const Eigen::Vector3d& p_S : inner.shell_points_S) {
      const Eigen::Vector3d p_B = inner.X_B_Shape * p_S;
      // Outside the bounding sphere of `outer`: outside it (the exact test, a winding number, is dearer).
      if ((p_B - outer.p_B_Centre).squaredNorm() > outer.bounding_radius_m * outer.bounding_radius_m)
        continue;
      if (SolidContains(outer.shape, outer.X_B_Shape.inverse() * p_B)) return true;
    }
    return false;
  };
  return some_point_inside(a, b) || some_point_inside(b, a);
}

}  // namespace

double InterferenceChecker::SignedDistance(int k) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  fcl::DistanceRequestd request = DistanceRequest();
  fcl::DistanceResultd result;
  if (!IsSurfaceMesh(a) && !IsSurfaceMesh(b)) {  // solids to GJK: primitives and convex meshes
    // Separation by GJK; when they meet, the depth from collide()'s contact (libccd MPR). Not FCL's
    // signed distance: its EPA can throw on nearly touching boxes ("The origin is outside of the
    // polytope") and then leaks its polytope.
    const double separation_m = fcl::distance(&impl_->Fcl(a), &impl_->Fcl(b), request, result);
    if (separation_m > 0) return separation_m;
    fcl::CollisionRequestd contact_request(1, true);
    fcl::CollisionResultd contact_result;
    if (fcl::collide(&impl_->Fcl(a), &impl_->Fcl(b), contact_request, contact_result) == 0) return 0;
    double depth_m = 0;
    for (size_t c = 0; c < contact_result.numContacts(); ++c) {
      depth_m = std::max(depth_m, contact_result.getContact(c).penetration_depth);
    }
    return -depth_m;
  }
  // A mesh is a surface to FCL: its distance is between surfaces, 0 when they meet, and positive also
  // when one solid holds the other. That case is caught here and given the negative sign (its magnitude,
  // the surfaces' distance, is then a lower bound on the penetration depth).
  const double surfaces_m = fcl::distance(&impl_->Fcl(a), &impl_->Fcl(b), request, result);
  if (surfaces_m <= 0) return 0;
  return OneInsideOther(a, b) ? -surfaces_m : surfaces_m;
}

double InterferenceChecker::ClearanceLowerBound(int k, double wanted_m) {
  double bound = BoundingClearance(k);
  if (bound >= wanted_m) return bound;
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  if (a.hull_box || b.hull_box) {
    // A mesh distance walks a BVH, or runs GJK over every vertex; the hull boxes' distance (GJK on
    // boxes) bounds it from below, cheaply.
    fcl::DistanceRequestd request = DistanceRequest();
    fcl::DistanceResultd result;
    const double hull_m = fcl::distance(&impl_->Hull(a), &impl_->Hull(b), request, result);
    bound = std::max(bound, hull_m - kClearanceSlack_m);
    if (bound >= wanted_m) return bound;
  }
  return std::max(bound, SignedDistance(k) - kClearanceSlack_m);
}

PairVerdict InterferenceChecker::Check(int k) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  PairVerdict v;
  const bool boxes = a.shape.type == CollisionShape::Type::kBox && b.shape.type == CollisionShape::Type::kBox;
  const bool has_mesh = IsSurfaceMesh(a) || IsSurfaceMesh(b);
  const bool triangulated = !a.triangles_S.empty() && !b.triangles_S.empty();  // boxes and meshes
  const bool use_triangles = triangulated && backend_ != CollisionBackend::kFcl;
  if (backend_ != CollisionBackend::kTriangle || !use_triangles) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&impl_->Fcl(a), &impl_->Fcl(b), request, result);
    v.fcl_checked = true;
    v.fcl_interferes = result.isCollision();
    // FCL tests a mesh's triangles only: a solid wholly inside another is found here.
    if (!v.fcl_interferes && has_mesh && BoundingClearance(k) <= 0 && OneInsideOther(a, b)) {
      v.fcl_interferes = v.contained = true;
    }
  }
  if (use_triangles && boxes) {
    const collision::BoxPairVerdict t = collision::BoxesInterfereByTriangles(
        a.X_B_Shape, 0.5 * a.shape.box_size_m, b.X_B_Shape, 0.5 * b.shape.box_size_m);
    v.triangle_checked = true;
    v.triangle_interferes = t.interferes();
    v.contained = t.a_inside_b || t.b_inside_a;
  } else if (use_triangles) {
    // The paper's test on the meshes' own triangles, after the bounding sphere / capsule pre-check;
    // then containment, which surfaces cannot show (a shell point of one solid inside the other).
    v.triangle_checked = true;
    if (BoundingClearance(k) <= 0) {
      if (collision::TriangleSetsIntersect(a.triangles_S, a.X_B_Shape, b.triangles_S, b.X_B_Shape)) {
        v.triangle_interferes = true;
      } else if (OneInsideOther(a, b)) {
        v.triangle_interferes = v.contained = true;
      }
    }
  }
  v.interferes = (v.fcl_checked && v.fcl_interferes) || (v.triangle_checked && v.triangle_interferes);
  return v;
}

}  // namespace swz
