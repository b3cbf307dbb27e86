// Synthetic data for the fitting tests: samples of a known model.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/fit/fit_data.h"
#include "alta/fit/request.h"
#include "alta/model/model.h"
#include "alta/param/parametrization.h"

namespace alta::test {

// What FitRequest::validate() says of r: its UsageError's message, or
// "accepted".
inline std::string refusal(const fit::FitRequest& r) {
  try {
    r.validate();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

// Samples of truth at n random upper-hemisphere direction pairs (both
// cosines at least 0.05), in CARTESIAN.
inline fit::FitData synthetic(const model::Model& truth, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  stream::Header h;
  h.parametrization = param::Parametrization::kCartesian;
  h.dim_in = 6;
  h.dim_out = truth.channels();
  stream::SampleBlock b(6, truth.channels(), false);
  std::vector<double> y(static_cast<std::size_t>(truth.channels()));
  for (std::size_t i = 0; i < n; ++i) {
    double d[6];
    for (int k = 0; k < 2; ++k) {
      const double z = 0.05 + 0.95 * u(rng), phi = 2 * M_PI * u(rng), r = std::sqrt(1 - z * z);
      d[3 * k] = r * std::cos(phi);
      d[3 * k + 1] = r * std::sin(phi);
      d[3 * k + 2] = z;
    }
    truth.evaluate(model::Geometry::from_cartesian(d), y.data());
    b.push_back(d, y.data());
  }
  return fit::FitData::from_samples(h, b);
}

// Two Beckmann lobes, ks 0.5 at alpha 0.1 and ks 0.3 at alpha 0.5, in one
// channel: a model whose default start (both lobes alike) is a saddle that
// gradient methods keep symmetric.
// lambert + beckmann with these parameters, one channel per value of kd
// (ks and alpha: one value shared, or one per channel).
inline model::Model lambert_beckmann(std::vector<double> kd, std::vector<double> ks,
                                     std::vector<double> alpha) {
  auto m = model::Model::parse("lambert + beckmann", static_cast<int>(kd.size()));
  m.parameter("kd").values = std::move(kd);
  m.parameter("ks").values = std::move(ks);
  m.parameter("alpha").values = std::move(alpha);
  m.relayout();
  return m;
}

inline model::Model two_beckmann_lobes() {
  auto truth = model::Model::parse("beckmann + beckmann", 1);
  truth.parameter("beckmann.ks").values = {0.5};
  truth.parameter("beckmann.alpha").values = {0.1};
  truth.parameter("beckmann_2.ks").values = {0.3};
  truth.parameter("beckmann_2.alpha").values = {0.5};
  truth.relayout();
  return truth;
}

}  // namespace alta::test
