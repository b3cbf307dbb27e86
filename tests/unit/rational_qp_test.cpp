// The QP backends and the vertical-segment fitters rational-qp and
// rational-parallel (alta::rational).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "alta/error.h"
#include "alta/fit/qp.h"
#include "alta/fit/vertical_segments.h"
#include "alta/io/alta_data_reader.h"
#include "alta/stream/sink.h"
#include "rational_test_data.h"
#include "test_util.h"

namespace alta::fit {
namespace {

using namespace alta::rational;

RationalData kirby2_with_intervals(double dt) {
  RationalData data = test::rational_data("Kirby2.dat");
  data.make_intervals(dt, IntervalWidth::kAbsolute);
  return data;
}

using test::unknown_input;

// How many values of f, evaluated here and compared with the data's own
// bounds, fall outside their intervals.
int values_outside(const RationalFunction& f, const RationalData& data) {
  int outside = 0;
  std::vector<double> out(static_cast<std::size_t>(f.channels()));
  for (std::size_t i = 0; i < data.count(); ++i) {
    f.evaluate(data.input(i), out.data());
    for (int c = 0; c < f.channels(); ++c)
      if (!(out[static_cast<std::size_t>(c)] >= data.lower(i)[c] &&
            out[static_cast<std::size_t>(c)] <= data.upper(i)[c]))
        ++outside;
  }
  return outside;
}

// ---- the QP backends ----------------------------------------------------

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The backends the fitters' QPs are tested with: CLP's quadratic simplex is
// not reliable on them (qp.h).
constexpr QpBackend kFitBackends[] = {QpBackend::kGoldfarbIdnani, QpBackend::kCgal,
                                      QpBackend::kIpopt};
// The backends of linear programs.
constexpr QpBackend kLpBackends[] = {QpBackend::kClp, QpBackend::kCgal, QpBackend::kIpopt};

// min 1/2 x^T H x, H = [2 1; 1 2], subject to x1 + x2 >= 4, x1 - x2 >= 1,
// x1 >= -5. Both first rows are active: x = (2.5, 1.5), and
// H x = (6.5, 5.5) = 6 (1, 1) + 0.5 (1, -1), so lambda = (6, 0.5, 0).
QuadraticProgram small_qp() {
  QuadraticProgram qp;
  qp.hessian.resize(2, 2);
  qp.hessian << 2, 1, 1, 2;
  qp.gradient = Eigen::VectorXd::Zero(2);
  qp.constraints.resize(3, 2);
  qp.constraints << 1, 1, 1, -1, 1, 0;
  qp.lower_bounds.resize(3);
  qp.lower_bounds << 4, 1, -5;
  return qp;
}

// The KKT conditions' largest violation: stationarity, primal feasibility,
// dual feasibility and complementarity.
double kkt_violation(const QuadraticProgram& qp, const QpSolution& s) {
  const Eigen::VectorXd slack = qp.constraints * s.x - qp.lower_bounds;
  const Eigen::VectorXd stationarity =
      qp.hessian * s.x + qp.gradient - qp.constraints.transpose() * s.multipliers;
  double worst = stationarity.cwiseAbs().maxCoeff();
  for (int i = 0; i < qp.rows(); ++i) {
    worst = std::max(worst, -slack[i]);
    worst = std::max(worst, -s.multipliers[i]);
    worst = std::max(worst, std::abs(s.multipliers[i] * slack[i]));
  }
  return worst;
}

TEST(RationalQp, EveryBackendSolvesASmallQpToItsAnalyticOptimum) {
  const QuadraticProgram qp = small_qp();
  for (QpBackend backend : all_qp_backends()) {
    const QpSolution s = solve_qp(qp, backend);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << name(backend) << ": " << s.message;
    EXPECT_NEAR(s.x[0], 2.5, 1e-9) << name(backend);
    EXPECT_NEAR(s.x[1], 1.5, 1e-9) << name(backend);
    ASSERT_EQ(s.multipliers.size(), 3);
    EXPECT_NEAR(s.multipliers[0], 6, 1e-8) << name(backend);
    EXPECT_NEAR(s.multipliers[1], 0.5, 1e-8) << name(backend);
    EXPECT_NEAR(s.multipliers[2], 0, 1e-8) << name(backend);
    EXPECT_LT(kkt_violation(qp, s), 1e-8) << name(backend);
  }
}

TEST(RationalQp, EveryBackendHonoursVariableBounds) {
  // small_qp() with x2 <= 1: then x = (3, 1), H x = (7, 5) = 7 (1, 1) +
  // 2 (0, -1), the bound's multiplier 2 and the rows' (7, 0, 0).
  QuadraticProgram qp = small_qp();
  qp.variable_lower = Eigen::Vector2d(-kInfinity, -kInfinity);
  qp.variable_upper = Eigen::Vector2d(kInfinity, 1);
  for (QpBackend backend : all_qp_backends()) {
    const QpSolution s = solve_qp(qp, backend);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << name(backend) << ": " << s.message;
    EXPECT_NEAR(s.x[0], 3, 1e-9) << name(backend);
    EXPECT_NEAR(s.x[1], 1, 1e-9) << name(backend);
    EXPECT_NEAR(s.multipliers[0], 7, 1e-8) << name(backend);
    EXPECT_NEAR(s.multipliers[1], 0, 1e-8) << name(backend);
  }
}

TEST(RationalQp, LpBackendsSolveALinearProgramWithBounds) {
  // min x1 + x2 subject to x1 + 2 x2 >= 2, 3 x1 + x2 >= 3, 0 <= x <= 10:
  // the vertex (0.8, 0.6).
  QuadraticProgram lp;
  lp.gradient = Eigen::Vector2d(1, 1);
  lp.constraints.resize(2, 2);
  lp.constraints << 1, 2, 3, 1;
  lp.lower_bounds = Eigen::Vector2d(2, 3);
  lp.variable_lower = Eigen::Vector2d(0, 0);
  lp.variable_upper = Eigen::Vector2d(10, 10);
  EXPECT_EQ(solve_qp(lp, QpBackend::kGoldfarbIdnani).status, QpStatus::kFailed);
  for (QpBackend backend : kLpBackends) {
    const QpSolution s = solve_qp(lp, backend);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << name(backend) << ": " << s.message;
    EXPECT_NEAR(s.x[0], 0.8, 1e-9) << name(backend);
    EXPECT_NEAR(s.x[1], 0.6, 1e-9) << name(backend);
  }
}

TEST(RationalQp, EveryBackendReportsAnInfeasibleProgram) {
  QuadraticProgram qp = small_qp();
  qp.constraints.resize(2, 2);
  qp.constraints << 1, 0, -1, 0;  // x1 >= 1 and x1 <= 0
  qp.lower_bounds = Eigen::Vector2d(1, 0);
  for (QpBackend backend : all_qp_backends())
    EXPECT_EQ(solve_qp(qp, backend).status, QpStatus::kInfeasible) << name(backend);
}

// Random strictly convex programs, some feasible and some not: right-hand
// sides around a random point, where negative offsets keep it feasible and
// larger positive ones (odd trials) make some programs infeasible.
QuadraticProgram random_program(std::mt19937& rng, int trial) {
  std::normal_distribution<double> normal(0, 1);
  const int n = 3 + trial % 6, m = 4 + 3 * (trial % 7);
  QuadraticProgram qp;
  const Eigen::MatrixXd f = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  qp.hessian = f * f.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.gradient = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
  qp.constraints = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return normal(rng); });
  const Eigen::VectorXd center = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
  const double push = trial % 2 ? 3.0 : -0.5;
  qp.lower_bounds =
      qp.constraints * center + Eigen::VectorXd::NullaryExpr(m, [&] { return push + normal(rng); });
  return qp;
}

