// SPDX-License-Identifier: BSD-3-Clause
// The interval type behind the proven rate tables: every enclosure contains the exact value at sampled
// points of its arguments (checked in long double, whose 64-bit significand resolves the doubles' rounding),
// at random and at the awkward places (extrema of sin and cos, zero in a factor or a divisor); and every
// affine form holds at sampled points of its cell (value within err of its linear part, and in its range),
// on wide and on narrow cells (where the rounding terms decide).
#include "kinematics/interval.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

namespace swz::kinematics {
namespace {

using Real = long double;

bool Encloses(const Interval& x, Real v) {
  return static_cast<Real>(x.lo) <= v && v <= static_cast<Real>(x.hi);
}

/// A random interval of width up to `width` about a centre in [-range, range].
Interval RandomInterval(std::mt19937* rng, double range, double width) {
  std::uniform_real_distribution<double> centre(-range, range), w(0, width);
  const double c = centre(*rng), half = 0.5 * w(*rng);
  return {c - half, c + half};
}

/// Points of x: its ends, its centre and random interior points.
std::vector<double> Samples(const Interval& x, std::mt19937* rng) {
  std::vector<double> v{x.lo, x.hi, 0.5 * (x.lo + x.hi)};
  std::uniform_real_distribution<double> u(x.lo, x.hi);
  for (int k = 0; k < 5; ++k) v.push_back(u(*rng));
  return v;
}

TEST(Interval, ArithmeticEnclosesSampledResults) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20000; ++trial) {
    const double range = trial % 3 == 0 ? 1e-3 : (trial % 3 == 1 ? 1.0 : 1e3);
    const Interval x = RandomInterval(&rng, range, trial % 5 == 0 ? 0.0 : range);
    const Interval y = RandomInterval(&rng, range, trial % 7 == 0 ? 0.0 : range);
    const Interval sum = x + y, difference = x - y, product = x * y, quotient = x / y, square = Sqr(x);
    const Interval root = Sqrt(Abs(x)), negated = -x, magnitude = Abs(x);
    for (double a : Samples(x, &rng)) {
      for (double b : Samples(y, &rng)) {
        const Real A = a, B = b;
        EXPECT_TRUE(Encloses(sum, A + B));
        EXPECT_TRUE(Encloses(difference, A - B));
        EXPECT_TRUE(Encloses(product, A * B));
        if (!y.Contains(0)) {
          EXPECT_TRUE(Encloses(quotient, A / B));
        }
      }
      EXPECT_TRUE(Encloses(square, static_cast<Real>(a) * a));
      EXPECT_TRUE(Encloses(root, std::sqrt(std::abs(static_cast<Real>(a)))));
      EXPECT_TRUE(Encloses(negated, -static_cast<Real>(a)));
      EXPECT_TRUE(Encloses(magnitude, std::abs(static_cast<Real>(a))));
      EXPECT_LE(magnitude.lo, x.Mig());
    }
  }
}

TEST(Interval, EndsMoveOutwardEvenForExactOperations) {
  // 1 + 2 = 3 exactly in doubles; the enclosure still has room on both sides (the rule is uniform).
  const Interval three = Interval(1.0) + Interval(2.0);
  EXPECT_LT(three.lo, 3.0);
  EXPECT_GT(three.hi, 3.0);
  // 1 / 3 is inexact: both ways of rounding are inside.
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_TRUE(Encloses(third, 1.0L / 3.0L));
  EXPECT_LT(third.hi - third.lo, 1e-14);  // and the enclosure is still tight
  // Subnormal and zero results keep a margin too.
  const Interval tiny = Interval(1e-300) * Interval(1e-300);
  EXPECT_LT(tiny.lo, 0.0);
  EXPECT_GT(tiny.hi, 0.0);
}

TEST(Interval, DivisionByAnIntervalContainingZeroIsUnbounded) {
  const Interval q = Interval(1.0) / Interval(-1e-3, 2.0);
  EXPECT_EQ(q.lo, -HUGE_VAL);
  EXPECT_EQ(q.hi, HUGE_VAL);
  EXPECT_EQ((Interval(1.0) / Interval(0.0)).hi, HUGE_VAL);
}

