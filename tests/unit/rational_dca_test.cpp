// rational-dca, the rational minimax fit (alta::rational).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "alta/error.h"
#include "alta/fit/dca.h"
#include "alta/fit/least_squares.h"
#include "alta/fit/vertical_segments.h"
#include "alta/io/alta_data_reader.h"
#include "alta/stream/sink.h"
#include "rational_test_data.h"
#include "test_util.h"

namespace alta::fit {
namespace {

using namespace alta::rational;

RationalData kirby2() { return test::rational_data("Kirby2.dat"); }

// max_i |f(u_i) - y_i|, evaluated here.
double max_error(const RationalFunction& f, const RationalData& data) {
  double worst = 0;
  for (std::size_t i = 0; i < data.count(); ++i) {
    double v;
    f.evaluate(data.input(i), &v);
    worst = std::max(worst, std::abs(v - data.value(i)[0]));
  }
  return worst;
}

TEST(RationalDca, LowersTheMaximumErrorMonotonicallyAndBeatsLeastSquares) {
  const RationalData data = kirby2();
  for (int terms : {3, 4}) {
    LeastSquaresOptions ls;
    ls.numerator_terms = terms;
    ls.denominator_terms = terms;
    const LeastSquaresResult least_squares = fit_least_squares(data, ls);
    DcaOptions o;
    o.numerator_terms = terms;
    o.denominator_terms = terms;
    const IntervalFitResult r = fit_dca(data, o);
    const IntervalFitSummary& s = r.summary;
    EXPECT_EQ(s.fitter, "rational-dca");
    ASSERT_GE(s.linf_history.size(), 3u) << s.termination;
    for (std::size_t k = 1; k < s.linf_history.size(); ++k)
      EXPECT_LE(s.linf_history[k], s.linf_history[k - 1]) << terms << " terms, step " << k;
    EXPECT_NEAR(s.linf, s.linf_history.back(), 1e-9 * s.linf);
    EXPECT_NEAR(max_error(r.function, data), s.linf, 1e-12);
    // Kirby2: 0.324 against 0.573 at 3 + 3 terms, 0.0395 against 0.0490 at 4 + 4.
    EXPECT_LT(s.linf, least_squares.summary.linf) << terms << " terms: " << s.termination;
    EXPECT_NE(s.termination.find("converged"), std::string::npos) << s.termination;
    EXPECT_TRUE(s.converged);
    // Every step's LP but the last lowered the error.
    EXPECT_EQ(s.iterations, static_cast<int>(s.linf_history.size()));
    // One step is not enough: stopped, not converged.
    DcaOptions one = o;
    one.max_iterations = 1;
    const IntervalFitSummary stopped = fit_dca(data, one).summary;
    EXPECT_FALSE(stopped.converged) << stopped.termination;
    EXPECT_NE(stopped.termination.find("maximum number of iterations"), std::string::npos);
  }
}

TEST(RationalDca, EveryLpSolverReachesTheSameMinimax) {
  // CGAL's exact LPs take seconds here (4.9 s at 3 + 3 terms, 13 s at 4 + 4),
  // Ipopt's interior-point ones 0.8 s.
  const RationalData data = kirby2();
  DcaOptions o;
  o.numerator_terms = 3;
  o.denominator_terms = 3;
  const IntervalFitResult clp = fit_dca(data, o);
  o.backend = QpBackend::kCgal;
  const IntervalFitResult cgal = fit_dca(data, o);
  EXPECT_NEAR(clp.summary.linf, cgal.summary.linf, 1e-6 * cgal.summary.linf);
  o.backend = QpBackend::kIpopt;
  const IntervalFitResult ipopt = fit_dca(data, o);
  EXPECT_NEAR(ipopt.summary.linf, cgal.summary.linf, 1e-6 * cgal.summary.linf)
      << ipopt.summary.termination;
}

TEST(RationalDca, MeetsTheIntervalsItsMinimaxFits) {
  // The minimax error at 4 + 4 terms is below 0.1: the intervals of
  // --dt 0.1 then hold, which the summary counts.
  RationalData data = kirby2();
  data.make_intervals(0.1, IntervalWidth::kAbsolute);
  DcaOptions o;
  o.numerator_terms = 4;
  o.denominator_terms = 4;
  const IntervalFitResult r = fit_dca(data, o);
  ASSERT_LT(r.summary.linf, 0.1) << r.summary.termination;
  EXPECT_TRUE(r.summary.interpolates);
  EXPECT_EQ(r.summary.violated_intervals, 0u);
}

TEST(RationalDca, ItsMinimaxErrorIsTheNarrowestHalfWidthRationalQpCanMeet) {
  // Two fitters, two kinds of program, one fact: a rational of 4 + 4 terms
  // within delta of every value exists for delta just above the minimax
  // error and not for delta just below it.
  DcaOptions o;
  o.numerator_terms = 4;
  o.denominator_terms = 4;
  const double minimax = fit_dca(kirby2(), o).summary.linf;
  VerticalSegmentOptions qp;
  qp.numerator_terms = 4;
  qp.denominator_terms = 4;
  RationalData data = kirby2();
  data.make_intervals(1.01 * minimax, IntervalWidth::kAbsolute);
  const IntervalFitResult above = fit_vertical_segments(data, qp);
  EXPECT_TRUE(above.summary.interpolates) << above.summary.termination;
  data.make_intervals(0.99 * minimax, IntervalWidth::kAbsolute);
  const IntervalFitResult below = fit_vertical_segments(data, qp);
  EXPECT_FALSE(below.summary.interpolates);
  EXPECT_TRUE(below.summary.infeasible) << below.summary.termination;
}

TEST(RationalDca, BadOptions) {
  const RationalData data = kirby2();
  DcaOptions o;
  o.numerator_terms = 3;
  EXPECT_THROW(fit_dca(data, o), UsageError);
  o.denominator_terms = 3;
  o.denominator_floor = 2;
  EXPECT_THROW(fit_dca(data, o), UsageError);
  o.denominator_floor = 1e-6;
  o.backend = QpBackend::kGoldfarbIdnani;
  EXPECT_THROW(fit_dca(data, o), UsageError);
  o.backend = QpBackend::kClp;
  o.numerator_terms = 200;
  EXPECT_THROW(fit_dca(data, o), DataError);
}

}  // namespace
}  // namespace alta::fit