TEST(RationalQp, DoublePrecisionBackendsAgreeWithTheExactSolverOnRandomPrograms) {
  // The same status, and at an optimum the same point and KKT conditions
  // that hold, to 1e-8 for both: Ipopt, stopping at its tolerance (1e-10)
  // from the optimum, is within 4e-10 in x and 1e-10 in the KKT conditions
  // there.
  for (QpBackend backend : {QpBackend::kGoldfarbIdnani, QpBackend::kIpopt}) {
    std::mt19937 rng(11);
    int feasible = 0, infeasible = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const QuadraticProgram qp = random_program(rng, trial);
      const QpSolution dense = solve_qp(qp, backend);
      const QpSolution exact = solve_qp(qp, QpBackend::kCgal);
      ASSERT_EQ(dense.status, exact.status)
          << name(backend) << ", trial " << trial << ": " << dense.message;
      if (exact.status == QpStatus::kInfeasible) {
        ++infeasible;
        continue;
      }
      ASSERT_EQ(exact.status, QpStatus::kOptimal);
      ++feasible;
      EXPECT_LT((dense.x - exact.x).norm(), 1e-8 * (1 + exact.x.norm()))
          << name(backend) << ", trial " << trial;
      EXPECT_LT(kkt_violation(qp, dense), 1e-8) << name(backend) << ", trial " << trial;
      EXPECT_LT(kkt_violation(qp, exact), 1e-8) << "trial " << trial;
    }
    EXPECT_GT(feasible, 5);
    EXPECT_GT(infeasible, 5);
  }
}