TEST(Interval, SquareOfAnIntervalAboutZeroIsNeverNegative) {
  const Interval s = Sqr(Interval(-2.0, 1.0));
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_TRUE(Encloses(s, 4.0L));
  EXPECT_LT(s.hi, 4.0 + 1e-14);
  // x * x is valid but wider.
  EXPECT_LT((Interval(-2.0, 1.0) * Interval(-2.0, 1.0)).lo, 0.0);
}

TEST(Interval, SinAndCosEncloseSampledValues) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20000; ++trial) {
    const double width = trial % 4 == 0 ? 1e-9 : (trial % 4 == 1 ? 1e-3 : (trial % 4 == 2 ? 0.5 : 7.0));
    const Interval x = RandomInterval(&rng, 8.0, width);
    const Interval s = Sin(x), c = Cos(x);
    EXPECT_GE(s.lo, -1.0);
    EXPECT_LE(s.hi, 1.0);
    for (double a : Samples(x, &rng)) {
      EXPECT_TRUE(Encloses(s, std::sin(static_cast<Real>(a)))) << x.lo << " " << x.hi << " " << a;
      EXPECT_TRUE(Encloses(c, std::cos(static_cast<Real>(a)))) << x.lo << " " << x.hi << " " << a;
    }
  }
}

TEST(Interval, SinAndCosReachTheirExtremaInsideTheArgument) {
  const Real pi = 3.141592653589793238462643383279502884L;
  // Intervals about k pi / 2, narrow and just touching it from either side.
  for (int k = -8; k <= 8; ++k) {
    const double e = static_cast<double>(k * pi / 2);
    for (const Interval& x : {Interval(e - 1e-12, e + 1e-12), Interval(e - 0.3, e + 0.3),
                              Interval(e - 1e-3, e), Interval(e, e + 1e-3), Interval(e, e)}) {
      const Interval s = Sin(x), c = Cos(x);
      for (double a : {x.lo, x.hi, 0.5 * (x.lo + x.hi)}) {
        EXPECT_TRUE(Encloses(s, std::sin(static_cast<Real>(a)))) << k;
        EXPECT_TRUE(Encloses(c, std::cos(static_cast<Real>(a)))) << k;
      }
      // The true extremum value is inside even where the endpoints do not show it.
      const int phase = ((k % 4) + 4) % 4;  // sin(k pi/2) = 0, 1, 0, -1; cos = 1, 0, -1, 0
      if (x.hi - x.lo > 1e-6 && x.lo < e && e < x.hi) {
        if (phase == 1) {
          EXPECT_EQ(s.hi, 1.0) << k;
        }
        if (phase == 3) {
          EXPECT_EQ(s.lo, -1.0) << k;
        }
        if (phase == 0) {
          EXPECT_EQ(c.hi, 1.0) << k;
        }
        if (phase == 2) {
          EXPECT_EQ(c.lo, -1.0) << k;
        }
      }
    }
  }
  // A whole period or more.
  EXPECT_EQ(Sin(Interval(0.0, 6.5)).lo, -1.0);
  EXPECT_EQ(Cos(Interval(-10.0, 10.0)).hi, 1.0);
  // A narrow interval away from the extrema stays narrow.
  const Interval s = Sin(Interval(0.5, 0.5 + 1e-6));
  EXPECT_LT(s.hi - s.lo, 1e-6);
}

/// The exact value of a cell coordinate at e in [-1, 1]: mid + rad e (long double resolves the doubles).
Real AtCoordinate(const Interval& x, Real e) {
  return (static_cast<Real>(x.lo) + x.hi) / 2 + (static_cast<Real>(x.hi) - x.lo) / 2 * e;
}

/// Whether q's affine form holds at the cell point (e1, e2, e3) for the exact value v:
/// |v - (c + a e1 + b e2 + h e3)| <= err, and v is in q's range.
bool Holds(const Affine& q, Real e1, Real e2, Real v, Real e3 = 0) {
  const Real linear = static_cast<Real>(q.c) + static_cast<Real>(q.a) * e1 + static_cast<Real>(q.b) * e2 +
                      static_cast<Real>(q.h) * e3;
  return std::abs(v - linear) <= static_cast<Real>(q.err) && Encloses(q.Range(), v);
}

