// SPDX-License-Identifier: BSD-3-Clause
#include "geometry/convex_hull.h"
#include "geometry/exact_predicates.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace swz::geometry {
namespace {

// Why the result is right whatever the rounding: every combinatorial decision below is the sign of an
// exact orient3d (Orient3DPlane::Side) or an exact coordinate comparison. Floating-point values only
// choose which point to insert next (the farthest, as quickhull does) and the starting simplex's
// candidates, and a candidate is always confirmed exactly before it is used.
//
// The invariants, in exact arithmetic:
// - the alive faces are triangles, counter-clockwise seen from outside, closing a convex polytope
//   (adjacent faces may be coplanar) whose vertices are input points;
// - every input point outside that polytope is in the conflict list of exactly one face it sees
//   (Side > 0); a point on a face's plane does not see it, so a point on the hull is never inserted.
// Inserting point p: the faces it sees are connected (a convex polytope seen from outside) and bounded
// by one cycle of edges, the horizon; they are replaced by the cone of triangles from p over the horizon.
// A point q that saw a removed face and is outside the new polytope sees one of the new faces (the
// segment from the removed face's interior to q leaves the new polytope through a face that lies above
// the removed face's plane, and no old face does), so testing the new faces alone keeps the invariant.
//
// The vertices of the result are the inserted points. One of them can end up on an edge or in a face of
// the final hull (inserted before the points that cover it); a vertex is extreme iff the faces around it
// lie in three or more planes (in one or two, it is in a facet or on an edge of the polytope). When some
// vertex is not extreme, the hull of the extreme ones is computed again: all its inputs are extreme, so
// all are its vertices.

/// A triangle of the hull under construction: vertices as input indices, counter-clockwise from outside.
struct Face {
  std::array<int, 3> v{};
  std::array<int, 3> adj{};    ///< adj[i]: the face across the edge v[i] -> v[(i + 1) % 3].
  Eigen::Vector3d normal_S;    ///< (v1 - v0) x (v2 - v0) in floating point: chooses the farthest point only.
  std::vector<int> conflicts;  ///< Input points that see this face (Side > 0), none of them a vertex.
  int farthest = -1;           ///< The conflict point farthest along normal_S (first index among equals).
  double farthest_value = 0;
  int mark = -1;  ///< Visibility of the point being inserted: 2 step (seen), 2 step + 1 (not seen).
  bool alive = true;
};

class HullBuilder {
 public:
  explicit HullBuilder(const std::vector<Eigen::Vector3d>& points) : p_(points) {}

  /// The hull of points[candidates] as faces of input indices; empty when the candidates span less than
  /// three dimensions.
  std::vector<std::array<int, 3>> Build(const std::vector<int>& candidates);

  /// Per input index, how many sharp edges (between faces of different planes) of the last Build's hull
  /// end at it; a hull vertex is extreme iff it has three or more.
  std::vector<int> SharpEdgeCounts() const;

 private:
  bool StartSimplex(const std::vector<int>& candidates);
  int NewFace(int a, int b, int c);
  void Offer(int face, int q);
  void Insert(int start_face);
  Orient3DPlane PlaneOf(const Face& f) const { return Orient3DPlane(p_[f.v[0]], p_[f.v[1]], p_[f.v[2]]); }

  const std::vector<Eigen::Vector3d>& p_;
  std::vector<Face> faces_;
  std::vector<int> free_faces_;
  /// Faces whose conflict list may be non-empty, first in first out: the hull is refined everywhere in
  /// turn. (Last in first out refines one region to the end first, and on points on two circles, a
  /// cylinder's rims, every insertion on the sparse rim then rebuilds a fan over the dense one: quadratic.)
  std::deque<int> with_conflicts_;
  std::vector<int> horizon_start_, horizon_end_, horizon_step_;  ///< Per input index, for Insert.
  int step_ = 0;
};

bool Collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return Orient2DSign(a.x(), a.y(), b.x(), b.y(), c.x(), c.y()) == 0 &&
         Orient2DSign(a.y(), a.z(), b.y(), b.z(), c.y(), c.z()) == 0 &&
         Orient2DSign(a.z(), a.x(), b.z(), b.x(), c.z(), c.x()) == 0;
}