TEST(RationalQp, BackendNamesAndSizeChecks) {
  EXPECT_EQ(parse_qp_backend("CGAL"), QpBackend::kCgal);
  EXPECT_EQ(parse_qp_backend("clp"), QpBackend::kClp);
  EXPECT_EQ(parse_qp_backend("Goldfarb-Idnani"), QpBackend::kGoldfarbIdnani);
  EXPECT_EQ(parse_qp_backend("Ipopt"), QpBackend::kIpopt);
  EXPECT_EQ(all_qp_backends().size(), 4u);
  for (QpBackend backend : all_qp_backends()) EXPECT_EQ(parse_qp_backend(name(backend)), backend);
  try {
    parse_qp_backend("quadprog");
    FAIL() << "quadprog was accepted";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown QP solver 'quadprog'; known: goldfarb-idnani, clp, cgal, ipopt");
  }
  QuadraticProgram qp = small_qp();
  qp.lower_bounds.resize(2);
  EXPECT_THROW(solve_qp(qp, QpBackend::kClp), UsageError);
}

TEST(RationalQp, NonFiniteCoefficientsAreRefusedByEveryBackend) {
  for (QpBackend backend : all_qp_backends()) {
    QuadraticProgram qp = small_qp();
    qp.gradient[1] = std::nan("");
    EXPECT_THROW(solve_qp(qp, backend), UsageError) << name(backend);
    qp = small_qp();
    qp.constraints(0, 0) = kInfinity;
    EXPECT_THROW(solve_qp(qp, backend), UsageError) << name(backend);
    qp = small_qp();
    qp.variable_lower = Eigen::Vector2d(std::nan(""), 0);
    qp.variable_upper = Eigen::Vector2d(kInfinity, kInfinity);
    EXPECT_THROW(solve_qp(qp, backend), UsageError) << name(backend);
  }
}

TEST(RationalQp, CrossedVariableBoundsAreInfeasibleForEveryBackend) {
  QuadraticProgram qp = small_qp();
  qp.variable_lower = Eigen::Vector2d(0, 2);
  qp.variable_upper = Eigen::Vector2d(1, 1);
  for (QpBackend backend : all_qp_backends()) {
    const QpSolution s = solve_qp(qp, backend);
    EXPECT_EQ(s.status, QpStatus::kInfeasible) << name(backend);
    EXPECT_EQ(s.message, "infeasible: the bounds of variable 1 cross");
  }
}