/// Points of [-1, 1]: the ends, 0 and random ones.
std::vector<Real> UnitSamples(std::mt19937* rng) {
  std::vector<Real> e{-1, 0, 1};
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 6; ++k) e.push_back(u(*rng));
  return e;
}

/// A unary operation on forms and its exact value (long double), on random intervals in [lo, hi].
struct UnaryCase {
  std::string name;
  std::function<Affine(const Affine&)> op;
  std::function<Real(Real)> exact;
  double lo, hi;
};

TEST(Affine, EachOperationHoldsAtEveryPoint) {
  // g(x) for each operation g on a coordinate x, and on x plus an uncorrelated error (Of): the form
  // holds at sampled points, wide and narrow cells alike (narrow ones test the rounding terms).
  const std::vector<UnaryCase> cases{
      {"sin", [](const Affine& x) { return Sin(x); }, [](Real v) { return std::sin(v); }, -8, 8},
      {"cos", [](const Affine& x) { return Cos(x); }, [](Real v) { return std::cos(v); }, -8, 8},
      {"sqrt", [](const Affine& x) { return Sqrt(x); }, [](Real v) { return std::sqrt(std::max(v, 0.0L)); },
       0, 10},
      {"sqr", [](const Affine& x) { return Sqr(x); }, [](Real v) { return v * v; }, -3, 3},
      {"abs", [](const Affine& x) { return Abs(x); }, [](Real v) { return std::abs(v); }, -3, 3},
      {"reciprocal", [](const Affine& x) { return 1 / x; }, [](Real v) { return 1 / v; }, -3, 3},
      {"negation", [](const Affine& x) { return -x; }, [](Real v) { return -v; }, -3, 3},
      {"times 1/3", [](const Affine& x) { return x * (1.0 / 3); }, [](Real v) { return v * (1.0 / 3); }, -3,
       3},
  };
  std::mt19937 rng(4);
  for (const UnaryCase& c : cases) {
    std::uniform_real_distribution<double> centre(c.lo, c.hi);
    for (int trial = 0; trial < 4000; ++trial) {
      const double width = trial % 4 == 0 ? 0.0 : (trial % 4 == 1 ? 1e-12 : (trial % 4 == 2 ? 1e-3 : 0.5));
      const double m = centre(rng);
      const Interval X{std::max(c.lo, m - width), std::min(c.hi, m + width)};
      const Interval noise{-1e-4 * (trial % 3), 1e-4 * (trial % 3)};
      const Affine x = Affine::Coordinate(X, 1), z = c.op(x), zn = c.op(x + Affine::Of(noise));
      for (Real e : UnitSamples(&rng)) {
        const Real v = AtCoordinate(X, e);
        if (c.name == "reciprocal" && v == 0) continue;
        ASSERT_TRUE(Holds(z, e, 0, c.exact(v))) << c.name << " on [" << X.lo << ", " << X.hi << "] at " << e;
        for (Real t : {Real{noise.lo}, Real{0}, Real{noise.hi}}) {
          if (c.name == "sqrt" && v + t < 0) continue;
          if (c.name == "reciprocal" && v + t == 0) continue;
          ASSERT_TRUE(Holds(zn, e, 0, c.exact(v + t))) << c.name << " with noise at " << e << " " << t;
        }
      }
    }
  }
}

TEST(Affine, BinaryOperationsHoldAtEveryPoint) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 5000; ++trial) {
    const double scale = trial % 3 == 0 ? 1e-3 : (trial % 3 == 1 ? 1.0 : 1e3);
    const Interval X = RandomInterval(&rng, scale, trial % 5 == 0 ? 0.0 : scale);
    const Interval Y = RandomInterval(&rng, scale, trial % 7 == 0 ? 0.0 : scale);
    const Affine x = Affine::Coordinate(X, 1), y = Affine::Coordinate(Y, 2), sy = Sin(y);
    const Interval k{0.25, 0.5};
    const Affine sum = x + y, difference = x - sy, product = x * sy, quotient = sy / x, scaled = x * k;
    for (Real e1 : UnitSamples(&rng)) {
      for (Real e2 : UnitSamples(&rng)) {
        const Real a = AtCoordinate(X, e1), b = AtCoordinate(Y, e2), s = std::sin(b);
        ASSERT_TRUE(Holds(sum, e1, e2, a + b));
        ASSERT_TRUE(Holds(difference, e1, e2, a - s));
        ASSERT_TRUE(Holds(product, e1, e2, a * s)) << a << " " << b;
        if (!X.Contains(0)) {
          ASSERT_TRUE(Holds(quotient, e1, e2, s / a)) << a << " " << b;
        }
        ASSERT_TRUE(Holds(scaled, e1, e2, a * 0.25L) && Holds(scaled, e1, e2, a * 0.5L));
      }
    }
  }
}

