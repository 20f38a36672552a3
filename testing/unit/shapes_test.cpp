#include "human/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "human/io.h"
#include "test_models.h"

using namespace human;

namespace {

constexpr double kDeg = M_PI / 180;
const Interpolator kAll[] = {Interpolator::Multilinear, Interpolator::InverseSquare,
                             Interpolator::Cubic, Interpolator::RadialBasis};

// A smooth made-up shape function of the orientation with `values` outputs.
std::vector<double> truth(const Eigen::VectorXd& q, int values = 3) {
  std::vector<double> v(values);
  for (int k = 0; k < values; ++k) {
    double s = 0.2 * k;
    for (int a = 0; a < q.size(); ++a)
      s += std::sin(1.1 * q[a] + 0.3 * a + 0.5 * k) * (1 + 0.2 * a);
    v[k] = s + 0.3 * q[0] * q[0];
  }
  return v;
}

// A grid of standards over the box [lo, hi] with n[a] nodes along axis a.
JointShapes grid(const std::vector<int>& n, const std::vector<double>& lo,
                 const std::vector<double>& hi, Interpolator m, int values = 3) {
  JointShapes js;
  js.child = "shank";
  js.parent = "thigh";
  const ShapeParameter params[] = {ShapeParameter::ChildRx, ShapeParameter::ChildRy,
                                   ShapeParameter::ChildRz, ShapeParameter::ParentRz};
  for (size_t a = 0; a < n.size(); ++a) js.parameters.push_back(params[a]);
  js.method = m;
  std::vector<int> idx(n.size(), 0);
  for (;;) {
    StandardShape s;
    s.key.resize(n.size());
    for (size_t a = 0; a < n.size(); ++a) {
      s.key[a] = n[a] == 1 ? lo[a] : lo[a] + (hi[a] - lo[a]) * idx[a] / (n[a] - 1);
    }
    s.state = truth(s.key, values);
    js.standards.push_back(s);
    int a = static_cast<int>(n.size()) - 1;
    while (a >= 0 && ++idx[a] == n[a]) idx[a--] = 0;
    if (a < 0) break;
  }
  js.prepare();
  return js;
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// The largest step of SHAPE between neighbouring samples of a sweep from a to b.
double largestStep(const JointShapes& js, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   int steps) {
  double worst = 0;
  std::vector<double> prev = js.shape(a);
  for (int i = 1; i <= steps; ++i) {
    const std::vector<double> cur = js.shape(a + (b - a) * (static_cast<double>(i) / steps));
    worst = std::max(worst, maxAbsDiff(cur, prev));
    prev = cur;
  }
  return worst;
}

}  // namespace

TEST(Shape, EveryInterpolatorReturnsEachStandardAtItsKey) {
  for (Interpolator m : kAll) {
    for (const auto& n : std::vector<std::vector<int>>{{5}, {3, 4}, {2, 3, 2}, {2, 2, 3, 2}}) {
      std::vector<double> lo(n.size(), -0.5), hi(n.size(), 1.7);
      const JointShapes js = grid(n, lo, hi, m);
      for (const StandardShape& s : js.standards) {
        EXPECT_LT(maxAbsDiff(js.shape(s.key), s.state), 1e-12)
            << toString(m) << " with " << n.size() << " parameters";
      }
    }
  }
}

TEST(Shape, RadialBasisReturnsScatteredStandardsAndStaysNearThemBetween) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  JointShapes js;
  js.child = "shank";
  js.parent = "thigh";
  js.parameters = {ShapeParameter::ChildRx, ShapeParameter::ChildRy};
  js.method = Interpolator::RadialBasis;
  for (int i = 0; i < 12; ++i) {
    StandardShape s;
    s.key.resize(2);
    s.key << u(rng), u(rng);
    s.state = truth(s.key);
    js.standards.push_back(s);
  }
  js.prepare();
  for (const StandardShape& s : js.standards) {
    EXPECT_LT(maxAbsDiff(js.shape(s.key), s.state), 1e-12);
    // Just beside a standard, the solve's own value agrees with it.
    Eigen::VectorXd near = s.key;
    near[0] += 1e-9;
    near[1] -= 1e-9;
    EXPECT_LT(maxAbsDiff(js.shape(near), s.state), 1e-6);
  }
}