TEST(RationalQp, IpoptIsSafeFromSeveralThreadsAtOnce) {
  // Debian 12's Ipopt (3.11) runs MUMPS, which is not thread-safe, without
  // a lock of its own: without qp_ipopt.cpp's, two threads crashed in
  // MUMPS within a few hundred solves.
  const QuadraticProgram qp = small_qp();
  constexpr int kThreads = 4, kSolves = 20;
  std::vector<int> wrong(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kSolves; ++k) {
        const QpSolution s = solve_qp(qp, QpBackend::kIpopt);
        if (s.status != QpStatus::kOptimal || std::abs(s.x[0] - 2.5) > 1e-9 ||
            std::abs(s.x[1] - 1.5) > 1e-9)
          ++wrong[static_cast<std::size_t>(t)];
      }
    });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[static_cast<std::size_t>(t)], 0) << t;
}

// ---- rational-qp --------------------------------------------------------

TEST(RationalVerticalSegments, Kirby2WithinPlusMinusPointOneAtFourAndFourTerms) {
  const RationalData data = kirby2_with_intervals(0.1);
  for (QpBackend backend : kFitBackends) {
    VerticalSegmentOptions o;
    o.numerator_terms = 4;
    o.denominator_terms = 4;
    o.backend = backend;
    const IntervalFitResult r = fit_vertical_segments(data, o);
    const IntervalFitSummary& s = r.summary;
    EXPECT_TRUE(s.interpolates) << name(backend) << ": " << s.termination;
    EXPECT_FALSE(s.infeasible);
    EXPECT_EQ(s.violated_intervals, 0u);
    EXPECT_EQ(values_outside(r.function, data), 0) << name(backend);
    EXPECT_EQ(s.fitter, "rational-qp");
    EXPECT_EQ(s.solver, std::string(name(backend)));
    EXPECT_EQ(s.numerator_terms, 4);
    EXPECT_EQ(s.denominator_terms, 4);
    EXPECT_EQ(s.samples, 151u);
    EXPECT_LE(s.linf, 0.1);
    EXPECT_GT(s.l2, 0);
    EXPECT_LT(s.active_samples, 151u);  // incremental: not every sample was needed
    EXPECT_GE(s.iterations, 1);
  }
}

TEST(RationalVerticalSegments, EveryQpBackendFindsTheSameFunction) {
  // Each program's optimum is unique (a strictly convex objective), so the
  // double-precision solvers and the exact one take the same rounds and end
  // at the same coefficients: Goldfarb-Idnani to rounding, Ipopt to its
  // tolerance.
  const RationalData data = kirby2_with_intervals(0.1);
  VerticalSegmentOptions o;
  o.numerator_terms = 4;
  o.denominator_terms = 4;
  o.backend = QpBackend::kCgal;
  const IntervalFitResult cgal = fit_vertical_segments(data, o);
  for (QpBackend backend : {QpBackend::kGoldfarbIdnani, QpBackend::kIpopt}) {
    o.backend = backend;
    const IntervalFitResult dense = fit_vertical_segments(data, o);
    ASSERT_EQ(dense.summary.iterations, cgal.summary.iterations) << name(backend);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(dense.function.numerator(0)[j], cgal.function.numerator(0)[j],
                  1e-8 * (1 + std::abs(cgal.function.numerator(0)[j])))
          << name(backend);
      EXPECT_NEAR(dense.function.denominator(0)[j], cgal.function.denominator(0)[j],
                  1e-8 * (1 + std::abs(cgal.function.denominator(0)[j])))
          << name(backend);
    }
  }
}

