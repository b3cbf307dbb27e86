// FitOptions::progress: every fitter reports its iterations in order, with
// alta's costs (the full sum of squares), and a last report per start that
// is its summary's; multistart says which start reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "alta/fit/fitter.h"
#include "alta/model/model.h"
#include "fit_test_util.h"

namespace alta::fit {
namespace {

// Samples of Lambert + GGX fitted with Lambert + Beckmann: the fit cannot
// reach zero, so that costs compare relatively at the end.
FitData mismatched_data() {
  auto truth = model::Model::parse("lambert + ggx", 3);
  truth.parameter("kd").values = {0.1, 0.2, 0.3};
  truth.parameter("ks").values = {0.5, 0.4, 0.3};
  truth.parameter("alpha").values = {0.2};
  truth.relayout();
  return test::synthetic(truth, 3000, 11);
}

std::vector<FitProgress> fit_recording(const std::string& fitter, int multistart,
                                       model::FitSummary* summary, bool global = false) {
  static const FitData data = mismatched_data();
  FitOptions o;
  o.fitter = fitter;
  o.multistart = multistart;
  o.global = global;
  std::vector<FitProgress> reports;
  o.progress = [&](const FitProgress& p) { reports.push_back(p); };
  auto m = model::Model::parse("lambert + beckmann", 3);
  *summary = fit(m, data, o);
  return reports;
}

class FitProgressOf : public testing::TestWithParam<const char*> {};

TEST_P(FitProgressOf, ReportsEachIterationThenTheSummary) {
  const std::string fitter = GetParam();
  model::FitSummary s;
  const auto reports = fit_recording(fitter, 1, &s);
  ASSERT_GE(reports.size(), 3u) << s.termination;
  const FitProgress& done = reports.back();
  const std::vector<FitProgress> steps(reports.begin(), reports.end() - 1);

  // The iterations, from the start to the end.
  EXPECT_EQ(steps.front().iteration, 0);
  EXPECT_NEAR(steps.front().cost, s.initial_cost, 1e-9 * s.initial_cost);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_FALSE(steps[i].done) << i;
    EXPECT_EQ(steps[i].start, 0);
    EXPECT_EQ(steps[i].starts, 1);
    if (i > 0) {
      EXPECT_GT(steps[i].iteration, steps[i - 1].iteration) << i;
      EXPECT_GE(steps[i].seconds, steps[i - 1].seconds) << i;
    }
  }
  EXPECT_EQ(steps.back().iteration, s.iterations) << s.termination;
  // The cost of the last iteration is the summary's: a sum of squares,
  // not Ceres' half of it. (eigen's comes from its compressed residual,
  // the summary's from the samples: equal to rounding.)
  EXPECT_GT(s.final_cost, 1e-4);
  EXPECT_NEAR(steps.back().cost, s.final_cost, 1e-9 * s.final_cost) << s.termination;
  EXPECT_LT(s.final_cost, s.initial_cost);

  // Then the start's summary, exactly.
  EXPECT_TRUE(done.done);
  EXPECT_EQ(done.iteration, s.iterations);
  EXPECT_EQ(done.cost, s.final_cost);
  EXPECT_GE(done.seconds, steps.back().seconds);
  EXPECT_LE(done.seconds, s.seconds + 1);
}

TEST_P(FitProgressOf, SaysWhichStartOfMultistartReports) {
  model::FitSummary s;
  const auto reports = fit_recording(GetParam(), 3, &s);
  int start = 0, iterations = 0;
  double lowest = HUGE_VAL;
  for (const auto& p : reports) {
    EXPECT_EQ(p.starts, 3);
    EXPECT_EQ(p.start, start);
    if (p.done) {
      iterations += p.iteration;
      lowest = std::min(lowest, p.cost);
      ++start;
    }
  }
  EXPECT_EQ(start, 3);
  EXPECT_EQ(iterations, s.iterations);
  EXPECT_EQ(lowest, s.final_cost);
}

// The global stage's local fits report as the others, each ending with its
// summary, marked exploring; with every sample in the subsample, the best of
// them is the fit.
TEST_P(FitProgressOf, ReportsTheGlobalStagesLocalFits) {
  model::FitSummary s;
  const auto reports = fit_recording(GetParam(), 1, &s, true);
  int fits = 0, iterations = 0, last = -1;
  double lowest = HUGE_VAL;
  for (const auto& p : reports) {
    EXPECT_TRUE(p.exploring);
    EXPECT_EQ(p.start, 0);
    if (p.done) {
      ++fits;
      iterations += p.iteration;
      lowest = std::min(lowest, p.cost);
      last = -1;
    } else {
      EXPECT_GT(p.iteration, last);
      last = p.iteration;
    }
  }
  EXPECT_NE(s.termination.find("global stage: 48 points of beckmann.alpha scanned, " +
                               std::to_string(fits) + " local fits"),
            std::string::npos)
      << s.termination;
  EXPECT_GE(fits, 2);
  EXPECT_EQ(iterations, s.iterations);
  EXPECT_EQ(lowest, s.final_cost);
}

INSTANTIATE_TEST_SUITE_P(EveryFitter, FitProgressOf,
                         testing::Values("ceres", "eigen", "ipopt", "nlopt"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param);
                         });

TEST(FitProgress, NoCallbackNoReports) {
  // An empty callback is no work: the fit runs as before.
  FitOptions o;
  EXPECT_FALSE(o.progress);
  auto m = model::Model::parse("lambert + beckmann", 3);
  const auto s = fit(m, mismatched_data(), o);
  EXPECT_LT(s.final_cost, s.initial_cost);
}

}  // namespace
}  // namespace alta::fit
