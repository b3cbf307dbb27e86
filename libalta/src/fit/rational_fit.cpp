#include "fit/rational_fit.h"

#include <limits>

#include "alta/error.h"
#include "alta/fit/dca.h"
#include "alta/fit/vertical_segments.h"
#include "alta/io/number_format.h"
#include "util/text.h"

namespace alta::fit {
namespace {

struct Entry {
  const char* name;
  model::Model (*fit)(RationalData&, const RationalFitOptions&);
};

// What every rational fitter measures of its function, in FitSummary's
// terms; the interval counts only where the data has intervals.
void set_errors(model::FitSummary& out, const RationalData& data, double seconds,
                std::uint64_t samples, double l2, double linf, std::uint64_t violated) {
  out.seconds = seconds;
  out.samples = samples;
  out.l2 = l2;
  out.linf = linf;
  if (data.has_intervals()) {
    out.intervals_checked = samples * static_cast<std::uint64_t>(data.channels());
    out.intervals_violated = violated;
  }
}

model::Model fit_ls(RationalData& data, const RationalFitOptions& options) {
  const auto r = fit_least_squares(data, options.least_squares);
  const auto& s = r.summary;
  model::Model m = model::Model::from_rational(data.header().parametrization, r.function);
  auto& out = m.fit_summary();
  out.fitter = s.fitter;
  out.metric = "l2";
  out.termination = "np " + std::to_string(r.function.numerator_terms()) + ", nq " +
                    std::to_string(r.function.denominator_terms()) + ", " +
                    std::to_string(s.reweighting_iterations) + " reweighted solves, " +
                    std::to_string(s.refinement_iterations) +
                    " refinement iterations: " + s.termination;
  out.converged = s.converged;
  out.iterations = s.iterations;
  out.initial_cost = s.reweighted_rss;
  out.final_cost = s.rss;
  set_errors(out, data, s.seconds, s.samples, s.l2, s.linf,
             s.samples * static_cast<std::uint64_t>(data.channels()) - s.within_intervals);
  if (s.denominator_sign_changes > 0)
    out.warnings.push_back(
        "the denominator changes sign among the samples (the minority sign at " +
        std::to_string(s.denominator_sign_changes) + " of " +
        std::to_string(s.samples * static_cast<std::uint64_t>(data.channels())) +
        " sample-channel pairs): the function has poles inside the data" +
        std::string(options.least_squares.keep_denominator_sign
                        ? ""
                        : "; without " + field("allow_poles") +
                              " rational-ls keeps q of one sign at the samples"));
  return m;
}

// The model of an interval fitter's result, its summary as FitSummary's.
model::Model interval_model(RationalData& data, const IntervalFitResult& r, bool converged) {
  const auto& s = r.summary;
  model::Model m = model::Model::from_rational(data.header().parametrization, r.function);
  auto& out = m.fit_summary();
  out.fitter = s.fitter;
  out.metric = s.fitter == "rational-dca" ? "linf" : "intervals";
  out.termination = "np " + std::to_string(s.numerator_terms) + ", nq " +
                    std::to_string(s.denominator_terms) + ", solver " + s.solver + ", " +
                    std::to_string(s.iterations) + " programs: " + s.termination;
  out.converged = converged;
  out.iterations = s.iterations;
  out.initial_cost = std::numeric_limits<double>::quiet_NaN();
  out.final_cost = s.l2 * s.l2 * static_cast<double>(s.samples);
  set_errors(out, data, s.seconds, s.samples, s.l2, s.linf, s.violated_intervals);
  return m;
}

// The settings VerticalSegmentOptions and DcaOptions share, from o; the
// others keep the fitter's defaults.
template <class Options>
Options interval_options(const RationalFitOptions& o) {
  Options v;
  v.basis = o.least_squares.basis;
  v.numerator_terms = o.least_squares.numerator_terms;
  v.denominator_terms = o.least_squares.denominator_terms;
  if (o.denominator_floor >= 0) v.denominator_floor = o.denominator_floor;
  if (!o.solver.empty()) v.backend = parse_qp_backend(o.solver);
  return v;
}

void require_terms(const RationalFitOptions& o) {
  const auto& ls = o.least_squares;
  if (ls.numerator_terms < 1 || ls.denominator_terms < 1)
    throw UsageError(o.fitter + " needs " + field("numerator_terms") + " N and " +
                     field("denominator_terms") + " N (numbers of terms, at least 1)");
}

model::Model fit_qp(RationalData& data, const RationalFitOptions& options) {
  require_terms(options);
  const auto r = fit_vertical_segments(data, interval_options<VerticalSegmentOptions>(options));
  return interval_model(data, r, r.summary.interpolates);
}

model::Model fit_parallel(RationalData& data, const RationalFitOptions& options) {
  ParallelOptions p;
  p.fit = interval_options<VerticalSegmentOptions>(options);
  p.min_total_terms = options.min_total_terms;
  p.max_total_terms = options.max_total_terms;
  p.threads = options.least_squares.threads;
  if (p.max_total_terms < 1)
    throw UsageError("rational-parallel needs " + field("max_total_terms") +
                     " N, the largest np + nq to try");
  p.validate();
  const auto r = fit_vertical_segments_parallel(data, p);
  return interval_model(data, {r.function, r.summary}, r.summary.interpolates);
}

model::Model fit_dca_model(RationalData& data, const RationalFitOptions& options) {
  require_terms(options);
  DcaOptions d = interval_options<DcaOptions>(options);
  d.max_iterations = options.least_squares.max_iterations;
  const auto r = fit_dca(data, d);
  return interval_model(data, r, r.summary.converged);
}

const std::vector<Entry>& fitters() {
  static const std::vector<Entry> all{{"rational-ls", fit_ls},
                                      {"rational-qp", fit_qp},
                                      {"rational-parallel", fit_parallel},
                                      {"rational-dca", fit_dca_model}};
  return all;
}

const Entry* find(const std::string& name) {
  for (const auto& e : fitters())
    if (util::iequals(e.name, name)) return &e;
  return nullptr;
}

}  // namespace

std::vector<std::string> rational_fitter_names() {
  std::vector<std::string> names;
  for (const auto& e : fitters()) names.emplace_back(e.name);
  return names;
}

bool is_rational_fitter(const std::string& name) { return find(name) != nullptr; }

void RationalFitOptions::validate() const {
  if (!find(fitter)) {
    std::string known;
    for (const auto& n : rational_fitter_names()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown rational fitter " + in_quotes(fitter) + "; known: " + known);
  }
  const bool sizes_searched = util::iequals(fitter, "rational-parallel");
  if (!sizes_searched) least_squares.validate();
  if (!solver.empty()) parse_qp_backend(solver);
  if (util::iequals(fitter, "rational-ls") && !solver.empty())
    throw UsageError("rational-ls solves its own linear systems: " + field("solver") +
                     " is for the interval fitters (rational-qp, rational-parallel, rational-dca)");
  if (dt >= 0 && !std::isfinite(dt))
    throw UsageError("the interval half-width must be finite, not " + io::format_double(dt));
}

model::Model fit_rational(RationalData& data, const RationalFitOptions& options) {
  options.validate();
  if (data.count() == 0) throw DataError("the data holds no sample to fit");
  if (options.dt >= 0) data.make_intervals(options.dt, options.width);
  return find(options.fitter)->fit(data, options);
}

}  // namespace alta::fit
