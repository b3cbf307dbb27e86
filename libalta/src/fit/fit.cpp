#include "alta/fit/fit.h"

#include <algorithm>
#include <optional>

#include "alta/fit/fit_data.h"
#include "alta/fit/rational_data.h"
#include "alta/model/model_file.h"
#include "fit/request_options.h"

namespace alta::fit {
namespace {

void say(const std::function<void(const std::string&)>& to, const std::string& what) {
  if (to) to(what);
}

// Reads the first dataset of input into data (FitData or RationalData).
template <class Data>
void read_first(const DatasetSource& source, Data& data, const FitHooks& hooks) {
  stream::StreamReader& input = source();
  if (!data.read(input)) throw DataError(input.name() + " holds no dataset");
  if (stream::Header next; input.next_dataset(next))
    say(hooks.warn, "the stream holds more than one dataset; only the first is fitted");
}

// Copies the values of the parameters model shares (by label.name) with
// init, reshaped to model's sharing.
void start_from(model::Model& model, const model::Model& init, const FitHooks& hooks) {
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
      throw DataError("parameter " + name + " has " + std::to_string(from.size()) +
                      " channels in the " + field("init") + " model but the data has " +
                      std::to_string(to.size()));
    }
    ++copied;
  }
  if (copied == 0)
    throw UsageError("the " + field("init") + " model (" + init.expression() +
                     ") shares no parameter with " + field("model") + " " + model.expression());
  model.relayout();
  say(hooks.note,
      "started from " + std::to_string(copied) + " parameters of the " + field("init") + " model");
}

model::Model analytic_model(const DatasetSource& input, const FitRequest& r, const FitHooks& hooks,
                            stream::Header& header) {
  std::optional<model::Model> init;
  if (!r.init.value_or("").empty()) init = model::read_model(*r.init);
  if (init && init->rational())
    throw UsageError("the " + field("init") + " model is a rational function; fit one with " +
                     field("fitter") + " " + rational_fitter_names().front());
  const std::string expression = r.model.value_or("").empty() ? init->expression() : *r.model;
  // Say what is wrong with the model before reading any data.
  model::Model::parse(expression, 1);
  FitOptions options = analytic_options(r);
  options.progress = hooks.progress;
  FitData data(stats::definition(options.metric).solid_angle ? FitData::Measures::kFind
                                                             : FitData::Measures::kSkip,
               options.weights == SampleWeights::kIntervals ? FitData::Intervals::kKeep
                                                            : FitData::Intervals::kDrop);
  read_first(input, data, hooks);
  header = data.header();
  auto model = model::Model::parse(expression, header.dim_out);
  if (init) start_from(model, *init, hooks);
  for (const auto& n : r.shared) model.set_shared(n, true);
  for (const auto& n : r.per_channel) model.set_shared(n, false);
  for (const auto& n : r.fix) model.parameter(n).fixed = true;
  model.relayout();
  fit(model, data, options);
  return model;
}

model::Model rational_model(const DatasetSource& input, const FitRequest& r, const FitHooks& hooks,
                            stream::Header& header) {
  RationalData data;
  read_first(input, data, hooks);
  header = data.header();
  return fit_rational(data, rational_options(r));
}

}  // namespace

model::Model fit(const DatasetSource& input, const FitRequest& request, const FitHooks& hooks) {
  request.validate();
  stream::Header header;
  model::Model model = request.rational() ? rational_model(input, request, hooks, header)
                                          : analytic_model(input, request, hooks, header);
  auto& origin = model.origin();
  origin.output_kind = header.output_kind;
  origin.units = header.units;
  origin.wavelengths = header.wavelengths;
  origin.history = header.history;
  origin.history.push_back(request.command_line);
  origin.metadata = header.metadata;
  const FieldNames none;
  const FieldNames& names = hooks.field_names ? *hooks.field_names : none;
  auto& s = model.fit_summary();
  s.termination = with_field_names(s.termination, names);
  for (auto& w : s.warnings) w = with_field_names(w, names);
  return model;
}

}  // namespace alta::fit
