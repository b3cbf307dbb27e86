// What a fit did: the fitter, metric, costs, iterations, time, errors and
// why it stopped, stored with the model it produced.
//
// A plain record, here rather than in fit/ (which makes it, see
// alta/fit/report.h for what a user is told of it), because the Model
// carries it: a model file holds the fit's settings and figures, and model/
// reads and writes model files below fit/ in the module order.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace alta::model {

// What a fit did, stored with the model it produced.
struct FitSummary {
  std::string fitter;
  std::string metric;
  std::string termination;
  bool converged = false;
  int iterations = 0;
  double initial_cost = 0;
  double final_cost = 0;
  double seconds = 0;
  std::uint64_t samples = 0;
  // The fitted function's errors over the samples and channels, where the
  // fitter measured them (NaN: not measured): sqrt(mean over samples of the
  // sum over channels of e^2), and max |e|.
  double l2 = std::numeric_limits<double>::quiet_NaN();
  double linf = std::numeric_limits<double>::quiet_NaN();
  // Sample-channel intervals the fitter checked, and of those how many the
  // function's value misses.
  std::uint64_t intervals_checked = 0;
  std::uint64_t intervals_violated = 0;
  // What the fitter found wrong with its result, for the user (alta-fit
  // prints them as warnings); not stored in the model file.
  std::vector<std::string> warnings;
  bool empty() const { return fitter.empty(); }
};

}  // namespace alta::model