// Samples of a known rational function of two coordinates, with intervals
// of half-width dt.
RationalData known_rational(int np, int nq, double dt, std::size_t count = 400) {
  stream::SampleBlock b(2, 1, false);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> points;
  for (std::size_t i = 0; i < count; ++i) {
    const double in[2] = {u(rng), 2 * u(rng)};
    const double zero = 0;
    b.push_back(in, &zero);
  }
  RationalFunction truth = function_for_data(RationalData::from_samples(unknown_input(2, 1), b),
                                             Basis::kChebyshev, np, nq);
  std::uniform_real_distribution<double> coefficient(-1, 1);
  for (double& a : truth.numerator(0)) a = coefficient(rng);
  for (double& q : truth.denominator(0)) q = 0.4 / nq * coefficient(rng);
  truth.denominator(0)[0] = 1;
  stream::SampleBlock with_values(2, 1, false);
  const stream::SampleView v = b.view();
  for (std::size_t i = 0; i < v.count; ++i) {
    double y;
    truth.evaluate(v.input(i), &y);
    with_values.push_back(v.input(i), &y);
  }
  RationalData data = RationalData::from_samples(unknown_input(2, 1), with_values);
  data.make_intervals(dt, IntervalWidth::kAbsolute);
  return data;
}

TEST(RationalVerticalSegments, AKnownRationalInterpolatesAtItsOwnSizes) {
  const RationalData data = known_rational(6, 3, 1e-4);
  VerticalSegmentOptions o;
  o.numerator_terms = 6;
  o.denominator_terms = 3;
  const IntervalFitResult r = fit_vertical_segments(data, o);
  EXPECT_TRUE(r.summary.interpolates) << r.summary.termination;
  EXPECT_EQ(values_outside(r.function, data), 0);
  EXPECT_LE(r.summary.linf, 1e-4);
}

// Values alternating between 0 and 1 at 40 points of a line, within 0.1:
// p - lo q changes sign 40 times, which no p/q of a few terms can.
RationalData alternating(std::size_t count = 40) {
  stream::SampleBlock b(1, 1, false);
  for (std::size_t i = 0; i < count; ++i) {
    const double x = static_cast<double>(i) / static_cast<double>(count - 1);
    const double y = i % 2 ? 1 : 0;
    b.push_back(&x, &y);
  }
  RationalData data = RationalData::from_samples(unknown_input(1, 1), b);
  data.make_intervals(0.1, IntervalWidth::kAbsolute);
  return data;
}

TEST(RationalVerticalSegments, AlternatingValuesAreReportedAsNotInterpolating) {
  const RationalData data = alternating();
  for (QpBackend backend : kFitBackends) {
    VerticalSegmentOptions o;
    o.numerator_terms = 3;
    o.denominator_terms = 2;
    o.backend = backend;
    const IntervalFitResult r = fit_vertical_segments(data, o);
    EXPECT_FALSE(r.summary.interpolates) << name(backend);
    EXPECT_TRUE(r.summary.infeasible) << name(backend) << ": " << r.summary.termination;
    EXPECT_NE(r.summary.termination.find("no rational with 3 + 2 terms"), std::string::npos)
        << r.summary.termination;
    EXPECT_GT(r.summary.violated_intervals, 0u);
  }
}

TEST(RationalVerticalSegments, RunningOutOfRoundsIsNeitherSuccessNorProof) {
  VerticalSegmentOptions o;
  o.numerator_terms = 4;
  o.denominator_terms = 4;
  o.max_rounds = 1;
  const IntervalFitResult r = fit_vertical_segments(kirby2_with_intervals(0.1), o);
  EXPECT_FALSE(r.summary.interpolates);
  EXPECT_FALSE(r.summary.infeasible);
  EXPECT_EQ(r.summary.iterations, 1);
  EXPECT_NE(r.summary.termination.find("round limit (1)"), std::string::npos)
      << r.summary.termination;
}