int HullBuilder::NewFace(int a, int b, int c) {
  int id;
  if (!free_faces_.empty()) {
    id = free_faces_.back();
    free_faces_.pop_back();
  } else {
    id = static_cast<int>(faces_.size());
    faces_.emplace_back();
  }
  Face& f = faces_[static_cast<size_t>(id)];
  f.v = {a, b, c};
  f.adj = {-1, -1, -1};
  f.normal_S = (p_[b] - p_[a]).cross(p_[c] - p_[a]);
  f.conflicts.clear();
  f.farthest = -1;
  f.farthest_value = 0;
  f.mark = -1;
  f.alive = true;
  return id;
}

/// q sees `face` (checked by the caller): into its conflict list.
void HullBuilder::Offer(int face, int q) {
  Face& f = faces_[static_cast<size_t>(face)];
  const double value = f.normal_S.dot(p_[q] - p_[f.v[0]]);
  if (f.farthest < 0 || value > f.farthest_value || (value == f.farthest_value && q < f.farthest)) {
    f.farthest = q;
    f.farthest_value = value;
  }
  if (f.conflicts.empty()) with_conflicts_.push_back(face);
  f.conflicts.push_back(q);
}

bool HullBuilder::StartSimplex(const std::vector<int>& candidates) {
  // Four affinely independent candidates, far apart where rounding lets us tell (a better start), and
  // confirmed exactly; an exact scan when the floating-point choice fails (tiny or huge coordinates).
  const int i0 = candidates[0];
  const Eigen::Vector3d& p0 = p_[i0];
  int i1 = -1;
  double best = 0;
  for (int q : candidates) {
    const double d = (p_[q] - p0).cwiseAbs().sum();
    if (d > best) best = d, i1 = q;
  }
  if (i1 < 0) {  // the sum can overflow to inf, never to 0 for a different point
    for (int q : candidates) {
      if (p_[q] != p0) {
        i1 = q;
        break;
      }
    }
  }
  if (i1 < 0) return false;  // one point
  const Eigen::Vector3d& p1 = p_[i1];
  const double scale = std::max((p1 - p0).cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::Vector3d u = (p1 - p0) / scale;
  int i2 = -1;
  best = 0;
  for (int q : candidates) {
    const double d = u.cross((p_[q] - p0) / scale).cwiseAbs().sum();
    if (d > best) best = d, i2 = q;
  }
  if (i2 < 0 || Collinear(p0, p1, p_[i2])) {
    i2 = -1;
    for (int q : candidates) {
      if (!Collinear(p0, p1, p_[q])) {
        i2 = q;
        break;
      }
    }
  }
  if (i2 < 0) return false;  // on a line
  const Orient3DPlane plane(p0, p1, p_[i2]);
  const Eigen::Vector3d n = u.cross((p_[i2] - p0) / scale);
  int i3 = -1;
  best = 0;
  for (int q : candidates) {
    const double d = std::abs(n.dot((p_[q] - p0) / scale));
    if (d > best) best = d, i3 = q;
  }
  if (i3 < 0 || plane.Side(p_[i3]) == 0) {
    i3 = -1;
    for (int q : candidates) {
      if (plane.Side(p_[q]) != 0) {
        i3 = q;
        break;
      }
    }
  }
  if (i3 < 0) return false;  // on a plane
  // Orient (a, b, c, d) so that d is below abc; then abc, adb, bdc, cda face outwards (even permutations).
  int a = i0, b = i1, c = i2;
  const int d = i3;
  if (plane.Side(p_[d]) > 0) std::swap(b, c);
  const int f0 = NewFace(a, b, c), f1 = NewFace(a, d, b), f2 = NewFace(b, d, c), f3 = NewFace(c, d, a);
  const std::array<int, 4> ids{f0, f1, f2, f3};
  for (int f : ids) {
    for (int i = 0; i < 3; ++i) {
      const int from = faces_[f].v[i], to = faces_[f].v[(i + 1) % 3];
      for (int g : ids) {
        for (int j = 0; j < 3; ++j) {
          if (faces_[g].v[j] == to && faces_[g].v[(j + 1) % 3] == from) faces_[f].adj[i] = g;
        }
      }
    }
  }
  std::array<Orient3DPlane, 4> planes;
  for (int k = 0; k < 4; ++k) planes[k] = PlaneOf(faces_[ids[k]]);
  for (int q : candidates) {
    if (q == a || q == b || q == c || q == d) continue;
    for (int k = 0; k < 4; ++k) {
      if (planes[k].Side(p_[q]) > 0) {
        Offer(ids[k], q);
        break;
      }
    }
  }
  return true;
}

/// Inserts the farthest conflict point of `start_face` (which it sees).
void HullBuilder::Insert(int start_face) {
  const int p = faces_[start_face].farthest;
  const Eigen::Vector3d& p_W = p_[p];
  ++step_;
  const int seen = 2 * step_, unseen = 2 * step_ + 1;
  // The faces p sees, from start_face over adjacency (they are connected), and the horizon: edges of seen
  // faces whose neighbour is not seen.
  struct HorizonEdge {
    int from, to, outside;
  };
  std::vector<int> visible{start_face}, todo{start_face};
  std::vector<HorizonEdge> horizon;
  faces_[start_face].mark = seen;
  while (!todo.empty()) {
    const int f = todo.back();
    todo.pop_back();
    for (int i = 0; i < 3; ++i) {
      const int g = faces_[f].adj[i];
      Face& neighbour = faces_[g];
      if (neighbour.mark != seen && neighbour.mark != unseen) {
        const bool sees = PlaneOf(neighbour).Side(p_W) > 0;
        neighbour.mark = sees ? seen : unseen;
        if (sees) {
          visible.push_back(g);
          todo.push_back(g);
        }
      }
      if (neighbour.mark == unseen) horizon.push_back({faces_[f].v[i], faces_[f].v[(i + 1) % 3], g});
    }
  }
  // Their conflict points, to be offered to the new faces; the seen faces' slots are reused.
  std::vector<int> orphans;
  for (int f : visible) {
    Face& face = faces_[f];
    for (int q : face.conflicts) {
      if (q != p) orphans.push_back(q);
    }
    face.conflicts.clear();
    face.alive = false;
    free_faces_.push_back(f);
  }
  // The cone from p: face (from, to, p) over each horizon edge; its edge to -> p meets the new face that
  // starts at `to`, its edge p -> from the one that ends at `from`. The horizon is one simple cycle, so each
  // of its vertices starts and ends exactly one edge: checked.
  std::vector<int> cone;
  cone.reserve(horizon.size());
  for (const HorizonEdge& e : horizon) {
    if (horizon_step_[e.from] == step_)
      throw std::logic_error("convex hull: the horizon is not a simple cycle");
    horizon_step_[e.from] = step_;
    const int t = NewFace(e.from, e.to, p);
    faces_[t].adj[0] = e.outside;
    Face& outside = faces_[e.outside];
    for (int j = 0; j < 3; ++j) {
      if (outside.v[j] == e.to && outside.v[(j + 1) % 3] == e.from) outside.adj[j] = t;
    }
    horizon_start_[e.from] = t;
    horizon_end_[e.to] = t;
    cone.push_back(t);
  }
  for (int t : cone) {
    Face& face = faces_[t];
    if (horizon_step_[face.v[1]] != step_) throw std::logic_error("convex hull: the horizon is not closed");
    face.adj[1] = horizon_start_[face.v[1]];
    face.adj[2] = horizon_end_[face.v[0]];
  }
  std::vector<Orient3DPlane> planes;
  planes.reserve(cone.size());
  for (int t : cone) planes.push_back(PlaneOf(faces_[t]));
  for (int q : orphans) {
    for (size_t k = 0; k < cone.size(); ++k) {
      if (planes[k].Side(p_[q]) > 0) {
        Offer(cone[k], q);
        break;
      }
    }  // else q is inside the new polytope or on it: dropped
  }
}

std::vector<std::array<int, 3>> HullBuilder::Build(const std::vector<int>& candidates) {
  faces_.clear();
  free_faces_.clear();
  with_conflicts_.clear();
  horizon_start_.assign(p_.size(), -1);
  horizon_end_.assign(p_.size(), -1);
  horizon_step_.assign(p_.size(), -1);
  step_ = 0;
  if (candidates.size() < 4 || !StartSimplex(candidates)) return {};
  while (!with_conflicts_.empty()) {
    const int f = with_conflicts_.front();
    with_conflicts_.pop_front();
    if (faces_[f].alive && !faces_[f].conflicts.empty()) Insert(f);
  }
  std::vector<std::array<int, 3>> triangles;
  for (const Face& f : faces_) {
    if (f.alive) triangles.push_back(f.v);
  }
  return triangles;
}

std::vector<int> HullBuilder::SharpEdgeCounts() const {
  std::vector<int> sharp(p_.size(), 0);
  for (const Face& f : faces_) {
    if (!f.alive) continue;
    const Orient3DPlane plane = PlaneOf(f);
    for (int i = 0; i < 3; ++i) {
      const int a = f.v[i], b = f.v[(i + 1) % 3];
      if (a > b) continue;  // each edge once
      const Face& g = faces_[f.adj[i]];
      int opposite = g.v[0];
      for (int j : g.v) {
        if (j != a && j != b) opposite = j;
      }
      if (plane.Side(p_[opposite]) != 0) ++sharp[a], ++sharp[b];
    }
  }
  return sharp;
}

}  // namespace

