// SPDX-License-Identifier: BSD-3-Clause
#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>

#include "collision/convex_separation.h"
#include "collision/gjk_direction.h"
#include "collision/tri_tri_intersect.h"
#include "swz/collision_pairs.h"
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
  // A closed mesh encloses a volume (MakeTriangleMesh), so its vertices span 3-D and have a hull.
  if (s.mesh->hull_triangles.empty()) throw InputError(s.mesh->source_path + ": mesh has no convex hull");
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

/// A lower bound on the distance between the segments p0 + s d0 and p1 + t d1, s, t in [-1, 1]: the gap
/// between their endpoints along the direction of their closest points (ClosestSegmentPoints,
/// convex_separation.h), a bound for any direction; 0 when the closest points coincide.
double SegmentGap(const Eigen::Vector3d& p0, const Eigen::Vector3d& d0, const Eigen::Vector3d& p1,
                  const Eigen::Vector3d& d1) {
  Eigen::Vector3d c0, c1;
  collision::ClosestSegmentPoints(p0 - d0, p0 + d0, p1 - d1, p1 + d1, &c0, &c1);
  const Eigen::Vector3d between = c0 - c1;  // from segment 1's point to segment 0's
  const double length = between.norm();
  if (!(length > 0)) return 0;
  const Eigen::Vector3d n = between / length;  // from segment 1 towards segment 0
  const double min_0 = n.dot(p0) - std::abs(n.dot(d0)), max_1 = n.dot(p1) + std::abs(n.dot(d1));
  return min_0 - max_1;
}

/// The convex hull of a closed mesh as an fcl::Convex (hull triangles face outwards), for GJK.
/// Precondition: SolidMesh accepted the mesh (it has a hull).
std::shared_ptr<fcl::CollisionGeometryd> MakeHullGeometry(const TriangleMesh& mesh) {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(mesh.hull_vertices_S);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& f : mesh.hull_triangles) faces->insert(faces->end(), {3, f[0], f[1], f[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(mesh.hull_triangles.size()), faces);
}

/// A closed mesh to FCL: a convex one as its hull (MakeHullGeometry: a solid to GJK/EPA, as the primitives
/// are, from fewer vertices), any other as a BVH of its triangles.
std::shared_ptr<fcl::CollisionGeometryd> MakeMeshGeometry(const TriangleMesh& mesh) {
  if (mesh.convex) return MakeHullGeometry(mesh);
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) triangles.emplace_back(f[0], f[1], f[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh.vertices_S.size()));
  bvh->addSubModel(mesh.vertices_S, triangles);
  bvh->endModel();
  return bvh;
}

/// `make(*mesh)`, made once per mesh for the whole process and shared by every shape and every checker
/// (one per worker thread) that uses the mesh, for as long as one holds it (readers only). One cache per
/// type T; thread-safe.
template <typename T, typename Make>
std::shared_ptr<T> SharedPerMesh(const std::shared_ptr<const TriangleMesh>& mesh, Make make) {
  using MeshKey = std::weak_ptr<const TriangleMesh>;
  static std::mutex mutex;
  static std::map<MeshKey, std::weak_ptr<T>, std::owner_less<MeshKey>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end();)
    it = it->first.expired() ? cache.erase(it) : std::next(it);
  std::weak_ptr<T>& entry = cache[MeshKey(mesh)];
  std::shared_ptr<T> value = entry.lock();
  if (!value) {
    value = make(*mesh);
    entry = value;
  }
  return value;
}

/// MakeMeshGeometry of `mesh`, one per mesh for the whole process, made on the first FCL query that
/// needs it. Building an fcl::Convex checks its topology and collects each vertex's neighbours, a BVH
/// fits two bounding volumes per triangle: seconds, and hundreds of bytes a triangle, for a part of 10^6
/// triangles.
std::shared_ptr<fcl::CollisionGeometryd> SharedMeshGeometry(const std::shared_ptr<const TriangleMesh>& mesh) {
  return SharedPerMesh<fcl::CollisionGeometryd>(mesh, MakeMeshGeometry);
}

