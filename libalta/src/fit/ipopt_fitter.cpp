// Ipopt sees the fit as a problem without constraints but bounds: f(x) the
// sum of squared residuals, its gradient 2 J^T r from Jets, both spread
// over options.threads threads (fit/problem.h). The Hessian is Ipopt's
// limited-memory approximation: the exact one would need second
// derivatives of the model, and the Gauss-Newton one is what ceres and
// eigen use already.
//
// Ipopt's own scaling (nlp_scaling_method gradient-based) only scales the
// cost, and its quasi-Newton Hessian then converges slowly on parameters of
// very different sensitivity (albedos, roughness): it stopped at
// "acceptable" points after 45-65 iterations on the tests' fits and on a
// full MERL file (41 s). Instead (user-scaling) the cost is divided by its
// value at the start, f0, and each parameter multiplied by
// sqrt(2 (J^T J)_ii / f0) there: the scaled cost starts at 1 with a
// Gauss-Newton Hessian of unit diagonal, so that tol = 1e-10 on the scaled
// problem means the same on any data set, and with 20 pairs of L-BFGS
// history instead of 6 the fits converge in 12-30 iterations (the full
// MERL file in 7 s).
//
// Ipopt is kept quiet (no banner, no output) and does not
// read an ipopt.opt file from the working directory. Its solves take turns
// with every other Ipopt solve of the process (util/ipopt_session.h).
#include "fit/ipopt_fitter.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>

#include "alta/error.h"
#include "fit/problem.h"
#include "util/ipopt_session.h"

namespace alta::fit {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class LeastSquares final : public Ipopt::TNLP {
 public:
  LeastSquares(const Problem& problem, int threads, double initial_cost,
               const std::function<void(const FitProgress&)>& progress)
      : problem_(problem),
        progress_(progress),
        threads_(threads),
        p_(problem.parameters()),
        x_(problem.start()),
        scale_(problem.jacobi_scale(x_.data(), threads)),
        cost0_(std::isfinite(initial_cost) && initial_cost > 0 ? initial_cost : 1) {}

  const std::vector<double>& x() const { return x_; }
  Ipopt::SolverReturn status() const { return status_; }
  int evaluations() const { return evaluations_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    // Ipopt reads +-1e19 and beyond as no bound.
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::max(problem_.lower()[static_cast<std::size_t>(i)], -1e19);
      x_u[i] = std::min(problem_.upper()[static_cast<std::size_t>(i)], 1e19);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = x_[static_cast<std::size_t>(i)];
    return true;
  }
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index, Number*) override {
    obj_scaling = 1 / cost0_;
    use_x_scaling = true;
    for (Index i = 0; i < n; ++i)
      x_scaling[i] = scale_[static_cast<std::size_t>(i)] / std::sqrt(cost0_);
    use_g_scaling = false;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    ++evaluations_;
    return problem_.cost(x, threads_, &f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    double f = 0;
    return problem_.cost_and_gradient(x, threads_, &f, grad);
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  // Ipopt's obj_value is the unscaled cost at the current iterate.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number, Number,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (progress_) {
      FitProgress p;
      p.iteration = iter;
      p.cost = obj_value;
      progress_(p);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    for (Index i = 0; i < n; ++i) x_[static_cast<std::size_t>(i)] = x[i];
  }

 private:
  const Problem& problem_;
  const std::function<void(const FitProgress&)>& progress_;
  int threads_, p_;
  std::vector<double> x_;
  std::vector<double> scale_;
  double cost0_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  int evaluations_ = 0;
};

std::string describe(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS:
      return "optimal solution found";
    case Ipopt::MAXITER_EXCEEDED:
      return "reached " + field("max_iterations");
    case Ipopt::CPUTIME_EXCEEDED:
      return "reached the time limit";
    case Ipopt::STOP_AT_TINY_STEP:
      return "stopped at a tiny step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "stopped at an acceptable point";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "locally infeasible";
    case Ipopt::USER_REQUESTED_STOP:
      return "stopped";
    case Ipopt::DIVERGING_ITERATES:
      return "the iterates diverge";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration failed";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "error in the step computation";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "the model or its gradient is not finite";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM:
      return "too few degrees of freedom";
    case Ipopt::INVALID_OPTION:
      return "invalid option";
    case Ipopt::OUT_OF_MEMORY:
      return "out of memory";
    case Ipopt::INTERNAL_ERROR:
      return "internal error";
    default:
      return "failed";
  }
}

}  // namespace

model::FitSummary fit_with_ipopt(model::Model& model, const FitData& data,
                                 const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Problem problem(model, data, options);
  model::FitSummary s;
  s.fitter = "ipopt";
  s.metric = name(options.metric);
  s.samples = problem.samples();
  const std::vector<double> x0 = problem.start();
  if (!problem.cost(x0.data(), options.threads, &s.initial_cost)) s.initial_cost = HUGE_VAL;

  Ipopt::SmartPtr<LeastSquares> nlp =
      new LeastSquares(problem, options.threads, s.initial_cost, options.progress);
  util::IpoptSession session;
  auto o = session.options();
  o->SetStringValue("hessian_approximation", "limited-memory");
  o->SetIntegerValue("max_iter", options.max_iterations);
  o->SetNumericValue("tol", 1e-10);
  o->SetStringValue("nlp_scaling_method", "user-scaling");
  o->SetIntegerValue("limited_memory_max_history", 20);
  if (!session.initialize()) throw Error(ExitCode::kInternal, "Ipopt could not be initialized");
  Ipopt::IpoptApplication& app = session.app();
  app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));

  // Ipopt may relax bounds by a hair.
  std::vector<double> x = nlp->x();
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::clamp(x[i], problem.lower()[i], problem.upper()[i]);
  if (!problem.cost(x.data(), options.threads, &s.final_cost)) s.final_cost = HUGE_VAL;
  // After a failure Ipopt's last iterate may be worse than the start.
  if (!(s.final_cost <= s.initial_cost)) {
    x = x0;
    s.final_cost = s.initial_cost;
  }
  model.set_free(x.data());
  s.converged = nlp->status() == Ipopt::SUCCESS;
  if (Ipopt::IsValid(app.Statistics())) s.iterations = app.Statistics()->IterationCount();
  s.termination = "Ipopt: " + describe(nlp->status()) + " after " + std::to_string(s.iterations) +
                  " iterations, " + std::to_string(nlp->evaluations()) + " evaluations";
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace alta::fit
