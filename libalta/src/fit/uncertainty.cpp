#include "fit/uncertainty.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "fit/problem.h"

namespace alta::fit {

void estimate_uncertainty(const model::Model& model, const FitData& data, const FitOptions& options,
                          model::FitSummary& summary) {
  const Problem problem(model, data, options);
  const int p = problem.parameters();
  const auto pu = static_cast<std::size_t>(p);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  summary.parameter_names = model.free_names();
  summary.standard_errors.assign(pu, kNaN);
  summary.correlations.assign(pu * pu, kNaN);
  std::vector<double> x(pu);
  model.get_free(x.data());
  Eigen::MatrixXd gram;
  if (!problem.total_gram(x.data(), options.threads, gram)) return;
  // The parameters inside their bounds: at a bound the optimum is the
  // bound's, not the residuals' minimum, and the curvature says nothing.
  std::vector<int> inside;
  for (int i = 0; i < p; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double tol = 1e-10 * (1 + std::abs(x[k]));
    if (x[k] - problem.lower()[k] > tol && problem.upper()[k] - x[k] > tol) inside.push_back(i);
  }
  const auto n = static_cast<int>(inside.size());
  const double residuals =
      static_cast<double>(problem.samples()) * static_cast<double>(model.channels());
  if (n == 0 || residuals <= n) return;
  Eigen::MatrixXd jtj(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) jtj(a, b) = gram(inside[a], inside[b]);
  const double s2 = gram(p, p) / (residuals - n);
  // Scaled to a unit diagonal, so that singularity is judged apart from the
  // parameters' units.
  Eigen::VectorXd d = jtj.diagonal().cwiseSqrt();
  if (!(d.minCoeff() > 0) || !d.allFinite()) return;
  const Eigen::MatrixXd scaled =
      d.cwiseInverse().asDiagonal() * jtj * d.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(scaled);
  if (es.info() != Eigen::Success) return;
  const auto& lambda = es.eigenvalues();
  if (!(lambda.minCoeff() > 1e-12 * lambda.maxCoeff())) return;
  const Eigen::MatrixXd inverse_scaled =
      es.eigenvectors() * lambda.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  const Eigen::MatrixXd cov =
      s2 * d.cwiseInverse().asDiagonal() * inverse_scaled * d.cwiseInverse().asDiagonal();
  for (int a = 0; a < n; ++a)
    summary.standard_errors[static_cast<std::size_t>(inside[a])] = std::sqrt(cov(a, a));
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      const auto i = static_cast<std::size_t>(inside[a]), j = static_cast<std::size_t>(inside[b]);
      const double r = a == b ? 1.0 : cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
      summary.correlations[i * pu + j] = summary.correlations[j * pu + i] = r;
    }
}

}  // namespace alta::fit