std::shared_ptr<fcl::CollisionGeometryd> MakeGeometry(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::kBox:
      return std::make_shared<fcl::Boxd>(s.box_size_m.x(), s.box_size_m.y(), s.box_size_m.z());
    case CollisionShape::Type::kCylinder: return std::make_shared<fcl::Cylinderd>(s.radius_m, s.length_m);
    case CollisionShape::Type::kSphere: return std::make_shared<fcl::Sphered>(s.radius_m);
    case CollisionShape::Type::kMesh:
      SolidMesh(s);  // refuses a mesh that bounds no solid
      return SharedMeshGeometry(s.mesh);
  }
  return nullptr;
}

/// Does the shape have a surface of triangles (boxes and meshes; SurfaceTriangles_S)?
bool Triangulated(const CollisionShape& s) {
  return s.type == CollisionShape::Type::kBox || s.type == CollisionShape::Type::kMesh;
}

/// The shape's surface triangles in its frame, for the triangle test and the surfaces' bound (boxes and
/// meshes; empty for the others). A mesh's are made once per mesh (SharedPerMesh): 72 bytes a triangle.
std::shared_ptr<const std::vector<collision::Triangle>> SurfaceTriangles_S(const CollisionShape& s) {
  if (s.type == CollisionShape::Type::kMesh) {
    SolidMesh(s);
    return SharedPerMesh<const std::vector<collision::Triangle>>(s.mesh, [](const TriangleMesh& mesh) {
      auto out = std::make_shared<std::vector<collision::Triangle>>();
      out->reserve(mesh.triangles.size());
      for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) out->push_back(mesh.Corners(t));
      return out;
    });
  }
  auto out = std::make_shared<std::vector<collision::Triangle>>();
  if (s.type == CollisionShape::Type::kBox) {
    const auto box = collision::BoxSurfaceTriangles(Eigen::Isometry3d::Identity(), 0.5 * s.box_size_m);
    out->assign(box.begin(), box.end());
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
  CheckShapePairCount(model);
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
  Eigen::Vector3d bounding_centre_S = Eigen::Vector3d::Zero();  ///< Of the sphere, capsule and box.
  double bounding_radius_m = 0;
  Capsule capsule;
  /// Half extents (m) of a box about bounding_centre_S, along S's axes, that holds the shape (the box
  /// itself for a box; a mesh's vertices' box; a cylinder's or sphere's box): for the SAT bound.
  Eigen::Vector3d box_half_m = Eigen::Vector3d::Zero();
  bool triangulated = false;  ///< Has a surface of triangles (Triangulated).
  /// The surface (SurfaceTriangles_S), made on first use: the triangle test and the surfaces' bound.
  std::shared_ptr<const std::vector<collision::Triangle>> triangles_S;
  std::vector<Eigen::Vector3d> shell_points_S;    ///< See ShellPoints_S.
  std::vector<Eigen::Vector3d> hull_points_Body;  ///< See InterferenceChecker::HullPoints_Body.
  std::unique_ptr<fcl::CollisionObjectd> object;  ///< Made on the first FCL query (Impl::Fcl).
  Eigen::Isometry3d X_B_Shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_B_Centre = Eigen::Vector3d::Zero();  ///< bounding_centre_S in B.
  std::vector<collision::Triangle> triangles_B;          ///< triangles_S placed in B, when used.
  bool pose_stale = true;       ///< X_B_Shape not yet computed for the current body poses.
  bool fcl_stale = true;        ///< FCL transform and AABB not yet updated for the current poses.
  bool triangles_stale = true;  ///< triangles_B not yet computed for the current poses.
};

/// Box half extents about `centre_S` holding the shape (see ShapeSlot::box_half_m).
Eigen::Vector3d HoldingBoxHalfExtents(const CollisionShape& s, const Eigen::Vector3d& centre_S) {
  switch (s.type) {
    case CollisionShape::Type::kBox: return 0.5 * s.box_size_m;
    case CollisionShape::Type::kCylinder: return {s.radius_m, s.radius_m, 0.5 * s.length_m};
    case CollisionShape::Type::kSphere: return Eigen::Vector3d::Constant(s.radius_m);
    case CollisionShape::Type::kMesh: return HullHalfExtents(s, centre_S);
  }
  return Eigen::Vector3d::Constant(HUGE_VAL);
}