TEST(Shape, SweepsHaveNoJumps) {
  // A jump stays the same size when the sweep's step shrinks; a continuous function's steps
  // shrink with it.
  for (Interpolator m : kAll) {
    const JointShapes one = grid({5}, {0}, {160 * kDeg}, m);
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 0),
                          b = Eigen::VectorXd::Constant(1, 2.79);
    EXPECT_LT(largestStep(one, a, b, 4000), 0.2 * largestStep(one, a, b, 400)) << toString(m);
    // Two parameters. The inverse-square weights of 5.3 are the thesis's: they are smooth inside
    // one cell of four standards (the thesis's case) but not across the cells of a larger grid,
    // so they are swept over one cell.
    const JointShapes two = m == Interpolator::InverseSquare
                                ? grid({2, 2}, {0, -0.6}, {2.0, 0.6}, m)
                                : grid({4, 3}, {0, -0.6}, {2.0, 0.6}, m);
    const Eigen::Vector2d c(0.01, -0.59), d(1.99, 0.58);
    EXPECT_LT(largestStep(two, c, d, 4000), 0.2 * largestStep(two, c, d, 400)) << toString(m);
  }
}

TEST(Shape, InverseSquareFollowsTheThesisFormulaInsideACell) {
  // Thesis 5.3 with u = (alpha_{a+1} - rx) / (alpha_{a+1} - alpha_a), v likewise, and the
  // corners p11 = P(alpha_a, beta_b) at (u, v) = (1, 1), p21 at (0, 1), p12 at (1, 0),
  // p22 at (0, 0); each weight the inverse square distance to its own corner.
  const JointShapes js = grid({2, 2}, {0.2, -0.3}, {1.0, 0.5}, Interpolator::InverseSquare, 1);
  auto p = [&](double rx, double ry) { return truth(Eigen::Vector2d(rx, ry), 1)[0]; };
  const double p11 = p(0.2, -0.3), p21 = p(1.0, -0.3), p12 = p(0.2, 0.5), p22 = p(1.0, 0.5);
  for (double rx : {0.25, 0.5, 0.93}) {
    for (double ry : {-0.2, 0.1, 0.45}) {
      const double u = (1.0 - rx) / 0.8, v = (0.5 - ry) / 0.8;
      const double w11 = 1 / ((1 - u) * (1 - u) + (1 - v) * (1 - v));
      const double w21 = 1 / (u * u + (1 - v) * (1 - v));
      const double w12 = 1 / ((1 - u) * (1 - u) + v * v);
      const double w22 = 1 / (u * u + v * v);
      const double expected =
          (w11 * p11 + w21 * p21 + w12 * p12 + w22 * p22) / (w11 + w21 + w12 + w22);
      EXPECT_NEAR(js.shape(Eigen::Vector2d(rx, ry))[0], expected, 1e-13);
    }
  }
  // No division by zero anywhere: corners, edges, the centre.
  for (double rx : {0.2, 0.6, 1.0}) {
    for (double ry : {-0.3, 0.1, 0.5}) {
      for (double v : js.shape(Eigen::Vector2d(rx, ry))) EXPECT_TRUE(std::isfinite(v));
    }
  }
}