TEST(RationalVerticalSegments, EveryChannelIsFittedOnItsOwn) {
  // Kirby2's values and an affine image of them, as two channels: each
  // interpolates its own intervals at 4 + 4 terms.
  stream::SampleCollector collector;
  io::read_alta_data(test::test_data("Kirby2.dat"), collector);
  const RationalData one = RationalData::from_samples(collector.datasets().at(0).header,
                                                      collector.datasets().at(0).samples);
  stream::SampleBlock b(1, 2, false);
  for (std::size_t i = 0; i < one.count(); ++i) {
    const double y[2] = {one.value(i)[0], 0.5 * one.value(i)[0] + 3};
    b.push_back(one.input(i), y);
  }
  RationalData two = RationalData::from_samples(unknown_input(1, 2), b);
  two.make_intervals(0.1, IntervalWidth::kAbsolute);
  VerticalSegmentOptions o;
  o.numerator_terms = 4;
  o.denominator_terms = 4;
  const IntervalFitResult r = fit_vertical_segments(two, o);
  EXPECT_TRUE(r.summary.interpolates) << r.summary.termination;
  EXPECT_EQ(values_outside(r.function, two), 0);
  EXPECT_EQ(r.function.channels(), 2);
  EXPECT_GE(r.summary.iterations, 2);  // at least one program per channel
}

TEST(RationalVerticalSegments, BadOptionsAndDataAreRefusedWithOneMessage) {
  const RationalData data = kirby2_with_intervals(0.1);
  VerticalSegmentOptions o;
  o.numerator_terms = 0;
  o.denominator_terms = 4;
  try {
    fit_vertical_segments(data, o);
    FAIL() << "np = 0 was accepted";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "the numerator needs at least 1 term (np), not 0");
  }
  o.numerator_terms = 4;
  o.denominator_terms = 0;
  EXPECT_THROW(fit_vertical_segments(data, o), UsageError);
  o.denominator_terms = 4;
  o.denominator_floor = 0;
  EXPECT_THROW(fit_vertical_segments(data, o), UsageError);
  o.denominator_floor = 1;

  // Data without intervals.
  stream::SampleCollector collector;
  io::read_alta_data(test::test_data("Kirby2.dat"), collector);
  auto& d = collector.datasets().at(0);
  const RationalData bare = RationalData::from_samples(d.header, d.samples);
  try {
    fit_vertical_segments(bare, o);
    FAIL() << "data without intervals was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no intervals"), std::string::npos) << e.what();
  }
  // A lower bound above its upper bound is the data's error already.
  stream::Header h = unknown_input(1, 1);
  h.confidence = stream::Confidence::kSymmetric;
  stream::SampleBlock b(1, 1, true);
  const double x = 0, y = 1, lo = 2, up = 0;
  b.push_back(&x, &y, &lo, &up);
  EXPECT_THROW(RationalData::from_samples(h, b), DataError);

  ParallelOptions p;
  p.min_total_terms = 5;
  p.max_total_terms = 4;
  EXPECT_THROW(fit_vertical_segments_parallel(data, p), UsageError);
  p.max_total_terms = 6;
  p.threads = 0;
  EXPECT_THROW(fit_vertical_segments_parallel(data, p), UsageError);
}

// ---- rational-parallel --------------------------------------------------

TEST(RationalParallel, Kirby2FindsTheSmallestInterpolatingSize) {
  const RationalData data = kirby2_with_intervals(0.1);
  ParallelOptions o;
  o.min_total_terms = 2;
  o.max_total_terms = 8;
  const ParallelResult r = fit_vertical_segments_parallel(data, o);
  const IntervalFitSummary& s = r.summary;
  ASSERT_TRUE(s.interpolates) << s.termination;
  EXPECT_EQ(s.fitter, "rational-parallel");
  const int total = s.numerator_terms + s.denominator_terms;
  EXPECT_LE(total, 8);
  EXPECT_EQ(values_outside(r.function, data), 0);
  EXPECT_EQ(r.function.numerator_terms(), s.numerator_terms);
  // Every smaller size was tried and failed; at the size found, the
  // function kept has the least L2 of the splits that interpolate.
  int at_total = 0;
  for (const SizeAttempt& a : r.attempts) {
    const int n = a.numerator_terms + a.denominator_terms;
    ASSERT_LE(n, total);
    if (n < total) {
      EXPECT_FALSE(a.interpolates) << a.numerator_terms << "/" << a.denominator_terms;
    } else {
      ++at_total;
      if (a.interpolates) {
        EXPECT_GE(a.l2, s.l2);
      }
    }
  }
  EXPECT_EQ(at_total, total - 1);
  EXPECT_NE(s.termination.find("N = " + std::to_string(total)), std::string::npos) << s.termination;
}

