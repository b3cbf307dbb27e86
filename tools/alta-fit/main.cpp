// alta-fit: fit an analytic model to a stream of BRDF samples.
#include <optional>
#include <string>
#include <utility>

#include "alta/cli/tool.h"
#include "alta/fit/fit.h"
#include "alta/fit/report.h"
#include "alta/model/model_file.h"
#include "alta/stats/metric.h"

namespace {

struct Options {
  alta::fit::FitRequest request;
  bool require_convergence = false;
  bool no_progress = false;
};

// Each option sets a field of the request; names maps the field to the flag.
void add_options(CLI::App& app, Options& o, alta::FieldNames& names) {
  auto& r = o.request;
  const auto add = [&](const std::string& flags, const char* field, auto& value, const char* type,
                       const std::string& help) {
    names[field] = flags.substr(flags.rfind(',') + 1);
    return app.add_option(flags, value, help)->type_name(type);
  };
  const auto flag = [&](const char* flag, const char* field, std::optional<bool>& value,
                        const char* help) {
    names[field] = flag;
    app.add_flag_function(
        flag, [&value](auto n) { value = n > 0; }, help);
  };
  std::string fitters;
  for (const auto& f : alta::fit::known_fitters()) fitters += (fitters.empty() ? "" : ", ") + f;
  add("-m,--model", "model", r.model, "EXPR",
      "Model to fit, e.g. 'lambert + beckmann' (alta-models(7)); by default the --init model's");
  add("--fitter", "fitter", r.fitter, "NAME", "Fitter: " + fitters + " (default ceres)");
  add("--algorithm", "algorithm", r.algorithm, "NAME",
      "The fitter's algorithm, for fitters with several (nlopt: LD_LBFGS, ...)");
  add("--multistart", "multistart", r.multistart, "N",
      "Fit from N starting points (the global stage's, then random ones within the search "
      "ranges, scales solved for) and keep the best");
  flag("--no-global", "no_global", r.no_global,
       "Skip the global stage (a scan of roughness, exponents, ... with the scales solved for, "
       "then local fits from its best points): start from the model's values only, e.g. --init's");
  add("--init", "init", r.init, "FILE", "Start from the parameters of this model file");
  add("--metric", "metric", r.metric, "NAME",
      "Metric to minimize: " + alta::stats::metric_names() + " (alta-fit(1), METRICS)");
  add("--loss", "loss", r.loss, "NAME",
      "Robust loss: squared (the default), huber or cauchy, which count residuals beyond "
      "--loss-scale less");
  add("--loss-scale", "loss_scale", r.loss_scale, "S",
      "Where huber and cauchy begin to count residuals less, in the metric's units");
  add("--weights", "weights", r.weights, "NAME",
      "metric (the default: the metric's own weights) or intervals (each residual also "
      "divided by its sample's confidence interval's half-width)");
  add("--max-theta", "max_theta", r.max_theta, "DEG",
      "Leave out samples with theta_i or theta_o above DEG degrees (default: the metric's "
      "cut-off, 80 for cosine and ngan2005, none otherwise)");
  add("--max-iterations", "max_iterations", r.max_iterations, "N", "Iteration limit");
  add("--threads", "threads", r.threads, "N", "Threads evaluating the model");
  // One name per occurrence (or several, comma-separated), so that a file
  // argument after --fix NAME stays the input.
  for (auto [flags, field, list, help] :
       {std::tuple{"--fix", "fix", &r.fix,
                   "Keep parameter NAME (e.g. beckmann.alpha) at its value"},
        std::tuple{"--shared", "shared", &r.shared, "Fit one value of NAME for every channel"},
        std::tuple{"--per-channel", "per_channel", &r.per_channel,
                   "Fit one value of NAME per channel"}})
    add(flags, field, *list, "NAME", help)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->delimiter(',');
  app.add_flag("--require-convergence", o.require_convergence,
               "Exit with status 1 when the fit does not converge");
  add("--np", "numerator_terms", r.numerator_terms, "N", "Rational fitters: numerator terms");
  add("--nq", "denominator_terms", r.denominator_terms, "N", "Rational fitters: denominator terms");
  add("--numerator-degree", "numerator_degree", r.numerator_degree, "D",
      "Rational fitters: the numerator's total degree, instead of --np");
  add("--denominator-degree", "denominator_degree", r.denominator_degree, "D",
      "Rational fitters: the denominator's total degree, instead of --nq");
  add("--basis", "basis", r.basis, "NAME",
      "Rational fitters: polynomial basis, chebyshev (default), legendre, monomial");
  flag("--raw-coordinates", "raw_coordinates", r.raw_coordinates,
       "Rational fitters: polynomials of the coordinates as they are, not mapped from the data's "
       "box to [-1, 1]");
  flag("--allow-poles", "allow_poles", r.allow_poles,
       "rational-ls: let the denominator change sign among the samples (by default it keeps q of "
       "one sign at them)");
  add("--dt", "dt", r.dt, "DT", "Rational fitters: give every sample the interval value +- DT");
  add("--dt-relative", "dt_relative", r.dt_relative, "DT",
      "Rational fitters: give every sample the interval value +- DT |value|");
  add("--solver", "solver", r.solver, "NAME",
      "rational-qp, -parallel, -dca: goldfarb-idnani (QP default), clp (LP default), cgal (exact), "
      "ipopt (interior point)");
  add("--min-denominator", "denominator_floor", r.denominator_floor, "C",
      "rational-qp, -parallel, -dca: keep q >= C at the samples (default 1; rational-dca 1e-6)");
  add("--min-terms", "min_total_terms", r.min_total_terms, "N",
      "rational-parallel: the smallest np + nq to try (default 2)");
  add("--max-terms", "max_total_terms", r.max_total_terms, "N",
      "rational-parallel: the largest np + nq to try");
  app.add_flag("--no-progress", o.no_progress,
               "Show no progress line (shown on stderr while fitting when it is a terminal)");
}

void run(alta::cli::Tool& tool, Options& o) {
  o.request.command_line = tool.command_line();
  // Opened first: a fit can take minutes, and a terminal on stdout or an
  // -o FILE that cannot be created should be said before, not after.
  const int out = tool.output_fd();
  const auto warn = [&](const std::string& line) { tool.warn(line); };
  alta::fit::FitHooks hooks{
      [&](const std::string& line) { tool.verbose(line); }, warn, {}, &tool.field_names()};
  if (!o.no_progress && tool.progress_wanted())
    hooks.progress = alta::fit::progress_line([&] { return tool.progress_due(); },
                                              [&](const std::string& l) { tool.progress(l); });
  const auto input = [&]() -> alta::stream::StreamReader& { return tool.input_stream(); };
  auto model = alta::fit::fit(input, o.request, hooks);
  tool.clear_progress();
  for (const auto& line : alta::fit::report(model)) tool.verbose(line);
  if (tool.verbosity() > 0)
    for (const auto& line : alta::fit::energy_warnings(model)) warn(line);
  alta::model::write_model(model, out);
  alta::fit::conclude(model.fit_summary(), o.require_convergence, warn);
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-fit", "Fit an analytic BRDF model to a stream of samples");
  Options options;
  alta::FieldNames names;
  add_options(tool.app(), options, names);
  tool.set_field_names(std::move(names));
  return tool.run(argc, argv, [&] { run(tool, options); });
}
