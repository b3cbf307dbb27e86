#include "alta/fit/sample_blocks.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <new>

namespace alta::fit {

void SampleBlocks::Free::operator()(double* p) const { std::free(p); }

SampleBlocks::Array SampleBlocks::new_array(std::size_t doubles) {
  // Whole 2 MiB pages, aligned to them, so that the kernel may back them
  // with huge pages (transparent huge pages in "madvise" mode); where it
  // does not, the memory is ordinary.
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  const std::size_t bytes = (doubles * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (!p) throw std::bad_alloc();
  ::madvise(p, bytes, MADV_HUGEPAGE);
  return Array(static_cast<double*>(p));
}

void SampleBlocks::reset(int input_width, int value_width, bool bounds) {
  input_width_ = input_width;
  value_width_ = value_width;
  bounds_ = bounds;
  count_ = 0;
  inputs_.clear();
  values_.clear();
  lower_.clear();
  upper_.clear();
}

SampleBlocks::Slice SampleBlocks::extend(std::size_t n) {
  const std::size_t at = count_ % stream::kChunkSamples;
  const auto in = static_cast<std::size_t>(input_width_);
  const auto out = static_cast<std::size_t>(value_width_);
  if (at == 0) {
    inputs_.push_back(new_array(in * stream::kChunkSamples));
    values_.push_back(new_array(out * stream::kChunkSamples));
    if (bounds_) {
      lower_.push_back(new_array(out * stream::kChunkSamples));
      upper_.push_back(new_array(out * stream::kChunkSamples));
    }
  }
  Slice s;
  s.count = std::min(stream::kChunkSamples - at, n);
  s.inputs = inputs_.back().get() + in * at;
  s.values = values_.back().get() + out * at;
  if (bounds_) {
    s.lower = lower_.back().get() + out * at;
    s.upper = upper_.back().get() + out * at;
  }
  count_ += s.count;
  return s;
}

void SampleBlocks::add_bounds() {
  const auto out = static_cast<std::size_t>(value_width_);
  if (!bounds_) {
    for (std::size_t b = 0; b < values_.size(); ++b) {
      lower_.push_back(new_array(out * stream::kChunkSamples));
      upper_.push_back(new_array(out * stream::kChunkSamples));
    }
  }
  bounds_ = true;
}

stream::SampleView SampleBlocks::block(std::size_t b) const {
  stream::SampleView v;
  v.dim_in = input_width_;
  v.dim_out = value_width_;
  v.count = std::min(stream::kChunkSamples, count_ - b * stream::kChunkSamples);
  const auto in = static_cast<std::size_t>(input_width_);
  const auto out = static_cast<std::size_t>(value_width_);
  v.inputs = {inputs_[b].get(), v.count * in};
  v.values = {values_[b].get(), v.count * out};
  if (bounds_) {
    v.lower = {lower_[b].get(), v.count * out};
    v.upper = {upper_[b].get(), v.count * out};
  }
  return v;
}

}  // namespace alta::fit
