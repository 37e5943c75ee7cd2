// SPDX-License-Identifier: BSD-3-Clause
#include "swz/safe_zone.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

#include "io/file_fingerprint.h"
#include "results/results_folder.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/swz_run.h"

namespace swz {

/// One solid as the queries use it: its heave range and its cross-section's numbers, precomputed.
struct SolidQuery {
  enum Kind { kCylinder, kEllipse, kPrism } kind = kCylinder;
  double z_lo = 0, z_hi = 0;
  // Cylinders: the centre at heave z is (cx + sx (z - z_lo), cy + sy (z - z_lo)); sx = sy = 0 centred.
  double cx = 0, cy = 0, sx = 0, sy = 0, r = 0, r2 = 0;
  // Ellipse (centred): its frame's axes (cos, sin of its angle), semi-axes a >= 0, b >= 0.
  double ca = 1, sa = 0, a = 0, b = 0;
  // Prism: vertices first..first + n - 1 of Index's arrays, convex about (0, 0); every pose with tilt
  // at most rin is inside, none beyond rout.
  int first = 0, n = 0;
  double rin2 = 0, rout2 = 0;
};

struct SafeZone::Index {
  std::vector<SolidQuery> solids;
  // Prism vertices and, per edge k (vertex k to k + 1), its outward normal and offset: inside iff
  // nx x + ny y <= d.
  std::vector<double> vx, vy, nx, ny, d;
  // Slices: heave z0 + k step, exactly slice_z[k]; r2[k] its proven radius squared (-1: none).
  double z0 = 0, inv_step = 0;
  std::vector<double> slice_z, slice_r2;
  double z_lo = HUGE_VAL, z_hi = -HUGE_VAL;  // of everything
  double L = 1, inv_L2 = 1;
};

namespace {

namespace fs = std::filesystem;

constexpr double kTwoPi = 2 * kPi;
/// The relative shrink of what was printed with 12 significant digits (summary.json's numbers).
constexpr double kPrintedRel = 1e-12;
/// slices.csv's radii have 6 decimals (deg): a row's radius is at least the printed one less this.
constexpr double kTableRadiusDeg = 1e-6;

/// The largest spread each test below is trusted over: it rounds to nearest, and its error is a few
/// DBL_EPSILON of the spread (relative), against the read-back's shrink of kPrintedRel. So it decides
/// only where the spread is at most kTrustedSpread (1e3 * 1e-16 is a tenth of 1e-12); beyond it the
/// answer is "not contained" (a cylinder's radius under 1e-3 of the tilts it is tested at) or the test of
/// a shape inside (an ellipse's inscribed disk, a prism's inscribed disk).
constexpr double kTrustedSpread = 1e3;

/// Whether (x, y) at heave z lies in the closed cross-section of `s` there (the heave range not checked),
/// surely: a pose on the outside of the boundary by rounding is never in.
bool InsideAt(const SolidQuery& s, const SafeZone::Index& ix, double x, double y, double z) {
  switch (s.kind) {
    case SolidQuery::kCylinder: {
      const double cx = s.cx + s.sx * (z - s.z_lo), cy = s.cy + s.sy * (z - s.z_lo);
      // dx cancels: its error is eps (|x| + |cx|), trusted only within kTrustedSpread of the radius.
      if (!(std::abs(x) + std::abs(y) + std::abs(cx) + std::abs(cy) <= kTrustedSpread * s.r)) return false;
      const double dx = x - cx, dy = y - cy;
      return dx * dx + dy * dy <= s.r2;
    }
    case SolidQuery::kEllipse: {
      if (!(s.a > 0) || !(s.b > 0)) return false;
      const double lo = std::min(s.a, s.b);
      if (!(std::max(s.a, s.b) <= kTrustedSpread * lo)) return x * x + y * y <= lo * lo * (1 - kPrintedRel);
      const double u = s.ca * x + s.sa * y, v = -s.sa * x + s.ca * y;
      return (u / s.a) * (u / s.a) + (v / s.b) * (v / s.b) <= 1;
    }
    case SolidQuery::kPrism: break;
  }
  const double p2 = x * x + y * y;
  if (p2 <= s.rin2) return true;
  if (p2 > s.rout2) return false;
  // The edge test errs by eps |n| r_out against a shrink of 1e-12 |n| r_in: trusted within the spread.
  if (!(s.rout2 <= kTrustedSpread * kTrustedSpread * s.rin2)) return false;
  // The sector that holds (x, y): inside iff on the inner side of its edge (the triangle (0, v_k,
  // v_k+1); a point on a sector's ray may fall in either, both edges hold it).
  double w = std::atan2(y, x);
  if (w < 0) w += kTwoPi;
  const int k = std::min(s.n - 1, static_cast<int>(w * (s.n / kTwoPi)));
  const size_t e = static_cast<size_t>(s.first + k);
  return ix.nx[e] * x + ix.ny[e] * y <= ix.d[e];
}

bool InSolid(const SolidQuery& s, const SafeZone::Index& ix, const PlatformPose& p) {
  return p.z_m >= s.z_lo && p.z_m <= s.z_hi && InsideAt(s, ix, p.alpha_rad, p.beta_rad, p.z_m);
}

/// The cross-section's centre at heave z (inside it).
void CentreAt(const SolidQuery& s, double z, double* x, double* y) {
  if (s.kind == SolidQuery::kCylinder) {
    *x = s.cx + s.sx * (z - s.z_lo);
    *y = s.cy + s.sy * (z - s.z_lo);
  } else {
    *x = 0;
    *y = 0;
  }
}

/// The closest point to (px, py) of a centred ellipse with semi-axes a, b (> 0) in its own frame, for a
/// point outside it: x = a^2 px / (t + a^2), y = b^2 py / (t + b^2) with t > 0 the root of
/// F(t) = (a px / (t + a^2))^2 + (b py / (t + b^2))^2 - 1, convex and decreasing for t > -min(a, b)^2:
/// Newton from t0 (F(t0) >= 0) climbs to it without overshooting (Eberly, "Distance from a point to an
/// ellipse").
void EllipseNearest(double a, double b, double px, double py, double* x, double* y) {
  const double ax = std::fabs(px), ay = std::fabs(py);
  double t = std::max(a * ax - a * a, b * ay - b * b);
  for (int it = 0; it < 64; ++it) {
    const double ea = a * ax / (t + a * a), eb = b * ay / (t + b * b);
    const double f = ea * ea + eb * eb - 1;
    if (!(f > 0)) break;
    const double df = -2 * (ea * ea / (t + a * a) + eb * eb / (t + b * b));
    const double next = t - f / df;
    if (!(next > t)) break;
    t = next;
  }
  *x = std::copysign(a * a * ax / (t + a * a), px);
  *y = std::copysign(b * b * ay / (t + b * b), py);
}

/// The closest point to (px, py) of the segment from (ax, ay) to (bx, by), and its squared distance.
double SegmentNearest(double ax, double ay, double bx, double by, double px, double py, double* x,
                      double* y) {
  const double ex = bx - ax, ey = by - ay, ee = ex * ex + ey * ey;
  double t = ee > 0 ? ((px - ax) * ex + (py - ay) * ey) / ee : 0;
  t = std::clamp(t, 0.0, 1.0);
  *x = ax + t * ex;
  *y = ay + t * ey;
  return (*x - px) * (*x - px) + (*y - py) * (*y - py);
}

/// The closest point of a prism's polygon to (px, py), outside it: from the edge of the point's sector
/// (the ray from the centre to the point leaves the polygon through it, so it is seen from the point),
/// along the boundary while the edges come nearer. Seen from an outside point, the distance to a convex
/// polygon's near boundary has sublevel sets that are intervals of directions, so the first edge where it
/// grows again in each direction bounds the minimum (tests/results/safe_zone_test.cpp checks it against
/// every edge).
void PrismNearest(const SolidQuery& s, const SafeZone::Index& ix, double px, double py, double* x,
                  double* y) {
  const int n = s.n;
  double w = std::atan2(py, px);
  if (w < 0) w += kTwoPi;
  const int k0 = std::min(n - 1, static_cast<int>(w * (n / kTwoPi)));
  auto edge = [&](int k, double* ex, double* ey) {
    const size_t i = static_cast<size_t>(s.first + k), j = static_cast<size_t>(s.first + (k + 1) % n);
    return SegmentNearest(ix.vx[i], ix.vy[i], ix.vx[j], ix.vy[j], px, py, ex, ey);
  };
  double best = edge(k0, x, y);
  for (int dir : {1, -1}) {
    double last = best;
    for (int step = 1; step < n; ++step) {
      double ex, ey;
      const double d2 = edge(((k0 + dir * step) % n + n) % n, &ex, &ey);
      if (d2 < best) {
        best = d2;
        *x = ex;
        *y = ey;
      }
      if (d2 > last) break;
      last = d2;
    }
  }
}

/// The closest pose of solid `s` to `p` under the metric, and its squared distance; the pose is inside
/// the solid (pulled towards its axis by a few rounding units when the projection fell outside).
double SolidNearest(const SolidQuery& s, const SafeZone::Index& ix, const PlatformPose& p,
                    PlatformPose* out) {
  const double px = p.alpha_rad, py = p.beta_rad;
  double z = std::clamp(p.z_m, s.z_lo, s.z_hi);
  if (s.kind == SolidQuery::kCylinder && (s.sx != 0 || s.sy != 0) && s.z_hi > s.z_lo) {
    // A tilted axis: the heave minimises g(z) = max(0, D(z) - r)^2 + ((z - p.z) / L)^2, D(z) the tilt
    // distance to the axis at z; g is convex (D is the norm of an affine function), g'' >= 2 / L^2, so
    // Newton's steps kept inside a shrinking bracket converge.
    double lo = s.z_lo, hi = s.z_hi;
    const double ss = s.sx * s.sx + s.sy * s.sy;
    auto derivatives = [&](double zz, double* g1, double* g2) {
      const double qx = px - (s.cx + s.sx * (zz - s.z_lo)), qy = py - (s.cy + s.sy * (zz - s.z_lo));
      const double dd = std::sqrt(qx * qx + qy * qy);
      const double h = std::max(0.0, dd - s.r);
      const double d1 = dd > 0 ? -(qx * s.sx + qy * s.sy) / dd : 0;
      const double d2 = dd > 0 ? (ss - d1 * d1) / dd : 0;
      *g1 = 2 * h * d1 + 2 * (zz - p.z_m) * ix.inv_L2;
      *g2 = (h > 0 ? 2 * (d1 * d1 + h * d2) : 0) + 2 * ix.inv_L2;
    };
    double g1, g2;
    derivatives(lo, &g1, &g2);
    if (g1 >= 0) {
      z = lo;
    } else {
      derivatives(hi, &g1, &g2);
      if (g1 <= 0) {
        z = hi;
      } else {
        z = std::clamp(z, lo, hi);
        for (int it = 0; it < 100 && hi - lo > 1e-15 * (1 + std::fabs(hi)); ++it) {
          derivatives(z, &g1, &g2);
          if (g1 == 0) break;
          (g1 > 0 ? hi : lo) = z;
          double next = z - g1 / g2;
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          if (std::fabs(next - z) <= 1e-16 * (1 + std::fabs(z))) {
            z = next;
            break;
          }
          z = next;
        }
      }
    }
  }
  double x = px, y = py;
  if (!InsideAt(s, ix, px, py, z)) {
    switch (s.kind) {
      case SolidQuery::kCylinder: {
        double cx, cy;
        CentreAt(s, z, &cx, &cy);
        const double dx = px - cx, dy = py - cy, dd = std::sqrt(dx * dx + dy * dy);
        x = cx + dx * (s.r / dd);
        y = cy + dy * (s.r / dd);
        break;
      }
      case SolidQuery::kEllipse: {
        if (!(s.a > 0) || !(s.b > 0)) {
          x = y = 0;
          break;
        }
        const double u = s.ca * px + s.sa * py, v = -s.sa * px + s.ca * py;
        double eu, ev;
        EllipseNearest(s.a, s.b, u, v, &eu, &ev);
        x = s.ca * eu - s.sa * ev;
        y = s.sa * eu + s.ca * ev;
        break;
      }
      case SolidQuery::kPrism: PrismNearest(s, ix, px, py, &x, &y); break;
    }
    // Rounding may leave the projection a few units outside: pull it towards the centre until inside.
    double cx, cy;
    CentreAt(s, z, &cx, &cy);
    for (int k = 0; k < 40 && !InsideAt(s, ix, x, y, z); ++k) {
      const double f = 1 - std::ldexp(1e-15, k);
      x = cx + (x - cx) * f;
      y = cy + (y - cy) * f;
    }
    if (!InsideAt(s, ix, x, y, z)) {
      x = cx;
      y = cy;
    }
  }
  *out = {x, y, z};
  return (x - px) * (x - px) + (y - py) * (y - py) + (z - p.z_m) * (z - p.z_m) * ix.inv_L2;
}

// --- Load -----------------------------------------------------------------------------------------------

std::string Text(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// Field `key` of `j` as a finite number, else an InputError naming `where`.
double Number(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>())) {
    throw InputError(where + ": '" + key + "' must be a finite number");
  }
  return j[key].get<double>();
}

/// The fields of one CSV record (RFC 4180: quoted fields, "" a quote), as swz writes its tables.
std::vector<std::string> SplitRecord(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

double Cell(const std::string& cell, const std::string& where) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (cell.empty() || end != begin + cell.size() || !std::isfinite(value)) {
    throw InputError(where + ": '" + cell + "' is not a finite number");
  }
  return value;
}

/// The margins a source records ("margins": clearance_m, joint_margin_deg, singularity_margin; absent or
/// null: none) against those asked, compared with a relative 1e-9 for their printing, as ReadProvenSolids
/// does.
void CheckMargins(const nlohmann::json& j, const std::string& path, const SafeZoneOptions& options,
                  const char* what) {
  const nlohmann::json margins = j.value("margins", nlohmann::json::object());
  const double clearance_m = margins.is_object() ? margins.value("clearance_m", 0.0) : 0.0;
  const double joint_deg = margins.is_object() ? margins.value("joint_margin_deg", 0.0) : 0.0;
  const double singularity = margins.is_object() ? margins.value("singularity_margin", 0.0) : 0.0;
  if (clearance_m < options.clearance_margin_m * (1 - 1e-9) ||
      DegToRad(joint_deg) < options.joint_margin_rad * (1 - 1e-9) ||
      singularity < options.singularity_margin * (1 - 1e-9)) {
    throw InputError(path + ": " + what + " proven with margins clearance " + std::to_string(clearance_m) +
                     " m, joint " + std::to_string(joint_deg) + " deg, singularity " +
                     std::to_string(singularity) + ", smaller than those asked");
  }
}

}  // namespace

