// Fitting's one door: a dataset and a request in, a fitted model out, for
// both families of fitters (request.h).
//
//   stream::StreamReader in("gold.stream");
//   FitRequest r;
//   r.model = "lambert + beckmann";
//   model::Model m = fit(in, r);
//   for (const auto& line : report(m)) std::cerr << line << '\n';   (report.h)
//
// The model comes with its origin (the data's output kind, units, metadata,
// and history followed by the request's command line) and with what the fit
// did (model.fit_summary()).
#pragma once

#include <functional>
#include <string>

#include "alta/error.h"
#include "alta/fit/fitter.h"
#include "alta/fit/request.h"
#include "alta/model/model.h"
#include "alta/stream/reader.h"

namespace alta::fit {

// What a caller hears while fit() works; every member may be empty.
struct FitHooks {
  // A line of detail (alta-fit -v): "started from 3 parameters of ...".
  std::function<void(const std::string&)> note;
  // Something the user should know ("the stream holds more than one
  // dataset; ...").
  std::function<void(const std::string&)> warn;
  // The analytic fitters' iterations (FitOptions::progress).
  std::function<void(const FitProgress&)> progress;
  // The caller's names for the request's fields, with which the texts the
  // model keeps (its fit summary's termination and warnings) name settings.
  const FieldNames* field_names = nullptr;
};

// Where the dataset comes from, asked for only once the request is found
// good and its init model read: a missing input is reported after them.
using DatasetSource = std::function<stream::StreamReader&()>;

// Validates request, reads the next dataset of input (only the first of
// several is fitted), and fits it. Throws UsageError for a bad request
// (before reading any data), NoInputError or DataError for an init model
// that cannot be read, DataError for data the fitter cannot take.
model::Model fit(const DatasetSource& input, const FitRequest& request, const FitHooks& hooks = {});
inline model::Model fit(stream::StreamReader& input, const FitRequest& request,
                        const FitHooks& hooks = {}) {
  return fit([&]() -> stream::StreamReader& { return input; }, request, hooks);
}

}  // namespace alta::fit
