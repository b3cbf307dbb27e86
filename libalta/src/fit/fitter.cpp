#include "alta/fit/fitter.h"

#include <cmath>
#include <numbers>

#include "alta/error.h"
#include "fit/ceres_fitter.h"
#include "util/text.h"

namespace alta::fit {

std::string name(Metric m) {
  switch (m) {
    case Metric::kL2: return "l2";
    case Metric::kRelative: return "relative";
    case Metric::kLog: return "log";
    case Metric::kCosine: return "cosine";
  }
  return "l2";
}

Metric parse_metric(const std::string& s) {
  for (Metric m : {Metric::kL2, Metric::kRelative, Metric::kLog, Metric::kCosine})
    if (util::iequals(name(m), s)) return m;
  throw UsageError("unknown metric " + in_quotes(s) + "; known: l2, relative, log, cosine");
}

std::vector<std::string> fitter_names() { return {"ceres"}; }

void FitOptions::validate() const {
  bool known = false;
  for (const auto& f : fitter_names()) known |= util::iequals(f, fitter);
  if (!known) {
    std::string all;
    for (const auto& f : fitter_names()) all += (all.empty() ? "" : ", ") + f;
    throw UsageError("unknown fitter " + in_quotes(fitter) + "; known: " + all);
  }
  if (max_iterations < 1) throw UsageError("--max-iterations must be at least 1");
  if (threads < 1) throw UsageError("--threads must be at least 1");
  if (max_theta > std::numbers::pi / 2 + 1e-12)
    throw UsageError("--max-theta must be at most 90 degrees");
}

double FitOptions::effective_max_theta() const {
  if (max_theta >= 0) return max_theta;
  return metric == Metric::kCosine ? 80.0 * std::numbers::pi / 180 : std::numbers::pi / 2;
}

model::FitSummary fit(model::Model& model, const FitData& data, const FitOptions& options) {
  options.validate();
  if (data.count() > 0 && data.channels() != model.channels())
    throw DataError("the model has " + std::to_string(model.channels()) +
                    " channels but the data has " + std::to_string(data.channels()));
  if (model.free_count() == 0) throw UsageError("every parameter is fixed: nothing to fit");
  model::FitSummary s = fit_with_ceres(model, data, options);
  model.fit_summary() = s;
  return s;
}

}  // namespace alta::fit