TEST(Shape, OutsideTheRangeIsClampedAndReported) {
  const JointShapes js = grid({5}, {0}, {160 * kDeg}, Interpolator::Cubic);
  std::vector<ShapeClamp> clamps;
  const auto at = js.shape(Eigen::VectorXd::Constant(1, 170 * kDeg), &clamps);
  ASSERT_EQ(clamps.size(), 1u);
  EXPECT_EQ(clamps[0].parameter, 0);
  EXPECT_NEAR(clamps[0].applied, 160 * kDeg, 1e-15);
  EXPECT_LT(maxAbsDiff(at, js.standards.back().state), 1e-12);
  clamps.clear();
  js.shape(Eigen::VectorXd::Constant(1, 80 * kDeg), &clamps);
  EXPECT_TRUE(clamps.empty());
}

TEST(Shape, AnglesWrapByWholeTurns) {
  const JointShapes js = grid({7}, {-170 * kDeg}, {170 * kDeg}, Interpolator::Multilinear);
  std::vector<ShapeClamp> clamps;
  EXPECT_LT(maxAbsDiff(js.shape(Eigen::VectorXd::Constant(1, 350 * kDeg), &clamps),
                       js.shape(Eigen::VectorXd::Constant(1, -10 * kDeg))),
            1e-12);
  EXPECT_TRUE(clamps.empty());
  // 178 degrees lies between the ends' 170 and -170 (= 190): clamped to the nearer end.
  js.shape(Eigen::VectorXd::Constant(1, 178 * kDeg), &clamps);
  ASSERT_EQ(clamps.size(), 1u);
  EXPECT_NEAR(clamps[0].applied, 170 * kDeg, 1e-12);
}

TEST(Shape, GridMethodsRefuseScatteredStandards) {
  JointShapes js = grid({3, 3}, {0, 0}, {1, 1}, Interpolator::Multilinear);
  js.standards.pop_back();
  EXPECT_THROW(js.prepare(), ModelError);
  js.method = Interpolator::RadialBasis;
  EXPECT_NO_THROW(js.prepare());
}

TEST(Shape, ANewStandardInterpolatedEditedAndAddedIsReturnedAtItsKey) {
  // Thesis 6.2: interpolate at a new orientation, edit, save as a standard.
  JointShapes js = grid({3}, {0}, {2}, Interpolator::Cubic);
  js.method = Interpolator::RadialBasis;
  js.prepare();
  StandardShape s = js.interpolateStandard(Eigen::VectorXd::Constant(1, 0.7), "new");
  s.state[1] += 0.05;
  js.addStandard(s);
  EXPECT_LT(maxAbsDiff(js.shape(Eigen::VectorXd::Constant(1, 0.7)), s.state), 1e-12);
  EXPECT_EQ(js.standards.size(), 4u);
}

TEST(Shape, StateRoundTripsThroughTheBodyAndItsMirror) {
  Body b = models::bentChain(2, 5, 6, 30);
  b.segment(0).rings[2].twist = 0.2;
  const std::vector<int> seg = {0, 1};
  const std::vector<double> s = shapeStateOf(b, seg);
  Body c = b;
  setShapeState(c, seg, s);
  EXPECT_EQ(shapeStateOf(c, seg), s);
  setShapeState(c, seg, s, true);
  EXPECT_DOUBLE_EQ(c.segment(0).rings[2].twist, -0.2);
  EXPECT_DOUBLE_EQ(c.segment(0).rings[1].points[1].x(), -b.segment(0).rings[1].points[5].x());
  EXPECT_NO_THROW(c.validate());
  EXPECT_THROW(setShapeState(c, {0}, s), ModelError);
}

