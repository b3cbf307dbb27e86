// Keeping the samples inside a box: ALTA's --min/--max on input coordinates
// (in the data's own parametrization) and --ymin/--ymax on values. Bounds
// are inclusive; a missing bound is unbounded.
#pragma once

#include <cstdint>
#include <vector>

#include "alta/stream/sink.h"

namespace alta::filter {

struct ClipOptions {
  std::vector<double> min, max;    // empty, or one per input dimension
  std::vector<double> ymin, ymax;  // empty, or one per value channel
};

class ClipFilter : public stream::SampleSink {
 public:
  ClipFilter(ClipOptions options, stream::SampleSink& next)
      : options_(std::move(options)), next_(next) {}

  // Throws UsageError when a bound's length does not match the data.
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override { next_.finish(); }

  std::uint64_t kept() const { return kept_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  ClipOptions options_;
  stream::SampleSink& next_;
  stream::SampleBlock block_;
  std::uint64_t kept_ = 0, dropped_ = 0;
};

}  // namespace alta::filter
