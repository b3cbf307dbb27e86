// The nlopt, eigen and ipopt fitters (and multistart, for every fitter):
// known parameters recovered from noise-free synthetic samples, bounds,
// metrics, and the names they accept.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/fit/fitter.h"
#include "alta/model/model.h"
#include "alta/param/parametrization.h"
#include "fit_test_util.h"

namespace alta::fit {
namespace {

using test::synthetic;

// Lambert + Beckmann, RGB, one alpha for all channels; fitted from the
// components' defaults (kd 0.5, ks 0.5, alpha 0.3).
model::Model rgb_truth() {
  auto truth = model::Model::parse("lambert + beckmann", 3);
  truth.parameter("kd").values = {0.1, 0.2, 0.3};
  truth.parameter("ks").values = {0.5, 0.4, 0.3};
  truth.parameter("alpha").values = {0.15};
  truth.relayout();
  return truth;
}

std::vector<double> free_values(const model::Model& m) {
  std::vector<double> x(static_cast<std::size_t>(m.free_count()));
  m.get_free(x.data());
  return x;
}

// Fits a default Lambert + Beckmann to the RGB truth and checks every
// parameter within `relative`.
model::FitSummary expect_recovers(const FitOptions& options, double relative,
                                  std::size_t samples = 20000) {
  const auto truth = rgb_truth();
  const auto data = synthetic(truth, samples, 1);
  auto m = model::Model::parse("lambert + beckmann", 3);
  const auto s = fit(m, data, options);
  EXPECT_TRUE(s.converged) << s.termination;
  EXPECT_EQ(s.fitter, options.fitter);
  EXPECT_EQ(s.metric, name(options.metric));
  if (options.effective_max_theta() >= M_PI / 2) {
    EXPECT_EQ(s.samples, data.count());
  }
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.initial_cost, 1.0);
  EXPECT_LT(s.final_cost, s.initial_cost);
  EXPECT_GT(s.seconds, 0);
  EXPECT_EQ(m.fit_summary().final_cost, s.final_cost);
  const auto got = free_values(m), want = free_values(truth);
  const auto names = m.free_names();
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], want[i], relative * want[i]) << names[i] << " " << s.termination;
  return s;
}

// The local fitters themselves, from the model's start: the global stage
// before them has tests of its own (fit_global_test).
FitOptions with_fitter(const std::string& fitter, const std::string& algorithm = "") {
  FitOptions o;
  o.fitter = fitter;
  o.algorithm = algorithm;
  o.global = false;
  return o;
}

TEST(FitFitters, KnowsEveryFitterByName) {
  EXPECT_EQ(fitter_names(), (std::vector<std::string>{"ceres", "eigen", "ipopt", "nlopt"}));
}

TEST(FitFitters, NloptLbfgsRecoversLambertPlusBeckmann) {
  const auto s = expect_recovers(with_fitter("nlopt"), 1e-6);
  EXPECT_NE(s.termination.find("LD_LBFGS"), std::string::npos) << s.termination;
  EXPECT_LT(s.final_cost, 1e-12);
}

TEST(FitFitters, NloptTakesAlgorithmsByNameInAnyCase) {
  const auto s = expect_recovers(with_fitter("nlopt", "nlopt_ld_slsqp"), 1e-6);
  EXPECT_NE(s.termination.find("LD_SLSQP"), std::string::npos) << s.termination;
}

TEST(FitFitters, NloptDerivativeFreeRecoversLambertPlusBeckmann) {
  auto o = with_fitter("nlopt", "LN_BOBYQA");
  o.max_iterations = 3000;
  const auto s = expect_recovers(o, 1e-4, 4000);
  EXPECT_NE(s.termination.find("of the cost"), std::string::npos) << s.termination;
}

TEST(FitFitters, EigenRecoversLambertPlusBeckmann) {
  const auto s = expect_recovers(with_fitter("eigen"), 1e-8);
  EXPECT_LT(s.final_cost, 1e-16);
  EXPECT_NE(s.termination.find("change of variables"), std::string::npos) << s.termination;
}

TEST(FitFitters, IpoptRecoversLambertPlusBeckmann) {
  const auto s = expect_recovers(with_fitter("ipopt"), 1e-6);
  EXPECT_LT(s.final_cost, 1e-10);
}

TEST(FitFitters, NloptLogMetric) {
  auto o = with_fitter("nlopt");
  o.metric = Metric::kLog;
  expect_recovers(o, 1e-6);
}

TEST(FitFitters, EigenCosineMetric) {
  auto o = with_fitter("eigen");
  o.metric = Metric::kCosine;
  const auto s = expect_recovers(o, 1e-8);
  EXPECT_LT(s.samples, 20000u);  // the 80 degree cut-off
}

