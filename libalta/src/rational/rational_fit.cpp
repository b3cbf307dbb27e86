#include "alta/rational/rational_fit.h"

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "util/text.h"

namespace alta::rational {
namespace {

struct Entry {
  const char* name;
  model::Model (*fit)(RationalData&, const RationalFitOptions&);
};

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
                    std::to_string(s.refinement_iterations) + " refinement iterations: " +
                    s.termination;
  out.converged = s.converged;
  out.iterations = s.iterations;
  out.initial_cost = s.reweighted_rss;
  out.final_cost = s.rss;
  out.seconds = s.seconds;
  out.samples = s.samples;
  out.l2 = s.l2;
  out.linf = s.linf;
  if (data.has_intervals()) {
    out.intervals_checked = s.samples * static_cast<std::uint64_t>(data.channels());
    out.intervals_violated = out.intervals_checked - s.within_intervals;
  }
  return m;
}

const std::vector<Entry>& fitters() {
  static const std::vector<Entry> all{{"rational-ls", fit_ls}};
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
  least_squares.validate();
  if (dt >= 0 && !std::isfinite(dt))
    throw UsageError("the interval half-width must be finite, not " + io::format_double(dt));
}

model::Model fit_rational(RationalData& data, const RationalFitOptions& options) {
  options.validate();
  if (data.count() == 0) throw DataError("the data holds no sample to fit");
  if (options.dt >= 0) data.make_intervals(options.dt, options.width);
  return find(options.fitter)->fit(data, options);
}

}  // namespace alta::rational
