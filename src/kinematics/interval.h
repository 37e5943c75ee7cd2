// SPDX-License-Identifier: BSD-3-Clause
// A small closed interval type with outward rounding (private header of the swz library), for the
// enclosures behind the proven rate tables of motion_bounds.cpp.
//
// Contract: for intervals x, y that contain real numbers x*, y*, op(x, y) contains op(x*, y*) for every
// operation below (an inclusion function), in round-to-nearest double arithmetic. Each computed endpoint
// is moved outward by Down/Up: 4 |v| DBL_EPSILON (at least 4 ulp of v, ulp(v) <= |v| DBL_EPSILON) plus
// DBL_MIN (for subnormal results). That covers the 0.5 ulp error of +, -, *, / and sqrt (correctly
// rounded by IEEE 754) and the < 1 ulp of glibc's sin and cos, with a wide margin; with fused multiply-add
// the error is only smaller. Sin and Cos also decide, with a margin, whether an extremum (k pi / 2) lies
// in the argument interval: a wrong "yes" only widens the result to +-1.
//
// Preconditions: finite endpoints, lo <= hi. Division by an interval that contains 0 gives the whole line
// [-inf, +inf]; callers test for it (Contains(0)) before relying on the result. No NaN is produced from
// finite input.
//
// Affine adds first-order affine forms over a cell (affine arithmetic, with every rounding and remainder
// bounded in the form's error term): they keep the correlations that intervals lose, so their ranges
// overestimate by the square of the cell's size where the natural interval extension overestimates
// linearly, with much smaller constants. The rate tables use them for every cell; Interval for ranges.
#pragma once

// The outward rounding above, the sigma_min bound (margins/sigma_min_bound.h) and the exact predicates'
// filters assume IEEE 754 round-to-nearest arithmetic that the compiler does not reassociate: a
// -ffast-math build would void every "proven" result (issue 31).
#ifdef __FAST_MATH__
#error "swz's proofs need IEEE 754 arithmetic: build without -ffast-math (and -Ofast)"
#endif

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "swz/angles.h"

namespace swz::kinematics {

/// v moved down (Down) or up (Up) by a margin larger than the error of one rounded operation.
inline double Down(double v) {
  return v - (std::abs(v) * (4 * DBL_EPSILON) + DBL_MIN);
}
inline double Up(double v) {
  return v + (std::abs(v) * (4 * DBL_EPSILON) + DBL_MIN);
}

/// The closed interval [lo, hi] of real numbers.
struct Interval {
  double lo = 0, hi = 0;

  Interval() = default;
  /// The point interval [v, v] (exact: a double is a real number).
  Interval(double v) : lo(v), hi(v) {}  // NOLINT(google-explicit-constructor): a double is an interval
  Interval(double lo_value, double hi_value) : lo(lo_value), hi(hi_value) {}