TEST(RationalParallel, TheSameAnswerWithOneThreadOrTwo) {
  const RationalData data = kirby2_with_intervals(0.1);
  ParallelOptions o;
  o.max_total_terms = 8;
  o.threads = 1;
  const ParallelResult one = fit_vertical_segments_parallel(data, o);
  o.threads = 2;
  const ParallelResult two = fit_vertical_segments_parallel(data, o);
  EXPECT_EQ(one.summary.numerator_terms, two.summary.numerator_terms);
  EXPECT_EQ(one.summary.denominator_terms, two.summary.denominator_terms);
  EXPECT_EQ(one.summary.l2, two.summary.l2);
}

TEST(RationalParallel, IpoptInTwoThreadsTriesAndProvesWhatGoldfarbIdnaniDoes) {
  // 28 sizes, most of them infeasible: Ipopt's restoration phase must
  // prove each so (an interior-point method has no certificate of its own),
  // and its solves in the two threads take turns (qp_ipopt.cpp).
  const RationalData data = kirby2_with_intervals(0.1);
  ParallelOptions o;
  o.max_total_terms = 8;
  const ParallelResult dense = fit_vertical_segments_parallel(data, o);
  o.fit.backend = QpBackend::kIpopt;
  o.threads = 2;
  const ParallelResult ipopt = fit_vertical_segments_parallel(data, o);
  ASSERT_TRUE(ipopt.summary.interpolates) << ipopt.summary.termination;
  EXPECT_EQ(ipopt.summary.numerator_terms, dense.summary.numerator_terms);
  EXPECT_EQ(ipopt.summary.denominator_terms, dense.summary.denominator_terms);
  EXPECT_NEAR(ipopt.summary.l2, dense.summary.l2, 1e-8 * dense.summary.l2);
  EXPECT_EQ(ipopt.summary.iterations, dense.summary.iterations);
  ASSERT_EQ(ipopt.attempts.size(), dense.attempts.size());
  for (std::size_t k = 0; k < dense.attempts.size(); ++k) {
    const SizeAttempt &a = ipopt.attempts[k], &b = dense.attempts[k];
    EXPECT_EQ(a.numerator_terms, b.numerator_terms);
    EXPECT_EQ(a.denominator_terms, b.denominator_terms);
    EXPECT_EQ(a.interpolates, b.interpolates) << b.numerator_terms << "/" << b.denominator_terms;
    EXPECT_EQ(a.infeasible, b.infeasible) << b.numerator_terms << "/" << b.denominator_terms;
  }
}

TEST(RationalParallel, AKnownRationalIsFoundAtItsSizeOrSmaller) {
  const RationalData data = known_rational(3, 3, 1e-6);
  ParallelOptions o;
  o.max_total_terms = 6;
  const ParallelResult r = fit_vertical_segments_parallel(data, o);
  ASSERT_TRUE(r.summary.interpolates) << r.summary.termination;
  EXPECT_LE(r.summary.numerator_terms + r.summary.denominator_terms, 6);
  EXPECT_EQ(values_outside(r.function, data), 0);
}

TEST(RationalParallel, SaysClearlyWhenNoAllowedSizeInterpolates) {
  const RationalData data = alternating();
  ParallelOptions o;
  o.min_total_terms = 2;
  o.max_total_terms = 6;
  const ParallelResult r = fit_vertical_segments_parallel(data, o);
  EXPECT_FALSE(r.summary.interpolates);
  EXPECT_TRUE(r.summary.infeasible) << r.summary.termination;
  EXPECT_EQ(r.attempts.size(), 1u + 2 + 3 + 4 + 5);
  EXPECT_NE(r.summary.termination.find("no rational with np + nq from 2 to 6"), std::string::npos)
      << r.summary.termination;
}

}  // namespace
}  // namespace alta::fit
