// Fitting a model's free parameters to data.
//
//   FitOptions options;              // ceres, l2, ...
//   options.validate();              // throws UsageError
//   FitSummary s = fit(model, data, options);
//
// The fit changes the model's parameters in place and returns (and stores
// in the model) what it did: metric, costs, iterations, time, termination.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "alta/fit/fit_data.h"
#include "alta/fit/loss.h"
#include "alta/model/model.h"
#include "alta/stats/metric.h"

namespace alta::fit {

// The metrics a fit minimizes (stats/metric.h: each one's formula and
// reference).
using stats::Metric;
using stats::name;
using stats::parse_metric;

// What weighs each residual besides the metric's own weights
// (FitOptions::weights).
enum class SampleWeights {
  kMetric,     // the metric's weights alone
  kIntervals,  // and 1 / the sample's interval half-width in the metric's
               // error (stats::error_half_width): its confidence interval
               // taken for +- one standard deviation
};
// "metric", "intervals".
std::string describe(SampleWeights weights);
// metric, intervals (any case); throws UsageError.
SampleWeights parse_weights(const std::string& name);

// Where a fit is, for a progress display: passed to FitOptions::progress.
struct FitProgress {
  // Which start of --multistart: 0 the global stage's (or, without it, the
  // model's own), then the random ones 1, 2, ...
  int start = 0;
  int starts = 1;  // FitOptions::multistart
  // The fitter's iteration within this local fit: 0 at its starting point;
  // for nlopt, which has no common notion of an iteration, its evaluation
  // count (as FitSummary::iterations).
  int iteration = 0;
  // The metric's sum of squares at the current iterate (nlopt: the lowest
  // evaluated so far), as FitSummary's costs.
  double cost = 0;
  double seconds = 0;  // since fit() began, over every start
  // The local fit's last report, after the fitter returned: iteration and
  // cost are then its summary's iterations and final cost.
  bool done = false;
  // A local fit of the global stage (FitOptions::global), on its subsample:
  // one from each of the scan's best points and one from the model's start,
  // each ending with a done report; then, for a dataset larger than the
  // subsample, the fit to every sample (not exploring) from the best.
  bool exploring = false;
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
  // The global stage before the local fit (global_search.h): the scales
  // that enter the model linearly solved for, a scan of the other
  // parameters over their ranges, local fits from the best points of the
  // scan and from the model's own start on a subsample of at most
  // global_samples samples; the best is then fitted to every sample. With
  // multistart, random starts get their scales solved for too. Off: the
  // fit starts from the model's values only (--init's, for speed).
  bool global = true;
  std::size_t global_samples = 20000;
  Metric metric = Metric::kL2;
  Loss loss;
  // With kIntervals the data must have confidence intervals (FitData keeps
  // them when asked: FitData::Intervals::kKeep).
  SampleWeights weights = SampleWeights::kMetric;
  // Samples with theta_i or theta_o above this (radians) are left out; by
  // default the metric's cut-off (80 degrees for cosine and ngan2005, none
  // for the others).
  double max_theta = -1;
  int max_iterations = 200;
  int threads = 2;
  bool verbose = false;
  // Called by every fitter once per iteration (nlopt: per evaluation), from
  // the thread that called fit(), and once more at the end of each start
  // (done). Cheap fitters make many calls: a display throttles itself. It
  // must not throw. Empty: no reports.
  std::function<void(const FitProgress&)> progress;

  // Throws UsageError naming the first bad setting.
  void validate() const;
  double effective_max_theta() const;
};

// The fitters alta knows, by name.
std::vector<std::string> fitter_names();

// Throws UsageError when model has no free parameter, or more than
// model::kMaxFreeParameters (derivatives are taken with Jets of at most
// that many parts). Only fitting has this limit: any model evaluates.
void check_fittable(const model::Model& model);

// Fits model to data with options.fitter. Throws UsageError for an unknown
// fitter, a model check_fittable refuses, DataError when no sample is
// usable.
model::FitSummary fit(model::Model& model, const FitData& data, const FitOptions& options);

}  // namespace alta::fit