TEST(Affine, ThreeCoordinatesHoldAtEveryPoint) {
  // The third coordinate (the pose cells' heave) is carried like the other two: sums, products, the
  // nonlinear operations and a product that cancels (x (1 + k z) - x, whose form keeps only the cross
  // term), at sampled points of the three-dimensional cell.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3000; ++trial) {
    const double scale = trial % 3 == 0 ? 1e-3 : (trial % 3 == 1 ? 1.0 : 1e2);
    const Interval X = RandomInterval(&rng, scale, trial % 5 == 0 ? 0.0 : scale);
    const Interval Y = RandomInterval(&rng, 1.0, trial % 7 == 0 ? 0.0 : 1.0);
    const Interval Z = RandomInterval(&rng, 1.0, trial % 4 == 0 ? 0.0 : 1e-3 * (trial % 4));
    const Affine x = Affine::Coordinate(X, 1), y = Affine::Coordinate(Y, 2), z = Affine::Coordinate(Z, 3);
    const Affine mixed = Sin(x * 0.01 + z) * Cos(y - z) + Sqr(z) * x;
    const Affine sheared = x * (1.0 + z * 0.5) - x;
    const Affine quotient = (y + z) / Sqrt(Sqr(z) + 1.0);
    for (Real e1 : UnitSamples(&rng)) {
      for (Real e3 : UnitSamples(&rng)) {
        const Real e2 = e1 * e3;  // a third of the points off the planes of the first two tests
        const Real a = AtCoordinate(X, e1), b = AtCoordinate(Y, e2), c = AtCoordinate(Z, e3);
        ASSERT_TRUE(Holds(mixed, e1, e2, std::sin(a * 0.01L + c) * std::cos(b - c) + c * c * a, e3))
            << a << " " << b << " " << c;
        ASSERT_TRUE(Holds(sheared, e1, e2, a * (1 + c * 0.5L) - a, e3)) << a << " " << c;
        ASSERT_TRUE(Holds(quotient, e1, e2, (b + c) / std::sqrt(c * c + 1), e3)) << b << " " << c;
      }
    }
  }
  // The heave coordinate's coefficient is its radius, and a form of it alone has no other coefficient.
  const Affine z = Affine::Coordinate({0.5, 0.502}, 3);
  EXPECT_DOUBLE_EQ(z.h, 0.001);
  EXPECT_EQ(z.a, 0.0);
  EXPECT_EQ(z.b, 0.0);
}

/// A composite of every operation, as the rate code combines them: in long double, and on forms.
Real Composite(Real x, Real y) {
  const Real c = std::cos(x * y) + 2.5L, s = std::sin(x) * std::cos(y), r = std::sqrt(x * x + y * y + 1);
  return s * r / c + std::abs(x - y + 10) * 0.25L - std::sin(y * 3) * x * x;
}
Affine Composite(const Affine& x, const Affine& y) {
  const Affine c = Cos(x * y) + 2.5, s = Sin(x) * Cos(y), r = Sqrt(Sqr(x) + Sqr(y) + 1.0);
  return s * r / c + Abs(x - y + 10.0) * 0.25 - Sin(y * 3.0) * Sqr(x);
}
Interval Composite(const Interval& x, const Interval& y) {
  const Interval c = Cos(x * y) + 2.5, s = Sin(x) * Cos(y), r = Sqrt(Sqr(x) + Sqr(y) + 1.0);
  return s * r / c + Abs(x - y + 10.0) * 0.25 - Sin(y * 3.0) * Sqr(x);
}

