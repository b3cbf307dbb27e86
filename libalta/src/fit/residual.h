// The residual of one channel of one sample under each metric, written once
// for values and Jets.
#pragma once

#include <cmath>

#include "alta/fit/fitter.h"

namespace alta::fit {

// Whether a sample enters the fit at all, and the per-sample weight the
// metric needs (cos theta_i).
struct SampleFilter {
  double min_cos = -1;  // cos(max_theta): both directions must be above it
  bool keep(const double* d) const { return d[2] > min_cos && d[5] > min_cos; }
};

template <class T>
T residual(Metric metric, const T& f, double y, double cos_i) {
  using std::log;
  switch (metric) {
    case Metric::kL2:
      return f - y;
    case Metric::kRelative:
      return y > 0 ? (f - y) / y : T(0.0);
    case Metric::kLog:
      return log(1.0 + f * cos_i) - std::log(1.0 + y * cos_i);
    case Metric::kCosine:
      return (f - y) * cos_i;
  }
  return f - y;
}

// The weight w with which the metric's residual is w (f - y), or nearly:
// where the metric is linear in f (l2, relative, cosine) exactly, and for
// log its linearization at f = y, d/df ln(1 + f cos_i) = cos_i / (1 + y
// cos_i). Scales that enter a model linearly are solved for by weighted
// least squares with it (global_search.h).
inline double linear_weight(Metric metric, double y, double cos_i) {
  switch (metric) {
    case Metric::kL2:
      return 1;
    case Metric::kRelative:
      return y > 0 ? 1 / y : 0;
    case Metric::kLog:
      return cos_i / (1 + y * cos_i);
    case Metric::kCosine:
      return cos_i;
  }
  return 1;
}

}  // namespace alta::fit
