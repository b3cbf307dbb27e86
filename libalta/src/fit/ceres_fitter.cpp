// Ceres sees the data in blocks of samples. Each block's cost function does
// not return the block's residuals (three per sample for RGB: millions in
// all, and a Jacobian of that many rows), but an equivalent residual of
// P + 1 numbers for P free parameters: with [J r] the block's Jacobian and
// residuals, and G = [J r]^T [J r] = R^T R for a square R, the residual
// R[:, P] and Jacobian R[:, 0:P] have the same norm (the same cost) and the
// same Gauss-Newton model ||J d + r||^2 as the block itself. Levenberg-
// Marquardt uses nothing else, so the iterations are those on the full
// problem, with memory for the data alone.
#include "fit/ceres_fitter.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <memory>

#include "alta/error.h"
#include "fit/residual.h"

namespace alta::fit {
namespace {

constexpr std::size_t kBlockSamples = 2048;

struct Problem {
  const model::Model* model;
  const FitData* data;
  Metric metric;
  std::vector<std::size_t> samples;  // indices of the samples in the fit
};

class BlockCost final : public ceres::CostFunction {
 public:
  BlockCost(const Problem& problem, std::size_t begin, std::size_t end)
      : problem_(problem), begin_(begin), end_(end), p_(problem.model->free_count()) {
    set_num_residuals(p_ + 1);
    mutable_parameter_block_sizes()->push_back(p_);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* x = parameters[0];
    if (!jacobians || !jacobians[0]) {
      double ss = 0;
      if (!sum_of_squares(x, &ss)) return false;
      for (int i = 0; i < p_; ++i) residuals[i] = 0;
      residuals[p_] = std::sqrt(ss);
      return true;
    }
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(p_ + 1, p_ + 1);
    bool ok = false;
    if (p_ <= 4) ok = accumulate<model::Jet4>(x, gram);
    else if (p_ <= 8) ok = accumulate<model::Jet8>(x, gram);
    else if (p_ <= 16) ok = accumulate<model::Jet16>(x, gram);
    else if (p_ <= 32) ok = accumulate<model::Jet32>(x, gram);
    else ok = accumulate<model::Jet64>(x, gram);
    if (!ok) return false;
    gram = gram.selfadjointView<Eigen::Upper>();
    // A symmetric square root: robust where J is rank-deficient (a
    // parameter with no effect), where Cholesky would fail.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
    const Eigen::VectorXd root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Eigen::MatrixXd r = root.asDiagonal() * eig.eigenvectors().transpose();
    for (int i = 0; i <= p_; ++i) {
      residuals[i] = r(i, p_);
      for (int j = 0; j < p_; ++j) jacobians[0][i * p_ + j] = r(i, j);
    }
    return true;
  }

 private:
  bool sum_of_squares(const double* x, double* ss) const {
    const auto& d = *problem_.data;
    const int channels = d.channels();
    std::vector<double> f(static_cast<std::size_t>(channels));
    double sum = 0;
    for (std::size_t i = begin_; i < end_; ++i) {
      const std::size_t s = problem_.samples[i];
      const auto g = model::Geometry::from_cartesian(d.direction(s));
      problem_.model->evaluate<double>(x, g, f.data());
      const double* y = d.value(s);
      for (int c = 0; c < channels; ++c) {
        const double r = residual(problem_.metric, f[c], y[c], g.cos_i);
        sum += r * r;
      }
    }
    *ss = sum;
    return std::isfinite(sum);
  }

  template <class J>
  bool accumulate(const double* x, Eigen::MatrixXd& gram) const {
    const auto& d = *problem_.data;
    const int channels = d.channels();
    std::vector<J> xj(static_cast<std::size_t>(p_));
    for (int i = 0; i < p_; ++i) xj[i] = J(x[i], i);
    std::vector<J> f(static_cast<std::size_t>(channels));
    // [J r] of the whole block, one column per residual, then one product:
    // much faster than a rank-one update per residual.
    Eigen::MatrixXd rows(p_ + 1, static_cast<Eigen::Index>((end_ - begin_) * channels));
    Eigen::Index col = 0;
    for (std::size_t i = begin_; i < end_; ++i) {
      const std::size_t s = problem_.samples[i];
      const auto g = model::Geometry::from_cartesian(d.direction(s));
      problem_.model->evaluate<J>(xj.data(), g, f.data());
      const double* y = d.value(s);
      for (int c = 0; c < channels; ++c, ++col) {
        const J r = residual(problem_.metric, f[c], y[c], g.cos_i);
        for (int k = 0; k < p_; ++k) rows(k, col) = r.v[k];
        rows(p_, col) = r.a;
      }
    }
    gram.selfadjointView<Eigen::Upper>().rankUpdate(rows);
    return gram.allFinite();
  }

  const Problem& problem_;
  std::size_t begin_, end_;
  int p_;
};

}  // namespace

model::FitSummary fit_with_ceres(model::Model& model, const FitData& data,
                                 const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Problem problem{&model, &data, options.metric, {}};
  SampleFilter filter{std::cos(options.effective_max_theta())};
  if (options.effective_max_theta() >= std::numbers::pi / 2) filter.min_cos = -2;
  for (std::size_t s = 0; s < data.count(); ++s)
    if (filter.keep(data.direction(s))) problem.samples.push_back(s);
  if (problem.samples.empty())
    throw DataError(data.count() == 0 ? std::string("the data holds no sample to fit")
                                    : "no sample is within --max-theta of the normal");

  const int p = model.free_count();
  std::vector<double> x(static_cast<std::size_t>(p)), lower(x.size()), upper(x.size());
  model.get_free(x.data());
  model.free_bounds(lower.data(), upper.data());
  for (int i = 0; i < p; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem cp(problem_options);
  for (std::size_t b = 0; b < problem.samples.size(); b += kBlockSamples)
    cp.AddResidualBlock(
        new BlockCost(problem, b, std::min(problem.samples.size(), b + kBlockSamples)), nullptr,
        x.data());
  for (int i = 0; i < p; ++i) {
    if (std::isfinite(lower[i])) cp.SetParameterLowerBound(x.data(), i, lower[i]);
    if (std::isfinite(upper[i])) cp.SetParameterUpperBound(x.data(), i, upper[i]);
  }

  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = options.threads;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &cp, &summary);
  model.set_free(x.data());

  model::FitSummary s;
  s.fitter = "ceres";
  s.metric = name(options.metric);
  s.termination = summary.message;
  s.converged = summary.termination_type == ceres::CONVERGENCE;
  s.iterations = static_cast<int>(summary.iterations.size()) - 1;
  s.initial_cost = 2 * summary.initial_cost;  // Ceres reports half the sum of squares
  s.final_cost = 2 * summary.final_cost;
  s.samples = problem.samples.size();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace alta::fit