TEST(FitFitters, IpoptRelativeMetric) {
  auto o = with_fitter("ipopt");
  o.metric = Metric::kRelative;
  expect_recovers(o, 1e-6);
}

// Where the data's optimum has kd < 0, the fit ends on kd's lower bound 0
// (and stays within every bound).
TEST(FitFitters, EndOnABoundTheOptimumIsBeyond) {
  auto truth = model::Model::parse("lambert + beckmann", 1);
  truth.parameter("kd").values = {-0.05};
  truth.parameter("ks").values = {0.5};
  truth.parameter("alpha").values = {0.15};
  truth.relayout();
  const auto data = synthetic(truth, 5000, 2);
  for (const char* fitter : {"ceres", "nlopt", "eigen", "ipopt"}) {
    auto m = model::Model::parse("lambert + beckmann", 1);
    const auto s = fit(m, data, with_fitter(fitter));
    const double kd = m.parameter("kd").values[0];
    EXPECT_GE(kd, 0.0) << fitter;
    EXPECT_NEAR(kd, 0.0, 1e-6) << fitter << ": " << s.termination;
    EXPECT_GE(m.parameter("ks").values[0], 0.0) << fitter;
    EXPECT_GE(m.parameter("alpha").values[0], 1e-4) << fitter;
    EXPECT_LT(s.final_cost, s.initial_cost) << fitter;
  }
}

// A start exactly on a bound: eigen's change of variables must not hold it
// there (dx/dt = 0 on the bound).
TEST(FitFitters, EigenLeavesAStartOnABound) {
  const auto truth = rgb_truth();
  const auto data = synthetic(truth, 5000, 3);
  auto m = model::Model::parse("lambert + beckmann", 3);
  m.parameter("kd").values = {0, 0, 0};
  m.relayout();
  const auto s = fit(m, data, with_fitter("eigen"));
  EXPECT_TRUE(s.converged) << s.termination;
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(m.parameter("kd").values[static_cast<std::size_t>(c)],
                truth.parameter("kd").values[static_cast<std::size_t>(c)], 1e-8);
}

TEST(FitFitters, NloptGlobalAlgorithmWithinFiniteBounds) {
  auto truth = model::Model::parse("lambert + beckmann", 1);
  truth.parameter("kd").values = {0.2};
  truth.parameter("ks").values = {0.6};
  truth.parameter("alpha").values = {0.15};
  truth.relayout();
  const auto data = synthetic(truth, 2000, 4);
  auto m = model::Model::parse("lambert + beckmann", 1);
  // Global algorithms search a box: an unbounded albedo is refused, and
  // named.
  try {
    fit(m, data, with_fitter("nlopt", "GN_DIRECT_L"));
    ADD_FAILURE() << "an infinite bound was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lambert.kd"), std::string::npos) << e.what();
    // The setting that keeps it, by the field a program maps to its flag.
    EXPECT_NE(e.message({{"fix", "--fix"}}).find("(--fix lambert.kd)"), std::string::npos)
        << e.what();
  }
  m.parameter("kd").upper = 1;
  m.parameter("ks").upper = 1;
  m.parameter("alpha").upper = 1;
  m.relayout();
  auto o = with_fitter("nlopt", "GN_DIRECT_L");
  o.max_iterations = 3000;
  const auto s = fit(m, data, o);
  EXPECT_NEAR(m.parameter("kd").values[0], 0.2, 0.02) << s.termination;
  EXPECT_NEAR(m.parameter("ks").values[0], 0.6, 0.06) << s.termination;
  EXPECT_NEAR(m.parameter("alpha").values[0], 0.15, 0.015) << s.termination;
  // MLSL runs LD_LBFGS from its quasi-random points: the truth exactly.
  m = model::Model::parse("lambert + beckmann", 1);
  m.parameter("kd").upper = 1;
  m.parameter("ks").upper = 1;
  m.parameter("alpha").upper = 1;
  m.relayout();
  o.algorithm = "G_MLSL_LDS";
  o.max_iterations = 2000;
  const auto g = fit(m, data, o);
  EXPECT_NEAR(m.parameter("alpha").values[0], 0.15, 1e-6) << g.termination;
}