/// What the current poses have computed of one pair (FCL's distance and the surfaces' bound are dear).
struct PairScratch {
  unsigned long long fcl_epoch = 0;  ///< SetBodyPoses epoch of the fcl_ values; 0: never computed.
  double fcl_distance_m = 0;         ///< fcl::distance(), as FCL gives it (negative when it finds contact).
  Eigen::Vector3d fcl_p_a_B = Eigen::Vector3d::Zero(),
                  fcl_p_b_B = Eigen::Vector3d::Zero();  ///< Its nearest points.
  /// The last unit direction (in B) of the support-gap stage, from a's nearest point towards b's; zero
  /// when none since ForgetWarmStarts.
  Eigen::Vector3d warm_direction_B = Eigen::Vector3d::Zero();
  unsigned long long warm_epoch = 0;      ///< SetBodyPoses epoch at which GJK last gave warm_direction_B.
  unsigned long long surfaces_epoch = 0;  ///< Epoch of surfaces_m.
  double surfaces_m = 0;                  ///< SurfaceSeparationBound; -HUGE_VAL when it bounds nothing.
  double surfaces_cap_m = 0;  ///< The cap it was computed with (surfaces_m = min(cap, the bound)).
};

}  // namespace

struct InterferenceChecker::Impl {
  std::vector<ShapeSlot> slots;
  std::array<int, kNumBodies> first_slot{};  ///< Slot index of each body's first shape.
  std::array<Eigen::Isometry3d, kNumBodies> X_B_Body;
  std::vector<PairScratch> scratch;  ///< Per pair.
  unsigned long long epoch = 1;      ///< Incremented by SetBodyPoses.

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
    if (!slot.object) {
      slot.object = std::make_unique<fcl::CollisionObjectd>(MakeGeometry(slot.shape));
      slot.fcl_stale = true;
    }
    if (slot.fcl_stale) {
      // FCL caches each object's AABB: it must be recomputed after every move.
      slot.object->setTransform(slot.X_B_Shape.linear(), slot.X_B_Shape.translation());
      slot.object->computeAABB();
      slot.fcl_stale = false;
    }
    return *slot.object;
  }

  const std::vector<collision::Triangle>& TrianglesB(ShapeSlot& slot) {
    if (slot.triangles_stale) {
      if (!slot.triangles_S) slot.triangles_S = SurfaceTriangles_S(slot.shape);
      const std::vector<collision::Triangle>& triangles_S = *slot.triangles_S;
      slot.triangles_B.resize(triangles_S.size());
      for (size_t t = 0; t < triangles_S.size(); ++t) {
        for (int c = 0; c < 3; ++c) slot.triangles_B[t][c] = slot.X_B_Shape * triangles_S[t][c];
      }
      slot.triangles_stale = false;
    }
    return slot.triangles_B;
  }

  /// FCL's distance of pair k and its nearest points, computed once per poses.
  const PairScratch& FclDistance(int k, ShapeSlot& a, ShapeSlot& b);

  /// The surfaces' bound of pair k (both triangulated), capped at `cap_m` (see
  /// TriangleSetsSeparationLowerBound); -HUGE_VAL when one solid holds the other. Cached per poses.
  double SurfaceSeparationBound(int k, ShapeSlot& a, ShapeSlot& b, double cap_m);
};