SafeZone::SafeZone(std::vector<ZoneSolid> solids, std::vector<double> slice_z_m,
                   std::vector<double> slice_radius_rad, double heave_scale_m)
    : solids_(std::move(solids)),
      slice_z_m_(std::move(slice_z_m)),
      slice_radius_rad_(std::move(slice_radius_rad)),
      heave_scale_m_(heave_scale_m) {
  if (slice_z_m_.size() != slice_radius_rad_.size())
    throw std::invalid_argument("SafeZone: slice heaves and radii differ in size");
  if (!(heave_scale_m_ > 0) || !std::isfinite(heave_scale_m_))
    throw std::invalid_argument("SafeZone: the heave scale must be positive");
  Build();
}

void SafeZone::Build() {
  auto ix = std::make_shared<Index>();
  ix->L = heave_scale_m_;
  ix->inv_L2 = 1 / (heave_scale_m_ * heave_scale_m_);
  for (const ZoneSolid& zs : solids_) {
    const ConvexSolid& c = zs.solid;
    SolidQuery q;
    q.z_lo = c.z_min_m;
    q.z_hi = c.z_max_m;
    switch (c.kind) {
      case SolidKind::kCentredCylinder:
      case SolidKind::kTiltedCylinder: {
        q.kind = SolidQuery::kCylinder;
        q.r = std::max(0.0, c.radius_rad);
        q.r2 = q.r * q.r;
        if (c.kind == SolidKind::kTiltedCylinder) {
          q.cx = c.axis_lo_rad.x();
          q.cy = c.axis_lo_rad.y();
          if (c.height_m() > 0) {
            q.sx = (c.axis_hi_rad.x() - c.axis_lo_rad.x()) / c.height_m();
            q.sy = (c.axis_hi_rad.y() - c.axis_lo_rad.y()) / c.height_m();
          }
        }
        break;
      }
      case SolidKind::kEllipticCylinder:
        q.kind = SolidQuery::kEllipse;
        q.ca = std::cos(c.ellipse.angle_rad);
        q.sa = std::sin(c.ellipse.angle_rad);
        q.a = c.ellipse.a_rad;
        q.b = c.ellipse.b_rad;
        break;
      case SolidKind::kConvexPrism: {
        q.kind = SolidQuery::kPrism;
        q.n = static_cast<int>(c.polygon.size());
        q.first = static_cast<int>(ix->vx.size());
        if (q.n < 3) throw std::invalid_argument("SafeZone: a prism needs at least 3 vertices");
        double rout = 0;
        for (int k = 0; k < q.n; ++k) {
          const double w = kTwoPi * k / q.n, r = c.polygon[static_cast<size_t>(k)].radius_rad;
          ix->vx.push_back(r * std::cos(w));
          ix->vy.push_back(r * std::sin(w));
          rout = std::max(rout, r);
        }
        double rin = HUGE_VAL;
        for (int k = 0; k < q.n; ++k) {
          const size_t i = static_cast<size_t>(q.first + k), j = static_cast<size_t>(q.first + (k + 1) % q.n);
          const double ex = ix->vx[j] - ix->vx[i], ey = ix->vy[j] - ix->vy[i];
          // Counter-clockwise, so the outward normal of edge (ex, ey) is (ey, -ex).
          ix->nx.push_back(ey);
          ix->ny.push_back(-ex);
          ix->d.push_back(ey * ix->vx[i] - ex * ix->vy[i]);
          const double len = std::hypot(ex, ey);
          if (len > 0) rin = std::min(rin, ix->d.back() / len);
        }
        // The fast accept and reject, a few rounding units on the safe side (the sector test decides).
        q.rin2 = rin > 0 && std::isfinite(rin) ? rin * rin * (1 - 1e-12) : 0;
        q.rout2 = rout * rout * (1 + 1e-12);
        break;
      }
    }
    ix->z_lo = std::min(ix->z_lo, q.z_lo);
    ix->z_hi = std::max(ix->z_hi, q.z_hi);
    ix->solids.push_back(q);
  }
  const size_t n = slice_z_m_.size();
  if (n > 0) {
    ix->z0 = slice_z_m_[0];
    const double step = n > 1 ? (slice_z_m_[n - 1] - slice_z_m_[0]) / static_cast<double>(n - 1) : 1;
    if (!(step > 0)) throw std::invalid_argument("SafeZone: slice heaves must increase");
    for (size_t k = 0; k < n; ++k) {
      if (std::fabs(slice_z_m_[k] - (ix->z0 + step * static_cast<double>(k))) > 1e-3 * step)
        throw std::invalid_argument("SafeZone: slice heaves must be a uniform grid");
    }
    ix->inv_step = 1 / step;
    ix->slice_z = slice_z_m_;
    for (double r : slice_radius_rad_) ix->slice_r2.push_back(r > 0 ? r * r : -1);
    ix->z_lo = std::min(ix->z_lo, slice_z_m_.front());
    ix->z_hi = std::max(ix->z_hi, slice_z_m_.back());
  }
  index_ = std::move(ix);
}

