// Ceres sees the data as one residual block, which does not return the
// residuals (three per sample for RGB: millions in all, and a Jacobian of
// that many rows), but an equivalent residual of P + 1 numbers for P free
// parameters: with [J r] the Jacobian and residuals, and
// G = [J r]^T [J r] = R^T R for a square R, the residual R[:, P] and
// Jacobian R[:, 0:P] have the same norm (the same cost) and the same
// Gauss-Newton model ||J d + r||^2 as the data themselves. Levenberg-
// Marquardt uses nothing else, so the iterations are those on the full
// problem, with memory for the data alone.
#include "fit/ceres_fitter.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "alta/error.h"
#include "fit/problem.h"

namespace alta::fit {
namespace {

// Ceres logs through glog, which before its initialisation writes
// "WARNING: Logging before InitGoogleLogging()" and then every LOG(ERROR)
// line of the solver to stderr: alta's tools say what went wrong in their
// own words, so glog is initialised once with nothing below FATAL shown.
void quiet_glog() {
  static std::once_flag once;
  std::call_once(once, [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    FLAGS_stderrthreshold = google::GLOG_FATAL;
    FLAGS_logtostderr = false;
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("alta");
  });
}

// The whole data as one residual block of P + 1 numbers (see the comment at
// the top): Ceres' own overhead is then independent of the number of
// samples, and the samples are spread over threads by Problem.
class WholeCost final : public ceres::CostFunction {
 public:
  WholeCost(const Problem& problem, int threads)
      : problem_(problem), threads_(threads), p_(problem.parameters()) {
    set_num_residuals(p_ + 1);
    mutable_parameter_block_sizes()->push_back(p_);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* x = parameters[0];
    if (!jacobians || !jacobians[0]) {
      double ss = 0;
      if (!problem_.cost(x, threads_, &ss)) return false;
      for (int i = 0; i < p_; ++i) residuals[i] = 0;
      residuals[p_] = std::sqrt(ss);
      return true;
    }
    // Ceres asks for the Jacobian at the same point more than once (after a
    // step it evaluates the new point again): keep the last one.
    if (cached_x_.size() != static_cast<std::size_t>(p_) ||
        !std::equal(cached_x_.begin(), cached_x_.end(), x)) {
      Eigen::MatrixXd gram;
      if (!problem_.total_gram(x, threads_, gram)) return false;
      compressed_residual(gram, cached_r_);
      cached_x_.assign(x, x + p_);
    }
    const Eigen::MatrixXd& r = cached_r_;
    for (int i = 0; i <= p_; ++i) {
      residuals[i] = r(i, p_);
      for (int j = 0; j < p_; ++j) jacobians[0][i * p_ + j] = r(i, j);
    }
    return true;
  }

 private:
  const Problem& problem_;
  int threads_;
  int p_;
  // Evaluate is called from one thread (one residual block, num_threads 1).
  mutable std::vector<double> cached_x_;
  mutable Eigen::MatrixXd cached_r_;
};

// Hands each iteration to FitOptions::progress, in alta's terms: Ceres'
// cost is half the sum of squares.
class ProgressCallback final : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const std::function<void(const FitProgress&)>& report)
      : report_(report) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    FitProgress p;
    p.iteration = summary.iteration;
    p.cost = 2 * summary.cost;
    report_(p);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(const FitProgress&)>& report_;
};

}  // namespace

model::FitSummary fit_with_ceres(model::Model& model, const FitData& data,
                                 const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Problem problem(model, data, options);
  const int p = problem.parameters();
  std::vector<double> x = problem.start();
  const auto& lower = problem.lower();
  const auto& upper = problem.upper();

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem cp(problem_options);
  cp.AddResidualBlock(new WholeCost(problem, options.threads), nullptr, x.data());
  for (int i = 0; i < p; ++i) {
    if (std::isfinite(lower[i])) cp.SetParameterLowerBound(x.data(), i, lower[i]);
    if (std::isfinite(upper[i])) cp.SetParameterUpperBound(x.data(), i, upper[i]);
  }

  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = 1;  // one residual block: Problem spreads the samples over threads
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ProgressCallback progress(options.progress);
  if (options.progress) so.callbacks.push_back(&progress);
  quiet_glog();
  ceres::Solver::Summary summary;
  ceres::Solve(so, &cp, &summary);
  model.set_free(x.data());

  model::FitSummary s;
  s.fitter = "ceres";
  s.metric = name(options.metric);
  s.termination = summary.message + " (" + std::to_string(summary.num_jacobian_evaluations) +
                  " Jacobian, " + std::to_string(summary.num_residual_evaluations) +
                  " residual evaluations)";
  s.converged = summary.termination_type == ceres::CONVERGENCE;
  s.iterations = static_cast<int>(summary.iterations.size()) - 1;
  // Ceres reports half the sum of squares, and -1 for a cost it could not
  // evaluate.
  const auto cost = [](double half) {
    return half < 0 ? std::numeric_limits<double>::quiet_NaN() : 2 * half;
  };
  s.initial_cost = cost(summary.initial_cost);
  s.final_cost = cost(summary.final_cost);
  s.iterations = std::max(s.iterations, 0);
  s.samples = problem.samples();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace alta::fit