  bool Contains(double v) const { return lo <= v && v <= hi; }
  /// max |x| over the interval.
  double Mag() const { return std::max(std::abs(lo), std::abs(hi)); }
  /// min |x| over the interval.
  double Mig() const { return lo > 0 ? lo : (hi < 0 ? -hi : 0.0); }
};

inline Interval operator+(const Interval& x, const Interval& y) {
  return {Down(x.lo + y.lo), Up(x.hi + y.hi)};
}
inline Interval operator-(const Interval& x, const Interval& y) {
  return {Down(x.lo - y.hi), Up(x.hi - y.lo)};
}
inline Interval operator-(const Interval& x) {
  return {-x.hi, -x.lo};  // exact
}
/// By the signs of the ends (the nine cases): the extreme products, two of the four except when both
/// intervals contain 0 inside.
inline Interval operator*(const Interval& x, const Interval& y) {
  const double a = x.lo, b = x.hi, c = y.lo, d = y.hi;
  double lo, hi;
  if (a >= 0) {
    if (c >= 0) {
      lo = a * c, hi = b * d;
    } else if (d <= 0) {
      lo = b * c, hi = a * d;
    } else {
      lo = b * c, hi = b * d;
    }
  } else if (b <= 0) {
    if (c >= 0) {
      lo = a * d, hi = b * c;
    } else if (d <= 0) {
      lo = b * d, hi = a * c;
    } else {
      lo = a * d, hi = a * c;
    }
  } else if (c >= 0) {
    lo = a * d, hi = b * d;
  } else if (d <= 0) {
    lo = b * c, hi = a * c;
  } else {
    lo = std::min(a * d, b * c), hi = std::max(a * c, b * d);
  }
  return {Down(lo), Up(hi)};
}
/// x times an exact c: two products instead of four.
inline Interval operator*(const Interval& x, double c) {
  return c >= 0 ? Interval{Down(x.lo * c), Up(x.hi * c)} : Interval{Down(x.hi * c), Up(x.lo * c)};
}
inline Interval operator*(double c, const Interval& x) {
  return x * c;
}
inline Interval operator/(const Interval& x, const Interval& y) {
  if (y.Contains(0)) return {-HUGE_VAL, HUGE_VAL};
  const double q1 = x.lo / y.lo, q2 = x.lo / y.hi, q3 = x.hi / y.lo, q4 = x.hi / y.hi;
  return {Down(std::min({q1, q2, q3, q4})), Up(std::max({q1, q2, q3, q4}))};
}

/// x^2 (tighter than x * x when x contains 0: never negative).
inline Interval Sqr(const Interval& x) {
  const double m = x.Mig(), M = x.Mag();
  return {std::max(0.0, Down(m * m)), Up(M * M)};
}

/// sqrt over the non-negative part of x (precondition: x.hi >= 0).
inline Interval Sqrt(const Interval& x) {
  return {std::max(0.0, Down(std::sqrt(std::max(0.0, x.lo)))), Up(std::sqrt(x.hi))};
}

/// |x|.
inline Interval Abs(const Interval& x) {
  return {x.Mig(), x.Mag()};  // exact
}

/// The smallest interval containing x and y.
inline Interval Hull(const Interval& x, const Interval& y) {
  return {std::min(x.lo, y.lo), std::max(x.hi, y.hi)};
}

namespace detail {

/// Whether some phase + k * period (k an integer) may lie in [lo, hi]; may answer true when one lies within
/// 1e-9 (1 + |lo| + |hi|) of it (a margin far above the rounding of the test and of kPi's 1.2e-16 from pi).
inline bool MayContainPhase(double lo, double hi, double phase, double period) {
  const double margin = 1e-9 * (1 + std::abs(lo) + std::abs(hi));
  const double k = std::ceil((lo - margin - phase) / period);
  return phase + k * period <= hi + margin;
}

}  // namespace detail

/// sin over x: the endpoints' values, widened, and +-1 where a maximum (pi/2 + 2 k pi) or minimum
/// (-pi/2 + 2 k pi) may lie inside. An argument wider than 6 gives [-1, 1].
inline Interval Sin(const Interval& x) {
  if (!(x.hi - x.lo < 6)) return {-1, 1};
  const double a = std::sin(x.lo), b = std::sin(x.hi);
  Interval s{std::max(-1.0, Down(std::min(a, b))), std::min(1.0, Up(std::max(a, b)))};
  if (detail::MayContainPhase(x.lo, x.hi, kPi / 2, 2 * kPi)) s.hi = 1;
  if (detail::MayContainPhase(x.lo, x.hi, -kPi / 2, 2 * kPi)) s.lo = -1;
  return s;
}

/// cos over x: as Sin, with maxima at 2 k pi and minima at pi + 2 k pi.
inline Interval Cos(const Interval& x) {
  if (!(x.hi - x.lo < 6)) return {-1, 1};
  const double a = std::cos(x.lo), b = std::cos(x.hi);
  Interval c{std::max(-1.0, Down(std::min(a, b))), std::min(1.0, Up(std::max(a, b)))};
  if (detail::MayContainPhase(x.lo, x.hi, 0, 2 * kPi)) c.hi = 1;
  if (detail::MayContainPhase(x.lo, x.hi, kPi, 2 * kPi)) c.lo = -1;
  return c;
}

/// Upper bound on the rounding error of one correctly rounded operation whose result is v (0.5 ulp of
/// the exact result, below |v| DBL_EPSILON), DBL_MIN covering an underflow.
inline double RoundingError(double v) {
  return std::abs(v) * DBL_EPSILON + DBL_MIN;
}

/// s, a sum or product chain of at most 32 rounded operations on non-negative numbers, moved up past its
/// exact value (each operation's relative error is below DBL_EPSILON / 2).
inline double SumUp(double s) {
  return s * (1 + 16 * DBL_EPSILON) + DBL_MIN;
}

/// p q for bounds p, q >= 0, with 0 when either is 0 (a zero term stays zero next to an unbounded one).
inline double Times(double p, double q) {
  return p == 0 || q == 0 ? 0.0 : p * q;
}

/// A first-order affine form over a cell (affine arithmetic): a quantity q of the cell's points p is
///   q(p) = c + a e1(p) + b e2(p) + h e3(p) + t(p),  |t(p)| <= err,
/// e1, e2, e3 in [-1, 1] the cell's three normalised coordinates (shared by every form of the cell:
/// Coordinate; the pose cells use them for tilt, direction and heave),
/// t this form's own error (rounding and the remainders of the nonlinear operations). Forms keep the
/// correlation between quantities that the intervals above lose, so a form's range overestimates the
/// quantity's range by the square of the cell's size, not linearly.
///
/// Each operation below keeps that contract; its proof is the comment over it. Rounding: every computed
/// coefficient's error (RoundingError, twice that for glibc's sin, cos: below 1 ulp) goes into err, and
/// err's own chain of operations is moved up by SumUp. A nonlinear g is linearised at c (Taylor with a
/// Lagrange remainder, over the form's range, where g must be twice differentiable); where it is not
/// (Sqrt of a range reaching 0, a reciprocal of one containing 0, Abs of one containing 0) the result is
/// the interval operation on the range, uncorrelated (Of). Preconditions as for Interval: finite input.
struct Affine {
  double c = 0, a = 0, b = 0, h = 0, err = 0;

