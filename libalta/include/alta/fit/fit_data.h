// Samples prepared for fitting: converted once to directions, so that a
// model is evaluated without any parametrization conversion in the loop.
//
// The samples are kept in SampleBlocks (sample_blocks.h), the directions as
// their inputs.
#pragma once

#include <cstddef>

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
  // Reads the next dataset of reader. Returns false at the end of the
  // stream. Throws DataError when its parametrization is not directional
  // or a value is not finite.
  bool read(stream::StreamReader& reader);
  // Converts samples already in memory.
  static FitData from_samples(const stream::Header& header, const stream::SampleBlock& samples);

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

 private:
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override {}

  stream::Header header_;
  SampleBlocks samples_;
};

}  // namespace alta::fit
