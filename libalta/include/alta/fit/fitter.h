// Fitting a model's free parameters to data.
//
//   FitOptions options;              // ceres, l2, ...
//   options.validate();              // throws UsageError
//   FitSummary s = fit(model, data, options);
//
// The fit changes the model's parameters in place and returns (and stores
// in the model) what it did: metric, costs, iterations, time, termination.
#pragma once

#include <string>
#include <vector>

#include "alta/fit/fit_data.h"
#include "alta/model/model.h"

namespace alta::fit {

enum class Metric {
  kL2,        // sum of (f - y)^2, as ALTA
  kRelative,  // sum of ((f - y) / y)^2 over samples with y > 0
  kLog,       // sum of (ln(1 + f cos_i) - ln(1 + y cos_i))^2, as Low et al. 2012
  kCosine,    // sum of ((f - y) cos_i)^2 below max_theta, as Ngan et al. 2005
};

struct FitOptions {
  std::string fitter = "ceres";
  // The fitter's own algorithm, for fitters that offer several (nlopt:
  // NLopt's algorithm names, e.g. LD_LBFGS, GN_DIRECT_L); empty: its default.
  std::string algorithm;
  // Fits from this many starting points (the model's, then random ones
  // within the parameters' bounds) and keeps the best.
  int multistart = 1;
  unsigned seed = 1;
  Metric metric = Metric::kL2;
  // Samples with theta_i or theta_o above this (radians) are left out; by
  // default none for l2, relative and log, and 80 degrees for cosine.
  double max_theta = -1;
  int max_iterations = 200;
  int threads = 2;
  bool verbose = false;

  // Throws UsageError naming the first bad setting.
  void validate() const;
  double effective_max_theta() const;
};

std::string name(Metric metric);
// Parses l2, relative, log, cosine. Throws UsageError.
Metric parse_metric(const std::string& name);

// The fitters alta knows, by name.
std::vector<std::string> fitter_names();

// Fits model to data with options.fitter. Throws UsageError for an unknown
// fitter, DataError when no sample is usable.
model::FitSummary fit(model::Model& model, const FitData& data, const FitOptions& options);

}  // namespace alta::fit