namespace {

/// The shape's holding box, placed (for the SAT bound).
collision::OrientedBox HoldingBox(const ShapeSlot& s) {
  collision::OrientedBox box;
  box.centre_W = s.p_B_Centre;
  box.axes_W = s.X_B_Shape.linear();
  box.half_m = s.box_half_m;
  return box;
}

/// The shape by its support function, placed: a box, a mesh's vertices, a cylinder or a sphere.
collision::SupportShape PlacedSupport(const ShapeSlot& s) {
  collision::SupportShape support;
  support.X_WS = s.X_B_Shape;
  switch (s.shape.type) {
    case CollisionShape::Type::kBox:
      support.kind = collision::SupportShape::Kind::kBox;
      support.box = HoldingBox(s);
      break;
    case CollisionShape::Type::kMesh:
      support.kind = collision::SupportShape::Kind::kPoints;
      support.points_S = &s.shape.mesh->hull_vertices_S;  // never empty (SolidMesh)
      break;
    case CollisionShape::Type::kCylinder:
      support.kind = collision::SupportShape::Kind::kCylinder;
      support.radius_m = s.shape.radius_m;
      support.half_length_m = 0.5 * s.shape.length_m;
      break;
    case CollisionShape::Type::kSphere:
      support.kind = collision::SupportShape::Kind::kSphere;
      support.radius_m = s.shape.radius_m;
      break;
  }
  return support;
}

/// Points in the body frame whose hull holds the shape: a mesh's hull vertices, else the corners of the
/// box that holds it (about centre_S, half extents half_m, along the shape's axes).
std::vector<Eigen::Vector3d> HoldingPoints_Body(const CollisionShape& shape, const Eigen::Vector3d& centre_S,
                                                const Eigen::Vector3d& half_m) {
  std::vector<Eigen::Vector3d> points;
  if (shape.type == CollisionShape::Type::kMesh) {
    for (const Eigen::Vector3d& v : shape.mesh->hull_vertices_S) points.push_back(shape.X_BodyShape * v);
    return points;
  }
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                               (corner & 4) ? 1.0 : -1.0);
    points.push_back(shape.X_BodyShape * (centre_S + sign.cwiseProduct(half_m)));
  }
  return points;
}

}  // namespace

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
      slot.box_half_m = HoldingBoxHalfExtents(shape, slot.bounding_centre_S);
      slot.triangulated = Triangulated(shape);
      slot.shell_points_S = ShellPoints_S(shape);
      if (shape.type == CollisionShape::Type::kMesh) SolidMesh(shape);  // refused now, not at a query
      slot.hull_points_Body = HoldingPoints_Body(shape, slot.bounding_centre_S, slot.box_half_m);
      reach = std::max(reach, (shape.X_BodyShape * slot.bounding_centre_S).norm() + slot.bounding_radius_m);
      impl_->slots.push_back(std::move(slot));
    }
    body_reach_m_[b] = reach;
  }
  impl_->scratch.resize(pairs_.size());
}

InterferenceChecker::~InterferenceChecker() = default;

void InterferenceChecker::SetBodyPoses(const std::array<Eigen::Isometry3d, kNumBodies>& X_B_Body) {
  impl_->X_B_Body = X_B_Body;
  ++impl_->epoch;
  for (ShapeSlot& slot : impl_->slots) slot.pose_stale = slot.fcl_stale = slot.triangles_stale = true;
}

void InterferenceChecker::ForgetWarmStarts() {
  for (PairScratch& s : impl_->scratch) {
    s.warm_direction_B = Eigen::Vector3d::Zero();
    s.warm_epoch = 0;
  }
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
      SegmentGap(a.p_B_Centre, a.X_B_Shape.linear() * (a.capsule.half_length_m * a.capsule.axis),
                 b.p_B_Centre, b.X_B_Shape.linear() * (b.capsule.half_length_m * b.capsule.axis)) -
      a.capsule.radius_m - b.capsule.radius_m;
  return std::max(sphere, capsule);
}