ConvexHull3 ComputeConvexHull3(const std::vector<Eigen::Vector3d>& points) {
  ConvexHull3 hull;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("ComputeConvexHull3: point " + std::to_string(i) + " is not finite");
    }
  }
  if (points.size() < 4) return hull;
  std::vector<int> candidates(points.size());
  for (size_t i = 0; i < points.size(); ++i) candidates[i] = static_cast<int>(i);
  HullBuilder builder(points);
  std::vector<std::array<int, 3>> triangles = builder.Build(candidates);
  if (triangles.empty()) return hull;
  std::vector<int> sharp = builder.SharpEdgeCounts();
  std::vector<char> is_vertex(points.size(), 0);
  for (const auto& t : triangles) {
    for (int v : t) is_vertex[v] = 1;
  }
  std::vector<int> extreme;
  bool all_extreme = true;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!is_vertex[i]) continue;
    if (sharp[i] >= 3) {
      extreme.push_back(static_cast<int>(i));
    } else {
      all_extreme = false;
    }
  }
  if (!all_extreme) {
    triangles = builder.Build(extreme);
    sharp = builder.SharpEdgeCounts();
    for (int v : extreme) {
      if (sharp[v] < 3) throw std::logic_error("convex hull: a vertex of the second pass is not extreme");
    }
  }
  std::vector<int> hull_index(points.size(), -1);
  std::fill(is_vertex.begin(), is_vertex.end(), 0);
  for (const auto& t : triangles) {
    for (int v : t) is_vertex[v] = 1;
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (!is_vertex[i]) continue;
    hull_index[i] = static_cast<int>(hull.vertices.size());
    hull.vertices.push_back(points[i]);
    hull.input_indices.push_back(static_cast<int>(i));
  }
  hull.triangles.reserve(triangles.size());
  for (const auto& t : triangles)
    hull.triangles.push_back({hull_index[t[0]], hull_index[t[1]], hull_index[t[2]]});
  return hull;
}

}  // namespace swz::geometry