  Affine() = default;
  /// A constant (exact).
  Affine(double v) : c(v) {}  // NOLINT(google-explicit-constructor): a constant is a form
  /// The cell coordinate x in [lo, hi], x = mid + rad e_which (which = 1, 2 or 3): err covers the
  /// rounding of mid and rad.
  static Affine Coordinate(const Interval& x, int which) {
    Affine q;
    q.c = 0.5 * (x.lo + x.hi);
    const double rad = 0.5 * (x.hi - x.lo);
    (which == 1 ? q.a : (which == 2 ? q.b : q.h)) = rad;
    q.err = SumUp(RoundingError(q.c) + RoundingError(rad));
    return q;
  }
  /// Some value in x, uncorrelated with everything: its midpoint and radius (rounded up) as error.
  static Affine Of(const Interval& x) {
    Affine q;
    if (!(std::isfinite(x.lo) && std::isfinite(x.hi))) {
      q.err = HUGE_VAL;
      return q;
    }
    q.c = 0.5 * (x.lo + x.hi);
    q.err = Up(std::max(x.hi - q.c, q.c - x.lo));
    return q;
  }
  /// Upper bound on |q - c| over the cell: |a| + |b| + |h| + err (exactly 0 for an exact constant).
  double Radius() const {
    return a == 0 && b == 0 && h == 0 && err == 0 ? 0.0
                                                  : SumUp(std::abs(a) + std::abs(b) + std::abs(h) + err);
  }
  /// An interval containing q over the cell.
  Interval Range() const {
    const double r = Radius();
    return {Down(c - r), Up(c + r)};
  }
};

/// Sum: coefficients add; their four roundings go into err.
inline Affine operator+(const Affine& x, const Affine& y) {
  Affine z;
  z.c = x.c + y.c, z.a = x.a + y.a, z.b = x.b + y.b, z.h = x.h + y.h;
  z.err = SumUp(x.err + y.err + RoundingError(z.c) + RoundingError(z.a) + RoundingError(z.b) +
                RoundingError(z.h));
  return z;
}
inline Affine operator-(const Affine& x) {
  Affine z = x;
  z.c = -x.c, z.a = -x.a, z.b = -x.b, z.h = -x.h;  // exact
  return z;
}
inline Affine operator-(const Affine& x, const Affine& y) {
  return x + (-y);
}
/// Times an exact k: |k| err plus the four roundings.
inline Affine operator*(const Affine& x, double k) {
  Affine z;
  z.c = x.c * k, z.a = x.a * k, z.b = x.b * k, z.h = x.h * k;
  z.err = SumUp(Times(std::abs(k), x.err) + RoundingError(z.c) + RoundingError(z.a) + RoundingError(z.b) +
                RoundingError(z.h));
  return z;
}
inline Affine operator*(double k, const Affine& x) {
  return x * k;
}
/// Product: with x = xc + dx, y = yc + dy (dx, dy the non-constant parts, |dx| <= Rx, |dy| <= Ry),
/// xy = xc yc + xc (y's linear part) + yc (x's linear part) + xc ty + yc tx + dx dy, so the error is
/// |xc| ty + |yc| tx + Rx Ry plus the roundings (two products and a sum per linear coefficient).
inline Affine operator*(const Affine& x, const Affine& y) {
  Affine z;
  const double pa = x.c * y.a, qa = y.c * x.a, pb = x.c * y.b, qb = y.c * x.b, ph = x.c * y.h, qh = y.c * x.h;
  z.c = x.c * y.c, z.a = pa + qa, z.b = pb + qb, z.h = ph + qh;
  const double rounding = RoundingError(z.c) + RoundingError(pa) + RoundingError(qa) + RoundingError(z.a) +
                          RoundingError(pb) + RoundingError(qb) + RoundingError(z.b) + RoundingError(ph) +
                          RoundingError(qh) + RoundingError(z.h);
  z.err = SumUp(Times(std::abs(x.c), y.err) + Times(std::abs(y.c), x.err) + Times(x.Radius(), y.Radius()) +
                rounding);
  return z;
}
/// Times a constant known to lie in k.
inline Affine operator*(const Affine& x, const Interval& k) {
  return x * Affine::Of(k);
}

namespace detail {

/// g(x) linearised at c: with x = c + d, |d| <= R (R = x.Radius()), Taylor gives
/// g(x) = g(c) + g'(c) d + g''(xi) d^2 / 2, xi in x's range. g0 is g(c) within g0_err, alpha is g'(c)
/// within alpha_err, m2 >= max |g''| over the range. The form g0 + alpha (x's linear part) leaves
/// |g(c) - g0| + |alpha| tx + |g'(c) - alpha| R + m2 R^2 / 2 and the roundings of alpha a, alpha b,
/// alpha h.
inline Affine Linearised(const Affine& x, double g0, double g0_err, double alpha, double alpha_err,
                         double m2) {
  const double R = x.Radius();
  Affine z;
  z.c = g0, z.a = alpha * x.a, z.b = alpha * x.b, z.h = alpha * x.h;
  z.err = SumUp(g0_err + Times(std::abs(alpha), x.err) + Times(alpha_err, R) + Times(0.5 * m2, Times(R, R)) +
                RoundingError(z.a) + RoundingError(z.b) + RoundingError(z.h));
  return z;
}

/// The error of a glibc sin or cos result v (below 1 ulp).
inline double LibmError(double v) {
  return 2 * RoundingError(v);
}

}  // namespace detail

/// sin: g'' = -sin, and |sin| over the range is at most min(1, |sin c| + R) (sin is 1-Lipschitz).
inline Affine Sin(const Affine& x) {
  const double s = std::sin(x.c), co = std::cos(x.c), s_err = detail::LibmError(s);
  const double m2 = std::min(1.0, SumUp(std::abs(s) + s_err + x.Radius()));
  return detail::Linearised(x, s, s_err, co, detail::LibmError(co), m2);
}
/// cos: g'' = -cos, bounded as for Sin.
inline Affine Cos(const Affine& x) {
  const double s = std::sin(x.c), co = std::cos(x.c), co_err = detail::LibmError(co);
  const double m2 = std::min(1.0, SumUp(std::abs(co) + co_err + x.Radius()));
  return detail::Linearised(x, co, co_err, -s, detail::LibmError(s), m2);
}
/// sqrt on a positive range [lo, hi]: g'' = -x^(-3/2) / 4, largest at lo; g(c) is correctly rounded
/// and g'(c) = 1 / (2 g(c)) is within two roundings (relative). A range reaching 0: Of(Sqrt(range)).
inline Affine Sqrt(const Affine& x) {
  const Interval range = x.Range();
  if (!(range.lo > 0)) return Affine::Of(Sqrt(Interval{std::max(0.0, range.lo), std::max(0.0, range.hi)}));
  const double g0 = std::sqrt(x.c), alpha = 0.5 / g0;
  const double m2 = SumUp(0.25 / (range.lo * std::sqrt(range.lo)));
  return detail::Linearised(x, g0, RoundingError(g0), alpha, 2 * RoundingError(alpha), m2);
}
/// x^2 = c^2 + 2 c d + d^2, 0 <= d^2 <= R^2: the linear part 2 c (x's linear part) and error
/// 2 |c| tx + R^2 plus the roundings.
inline Affine Sqr(const Affine& x) {
  const double R = x.Radius();
  Affine z;
  z.c = x.c * x.c, z.a = 2 * x.c * x.a, z.b = 2 * x.c * x.b, z.h = 2 * x.c * x.h;
  z.err = SumUp(Times(2 * std::abs(x.c), x.err) + Times(R, R) + RoundingError(z.c) + RoundingError(z.a) +
                RoundingError(z.b) + RoundingError(z.h));
  return z;
}
/// 1 / x on a range [lo, hi] without 0: g'' = 2 / x^3, largest at the smallest |x|, m; g(c) is correctly
/// rounded and g'(c) = -g(c)^2 within four roundings (relative). A range containing 0: unbounded.
inline Affine Reciprocal(const Affine& x) {
  const Interval range = x.Range();
  if (range.Contains(0) || !std::isfinite(range.lo) || !std::isfinite(range.hi))
    return Affine::Of({-HUGE_VAL, HUGE_VAL});
  const double m = range.Mig(), g0 = 1 / x.c, alpha = -(g0 * g0);
  return detail::Linearised(x, g0, RoundingError(g0), alpha, 4 * RoundingError(alpha),
                            SumUp(2 / (m * m * m)));
}
inline Affine operator/(const Affine& x, const Affine& y) {
  return x * Reciprocal(y);
}
/// |x|: x or -x on a range of one sign, else Of(|range|).
inline Affine Abs(const Affine& x) {
  const Interval range = x.Range();
  if (range.lo >= 0) return x;
  if (range.hi <= 0) return -x;
  return Affine::Of(Abs(range));
}

}  // namespace swz::kinematics
