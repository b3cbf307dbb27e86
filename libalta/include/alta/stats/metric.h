// The error metrics of a fit and of a comparison, by name: alta's own
// (l2, relative, log, cosine) and those the literature fits under (Ngan et
// al. 2005, Low et al. 2012's E1 and E2, Bieron and Peers 2020, the cube
// root metric of Fores et al. 2012).
//
// Every metric is a weighted sum over samples s and channels c of a squared
// error,
//
//   sum_s w_s sum_c e(f_sc, y_sc)^2,   w_s = m_s [cos theta_o],
//
// f the model's value, y the data's; samples with theta_i or theta_o above
// the metric's cut-off are left out. e is one of
//
//   difference   (f - y) k
//   relative     (f - y) / y           (y > 0; 0 otherwise)
//   log          ln(1 + f k) - ln(1 + y k)
//   cube root    cbrt(f k) - cbrt(y k)
//
// with k = cos theta_i for the metrics that weigh by it (1 otherwise); m_s
// is the solid-angle measure dwi dwo the sample stands for
// (sample_measure.h), normalized to a mean of 1, for the metrics that
// integrate over the pair of hemispheres (1 otherwise). A fit minimizes the
// sum; a comparison reports sqrt(sum / sum_s w_s) (ALTA's L2 for l2).
//
// One definition serves the fitters' residuals (value and Jets) and
// alta-compare's figures, so that the two agree.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace alta::stats {

enum class Metric {
  kL2,             // (f - y)^2, as ALTA
  kRelative,       // ((f - y) / y)^2
  kLog,            // (ln(1 + f cos_i) - ln(1 + y cos_i))^2, unweighted
  kCosine,         // ((f - y) cos_i)^2, theta <= 80 degrees, unweighted
  kNgan2005,       // ((f - y) cos_i)^2 dwi dwo, theta <= 80 degrees
  kLow2012E1,      // ((f - y) cos_i)^2 dwi dwo
  kLow2012E2,      // (ln(1 + f cos_i) - ln(1 + y cos_i))^2 dwi dwo
  kBieron2020L2,   // ((f - y) cos_i)^2 cos_o dwi dwo
  kBieron2020Log,  // (ln(1 + f cos_i) - ln(1 + y cos_i))^2 cos_o dwi dwo
  kCubeRoot,       // (cbrt(f cos_i) - cbrt(y cos_i))^2 dwi dwo, Fores et al. 2012
};

enum class MetricError { kDifference, kRelative, kLog, kCubeRoot };

struct MetricDefinition {
  Metric metric;
  const char* name;  // as --metric takes it
  MetricError error;
  bool cos_i = false;         // f and y times cos theta_i inside the error
  bool cos_o = false;         // the squared error times cos theta_o
  bool solid_angle = false;   // each sample weighted by its measure dwi dwo
  double max_theta_deg = 90;  // samples with theta_i or theta_o above it left out
  const char* formula;        // one line, for --help and the man pages
  const char* reference;      // where it comes from
};

// The cosine both directions of a sample must exceed to be within a cut-off
// of max_theta radians: cos(max_theta), or -2 (every sample) at 90 degrees
// and beyond, so that grazing samples count when nothing is cut off.
inline double min_cos(double max_theta) {
  return max_theta >= std::numbers::pi / 2 ? -2 : std::cos(max_theta);
}

// Every metric, in the order of Metric.
const std::vector<MetricDefinition>& metric_definitions();
const MetricDefinition& definition(Metric metric);
std::string name(Metric metric);
// The metric by name (any case). Throws UsageError listing the names.
Metric parse_metric(const std::string& name);
// "l2, relative, ...", for messages.
std::string metric_names();

// Within this of 0, the cube root is replaced by its secant through 0:
// cbrt's derivative is infinite at 0, where a model's lobe may vanish, and
// a fitter needs a finite Jacobian. A BRDF value (times cos theta_i) of
// 1e-15 is zero for any purpose; at 0 and beyond it (either sign) the
// error is the cube root's exactly, between them within 4e-6 of it.
inline constexpr double kCubeRootFloor = 1e-15;

namespace detail {
template <class T>
T cube_root(const T& x) {
  using std::cbrt;
  if (x >= kCubeRootFloor || x <= -kCubeRootFloor) return cbrt(x);
  return x * (std::cbrt(kCubeRootFloor) / kCubeRootFloor);
}
}  // namespace detail

// e(f, y) of one channel of one sample (not yet weighted by w_s), written
// once for values and Jets.
template <class T>
T metric_error(const MetricDefinition& m, const T& f, double y, double cos_i) {
  using std::log;
  const double k = m.cos_i ? cos_i : 1.0;
  switch (m.error) {
    case MetricError::kDifference:
      return (f - y) * k;
    case MetricError::kRelative:
      return y > 0 ? (f - y) / y : T(0.0);
    case MetricError::kLog:
      return log(1.0 + f * k) - std::log(1.0 + y * k);
    case MetricError::kCubeRoot:
      return detail::cube_root(f * k) - detail::cube_root(T(y * k));
  }
  return f - y;
}

// The half-width of a value's interval [lower, upper] carried into the
// metric's error, |e(upper, y) - e(lower, y)| / 2: exact, not a
// linearization, because e is monotone in f. A fit weighted by intervals
// divides each residual by it, so that under l2 its cost is chi^2 with the
// intervals' half-widths as the values' standard deviations, and under
// any metric the residuals are in units of their own uncertainty. 0 where
// the metric maps the interval to a point (relative at y = 0, cos theta_i
// = 0); not finite where e is undefined at a bound (log of 1 + f k <= 0).
inline double error_half_width(const MetricDefinition& m, double lower, double upper, double y,
                               double cos_i) {
  return std::abs(metric_error(m, upper, y, cos_i) - metric_error(m, lower, y, cos_i)) / 2;
}

// The weight w_s of a sample, from cos theta_o and its normalized measure
// (1 when the metric does not weigh by it).
inline double sample_weight(const MetricDefinition& m, double cos_o, double measure) {
  double w = m.solid_angle ? measure : 1.0;
  if (m.cos_o) w *= cos_o > 0 ? cos_o : 0.0;
  return w;
}

// de/df at f = y: where e is linear in f (difference, relative) exactly the
// factor by which e = (f - y) de/df, otherwise its linearization there.
// Scales that enter a model linearly are solved for by weighted least
// squares with it (the fit's global stage).
inline double linear_weight(const MetricDefinition& m, double y, double cos_i) {
  const double k = m.cos_i ? cos_i : 1.0;
  switch (m.error) {
    case MetricError::kDifference:
      return k;
    case MetricError::kRelative:
      return y > 0 ? 1 / y : 0;
    case MetricError::kLog:
      return k / (1 + y * k);
    case MetricError::kCubeRoot: {
      const double x = y * k;
      if (std::abs(x) < kCubeRootFloor) return k * std::cbrt(kCubeRootFloor) / kCubeRootFloor;
      const double c = std::cbrt(x);
      return k / (3 * c * c);
    }
  }
  return 1;
}

}  // namespace alta::stats
