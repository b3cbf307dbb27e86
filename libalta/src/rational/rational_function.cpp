#include "alta/rational/rational_function.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "alta/error.h"

namespace alta::rational {
namespace {

// F(n, j): the coefficient of t^j in phi_n(t), for n, j <= degree.
Eigen::MatrixXd power_coefficients(Basis basis, int degree) {
  const int n1 = degree + 1;
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n1, n1);
  f(0, 0) = 1;
  if (degree >= 1) f(1, 1) = 1;
  for (int n = 1; n < degree; ++n) {
    switch (basis) {
      case Basis::kMonomial:
        f(n + 1, n + 1) = 1;
        break;
      case Basis::kLegendre:
        for (int j = 0; j <= n + 1; ++j)
          f(n + 1, j) = ((j > 0 ? (2 * n + 1) * f(n, j - 1) : 0.0) - n * f(n - 1, j)) / (n + 1);
        break;
      case Basis::kChebyshev:
        for (int j = 0; j <= n + 1; ++j)
          f(n + 1, j) = (j > 0 ? 2 * f(n, j - 1) : 0.0) - f(n - 1, j);
        break;
    }
  }
  return f;
}

// M(n, m): phi_n(gamma s + delta) = sum_m M(n, m) psi_m(s), for the old
// basis phi and the new one psi: powers of t, t = gamma s + delta expanded
// in powers of s, powers of s in psi.
Eigen::MatrixXd change_of_basis(Basis from, Basis to, double gamma, double delta, int degree) {
  const int n1 = degree + 1;
  Eigen::MatrixXd shift = Eigen::MatrixXd::Zero(n1, n1);
  for (int j = 0; j < n1; ++j) {
    double binomial = 1;  // C(j, i)
    for (int i = 0; i <= j; ++i) {
      shift(j, i) = binomial * std::pow(gamma, i) * std::pow(delta, j - i);
      binomial = binomial * (j - i) / (i + 1);
    }
  }
  const Eigen::MatrixXd to_powers = power_coefficients(to, degree);
  const Eigen::MatrixXd powers_to =
      to_powers.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n1, n1));
  return power_coefficients(from, degree) * shift * powers_to;
}

void check_box(int dim_in, const std::vector<double>& min, const std::vector<double>& max) {
  if (static_cast<int>(min.size()) != dim_in || static_cast<int>(max.size()) != dim_in)
    throw DataError("a rational function of " + std::to_string(dim_in) + " coordinates needs " +
                    std::to_string(dim_in) + " box bounds, not " + std::to_string(min.size()) +
                    " and " + std::to_string(max.size()));
  for (int k = 0; k < dim_in; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    if (!std::isfinite(min[i]) || !std::isfinite(max[i]) || !(min[i] < max[i]))
      throw DataError("the box of coordinate " + std::to_string(k + 1) + ", [" +
                      std::to_string(min[i]) + ", " + std::to_string(max[i]) +
                      "], is not a finite interval with min < max");
  }
}

}  // namespace

RationalFunction::RationalFunction(Basis basis, int dim_in, int channels, int numerator_terms,
                                   int denominator_terms, std::vector<double> input_min,
                                   std::vector<double> input_max)
    : basis_(basis),
      dim_in_(dim_in),
      channels_(channels),
      np_(numerator_terms),
      nq_(denominator_terms),
      min_(std::move(input_min)),
      max_(std::move(input_max)) {
  if (dim_in < 1) throw DataError("a rational function needs at least one input coordinate");
  if (channels < 1) throw DataError("a rational function needs at least one channel");
  if (np_ < 1 || nq_ < 1)
    throw DataError(
        "a rational function needs at least one numerator and one denominator "
        "term, not " +
        std::to_string(np_) + " and " + std::to_string(nq_));
  check_box(dim_in, min_, max_);
  center_.resize(min_.size());
  inverse_half_width_.resize(min_.size());
  for (std::size_t k = 0; k < min_.size(); ++k) {
    center_[k] = 0.5 * (min_[k] + max_[k]);
    inverse_half_width_[k] = 2.0 / (max_[k] - min_[k]);
  }
  a_.assign(static_cast<std::size_t>(channels) * static_cast<std::size_t>(np_), 0.0);
  b_.assign(static_cast<std::size_t>(channels) * static_cast<std::size_t>(nq_), 0.0);
  for (int c = 0; c < channels; ++c) denominator(c)[0] = 1;
  functions_ = BasisFunctions(basis, dim_in, std::max(np_, nq_));
}

