// NLopt minimizes f(x) = sum of squared residuals, with gradient 2 J^T r:
// each evaluation spreads the blocks of samples over options.threads
// std::threads (fit/problem.h) and sums them in block order, so a fit does
// not depend on the thread count. Derivative-free algorithms (LN_*, GN_*)
// ask for f alone, which costs a plain evaluation without Jets.
//
// NLopt's quasi-Newton methods start from the identity as Hessian, and so
// take a first step as long as the gradient: on a BRDF, whose cost moves
// much faster with a roughness than with an albedo, that step can land on a
// bound (alpha = 1e-4, no specular lobe left: a local minimum it never
// leaves). NLopt therefore works on scaled parameters
// y_i = d_i x_i, with d_i = sqrt(2 (J^T J)_ii) at the start: the square root
// of the Gauss-Newton Hessian's diagonal (Jacobi preconditioning), which
// makes the identity a good first guess. Relative tolerances (xtol_rel,
// ftol_rel) do not change with it; boxes of global algorithms only scale.
//
// max_iterations bounds NLopt's evaluations (maxeval), which is also what
// the summary counts as iterations: NLopt has no common notion of an
// iteration across its algorithms.
#include "fit/nlopt_fitter.h"

#include <nlopt.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "fit/problem.h"

namespace alta::fit {
namespace {

constexpr double kFtolRel = 1e-12;
constexpr double kXtolRel = 1e-10;

std::string upper_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool compiled(nlopt_algorithm a) {
  return std::string(nlopt_algorithm_name(a)).find("NOT COMPILED") == std::string::npos;
}

nlopt_algorithm algorithm_named(const std::string& requested) {
  if (requested.empty()) return NLOPT_LD_LBFGS;
  std::string name = upper_case(requested);
  if (name.starts_with("NLOPT_")) name = name.substr(6);
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(a) < 0 || a >= NLOPT_NUM_ALGORITHMS)
    throw UsageError("unknown nlopt algorithm " + in_quotes(requested) +
                     "; e.g. LD_LBFGS (the default), LD_SLSQP, LD_MMA, LN_BOBYQA, LN_SBPLX, "
                     "LN_NELDERMEAD, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, G_MLSL_LDS (see NLopt's "
                     "documentation for all)");
  if (!compiled(a))
    throw UsageError("nlopt algorithm " + in_quotes(requested) +
                     " is not compiled into this NLopt; e.g. LD_LBFGS, LN_BOBYQA, GN_DIRECT_L");
  return a;
}

// GN_*, GD_* and G_* search a box: every bound must be finite.
bool global(nlopt_algorithm a) {
  const std::string s = nlopt_algorithm_to_string(a);
  return s.starts_with("GN_") || s.starts_with("GD_") || s.starts_with("G_");
}

// AUGLAG, AUGLAG_EQ, G_MLSL and G_MLSL_LDS run another algorithm inside.
bool needs_local(nlopt_algorithm a) {
  return a == NLOPT_AUGLAG || a == NLOPT_AUGLAG_EQ || a == NLOPT_G_MLSL || a == NLOPT_G_MLSL_LDS;
}

bool uses_gradient(nlopt_algorithm a) {
  const std::string s = nlopt_algorithm_to_string(a);
  return s[1] == 'D' || needs_local(a);  // the local algorithm is LD_LBFGS
}

std::string describe(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "the cost reached the stop value";
    case NLOPT_FTOL_REACHED:
      return "relative change of the cost below 1e-12 (ftol_rel)";
    case NLOPT_XTOL_REACHED:
      return "relative change of the parameters below 1e-10 (xtol_rel)";
    case NLOPT_MAXEVAL_REACHED:
      return "reached " + field("max_iterations") + " evaluations (maxeval)";
    case NLOPT_MAXTIME_REACHED:
      return "reached the time limit";
    case NLOPT_FAILURE:
      return "failure";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff errors limited progress";
    case NLOPT_FORCED_STOP:
      return "forced stop";
    default:
      return "result " + std::to_string(static_cast<int>(r));
  }
}

struct Objective {
  const Problem* problem;
  int threads;
  std::vector<double> scale;  // d: NLopt's y = d x
  long evaluations = 0;
  std::vector<double> x;  // scratch
  const std::function<void(const FitProgress&)>* progress = nullptr;
  double lowest = HUGE_VAL;  // the lowest cost evaluated, for progress
};

// One report per evaluation: what NLopt counts.
void report(Objective& o, double f) {
  if (!*o.progress) return;
  o.lowest = std::min(o.lowest, f);
  FitProgress p;
  p.iteration = static_cast<int>(o.evaluations);
  p.cost = o.lowest;
  (*o.progress)(p);
}

