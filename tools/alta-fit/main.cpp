// alta-fit: fit an analytic model to a stream of BRDF samples.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <numbers>
#include <tuple>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/fit/fitter.h"
#include "alta/io/number_format.h"
#include "alta/model/model_file.h"
#include "alta/fit/rational_fit.h"

namespace {

struct Options {
  std::string model;
  std::string metric = "l2";
  double max_theta_degrees = -1;
  std::vector<std::string> fix, shared, per_channel;
  bool require_convergence = false;
  bool no_progress = false;
  std::string init;
  alta::fit::FitOptions fit;
  // --fitter rational-*: p/q of the data's own coordinates.
  alta::rational::RationalFitOptions rational;
  std::string basis = "chebyshev";
  bool raw_coordinates = false;
  bool allow_poles = false;
  double dt_relative = -1;
};

// Options that only one family of fitters reads: giving one to the other
// family is a mistake to report, not to ignore.
const std::vector<std::string> kAnalyticOnly{"--model", "--algorithm", "--multistart", "--init",
                                             "--metric", "--max-theta", "--fix", "--shared",
                                             "--per-channel"};
const std::vector<std::string> kRationalOnly{"--np", "--nq", "--numerator-degree",
                                             "--denominator-degree", "--basis",
                                             "--raw-coordinates", "--dt", "--dt-relative",
                                             "--solver", "--min-denominator", "--min-terms",
                                             "--max-terms", "--allow-poles"};

void add_options(CLI::App& app, Options& o) {
  app.add_option("-m,--model", o.model,
                 "Model to fit, e.g. 'lambert + beckmann' (alta-models(7)); by default the "
                 "--init model's")
      ->type_name("EXPR");
  std::string fitters;
  for (const auto& f : alta::fit::fitter_names()) fitters += (fitters.empty() ? "" : ", ") + f;
  for (const auto& f : alta::rational::rational_fitter_names()) fitters += ", " + f;
  app.add_option("--fitter", o.fit.fitter, "Fitter: " + fitters + " (default ceres)")
      ->type_name("NAME");
  app.add_option("--algorithm", o.fit.algorithm,
                 "The fitter's algorithm, for fitters with several (nlopt: LD_LBFGS, ...)")
      ->type_name("NAME");
  app.add_option("--multistart", o.fit.multistart,
                 "Fit from N starting points (the model's, then random ones within the bounds) "
                 "and keep the best")
      ->type_name("N");
  app.add_option("--init", o.init, "Start from the parameters of this model file")
      ->type_name("FILE");
  app.add_option("--metric", o.metric, "Metric: l2, relative, log, cosine")->type_name("NAME");
  app.add_option("--max-theta", o.max_theta_degrees,
                 "Leave out samples with theta_i or theta_o above DEG degrees "
                 "(default: 80 for the cosine metric, none otherwise)")
      ->type_name("DEG");
  app.add_option("--max-iterations", o.fit.max_iterations, "Iteration limit")->type_name("N");
  app.add_option("--threads", o.fit.threads, "Threads evaluating the model")->type_name("N");
  // One name per occurrence (or several, comma-separated), so that a file
  // argument after --fix NAME stays the input.
  for (auto [flag, list, help] :
       {std::tuple{"--fix", &o.fix, "Keep parameter NAME (e.g. beckmann.alpha) at its value"},
        std::tuple{"--shared", &o.shared, "Fit one value of NAME for every channel"},
        std::tuple{"--per-channel", &o.per_channel, "Fit one value of NAME per channel"}})
    app.add_option(flag, *list, help)
        ->type_name("NAME")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->delimiter(',');
  app.add_flag("--require-convergence", o.require_convergence,
               "Exit with status 1 when the fit does not converge");
  auto& ls = o.rational.least_squares;
  app.add_option("--np", ls.numerator_terms, "Rational fitters: numerator terms")
      ->type_name("N");
  app.add_option("--nq", ls.denominator_terms, "Rational fitters: denominator terms")
      ->type_name("N");
  app.add_option("--numerator-degree", ls.numerator_degree,
                 "Rational fitters: the numerator's total degree, instead of --np")
      ->type_name("D");
  app.add_option("--denominator-degree", ls.denominator_degree,
                 "Rational fitters: the denominator's total degree, instead of --nq")
      ->type_name("D");
  app.add_option("--basis", o.basis,
                 "Rational fitters: polynomial basis, chebyshev (default), legendre, monomial")
      ->type_name("NAME");
  app.add_flag("--raw-coordinates", o.raw_coordinates,
               "Rational fitters: polynomials of the coordinates as they are, not mapped from "
               "the data's box to [-1, 1]");
  app.add_flag("--allow-poles", o.allow_poles,
               "rational-ls: let the denominator change sign among the samples (by default "
               "it keeps q of one sign at them)");
  app.add_option("--dt", o.rational.dt,
                 "Rational fitters: give every sample the interval value +- DT")
      ->type_name("DT");
  app.add_option("--dt-relative", o.dt_relative,
                 "Rational fitters: give every sample the interval value +- DT |value|")
      ->type_name("DT");
  app.add_option("--solver", o.rational.solver,
                 "rational-qp, -parallel, -dca: goldfarb-idnani (QP default), clp (LP "
                 "default), cgal (exact), ipopt (interior point)")
      ->type_name("NAME");
  app.add_option("--min-denominator", o.rational.denominator_floor,
                 "rational-qp, -parallel, -dca: keep q >= C at the samples (default 1; "
                 "rational-dca 1e-6)")
      ->type_name("C");
  app.add_option("--min-terms", o.rational.min_total_terms,
                 "rational-parallel: the smallest np + nq to try (default 2)")
      ->type_name("N");
  app.add_option("--max-terms", o.rational.max_total_terms,
                 "rational-parallel: the largest np + nq to try")
      ->type_name("N");
  app.add_flag("--no-progress", o.no_progress,
               "Show no progress line (shown on stderr while fitting when it is a terminal)");
}


// "start 2/4, iteration 12, cost 0.0352, 1.2 s", redrawn at most ten times a
// second and whenever a start begins.
std::function<void(const alta::fit::FitProgress&)> progress_line(const alta::cli::Tool& tool) {
  return [&tool, start = -1](const alta::fit::FitProgress& p) mutable {
    if (p.start == start && !tool.progress_due()) return;
    start = p.start;
    char line[160];
    if (p.starts > 1)
      std::snprintf(line, sizeof line, "start %d/%d, iteration %d, cost %.3g, %.1f s",
                    p.start + 1, p.starts, p.iteration, p.cost, p.seconds);
    else
      std::snprintf(line, sizeof line, "iteration %d, cost %.3g, %.1f s", p.iteration, p.cost,
                    p.seconds);
    tool.progress(line);
  };
}


void finish(alta::cli::Tool& tool, const Options& o, const alta::stream::Header& header,
            alta::model::Model& model);

void reject_options_of_the_other_family(alta::cli::Tool& tool, bool rational) {
  for (const auto& flag : rational ? kAnalyticOnly : kRationalOnly)
    if (tool.app().count(flag))
      throw alta::UsageError(flag + (rational ? " applies to the analytic fitters, not to "
                                              : " applies to the rational fitters, not to ") +
                             tool.app().get_option("--fitter")->as<std::string>());
}

// --fitter rational-*: the data's coordinates as they are, any
// parametrization (UNKNOWN_INPUT too).
void run_rational(alta::cli::Tool& tool, Options& o) {
  auto& ro = o.rational;
  ro.fitter = o.fit.fitter;
  auto& ls = ro.least_squares;
  ls.basis = alta::rational::parse_basis(o.basis);
  ls.rescale_inputs = !o.raw_coordinates;
  if (tool.app().count("--max-iterations")) ls.max_iterations = o.fit.max_iterations;
  ls.threads = o.fit.threads;
  for (const char* flag : {"--np", "--nq"})
    if (tool.app().count(flag) && tool.app().get_option(flag)->as<int>() < 1)
      throw alta::UsageError(std::string(flag) + " must be at least 1");
  if (tool.app().count("--dt") && tool.app().count("--dt-relative"))
    throw alta::UsageError("give --dt or --dt-relative, not both");
  for (const char* flag : {"--dt", "--dt-relative"})
    if (tool.app().count(flag) && !(tool.app().get_option(flag)->as<double>() >= 0))
      throw alta::UsageError(std::string(flag) + " must be a non-negative half-width");
  if (tool.app().count("--dt-relative")) {
    ro.dt = o.dt_relative;
    ro.width = alta::rational::IntervalWidth::kRelative;
  }
  std::transform(ro.fitter.begin(), ro.fitter.end(), ro.fitter.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool parallel = ro.fitter == "rational-parallel";
  for (const char* flag : {"--np", "--nq", "--numerator-degree", "--denominator-degree"})
    if (parallel && tool.app().count(flag))
      throw alta::UsageError(std::string(flag) +
                             " does not apply to rational-parallel, which searches the sizes: "
                             "give --min-terms and --max-terms");
  for (const char* flag : {"--min-terms", "--max-terms"})
    if (!parallel && tool.app().count(flag))
      throw alta::UsageError(std::string(flag) + " applies to rational-parallel only");
  if (o.allow_poles && ro.fitter != "rational-ls")
    throw alta::UsageError("--allow-poles applies to rational-ls only: the interval fitters "
                           "keep q >= --min-denominator at the samples");
  ls.keep_denominator_sign = !o.allow_poles;
  ro.validate();
  alta::rational::RationalData data;
  if (!data.read(tool.input_stream()))
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  if (alta::stream::Header next; tool.input_stream().next_dataset(next))
    tool.warn("the stream holds more than one dataset; only the first is fitted");
  auto model = alta::rational::fit_rational(data, ro);
  finish(tool, o, data.header(), model);
}

// Copies the values of the parameters model shares (by label.name) with
// init, reshaped to model's sharing.
void start_from(alta::model::Model& model, const alta::model::Model& init,
                const alta::cli::Tool& tool) {
  const auto known = init.parameter_names();
  int copied = 0;
  for (const auto& name : model.parameter_names()) {
    if (std::find(known.begin(), known.end(), name) == known.end()) continue;
    const auto& from = init.parameter(name).values;
    auto& to = model.parameter(name).values;
    if (from.size() == to.size()) {
      to = from;
    } else if (from.size() == 1) {
      to.assign(to.size(), from[0]);
    } else if (to.size() == 1) {
      double mean = 0;
      for (double v : from) mean += v;
      to[0] = mean / static_cast<double>(from.size());
    } else {
      throw alta::DataError("parameter " + name + " has " + std::to_string(from.size()) +
                            " channels in the --init model but the data has " +
                            std::to_string(to.size()));
    }
    ++copied;
  }
  if (copied == 0)
    throw alta::UsageError("the --init model (" + init.expression() +
                           ") shares no parameter with --model " + model.expression());
  model.relayout();
  tool.verbose("started from " + std::to_string(copied) + " parameters of the --init model");
}

void run(alta::cli::Tool& tool, Options& o) {
  const bool rational = alta::rational::is_rational_fitter(o.fit.fitter);
  reject_options_of_the_other_family(tool, rational);
  if (rational) return run_rational(tool, o);
  o.fit.metric = alta::fit::parse_metric(o.metric);
  if (tool.app().count("--max-theta")) {
    if (!(o.max_theta_degrees > 0 && o.max_theta_degrees <= 90))
      throw alta::UsageError("--max-theta must be in (0, 90] degrees, not " +
                             alta::io::format_double(o.max_theta_degrees));
    o.fit.max_theta = o.max_theta_degrees * std::numbers::pi / 180;
  }
  o.fit.validate();
  if (o.model.empty() && o.init.empty())
    throw alta::UsageError("--model EXPR is required (or --init MODEL to refit a model)");
  std::optional<alta::model::Model> init;
  if (!o.init.empty()) init = alta::model::read_model(o.init);
  if (init && init->rational())
    throw alta::UsageError("the --init model is a rational function; fit one with --fitter " +
                           alta::rational::rational_fitter_names().front());
  if (o.model.empty()) o.model = init->expression();
  // Say what is wrong with the model before reading any data.
  alta::model::Model::parse(o.model, 1);
  alta::fit::FitData data;
  if (!data.read(tool.input_stream()))
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  const auto& header = data.header();
  if (alta::stream::Header next; tool.input_stream().next_dataset(next))
    tool.warn("the stream holds more than one dataset; only the first is fitted");
  auto model = alta::model::Model::parse(o.model, header.dim_out);
  if (init) start_from(model, *init, tool);
  for (const auto& n : o.shared) model.set_shared(n, true);
  for (const auto& n : o.per_channel) model.set_shared(n, false);
  for (const auto& n : o.fix) model.parameter(n).fixed = true;
  model.relayout();
  if (!o.no_progress && tool.progress_wanted()) o.fit.progress = progress_line(tool);
  alta::fit::fit(model, data, o.fit);
  tool.clear_progress();
  finish(tool, o, header, model);
}

// Records where the model came from, says what the fit did (-v), writes the
// model, and judges convergence.
void finish(alta::cli::Tool& tool, const Options& o, const alta::stream::Header& header,
            alta::model::Model& model) {
  const auto& s = model.fit_summary();
  model.origin().output_kind = header.output_kind;
  model.origin().units = header.units;
  model.origin().history = header.history;
  model.origin().history.push_back(tool.command_line());
  model.origin().metadata = header.metadata;
  // The interval fitters start from no cost of their own.
  const std::string costs = std::isfinite(s.initial_cost)
                                ? "cost " + alta::io::format_double(s.initial_cost) + " -> " +
                                      alta::io::format_double(s.final_cost)
                                : "sum of squares " + alta::io::format_double(s.final_cost);
  tool.verbose("fitter " + s.fitter + ", metric " + s.metric + ", " + std::to_string(s.samples) +
               " samples: " + costs + " in " + std::to_string(s.iterations) +
               " iterations, " + alta::io::format_double(std::round(s.seconds * 1000) / 1000) +
               " s; " + s.termination);
  if (std::isfinite(s.l2))
    tool.verbose("L2 " + alta::io::format_double(s.l2) + ", Linf " +
                 alta::io::format_double(s.linf) +
                 (s.intervals_checked ? ", " + std::to_string(s.intervals_violated) + " of " +
                                            std::to_string(s.intervals_checked) +
                                            " intervals missed"
                                      : std::string()));
  if (tool.verbosity() > 0) {
    std::vector<double> x(static_cast<std::size_t>(model.free_count()));
    model.get_free(x.data());
    const auto names = model.free_names();
    for (std::size_t i = 0; i < names.size(); ++i)
      tool.verbose("  " + names[i] + " = " + alta::io::format_double(x[i]));
  }
  alta::model::write_model(model, tool.output_fd());
  for (const auto& w : s.warnings) tool.warn(w);
  if (!s.converged) {
    if (o.require_convergence)
      throw alta::Error(alta::ExitCode::kNegativeAnswer,
                        "the fit did not converge: " + s.termination);
    tool.warn("the fit did not converge: " + s.termination);
  }
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-fit", "Fit an analytic BRDF model to a stream of samples");
  Options options;
  add_options(tool.app(), options);
  return tool.run(argc, argv, [&] { run(tool, options); });
}
