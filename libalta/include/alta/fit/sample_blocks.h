// The one sample store of both families of fitters: samples kept in blocks
// of stream::kChunkSamples, as they arrive from a stream, so that preparing
// a million samples copies each number once and never reallocates.
//
// A block holds, for its samples, one array per column set: inputs (a fixed
// number per sample: FitData's directions, RationalData's coordinates),
// values (one per channel) and, when the store has bounds, lower and upper
// bounds per channel. Each array is asked for in huge pages where the kernel
// grants them: a million samples in 4 KiB pages cost tens of thousands of
// page faults, a tenth of a second in a VM.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "alta/stream/samples.h"

namespace alta::fit {

class SampleBlocks {
 public:
  // Forgets every sample; inputs and values per sample, and whether
  // samples have bounds.
  void reset(int input_width, int value_width, bool bounds);

  // Where the next samples go: at most n of them, in the last block or a
  // new one. count() grows by `count`, and the caller fills the arrays.
  struct Slice {
    std::size_t count = 0;
    double* inputs = nullptr;
    double* values = nullptr;
    double* lower = nullptr;  // with bounds only
    double* upper = nullptr;
  };
  Slice extend(std::size_t n);

  // Gives every sample bounds (their values for the caller to set): the
  // store has bounds from then on.
  void add_bounds();

  std::size_t count() const { return count_; }
  bool has_bounds() const { return bounds_; }
  const double* input(std::size_t s) const { return at(inputs_, input_width_, s); }
  const double* value(std::size_t s) const { return at(values_, value_width_, s); }
  const double* lower(std::size_t s) const { return at(lower_, value_width_, s); }
  const double* upper(std::size_t s) const { return at(upper_, value_width_, s); }

  // Block b: samples [b * kChunkSamples, ...), at most kChunkSamples.
  std::size_t block_count() const { return values_.size(); }
  stream::SampleView block(std::size_t b) const;
  double* lower_of_block(std::size_t b) { return lower_[b].get(); }
  double* upper_of_block(std::size_t b) { return upper_[b].get(); }

 private:
  struct Free {
    void operator()(double* p) const;
  };
  using Array = std::unique_ptr<double[], Free>;
  static Array new_array(std::size_t doubles);
  static const double* at(const std::vector<Array>& arrays, int width, std::size_t s) {
    return arrays[s / stream::kChunkSamples].get() +
           static_cast<std::size_t>(width) * (s % stream::kChunkSamples);
  }

  int input_width_ = 0, value_width_ = 0;
  bool bounds_ = false;
  std::size_t count_ = 0;
  std::vector<Array> inputs_, values_, lower_, upper_;
};

}  // namespace alta::fit