void RationalFunction::evaluate_parts(const double* u, double* p, double* q) const {
  thread_local std::vector<double> scratch;
  const std::size_t d = static_cast<std::size_t>(dim_in_);
  const std::size_t terms = static_cast<std::size_t>(functions_.size());
  scratch.resize(d + terms + functions_.workspace_size());
  double* t = scratch.data();
  double* phi = t + d;
  to_unit_box(u, t);
  functions_.evaluate(t, phi, phi + terms);
  for (int c = 0; c < channels_; ++c) {
    const auto a = numerator(c);
    const auto b = denominator(c);
    double pc = 0, qc = 0;
    for (int i = 0; i < np_; ++i) pc += a[i] * phi[i];
    for (int j = 0; j < nq_; ++j) qc += b[j] * phi[j];
    p[c] = pc;
    q[c] = qc;
  }
}

void RationalFunction::evaluate(const double* u, double* out) const {
  thread_local std::vector<double> q;
  q.resize(static_cast<std::size_t>(channels_));
  evaluate_parts(u, out, q.data());
  for (int c = 0; c < channels_; ++c) out[c] /= q[c];
}

void RationalFunction::evaluate(const double* inputs, std::size_t count, double* out) const {
  for (std::size_t i = 0; i < count; ++i)
    evaluate(inputs + i * static_cast<std::size_t>(dim_in_),
             out + i * static_cast<std::size_t>(channels_));
}

RationalFunction RationalFunction::rebased(Basis basis, std::vector<double> input_min,
                                           std::vector<double> input_max) const {
  RationalFunction g(basis, dim_in_, channels_, np_, nq_, std::move(input_min),
                     std::move(input_max));
  const int degree = functions_.max_degree();
  // Coordinate k: t = gamma s + delta, t the old unit-box coordinate and s
  // the new one.
  std::vector<Eigen::MatrixXd> change;
  for (int k = 0; k < dim_in_; ++k) {
    const double gamma = inverse_half_width_[k] / g.inverse_half_width_[k];
    const double delta = (g.center_[k] - center_[k]) * inverse_half_width_[k];
    change.push_back(change_of_basis(basis_, basis, gamma, delta, degree));
  }
  std::map<std::vector<int>, int> position;
  for (int j = 0; j < functions_.size(); ++j) {
    const auto e = functions_.exponents(j);
    position.emplace(std::vector<int>(e.begin(), e.end()), j);
  }
  // phi_alpha = prod_k sum_{beta_k <= alpha_k} M_k(alpha_k, beta_k) psi_{beta_k}:
  // the new coefficient of beta gathers every alpha >= beta.
  auto convert = [&](std::span<const double> from, std::span<double> to) {
    std::fill(to.begin(), to.end(), 0.0);
    for (std::size_t j = 0; j < from.size(); ++j) {
      if (from[j] == 0) continue;
      const auto alpha = functions_.exponents(static_cast<int>(j));
      std::vector<int> beta(alpha.size(), 0);
      while (true) {
        double w = from[j];
        for (int k = 0; k < dim_in_; ++k)
          w *= change[static_cast<std::size_t>(k)](alpha[static_cast<std::size_t>(k)],
                                                   beta[static_cast<std::size_t>(k)]);
        to[static_cast<std::size_t>(position.at(beta))] += w;
        int k = dim_in_ - 1;
        while (k >= 0 && beta[static_cast<std::size_t>(k)] == alpha[static_cast<std::size_t>(k)])
          beta[static_cast<std::size_t>(k--)] = 0;
        if (k < 0) break;
        ++beta[static_cast<std::size_t>(k)];
      }
    }
  };
  for (int c = 0; c < channels_; ++c) {
    convert(numerator(c), g.numerator(c));
    convert(denominator(c), g.denominator(c));
  }
  return g;
}

void RationalFunction::normalize() {
  for (int c = 0; c < channels_; ++c) {
    const double b0 = denominator(c)[0];
    if (b0 == 0) continue;
    for (double& a : numerator(c)) a /= b0;
    for (double& b : denominator(c)) b /= b0;
  }
}

}  // namespace alta::rational
