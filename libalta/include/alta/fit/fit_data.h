// Samples prepared for fitting: converted once to directions, so that a
// model is evaluated without any parametrization conversion in the loop.
//
// Samples are kept in blocks of stream::kChunkSamples, as they arrive from
// a stream, so that preparing a million samples copies each number once and
// never reallocates. The blocks (3 MiB of directions each) are asked for in
// huge pages where the kernel grants them: a million samples in 4 KiB pages
// cost tens of thousands of page faults, a tenth of a second in a VM.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "alta/stream/header.h"
#include "alta/stream/reader.h"
#include "alta/stream/sink.h"
#include "alta/stream/samples.h"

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

  std::size_t count() const { return count_; }
  int channels() const { return header_.dim_out; }
  const stream::Header& header() const { return header_; }
  // CARTESIAN directions of sample s: V then L.
  const double* direction(std::size_t s) const {
    return directions_[s / stream::kChunkSamples].get() + 6 * (s % stream::kChunkSamples);
  }
  const double* value(std::size_t s) const {
    return values_[s / stream::kChunkSamples].get() +
           static_cast<std::size_t>(channels()) * (s % stream::kChunkSamples);
  }

 private:
  struct BlockFree {
    void operator()(double* p) const;
  };
  using Block = std::unique_ptr<double[], BlockFree>;
  static Block new_block(std::size_t doubles);

  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override {}

  stream::Header header_;
  std::size_t count_ = 0;
  std::vector<Block> directions_, values_;
};

}  // namespace alta::fit
