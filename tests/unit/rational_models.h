// Rational models for the export tests: a function of each parametrization
// the exports translate, in each basis, with coefficients drawn from a
// fixed seed and a denominator kept away from 0 (b_0 = 1, the others
// small), on a box unlike [-1, 1] so that the mapping to it is exercised.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "alta/model/model.h"
#include "alta/param/parametrization.h"
#include "alta/rational/basis.h"
#include "alta/rational/rational_function.h"

namespace alta_test {

inline alta::model::Model rational_model(alta::param::Parametrization p,
                                         alta::rational::Basis basis, int channels, int dim,
                                         unsigned seed) {
  std::vector<double> lo, hi;
  for (int k = 0; k < dim; ++k) {
    lo.push_back(-0.5 - 0.1 * k);
    hi.push_back(2.0 + 0.3 * k);
  }
  alta::rational::RationalFunction f(basis, dim, channels, 10, 6, lo, hi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < channels; ++c) {
    for (double& a : f.numerator(c)) a = u(rng);
    auto b = f.denominator(c);
    b[0] = 1;
    for (std::size_t j = 1; j < b.size(); ++j) b[j] = 0.03 * u(rng);
  }
  return alta::model::Model::from_rational(p, std::move(f));
}

// Every parametrization the exports compute from directions, in every
// basis (RGB), and one luminance model.
inline std::vector<alta::model::Model> directional_rational_models() {
  using P = alta::param::Parametrization;
  std::vector<alta::model::Model> models;
  unsigned seed = 7;
  for (P p :
       {P::kRusinThTdPd, P::kRusinThPhTdPd, P::kRusinThTd, P::kIsotropicTvTlDphi, P::kCartesian})
    for (auto basis : alta::rational::all_bases())
      models.push_back(rational_model(p, basis, 3, alta::param::dimension(p), seed++));
  models.push_back(rational_model(P::kRusinThTdPd, alta::rational::Basis::kLegendre, 1, 3, seed++));
  return models;
}

}  // namespace alta_test