bool SafeZone::Contains(const PlatformPose& p) const {
  const Index& ix = *index_;
  if (!(p.z_m >= ix.z_lo && p.z_m <= ix.z_hi)) return false;  // also a NaN heave
  if (!std::isfinite(p.alpha_rad) || !std::isfinite(p.beta_rad)) return false;
  for (const SolidQuery& s : ix.solids) {
    if (InSolid(s, ix, p)) return true;
  }
  if (!ix.slice_z.empty()) {
    // A row proves its disk at exactly its heave (the nearest row by index, then equality).
    const double k = std::nearbyint((p.z_m - ix.z0) * ix.inv_step);
    if (k >= 0 && k < static_cast<double>(ix.slice_z.size())) {
      const size_t i = static_cast<size_t>(k);
      if (p.z_m == ix.slice_z[i] && p.alpha_rad * p.alpha_rad + p.beta_rad * p.beta_rad <= ix.slice_r2[i]) {
        return true;
      }
    }
  }
  return false;
}

std::vector<std::string> SafeZone::ProvenBy(const PlatformPose& p) const {
  std::vector<std::string> out;
  const Index& ix = *index_;
  if (!Contains(p)) return out;
  for (size_t k = 0; k < ix.solids.size(); ++k) {
    if (InSolid(ix.solids[k], ix, p)) out.push_back(solids_[k].source);
  }
  for (size_t k = 0; k < ix.slice_z.size(); ++k) {
    if (p.z_m == ix.slice_z[k] && p.alpha_rad * p.alpha_rad + p.beta_rad * p.beta_rad <= ix.slice_r2[k]) {
      char text[80];
      std::snprintf(text, sizeof text, "slices.csv: slice %zu (z %.6f m)", k, ix.slice_z[k]);
      out.push_back(text);
    }
  }
  return out;
}