TEST(Affine, CompositeHoldsAtEveryPoint) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 3000; ++trial) {
    const double width = trial % 3 == 0 ? 1e-9 : (trial % 3 == 1 ? 1e-3 : 0.4);
    const Interval X = RandomInterval(&rng, 2.0, width), Y = RandomInterval(&rng, 2.0, width);
    const Affine z = Composite(Affine::Coordinate(X, 1), Affine::Coordinate(Y, 2));
    for (Real e1 : UnitSamples(&rng)) {
      for (Real e2 : UnitSamples(&rng)) {
        ASSERT_TRUE(Holds(z, e1, e2, Composite(AtCoordinate(X, e1), AtCoordinate(Y, e2))))
            << X.lo << " " << X.hi << " " << Y.lo << " " << Y.hi << " at " << e1 << " " << e2;
      }
    }
  }
}

TEST(Affine, RangeOverestimatesQuadratically) {
  // The excess of the form's range over the true maximum (a dense grid's) shrinks with the square of the
  // cell, the natural interval extension's only linearly, and is far smaller.
  auto excess = [](double width) {
    const Interval X{0.7, 0.7 + width}, Y{-0.4, -0.4 + width};
    Real maximum = -HUGE_VALL;
    for (int i = 0; i <= 200; ++i) {
      for (int j = 0; j <= 200; ++j) {
        maximum =
            std::max(maximum, Composite(AtCoordinate(X, -1 + i / 100.0L), AtCoordinate(Y, -1 + j / 100.0L)));
      }
    }
    const Affine z = Composite(Affine::Coordinate(X, 1), Affine::Coordinate(Y, 2));
    return std::pair{static_cast<double>(z.Range().hi - maximum),
                     static_cast<double>(Composite(X, Y).hi - maximum)};
  };
  const auto [affine_wide, natural_wide] = excess(2e-2);
  const auto [affine_narrow, natural_narrow] = excess(5e-3);
  EXPECT_GT(affine_narrow, 0);
  EXPECT_GT(affine_wide / affine_narrow, 10);   // 16 for a pure square
  EXPECT_LT(natural_wide / natural_narrow, 6);  // 4 for a linear excess
  EXPECT_LT(affine_narrow, 0.1 * natural_narrow);
}

TEST(Affine, FallsBackToIntervalsWhereNotDifferentiable) {
  const Affine x = Affine::Coordinate({-1.0, 2.0}, 1);
  // sqrt of a range reaching below 0 (of the non-negative part), 1 / x across 0, |x| across 0.
  const Affine root = Sqrt(x), reciprocal = 1 / x, magnitude = Abs(x);
  EXPECT_EQ(root.a, 0.0);
  EXPECT_TRUE(Encloses(root.Range(), std::sqrt(2.0L)) && Encloses(root.Range(), 0));
  EXPECT_EQ(reciprocal.Range().hi, HUGE_VAL);
  EXPECT_EQ(reciprocal.Range().lo, -HUGE_VAL);
  EXPECT_TRUE(Encloses(magnitude.Range(), 0) && Encloses(magnitude.Range(), 2));
  // An unbounded form never produces a NaN: times an exact 0 it is 0, through sin it stays a form.
  EXPECT_LE((reciprocal * 0.0).Range().hi, 1e-300);  // 0 up to the DBL_MIN of the rounding terms
  EXPECT_LE((reciprocal * Affine(0.0)).Range().hi, 1e-300);
  const Interval s = Sin(reciprocal).Range();
  EXPECT_FALSE(std::isnan(s.lo) || std::isnan(s.hi));
  EXPECT_FALSE(std::isnan(Sqrt(reciprocal).Range().hi));
}

TEST(Affine, ExactInputsStillGetRoomForRounding) {
  // 1 / 3 and sqrt(2) are inexact: the forms of the constants hold both roundings.
  EXPECT_TRUE(Holds(1 / Affine(3.0), 0, 0, 1.0L / 3.0L));
  EXPECT_TRUE(Holds(Sqrt(Affine(2.0)), 0, 0, std::sqrt(2.0L)));
  EXPECT_TRUE(Holds(Sin(Affine(1.0)), 0, 0, std::sin(1.0L)));
  EXPECT_GT((Affine(1.0) + Affine(2.0)).err, 0.0);
  EXPECT_LT((1 / Affine(3.0)).err, 1e-15);  // and stays tight
}

}  // namespace
}  // namespace swz::kinematics
