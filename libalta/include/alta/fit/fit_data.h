// Samples prepared for fitting: converted once to directions, so that a
// model is evaluated without any parametrization conversion in the loop.
//
// The samples are kept in SampleBlocks (sample_blocks.h), the directions as
// their inputs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "alta/fit/sample_blocks.h"
#include "alta/stream/header.h"
#include "alta/stream/reader.h"
#include "alta/stream/samples.h"
#include "alta/stream/sink.h"

namespace alta::fit {

// Filled as a sink of one dataset (private: read() and from_samples() are
// how it is made).
class FitData : private stream::SampleSink {
 public:
  // Whether to find each sample's solid-angle measure (stats/
  // sample_measure.h) as the samples arrive, for the metrics that weigh by
  // it: it costs a pass over the coordinates and their copy meanwhile.
  enum class Measures { kSkip, kFind };
  // Whether to keep the samples' confidence intervals, for a fit weighted
  // by them (FitOptions::weights): a dataset without them has none either
  // way.
  enum class Intervals { kDrop, kKeep };
  explicit FitData(Measures measures = Measures::kSkip, Intervals intervals = Intervals::kDrop)
      : find_measures_(measures), keep_intervals_(intervals) {}

  // Reads the next dataset of reader. Returns false at the end of the
  // stream. Throws DataError when its parametrization is not directional
  // or a value is not finite.
  bool read(stream::StreamReader& reader);
  // Converts samples already in memory.
  static FitData from_samples(const stream::Header& header, const stream::SampleBlock& samples,
                              Measures measures = Measures::kSkip,
                              Intervals intervals = Intervals::kDrop);

  // Every k-th sample, k the smallest stride that keeps at most
  // `at_most` of them (all of them when there are no more): what a global
  // search explores before the local fit sees every sample.
  FitData subsample(std::size_t at_most) const;

  std::size_t count() const { return samples_.count(); }
  int channels() const { return header_.dim_out; }
  const stream::Header& header() const { return header_; }
  // CARTESIAN directions of sample s: V then L.
  const double* direction(std::size_t s) const { return samples_.input(s); }
  const double* value(std::size_t s) const { return samples_.value(s); }
  // Sample s's interval per channel, when kept (Intervals::kKeep of a
  // dataset that has them).
  bool has_intervals() const { return samples_.has_bounds(); }
  const double* lower(std::size_t s) const { return samples_.lower(s); }
  const double* upper(std::size_t s) const { return samples_.upper(s); }
  // Sample s's solid-angle measure, normalized to a mean of 1 over the
  // dataset; 1 for every sample when it has none (or none was asked for).
  bool has_measures() const { return !measures_.empty(); }
  double measure(std::size_t s) const { return measures_.empty() ? 1.0 : measures_[s]; }
  // How the measures were found, or why there are none.
  const std::string& measure_rule() const { return measure_rule_; }

 private:
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;

  Measures find_measures_;
  Intervals keep_intervals_;
  stream::Header header_;
  SampleBlocks samples_;
  std::vector<double> coordinates_;  // the inputs as they came, while measures are found
  std::vector<double> measures_;
  std::string measure_rule_ = "no measure was asked for";
};

}  // namespace alta::fit
