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
  // The iterations of earlier solves of the same fit: a later solve's
  // iterations continue their count, and its iteration 0 (the point where
  // the last one ended) is not reported again.
  int earlier = 0;
  bool again = false;
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (again && summary.iteration == 0) return ceres::SOLVER_CONTINUE;
    FitProgress p;
    p.iteration = earlier + summary.iteration;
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

  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.num_threads = 1;  // one residual block: Problem spreads the samples over threads
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ProgressCallback progress(options.progress);
  if (options.progress) so.callbacks.push_back(&progress);
  quiet_glog();

  // Ceres keeps bounds by projecting its steps, which stalls while a
  // parameter that belongs at its bound is still free: the steps the
  // linear model asks for leave the box, and the trust region shrinks to
  // nothing (lambert + cook-torrance on a felt, f0 at 1: cost 1581 where
  // 1557 is nine iterations away). A solve that ends with parameters at a
  // bound the gradient pushes them against is followed by one with them
  // held there; a held parameter whose gradient then points into the box is
  // let go. At most kSolves such solves.
  //
  // And in a long curved valley Ceres' steps crawl: it scales the
  // parameters by the Jacobian's column norms at a solve's first iteration
  // only, which stop fitting when they change by orders of magnitude on the
  // way (lambert + abc: the Fresnel term's slope in ior between ior 1.5 and
  // 27), and its trust region, grown at most threefold a step, stays small
  // (lambert + abc under low2012-e2: 9 of the 20 MERL slices unconverged
  // after 200 iterations, B and C correlated to -0.99). A solve is
  // therefore at most kRestartIterations long, and one that stops there
  // unconverged is restarted from where it is, its scaling measured anew
  // and its trust region kRestartWidening times wider than it was: all 20
  // then converge, at a cost elsewhere (lambert + cook-torrance on teflon:
  // 193 iterations instead of 113; 241 restarted from Ceres' initial
  // radius). With the radius as it was the ABC fits crawled as before, with
  // it 100 times wider 4 of 20 did. A fit that converges within
  // kRestartIterations is the same as without restarts. Each of the
  // kSolves solves has the fit's iterations, over its restarts.
  constexpr int kSolves = 4;
  constexpr int kRestartIterations = 40;
  constexpr double kRestartWidening = 1e4;
  std::vector<int> held;
  model::FitSummary s;
  ceres::Solver::Summary summary;
  int jacobians = 0, residuals = 0, iterations = 0;
  int bound_solves = 0, solve_iterations = 0;  // of the solve with these held parameters
  for (int solve = 0; bound_solves < kSolves; ++solve) {
    so.max_num_iterations = std::min(kRestartIterations, options.max_iterations - solve_iterations);
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem cp(problem_options);
    cp.AddResidualBlock(new WholeCost(problem, options.threads), nullptr, x.data());
    for (int i = 0; i < p; ++i) {
      if (std::isfinite(lower[i])) cp.SetParameterLowerBound(x.data(), i, lower[i]);
      if (std::isfinite(upper[i])) cp.SetParameterUpperBound(x.data(), i, upper[i]);
    }
    if (!held.empty()) cp.SetManifold(x.data(), new ceres::SubsetManifold(p, held));
    ceres::Solver::Summary this_solve;
    progress.earlier = iterations;
    progress.again = solve > 0;
    ceres::Solve(so, &cp, &this_solve);
    if (solve == 0) s.initial_cost = this_solve.initial_cost;
    summary = this_solve;
    jacobians += this_solve.num_jacobian_evaluations;
    residuals += this_solve.num_residual_evaluations;
    const int made = std::max(static_cast<int>(this_solve.iterations.size()) - 1, 0);
    iterations += made;
    solve_iterations += made;
    if (this_solve.termination_type == ceres::FAILURE) break;
    // Stopped by a restart's limit, not the fit's: go on from here, with
    // the trust region where it was (a restart from Ceres' initial radius
    // spends iterations on steps far too long).
    if (this_solve.termination_type == ceres::NO_CONVERGENCE && made > 0 &&
        solve_iterations < options.max_iterations) {
      // Within Ceres' largest radius, which Solve() refuses to start beyond.
      so.initial_trust_region_radius =
          std::min(this_solve.iterations.back().trust_region_radius * kRestartWidening,
                   so.max_trust_region_radius);
      continue;
    }
    so.initial_trust_region_radius = ceres::Solver::Options().initial_trust_region_radius;
    ++bound_solves;
    solve_iterations = 0;
    bool at_bound = false;
    for (int i = 0; i < p; ++i) at_bound |= x[i] <= lower[i] || x[i] >= upper[i];
    if (!at_bound) break;
    double cost = 0;
    std::vector<double> gradient(static_cast<std::size_t>(p));
    if (!problem.cost_and_gradient(x.data(), options.threads, &cost, gradient.data())) break;
    std::vector<int> pushed;
    for (int i = 0; i < p; ++i) {
      const double g = gradient[static_cast<std::size_t>(i)];
      if ((x[i] <= lower[i] && g > 0) || (x[i] >= upper[i] && g < 0)) pushed.push_back(i);
    }
    if (pushed == held || static_cast<int>(pushed.size()) == p) break;
    held = pushed;
  }
  model.set_free(x.data());

  s.fitter = "ceres";
  s.metric = name(options.metric);
  s.termination = summary.message + " (" + std::to_string(jacobians) + " Jacobian, " +
                  std::to_string(residuals) + " residual evaluations)";
  if (!held.empty()) {
    std::string names;
    for (int i : held) names += (names.empty() ? "" : ", ") + problem.parameter_name(i);
    s.termination += "; held at their bounds for a final solve: " + names;
  }
  s.converged = summary.termination_type == ceres::CONVERGENCE;
  s.iterations = iterations;
  // Ceres reports half the sum of squares, and -1 for a cost it could not
  // evaluate.
  const auto cost = [](double half) {
    return half < 0 ? std::numeric_limits<double>::quiet_NaN() : 2 * half;
  };
  s.initial_cost = cost(s.initial_cost);
  s.final_cost = cost(summary.final_cost);
  s.iterations = std::max(s.iterations, 0);
  s.samples = problem.samples();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace alta::fit
