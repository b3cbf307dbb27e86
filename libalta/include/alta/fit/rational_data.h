// Samples prepared for rational fitting: coordinates as they are, values,
// and optionally an interval [lower, upper] per sample and channel.
//
// A rational function is a polynomial ratio in the data's own coordinates,
// whatever they mean (any parametrization, UNKNOWN_INPUT included), so
// nothing is converted: the samples are copied once into SampleBlocks
// (sample_blocks.h), the store FitData keeps too, with the box the
// coordinates span. Intervals (ALTA's vertical segments) are what the
// interval fitters bound the function by; they come from the stream when
// its header says it carries them, or are made from the values with a
// half-width (--dt, --dt-relative), which replaces any the stream had.
//
//   stream::StreamReader in("-");
//   RationalData data;
//   while (data.read(in)) { ... }
#pragma once

#include <cstddef>
#include <vector>

#include "alta/fit/sample_blocks.h"
#include "alta/rational/basis.h"
#include "alta/rational/rational_function.h"
#include "alta/stream/header.h"
#include "alta/stream/reader.h"
#include "alta/stream/samples.h"
#include "alta/stream/sink.h"

namespace alta::fit {

// How a half-width makes an interval from a value y.
enum class IntervalWidth {
  kAbsolute,  // [y - dt, y + dt]            (--dt)
  kRelative,  // [y - dt |y|, y + dt |y|]    (--dt-relative)
};

// Filled as a sink of one dataset (private: read() and from_samples() are
// how it is made).
class RationalData : private stream::SampleSink {
 public:
  // Reads the next dataset of reader. Returns false at the end of the
  // stream. Throws DataError when the dataset has no coordinate, when a
  // coordinate, value or bound is not finite, or when a lower bound exceeds
  // its upper bound (each naming the sample and channel).
  bool read(stream::StreamReader& reader);
  // Copies samples already in memory, with the same checks.
  static RationalData from_samples(const stream::Header& header,
                                   const stream::SampleBlock& samples);

  const stream::Header& header() const { return header_; }
  std::size_t count() const { return samples_.count(); }
  int dim_in() const { return header_.dim_in; }
  int channels() const { return header_.dim_out; }

  const double* input(std::size_t s) const { return samples_.input(s); }
  const double* value(std::size_t s) const { return samples_.value(s); }
  // Intervals, when the data has them: channels() bounds per sample.
  bool has_intervals() const { return samples_.has_bounds(); }
  const double* lower(std::size_t s) const { return samples_.lower(s); }
  const double* upper(std::size_t s) const { return samples_.upper(s); }

  // The box the coordinates span: per coordinate, the least and greatest
  // value over all samples (empty without samples).
  const std::vector<double>& input_min() const { return input_min_; }
  const std::vector<double>& input_max() const { return input_max_; }

  // Contiguous runs of samples, for loops that want whole arrays: block b
  // holds samples [b * kChunkSamples, ...), at most kChunkSamples of them.
  std::size_t block_count() const { return samples_.block_count(); }
  stream::SampleView block(std::size_t b) const { return samples_.block(b); }

  // Gives every sample the interval of half-width dt around each value,
  // replacing any intervals the data had. Throws UsageError unless dt is
  // finite and non-negative.
  void make_intervals(double dt, IntervalWidth width);

 private:
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override {}

  stream::Header header_;
  SampleBlocks samples_;
  std::vector<double> input_min_, input_max_;
};

// A function that is 0 everywhere on the box data's coordinates span. A
// coordinate that does not vary (a slice at fixed phi_d) gets a box of
// width 1 around its value, so that it is t = 0 at every sample. Throws
// DataError when data holds no sample.
rational::RationalFunction function_for_data(const RationalData& data, rational::Basis basis,
                                             int numerator_terms, int denominator_terms);

}  // namespace alta::fit