// Thesis 4.3.3 claims an error of O(1/n + 1/m) for n x m standards. This measures each
// interpolator against a smooth truth on grids of 2, 3, 5, 9, 17 standards an axis, writes the
// table (README.md quotes it) and checks the orders that each method's construction promises.
TEST(ShapeAccuracy, ErrorShrinksWithTheNumberOfStandardsAtEachMethodsOrder) {
  const std::vector<int> counts = {2, 3, 5, 9, 17};
  const double lo[2] = {0, -45 * kDeg}, hi[2] = {160 * kDeg, 45 * kDeg};
  std::FILE* out = std::fopen("shape_accuracy.md", "w");
  ASSERT_NE(out, nullptr);
  std::fprintf(out, "| standards an axis |");
  for (int n : counts) std::fprintf(out, " %d x %d |", n, n);
  std::fprintf(out, " measured order |\n|---|");
  for (size_t i = 0; i <= counts.size(); ++i) std::fprintf(out, "---|");
  std::fprintf(out, "\n");
  for (Interpolator m : kAll) {
    std::vector<double> err;
    for (int n : counts) {
      const JointShapes js = grid({n, n}, {lo[0], lo[1]}, {hi[0], hi[1]}, m, 1);
      double worst = 0;
      for (int i = 0; i <= 60; ++i) {
        for (int j = 0; j <= 60; ++j) {
          const Eigen::Vector2d q(lo[0] + (hi[0] - lo[0]) * i / 60.0,
                                  lo[1] + (hi[1] - lo[1]) * j / 60.0);
          worst = std::max(worst, std::abs(js.shape(q)[0] - truth(q, 1)[0]));
        }
      }
      err.push_back(worst);
    }
    // Order p in error ~ h^p, from the last two grids (h halves from 9 to 17 standards).
    const double order = std::log2(err[err.size() - 2] / err.back());
    std::fprintf(out, "| %s |", toString(m));
    for (double e : err) std::fprintf(out, " %.2e |", e);
    std::fprintf(out, " %.2f |\n", order);
    for (size_t k = 1; k < err.size(); ++k) EXPECT_LT(err[k], err[k - 1]) << toString(m);
    switch (m) {
      case Interpolator::Multilinear:
        EXPECT_GT(order, 1.8);
        break;
      case Interpolator::Cubic:
        EXPECT_GT(order, 2.7);
        break;
      case Interpolator::InverseSquare:
        EXPECT_GT(order, 0.9);
        break;
      case Interpolator::RadialBasis:
        EXPECT_GT(order, 1.8);
        break;
    }
  }
  std::fclose(out);
}

TEST(ShapeFile, SaveThenLoadGivesTheSameStandards) {
  Body b = models::bentChain(2, 5, 6, 0);
  JointShapes js;
  js.child = b.segment(1).name;
  js.parent = b.segment(0).name;
  js.parameters = {ShapeParameter::ChildRx};
  js.takeLayoutFrom(b);
  for (int k = 0; k < 3; ++k) {
    Body c = b;
    c.segment(1).rings[0].tilt = 0.1 * k;
    c.segment(0).rings[3].points[2] *= 1 + 0.1 * k;
    js.standards.push_back(
        {Eigen::VectorXd::Constant(1, 0.5 * k), shapeStateOf(c, {0, 1}), "k" + std::to_string(k)});
  }
  js.prepare();
  const std::string text = formatJointShapes(js);
  const JointShapes back = parseJointShapes(text, "s.json");
  EXPECT_EQ(formatJointShapes(back), text);
  ASSERT_EQ(back.standards.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_LT(maxAbsDiff(back.standards[i].state, js.standards[i].state), 1e-15);
  }
  EXPECT_NO_THROW(checkJointShapesFit(back, b));
}

TEST(ShapeFile, ErrorsNameTheFileAndPlace) {
  auto err = [](const std::string& text) {
    try {
      parseJointShapes(text, "s.json");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(err("{\"format\": \"human-shapes\", \"version\": 1, \"joint\": \"a\", \"parent\": "
                "\"b\", \"parameters\": [\"rq\"], \"standards\": []}"),
            "s.json:1:86: unknown parameter \"rq\" (known: rx, ry, rz, parent_rz)");
  EXPECT_EQ(err("{\"format\": \"human-shapes\", \"version\": 1, \"joint\": \"a\", \"parent\": "
                "\"b\", \"parameters\": [\"rx\"], \"standards\": []}"),
            "s.json:1:106: there are no standards");
}