namespace {

/// FCL's distance query: libccd GJK, iterated to 1e-9 m (FCL's default, 1e-6 m, leaves convex-mesh
/// distances up to ~2e-6 m too large), with the nearest points (in the world frame, here B), whose
/// direction the support gap uses.
fcl::DistanceRequestd DistanceRequest() {
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = 1e-9;
  request.enable_nearest_points = true;
  return request;
}

/// A non-convex mesh: FCL sees only its surface (a BVH of triangles).
bool IsSurfaceMesh(const ShapeSlot& s) {
  return s.shape.type == CollisionShape::Type::kMesh && !s.shape.mesh->convex;
}

bool IsBox(const ShapeSlot& s) {
  return s.shape.type == CollisionShape::Type::kBox;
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

const PairScratch& InterferenceChecker::Impl::FclDistance(int k, ShapeSlot& a, ShapeSlot& b) {
  PairScratch& s = scratch[k];
  if (s.fcl_epoch != epoch) {
    fcl::DistanceResultd result;
    s.fcl_distance_m = fcl::distance(&Fcl(a), &Fcl(b), DistanceRequest(), result);
    s.fcl_p_a_B = result.nearest_points[0];
    s.fcl_p_b_B = result.nearest_points[1];
    s.fcl_epoch = epoch;
  }
  return s;
}

double InterferenceChecker::Impl::SurfaceSeparationBound(int k, ShapeSlot& a, ShapeSlot& b, double cap_m) {
  PairScratch& s = scratch[k];
  // A cached min(cap', bound) answers any cap <= cap', and any cap at all when below cap'.
  const bool cached =
      s.surfaces_epoch == epoch && (cap_m <= s.surfaces_cap_m || s.surfaces_m < s.surfaces_cap_m);
  if (!cached) {
    s.surfaces_m = collision::TriangleSetsSeparationLowerBound(TrianglesB(a), TrianglesB(b), cap_m);
    s.surfaces_cap_m = cap_m;
    // Surfaces apart bound the solids' distance unless one solid holds the other.
    if (s.surfaces_m > 0 && OneInsideOther(a, b)) s.surfaces_m = -HUGE_VAL;
    s.surfaces_epoch = epoch;
  }
  return std::min(s.surfaces_m, cap_m);
}

double InterferenceChecker::FclSignedDistance(int k) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  const double distance_m = impl_->FclDistance(k, a, b).fcl_distance_m;
  if (!IsSurfaceMesh(a) && !IsSurfaceMesh(b)) {  // solids to GJK: primitives and convex meshes
    // Separation by GJK; when they meet, the depth from collide()'s contact (box-box: boxBoxIntersect;
    // others: libccd MPR). Not FCL's signed distance: its EPA can throw on nearly touching boxes ("The
    // origin is outside of the polytope") and then leaks its polytope.
    if (distance_m > 0) return distance_m;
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
  if (distance_m <= 0) return 0;
  return OneInsideOther(a, b) ? -distance_m : distance_m;
}

PairDistances InterferenceChecker::Distances(int k) {
  PairDistances d;
  const double fcl_m = FclSignedDistance(k);
  d.fcl_distance_m = fcl_m > 0 ? fcl_m : 0.0;
  d.fcl_contact_depth_m = fcl_m < 0 ? -fcl_m : 0.0;
  const ShapePair& p = pairs_[k];
  const ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  const ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  if (IsBox(a) && IsBox(b)) {
    d.penetration_depth_m = std::max(0.0, -collision::BoxSatSeparation(HoldingBox(a), HoldingBox(b)).gap_m);
  }
  return d;
}

const std::vector<Eigen::Vector3d>& InterferenceChecker::HullPoints_Body(int body, int shape) const {
  return impl_->slots[impl_->first_slot[body] + shape].hull_points_Body;
}

Eigen::Vector3d InterferenceChecker::NearestDirection_B(int k) {
  const ShapePair& p = pairs_[k];
  const ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  const ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  PairScratch& scratch = impl_->scratch[k];
  // The support-gap stage's direction at these poses, when it ran (GJK to the same tolerance).
  if (scratch.warm_epoch == impl_->epoch) return scratch.warm_direction_B;
  const collision::GjkDirection nearest =
      collision::NearestDirection(PlacedSupport(a), PlacedSupport(b), scratch.warm_direction_B);
  if (nearest.n_W != Eigen::Vector3d::Zero()) {
    scratch.warm_direction_B = nearest.n_W;
    scratch.warm_epoch = impl_->epoch;
  }
  return nearest.n_W;
}

double InterferenceChecker::ClearanceLowerBound(int k, double wanted_m) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  // Each stage is a lower bound on the separation but for rounding, allowed for once here.
  const double scale_m = a.p_B_Centre.cwiseAbs().maxCoeff() + b.p_B_Centre.cwiseAbs().maxCoeff() +
                         a.bounding_radius_m + b.bounding_radius_m;
  const double offset_m = kContactTolerance_m + collision::RoundingAllowance_m(scale_m);
  const double target_m = wanted_m + offset_m;  // stop once the clearance exceeds wanted_m
  // 1. Bounding spheres (most pairs end here), then capsules.
  double bound_m = SphereClearance(k);
  if (bound_m > target_m) return bound_m - offset_m;
  bound_m = BoundingClearance(k);
  if (bound_m > target_m) return bound_m - offset_m;
  // 2. Two boxes (a box itself; the holding box of any other shape): the 15 separating axes, and the
  // direction from the nearest vertex. Tight (to rounding) for two boxes: FCL is not asked.
  if (IsBox(a) && IsBox(b)) {
    bound_m = std::max(bound_m, collision::BoxDistanceLowerBound(HoldingBox(a), HoldingBox(b), target_m));
    return bound_m - offset_m;
  }
  // 3. The support gap along the direction of the nearest points of the two convex solids (GJK on their
  // support functions, warm-started from this pair's last direction; a non-convex mesh counts here as
  // its hull, which holds it: a bound still, loose in its recesses). Tight for convex solids but for
  // GJK's tolerance; FCL is not asked (FCL #508, and its cost).
  PairScratch& scratch = impl_->scratch[k];
  const collision::SupportShape support_a = PlacedSupport(a), support_b = PlacedSupport(b);
  const collision::GjkDirection nearest =
      collision::NearestDirection(support_a, support_b, scratch.warm_direction_B, target_m);
  if (nearest.n_W != Eigen::Vector3d::Zero()) {
    scratch.warm_direction_B = nearest.n_W;
    scratch.warm_epoch = impl_->epoch;
    bound_m = std::max(bound_m, collision::SupportGap(support_a, support_b, nearest.n_W));
  }
  if (bound_m > target_m) return bound_m - offset_m;
  const bool triangulated = a.triangulated && b.triangulated;  // boxes and meshes
  const bool both_convex = !IsSurfaceMesh(a) && !IsSurfaceMesh(b);
  // The surfaces' bound below settles contact. For convex solids the gap above is tight anyway (FCL's
  // direction can be off by enough to leave a pair just apart below the tolerance, no more); for a
  // non-convex mesh the hull's gap is loose, but the surfaces' bound costs up to ~1 ms a pair (the
  // I-section's long triangles defeat the sphere pruning), so a search takes the loose bound and a
  // report (wanted_m infinite: swz pose) the tight one.
  const bool tighten = !both_convex && !std::isfinite(wanted_m);
  if (!triangulated || (!tighten && bound_m > offset_m)) return bound_m - offset_m;
  // 4. The surfaces' bound, with containment ruled out: the tight bound of a non-convex mesh. Capped at
  // what is wanted (but above the offset, so that it can prove a pair free) and at FCL's distance plus
  // 1 um: any cap keeps it a bound (convex_separation.h), and it prunes the triangle pairs to those
  // whose spheres come that close.
  const PairScratch& fcl = impl_->FclDistance(k, a, b);
  const double cap_m = std::min(std::max(target_m, 2 * offset_m), std::max(fcl.fcl_distance_m, 0.0) + 1e-6);
  bound_m = std::max(bound_m, impl_->SurfaceSeparationBound(k, a, b, cap_m));
  return bound_m - offset_m;
}

PairVerdict InterferenceChecker::Check(int k, CollisionBackend backend) {
  const ShapePair& p = pairs_[k];
  ShapeSlot& a = impl_->Slot(p.body_a, p.shape_a);
  ShapeSlot& b = impl_->Slot(p.body_b, p.shape_b);
  PairVerdict v;
  const bool boxes = IsBox(a) && IsBox(b);
  const bool has_mesh = IsSurfaceMesh(a) || IsSurfaceMesh(b);
  const bool triangulated = a.triangulated && b.triangulated;  // boxes and meshes
  const bool use_triangles = triangulated && backend != CollisionBackend::kFcl;
  if (backend != CollisionBackend::kTriangle || !use_triangles) {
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
      if (collision::PlacedTriangleSetsIntersect(impl_->TrianglesB(a), impl_->TrianglesB(b))) {
        v.triangle_interferes = true;
      } else if (OneInsideOther(a, b)) {
        v.triangle_interferes = v.contained = true;
      }
    }
  }
  // The contact policy: apart by at most kContactTolerance_m (as far as the proven bound can tell)
  // interferes, whichever test ran. So the backends agree at contact, whatever the rounding. (A pair a
  // test finds interfering has a bound <= 0 anyway: no need to ask.)
  const bool some_test_free =
      (v.fcl_checked && !v.fcl_interferes) || (v.triangle_checked && !v.triangle_interferes);
  if (some_test_free && ClearanceLowerBound(k, 0) <= 0) {
    v.fcl_interferes = v.fcl_checked;
    v.triangle_interferes = v.triangle_checked;
  }
  v.interferes = (v.fcl_checked && v.fcl_interferes) || (v.triangle_checked && v.triangle_interferes);
  return v;
}

PairVerdict InterferenceChecker::CrossCheck(int k, double* fcl_signed_distance_m) {
  // Check's contact policy and FclSignedDistance may move the pair's warm start and refine its cached
  // bounds; the caller's next bound must not see that.
  const PairScratch saved = impl_->scratch[k];
  const PairVerdict v = Check(k, CollisionBackend::kBoth);
  if (fcl_signed_distance_m != nullptr && v.disagree()) *fcl_signed_distance_m = FclSignedDistance(k);
  impl_->scratch[k] = saved;
  return v;
}

}  // namespace swz