// Two Beckmann lobes started alike have equal derivatives: nlopt's and
// ipopt's quasi-Newton steps keep them equal, and the single start ends
// in the symmetric local minimum, one lobe's worth of fit (cost 4.9).
// Random starts tell the lobes apart. (ceres' and eigen's
// Levenberg-Marquardt break the symmetry by rounding in their
// rank-deficient linear algebra and find the truth from one start.)
TEST(FitFitters, MultistartFindsABetterMinimum) {
  const auto data = test::synthetic(test::two_beckmann_lobes(), 2000, 5);
  for (const char* fitter : {"ceres", "nlopt", "eigen", "ipopt"}) {
    const bool symmetric = fitter == std::string("nlopt") || fitter == std::string("ipopt");
    auto single = model::Model::parse("beckmann + beckmann", 1);
    auto o = with_fitter(fitter);  // the global stage finds the truth from one start
    const auto one = fit(single, data, o);
    if (symmetric) {
      EXPECT_GT(one.final_cost, 1.0) << fitter << ": " << one.termination;
    }
    auto many = model::Model::parse("beckmann + beckmann", 1);
    o.multistart = 6;
    const auto best = fit(many, data, o);
    EXPECT_LE(best.final_cost, one.final_cost) << fitter;
    EXPECT_LT(best.final_cost, 1e-10) << fitter << ": " << best.termination;
    EXPECT_TRUE(best.converged) << fitter << ": " << best.termination;
    EXPECT_EQ(best.initial_cost, one.initial_cost) << fitter;
    EXPECT_GT(best.iterations, one.iterations) << fitter;
    EXPECT_NE(best.termination.find("best of 6 starts"), std::string::npos) << best.termination;
    EXPECT_EQ(many.fit_summary().final_cost, best.final_cost);
    // The kept parameters are those of the best start.
    const auto x = free_values(many);
    EXPECT_NEAR(std::min(x[1], x[3]), 0.1, 1e-6) << fitter;
    EXPECT_NEAR(std::max(x[1], x[3]), 0.5, 1e-6) << fitter;
  }
}

TEST(FitFitters, MultistartIsReproducibleAndNeverWorse) {
  const auto truth = rgb_truth();
  const auto data = synthetic(truth, 3000, 6);
  auto o = with_fitter("nlopt");
  o.max_iterations = 30;  // stopped early: the starts end at different costs
  auto single = model::Model::parse("lambert + beckmann", 3);
  const auto one = fit(single, data, o);
  o.multistart = 4;
  o.seed = 7;
  auto a = model::Model::parse("lambert + beckmann", 3);
  auto b = model::Model::parse("lambert + beckmann", 3);
  const auto sa = fit(a, data, o);
  const auto sb = fit(b, data, o);
  EXPECT_LE(sa.final_cost, one.final_cost);
  EXPECT_EQ(sa.final_cost, sb.final_cost);
  EXPECT_EQ(free_values(a), free_values(b));
}

TEST(FitFitters, ResultsDoNotDependOnTheThreadCount) {
  const auto data = synthetic(rgb_truth(), 9000, 7);
  auto o = with_fitter("nlopt");
  o.threads = 1;
  auto one = model::Model::parse("lambert + beckmann", 3);
  const auto s1 = fit(one, data, o);
  o.threads = 3;
  auto three = model::Model::parse("lambert + beckmann", 3);
  const auto s3 = fit(three, data, o);
  EXPECT_EQ(free_values(one), free_values(three));
  EXPECT_EQ(s1.iterations, s3.iterations);
}

TEST(FitFitters, RejectsUnknownNames) {
  auto m = model::Model::parse("lambert", 1);
  const auto data = synthetic(m, 10, 8);
  EXPECT_THROW(fit(m, data, with_fitter("levmar")), UsageError);
  EXPECT_THROW(with_fitter("levmar").validate(), UsageError);
  EXPECT_THROW(fit(m, data, with_fitter("nlopt", "LD_NOPE")), UsageError);
  EXPECT_THROW(with_fitter("nlopt", "LD_NOPE").validate(), UsageError);
  try {
    with_fitter("nlopt", "LD_NOPE").validate();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'LD_NOPE'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("LD_LBFGS"), std::string::npos) << e.what();
  }
  // Compiled out of Debian's NLopt.
  EXPECT_THROW(with_fitter("nlopt", "GD_STOGO").validate(), UsageError);
  // Only nlopt has algorithms.
  EXPECT_THROW(with_fitter("eigen", "LD_LBFGS").validate(), UsageError);
  EXPECT_THROW(with_fitter("ceres", "dogleg").validate(), UsageError);
  EXPECT_NO_THROW(with_fitter("NLopt", "ln_sbplx").validate());
  auto o = with_fitter("ipopt");
  o.multistart = 0;
  EXPECT_THROW(o.validate(), UsageError);
}

TEST(FitFitters, EveryFitterRejectsEmptyData) {
  FitData empty;
  for (const auto& f : fitter_names()) {
    auto m = model::Model::parse("lambert", 1);
    EXPECT_THROW(fit(m, empty, with_fitter(f)), DataError) << f;
  }
}

}  // namespace
}  // namespace alta::fit