double objective(unsigned n, const double* y, double* grad, void* data) {
  auto& o = *static_cast<Objective*>(data);
  ++o.evaluations;
  for (unsigned i = 0; i < n; ++i) o.x[i] = y[i] / o.scale[i];
  double f = 0;
  const bool ok = grad ? o.problem->cost_and_gradient(o.x.data(), o.threads, &f, grad)
                       : o.problem->cost(o.x.data(), o.threads, &f);
  if (ok) {
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] /= o.scale[i];
    report(o, f);
    return f;
  }
  // A point where the model is not finite: worse than any other, which
  // sends line searches and simplexes back.
  if (grad) std::fill(grad, grad + n, 0.0);
  report(o, HUGE_VAL);
  return HUGE_VAL;
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using Opt = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

void configure(nlopt_opt opt, const Problem& problem, const std::vector<double>& scale,
               int max_evaluations) {
  std::vector<double> lower(scale.size()), upper(scale.size());
  for (std::size_t i = 0; i < scale.size(); ++i) {
    lower[i] = problem.lower()[i] * scale[i];
    upper[i] = problem.upper()[i] * scale[i];
  }
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_ftol_rel(opt, kFtolRel);
  nlopt_set_xtol_rel(opt, kXtolRel);
  nlopt_set_maxeval(opt, max_evaluations);
}

}  // namespace

void check_nlopt_algorithm(const std::string& name) { algorithm_named(name); }

model::FitSummary fit_with_nlopt(model::Model& model, const FitData& data,
                                 const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const nlopt_algorithm algorithm = algorithm_named(options.algorithm);
  const std::string algorithm_name = nlopt_algorithm_to_string(algorithm);
  const Problem problem(model, data, options);
  const int p = problem.parameters();
  if (global(algorithm))
    for (int i = 0; i < p; ++i)
      if (!std::isfinite(problem.lower()[i]) || !std::isfinite(problem.upper()[i])) {
        std::string name = problem.parameter_name(i);
        const std::string parameter = name.substr(0, name.find('['));
        throw UsageError(
            "nlopt algorithm " + algorithm_name + " searches within finite bounds, but " +
            in_quotes(name) + " lies in [" + io::format_double(problem.lower()[i]) + ", " +
            io::format_double(problem.upper()[i]) + "]: fix it (" + field("fix") + " " + parameter +
            "), use a model whose parameters are bounded, or a local algorithm "
            "(LD_LBFGS, LN_BOBYQA)");
      }

  std::vector<double> x = problem.start();
  model::FitSummary s;
  s.fitter = "nlopt";
  s.metric = name(options.metric);
  s.samples = problem.samples();
  if (!problem.cost(x.data(), options.threads, &s.initial_cost)) s.initial_cost = HUGE_VAL;

  Objective o{&problem,
              options.threads,
              problem.jacobi_scale(x.data(), options.threads),
              0,
              std::vector<double>(x.size()),
              &options.progress};
  report(o, s.initial_cost);  // evaluation 0: the start
  Opt opt(nlopt_create(algorithm, static_cast<unsigned>(p)));
  if (!opt) throw Error(ExitCode::kInternal, "nlopt could not create " + algorithm_name);
  configure(opt.get(), problem, o.scale, options.max_iterations);
  if (needs_local(algorithm)) {
    Opt local(nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(p)));
    configure(local.get(), problem, o.scale, options.max_iterations);
    nlopt_set_local_optimizer(opt.get(), local.get());  // copies it
  }
  nlopt_set_min_objective(opt.get(), objective, &o);
  // The stochastic algorithms (CRS, MLSL, ISRES, ESCH, DIRECT_L_RAND) draw
  // from NLopt's generator, seeded from the clock unless told otherwise.
  nlopt_srand(options.seed);
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = x[i] * o.scale[i];
  double final_cost = HUGE_VAL;
  const nlopt_result r = nlopt_optimize(opt.get(), y.data(), &final_cost);
  for (std::size_t i = 0; i < y.size(); ++i) x[i] = y[i] / o.scale[i];
  if (r == NLOPT_INVALID_ARGS) {
    const char* why = nlopt_get_errmsg(opt.get());
    throw UsageError("nlopt " + algorithm_name + " refused the problem" +
                     (why ? std::string(": ") + why : std::string()));
  }
  for (int i = 0; i < p; ++i) x[i] = std::clamp(x[i], problem.lower()[i], problem.upper()[i]);
  if (!problem.cost(x.data(), options.threads, &s.final_cost)) s.final_cost = HUGE_VAL;
  // NLopt returns the best point it evaluated, but after a failure x may
  // be the last one: never end worse than the start.
  if (!(s.final_cost <= s.initial_cost)) {
    x = problem.start();
    s.final_cost = s.initial_cost;
  }
  model.set_free(x.data());

  s.converged = r == NLOPT_SUCCESS || r == NLOPT_FTOL_REACHED || r == NLOPT_XTOL_REACHED ||
                r == NLOPT_STOPVAL_REACHED;
  s.iterations = static_cast<int>(o.evaluations);
  s.termination = "NLopt " + algorithm_name + ": " + describe(r) + " after " +
                  std::to_string(o.evaluations) + " evaluations" +
                  (uses_gradient(algorithm) ? " of the cost and gradient" : " of the cost");
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace alta::fit
