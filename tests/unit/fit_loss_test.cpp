// Robust losses (FitOptions::loss): the cost a fit reports is the loss of
// its residuals summed, the residual a fitter sees is continuous where the
// loss changes form, outliers pull a robust fit much less than a squared
// one, and the request says what a loss needs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "alta/error.h"
#include "alta/fit/fit_data.h"
#include "alta/fit/fitter.h"
#include "alta/fit/loss.h"
#include "alta/fit/request.h"
#include "alta/model/model.h"
#include "fit_test_util.h"

namespace alta::fit {
namespace {

// rho(r^2) as fitter.h defines it.
double rho(const Loss& loss, double r) {
  const double s = loss.scale, a = std::abs(r);
  switch (loss.kind) {
    case Loss::Kind::kSquared:
      return r * r;
    case Loss::Kind::kHuber:
      return a <= s ? r * r : 2 * s * a - s * s;
    case Loss::Kind::kCauchy:
      return s * s * std::log1p(r * r / (s * s));
  }
  return r * r;
}

// data with every 20th sample's value made 3 times as large plus 0.5.
FitData with_outliers(const FitData& clean) {
  stream::SampleBlock b(6, 1, false);
  for (std::size_t s = 0; s < clean.count(); ++s) {
    double y = clean.value(s)[0];
    if (s % 20 == 7) y = 3 * y + 0.5;
    b.push_back(clean.direction(s), &y);
  }
  return FitData::from_samples(clean.header(), b);
}

TEST(FitLoss, ReportedCostIsTheLossOfTheResidualsSummed) {
  const auto data =
      with_outliers(test::synthetic(test::lambert_beckmann({0.1}, {0.5}, {0.2}), 500, 3));
  const auto start = test::lambert_beckmann({0.2}, {0.3}, {0.3});
  for (const Loss loss : {Loss{Loss::Kind::kHuber, 0.05}, Loss{Loss::Kind::kCauchy, 0.05},
                          Loss{Loss::Kind::kSquared, 1}}) {
    double want = 0;
    for (std::size_t s = 0; s < data.count(); ++s) {
      double f;
      start.evaluate(model::Geometry::from_cartesian(data.direction(s)), &f);
      want += rho(loss, f - data.value(s)[0]);
    }
    auto m = start;
    FitOptions o;
    o.loss = loss;
    o.global = false;
    o.max_iterations = 1;
    const auto summary = fit(m, data, o);
    EXPECT_NEAR(summary.initial_cost, want, 1e-10 * want) << describe(loss);
    EXPECT_EQ(summary.loss, loss.robust() ? describe(loss) : "");
  }
}

// Where the loss changes form (Huber at |r| = s, Cauchy's series near 0)
// the residual and its derivative run on; its square is the loss.
TEST(FitLoss, RobustResidualIsSmoothWhereItChangesForm) {
  using J = ceres::Jet<double, 1>;
  const Loss huber{Loss::Kind::kHuber, 0.5}, cauchy{Loss::Kind::kCauchy, 2.0};
  for (double sign : {-1.0, 1.0}) {
    const J below = robust_residual(huber, J(sign * (0.5 - 1e-9), 0));
    const J above = robust_residual(huber, J(sign * (0.5 + 1e-9), 0));
    EXPECT_NEAR(below.a, above.a, 1e-8);
    EXPECT_NEAR(below.v[0], 1, 1e-8);
    EXPECT_NEAR(above.v[0], 1, 1e-8);
    const J in = robust_residual(cauchy, J(sign * 2 * (1e-4 - 1e-12), 0));
    const J out = robust_residual(cauchy, J(sign * 2 * (1e-4 + 1e-12), 0));
    EXPECT_NEAR(in.a, out.a, 1e-11);  // the arguments differ by 4e-12
    EXPECT_NEAR(in.v[0], out.v[0], 1e-9);
  }
  for (const Loss& loss : {huber, cauchy})
    for (double r : {-7.0, -0.3, 1e-6, 0.2, 0.9, 40.0}) {
      const double t = robust_residual(loss, r);
      EXPECT_NEAR(t * t, rho(loss, r), 1e-12 * rho(loss, r)) << describe(loss) << " " << r;
      EXPECT_EQ(std::signbit(t), std::signbit(r));
    }
}

// One sample in 20 far off: the squared fit is pulled away, Huber much
// less, Cauchy (whose pull fades with distance) least.
TEST(FitLoss, OutliersPullARobustFitMuchLess) {
  const std::vector<double> want = {0.1, 0.5, 0.2};
  const auto data =
      with_outliers(test::synthetic(test::lambert_beckmann({0.1}, {0.5}, {0.2}), 2000, 5));
  const auto worst_error = [&](const Loss& loss) {
    auto m = model::Model::parse("lambert + beckmann", 1);
    FitOptions o;
    o.loss = loss;
    fit(m, data, o);
    std::vector<double> got(3);
    m.get_free(got.data());
    double worst = 0;
    for (std::size_t k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] / want[k] - 1));
    return worst;
  };
  const double squared = worst_error({}), huber = worst_error({Loss::Kind::kHuber, 0.01}),
               cauchy = worst_error({Loss::Kind::kCauchy, 0.01});
  EXPECT_GT(squared, 0.1);
  EXPECT_LT(huber, squared / 10);
  // Cauchy's pull at |r| >> s is s^2 / r: for these outliers (r about 0.5
  // and more, s = 0.01) 2e-4 of an inlier's, which leaves a bias of that
  // order. (Measured: the worst relative errors 0.90 squared, 0.017 huber,
  // 3.0e-4 cauchy.)
  EXPECT_LT(cauchy, huber / 10);
  EXPECT_LT(cauchy, 1e-3);
}

TEST(FitLoss, RequestsSayWhatALossNeeds) {
  using test::refusal;
  FitRequest r;
  r.model = "lambert";
  r.loss = "huber";
  EXPECT_NE(refusal(r).find("loss huber needs loss_scale S"), std::string::npos) << refusal(r);
  r.loss_scale = 0.1;
  EXPECT_EQ(refusal(r), "accepted");
  r.loss_scale = -1;
  EXPECT_NE(refusal(r).find("loss_scale must be a positive number"), std::string::npos)
      << refusal(r);
  r.loss = "squared";
  r.loss_scale = 0.1;
  EXPECT_NE(refusal(r).find("loss_scale is for loss huber or cauchy"), std::string::npos)
      << refusal(r);
  r.loss = "tukey";
  EXPECT_NE(refusal(r).find("unknown loss 'tukey'; known: squared, huber, cauchy"),
            std::string::npos)
      << refusal(r);
  FitRequest q;
  q.fitter = "rational-ls";
  q.loss = "cauchy";
  EXPECT_NE(refusal(q).find("loss applies to the analytic fitters"), std::string::npos)
      << refusal(q);
}

}  // namespace
}  // namespace alta::fit