PlatformPose SafeZone::Nearest(const PlatformPose& p, double* distance_rad) const {
  const Index& ix = *index_;
  if (!std::isfinite(p.alpha_rad) || !std::isfinite(p.beta_rad) || !std::isfinite(p.z_m)) {
    if (distance_rad) *distance_rad = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
  if (Contains(p)) {
    if (distance_rad) *distance_rad = 0;
    return p;
  }
  double best = HUGE_VAL;
  PlatformPose out = p;
  for (const SolidQuery& s : ix.solids) {
    // The heave alone bounds the distance from below: a solid that far away cannot be nearer.
    const double dz = p.z_m < s.z_lo ? s.z_lo - p.z_m : (p.z_m > s.z_hi ? p.z_m - s.z_hi : 0);
    if (dz * dz * ix.inv_L2 >= best) continue;
    PlatformPose q;
    const double d2 = SolidNearest(s, ix, p, &q);
    if (d2 < best) {
      best = d2;
      out = q;
    }
  }
  if (distance_rad) *distance_rad = std::sqrt(best);
  return out;
}

double SafeZone::Distance(const PlatformPose& pose) const {
  double d = 0;
  Nearest(pose, &d);
  return d;
}

double SafeZone::MetricDistance(const PlatformPose& a, const PlatformPose& b) const {
  const double da = a.alpha_rad - b.alpha_rad, db = a.beta_rad - b.beta_rad, dz = a.z_m - b.z_m;
  return std::sqrt(da * da + db * db + dz * dz * index_->inv_L2);
}

SafeZone SafeZone::Load(const std::string& folder, const SafeZoneOptions& options) {
  const std::string summary_path = (fs::path(folder) / "summary.json").string();
  const std::string table_path = (fs::path(folder) / "slices.csv").string();
  // Complete, and slices.csv its table (the checks of swz path --results).
  const nlohmann::json s = CheckRunSummary(folder);
  if (!s.contains("robot") || !s["robot"].is_object() || !s["robot"].contains("urdf_fnv1a64"))
    throw InputError(summary_path + ": no robot fingerprints (robot.urdf_fnv1a64)");
  const nlohmann::json& robot = s["robot"];
  const std::string branch = Text(s, "branch");
  if (!s.value("certified", false)) {
    throw InputError(summary_path + ": the run's method '" + Text(s, "method") +
                     "' is not certified: its radii are not proven (swz run --method cover)");
  }
  if (Text(s, "levels") != "s1,s2,s3")
    throw InputError(summary_path + ": the run has no S3 (--skip-s3): it proves no safe zone");
  if (Text(s, "s3_constraints") != "interference,joint_limits") {
    throw InputError(summary_path +
                     ": the run's S3 was proven without joint limits (--ignore-joint-limits): it does not "
                     "prove S3");
  }
  CheckMargins(s, summary_path, options, "the run was");
  if (!options.branch.empty() && branch != options.branch) {
    throw InputError(summary_path + ": the run is of branch '" + branch + "', not '" + options.branch + "'");
  }
  if (options.robot) {
    const RobotModel& m = *options.robot;
    std::string mismatch;
    if (Text(robot, "urdf_fnv1a64") != FileFingerprint(m.source_path)) {
      mismatch = "its robot's URDF differs (another robot, or an edited one)";
    } else if (Text(robot, "meshes_fnv1a64") != MeshesFingerprint(m)) {
      mismatch = "its robot's collision meshes differ";
    } else if (Text(robot, "srdf_fnv1a64") != FileFingerprint(m.srdf_path)) {
      mismatch = "its SRDF differs (or one of the two has none)";
    }
    if (!mismatch.empty())
      throw InputError(summary_path + ": the run is not of " + m.source_path + ": " + mismatch);
  }

  SafeZone zone;
  zone.folder_ = folder;
  zone.branch_ = branch;
  zone.clearance_margin_m_ = options.clearance_margin_m;
  zone.joint_margin_rad_ = options.joint_margin_rad;
  zone.heave_scale_m_ = options.heave_scale_m;
  if (!(zone.heave_scale_m_ > 0)) {
    const std::string where = summary_path + ": robot.dimensions_m";
    zone.heave_scale_m_ = Number(robot.value("dimensions_m", nlohmann::json::object()), "a", where);
    if (!(zone.heave_scale_m_ > 0)) throw InputError(where + ": 'a' must be positive");
  }

  // The table: each row's r_s3 at the slice's own heave, the grid of the summary's resolution.
  {
    const nlohmann::json res = s.value("resolution", nlohmann::json::object());
    const std::string where = summary_path + ": resolution";
    std::vector<double> grid;
    try {
      grid = HeaveGrid(Number(res, "z_min_m", where), Number(res, "z_max_m", where),
                       Number(res, "z_step_m", where));
    } catch (const OptionValueError& e) {
      throw InputError(where + ": " + e.what());
    }
    std::ifstream in(table_path, std::ios::binary);
    if (!in) throw InputError(table_path + ": cannot read file");
    std::string line;
    if (!std::getline(in, line)) throw InputError(table_path + ": empty file");
    const std::vector<std::string> header = SplitRecord(line);
    int z_col = -1, r_col = -1, c_col = -1;
    for (int c = 0; c < static_cast<int>(header.size()); ++c) {
      if (header[static_cast<size_t>(c)] == "z_m") z_col = c;
      if (header[static_cast<size_t>(c)] == "r_s3_deg") r_col = c;
      if (header[static_cast<size_t>(c)] == "centre_reachable") c_col = c;
    }
    if (z_col < 0 || r_col < 0 || c_col < 0)
      throw InputError(table_path + ":1: no z_m, centre_reachable or r_s3_deg column");
    for (int row = 2; std::getline(in, line); ++row) {
      if (line.empty() || line == "\r") continue;
      const std::string where_row = table_path + ":" + std::to_string(row);
      const std::vector<std::string> cells = SplitRecord(line);
      if (static_cast<int>(cells.size()) <= std::max({z_col, r_col, c_col}))
        throw InputError(where_row + ": too few columns");
      const size_t k = zone.slice_z_m_.size();
      const double z = Cell(cells[static_cast<size_t>(z_col)], where_row);
      if (k >= grid.size() || std::fabs(z - grid[k]) > 5.01e-7) {
        throw InputError(where_row + ": z_m " + cells[static_cast<size_t>(z_col)] + " is not slice " +
                         std::to_string(k) + " of the summary's heave grid");
      }
      const double r_deg = Cell(cells[static_cast<size_t>(r_col)], where_row) - kTableRadiusDeg;
      const bool reachable = cells[static_cast<size_t>(c_col)] == "1";
      zone.slice_z_m_.push_back(grid[k]);
      zone.slice_radius_rad_.push_back(reachable && r_deg > 0 ? DegToRad(r_deg) * (1 - kPrintedRel) : 0);
    }
    if (zone.slice_z_m_.size() != grid.size()) {
      throw InputError(table_path + ": " + std::to_string(zone.slice_z_m_.size()) +
                       " rows, but the summary's heave grid has " + std::to_string(grid.size()) + " slices");
    }
  }

  // The summary's cylinders, proven for every heave of their range.
  const nlohmann::json cylinders = s.value("cylinders", nlohmann::json::object());
  for (const char* name : {"largest_volume", "for_height", "for_radius"}) {
    if (!cylinders.is_object() || !cylinders.contains(name) || !cylinders[name].is_object()) continue;
    const nlohmann::json& c = cylinders[name];
    if (!c.value("proven_for_every_z", false)) continue;
    const std::string where = summary_path + ": cylinders." + name;
    ConvexSolid solid;
    solid.kind = SolidKind::kCentredCylinder;
    solid.radius_rad = DegToRad(Number(c, "radius_deg", where)) * (1 - kPrintedRel);
    const double z_min = Number(c, "z_min_m", where), z_max = Number(c, "z_max_m", where);
    solid.z_min_m = z_min + kPrintedRel * std::max(1.0, std::fabs(z_min));
    solid.z_max_m = z_max - kPrintedRel * std::max(1.0, std::fabs(z_max));
    if (!(solid.radius_rad > 0) || !(solid.z_max_m >= solid.z_min_m)) continue;
    zone.solids_.push_back({solid, std::string("summary.json: cylinders.") + name});
  }

  // The boundary's solids, when swz boundary wrote them here: of the run's robot and working mode.
  const std::string boundary_path = (fs::path(folder) / "boundary_summary.json").string();
  std::error_code ec;
  if (options.use_boundary && fs::exists(boundary_path, ec)) {
    const std::optional<nlohmann::json> b = ReadJsonObject(boundary_path);
    if (!b) throw InputError(boundary_path + ": cannot read it as a JSON object");
    if (!b->contains("solids") || !(*b)["solids"].is_array())
      throw InputError(boundary_path + ": no 'solids' list (a boundary_summary.json of swz boundary)");
    std::string mismatch;
    if (Text(*b, "urdf_fnv1a64") != Text(robot, "urdf_fnv1a64")) {
      mismatch = "its robot's URDF differs from the run's (another robot, or an edited one)";
    } else if (Text(*b, "meshes_fnv1a64") != Text(robot, "meshes_fnv1a64")) {
      mismatch = "its robot's collision meshes differ from the run's";
    } else if (Text(*b, "srdf_fnv1a64") != Text(robot, "srdf_fnv1a64")) {
      mismatch = "its SRDF differs from the run's";
    } else if (Text(*b, "working_mode") != branch) {
      mismatch = "its working mode is '" + Text(*b, "working_mode") + "', not the run's '" + branch + "'";
    }
    if (!mismatch.empty())
      throw InputError(boundary_path + ": not of the run of " + summary_path + ": " + mismatch);
    if (!b->value("joint_limits", false)) {
      throw InputError(boundary_path +
                       ": its solids were proven without joint limits (--ignore-joint-limits): they do not "
                       "prove S3");
    }
    CheckMargins(*b, boundary_path, options, "its solids were");
    const std::vector<ConvexSolid> solids = ParseProvenSolids((*b)["solids"], boundary_path);
    for (size_t i = 0; i < solids.size(); ++i) {
      zone.solids_.push_back({solids[i], "boundary_summary.json: solids[" + std::to_string(i) + "] (" +
                                             SolidKindName(solids[i].kind) + ")"});
    }
  }
  if (zone.solids_.empty()) {
    throw InputError(summary_path +
                     ": no proven solid (the run's cylinders were not computed, --no-cylinders, and no "
                     "boundary_summary.json): nothing for Nearest to clamp to");
  }
  zone.Build();
  return zone;
}

}  // namespace swz
