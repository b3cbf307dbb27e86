// Comparing two datasets sample by sample: the figures of merit of a fit.
//
// The datasets must hold the same positions in the same order (a dataset
// and alta-eval of a model at its positions, say). The first is the
// reference: relative errors are relative to its values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "alta/stream/reader.h"

namespace alta::stats {

struct Comparison {
  std::uint64_t samples = 0;
  int channels = 0;
  double l2 = 0;            // ALTA's L2: sqrt(mean over samples of |a - b|^2)
  double linf = 0;          // max over samples and channels of |a - b|
  std::vector<double> rms;  // per channel: sqrt(mean (a - b)^2)
  double relative = 0;      // sqrt(mean over samples and channels, a != 0, of ((a - b) / a)^2)
  // Needing directions (absent for UNKNOWN_INPUT data):
  bool directional = false;
  double log_rms = 0;  // sqrt(mean (ln(1 + a cos_i) - ln(1 + b cos_i))^2)
  double cosine = 0;   // sqrt(mean over theta_i, theta_o <= max_theta of |(a - b) cos_i|^2)
  std::uint64_t cosine_samples = 0;
};

struct CompareOptions {
  double max_theta = 80.0 * 3.14159265358979323846 / 180;  // for the cosine metric
  double position_tolerance = 1e-9;                        // how far apart the two inputs may be
};

// Compares the next dataset of a with the next dataset of b. Throws
// DataError when their dimensions or positions differ, naming the first
// sample that does.
Comparison compare(stream::StreamReader& a, stream::StreamReader& b,
                   const CompareOptions& options = {});

// The metric by name: l2, linf, relative, log, cosine, rms (the largest
// channel's). Throws UsageError for another name.
double metric_value(const Comparison& c, const std::string& metric);

std::string format_comparison(const Comparison& c);
std::string comparison_json(const Comparison& c);

}  // namespace alta::stats
