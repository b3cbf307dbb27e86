// Samples: blocks of (input coordinates, values, optional bounds).
//
// Samples travel in blocks laid out as the stream's chunks are: one array
// per field, each sample-major (inputs[i * dim_in + k] is coordinate k of
// sample i). SampleView borrows memory (a chunk mapped from a file, a tool's
// scratch buffer); SampleBlock owns it.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace alta::stream {

namespace detail {
// Arrays of at least this many bytes take memory the kernel may back with
// huge pages (2 MB each instead of 4 KB). A whole MERL file is 70 MB of
// samples: touched a page at a time, its page faults alone cost a tool
// more (0.3 s on a virtual machine) than all it does with the samples.
inline constexpr std::size_t kLargeArrayBytes = std::size_t{4} << 20;
void* allocate_large_array(std::size_t bytes);  // throws std::bad_alloc
void free_large_array(void* p);
}  // namespace detail

// The allocator of sample arrays: the standard one for small arrays, huge
// pages where the kernel grants them for large ones.
template <class T>
struct SampleAllocator {
  using value_type = T;
  SampleAllocator() = default;
  template <class U>
  SampleAllocator(const SampleAllocator<U>&) {}
  T* allocate(std::size_t n) {
    if (n * sizeof(T) < detail::kLargeArrayBytes) return std::allocator<T>().allocate(n);
    return static_cast<T*>(detail::allocate_large_array(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < detail::kLargeArrayBytes)
      std::allocator<T>().deallocate(p, n);
    else
      detail::free_large_array(p);
  }
  friend bool operator==(const SampleAllocator&, const SampleAllocator&) { return true; }
};

// One field of a block of samples.
using SampleArray = std::vector<double, SampleAllocator<double>>;

// Samples per chunk of a stream; also the block size readers of other
// formats use, so that memory stays bounded.
inline constexpr std::size_t kChunkSamples = 65536;

struct SampleView {
  std::size_t count = 0;
  int dim_in = 0;
  int dim_out = 0;
  std::span<const double> inputs;  // count * dim_in
  std::span<const double> values;  // count * dim_out
  std::span<const double> lower;   // count * dim_out, or empty
  std::span<const double> upper;   // count * dim_out, or empty

  bool has_bounds() const { return !lower.empty(); }
  const double* input(std::size_t i) const { return inputs.data() + i * dim_in; }
  const double* value(std::size_t i) const { return values.data() + i * dim_out; }
};

class SampleBlock {
 public:
  SampleBlock() = default;
  SampleBlock(int dim_in, int dim_out, bool bounds)
      : dim_in_(dim_in), dim_out_(dim_out), bounds_(bounds) {}

  void reset(int dim_in, int dim_out, bool bounds) {
    dim_in_ = dim_in;
    dim_out_ = dim_out;
    bounds_ = bounds;
    clear();
  }
  void clear() {
    inputs_.clear();
    values_.clear();
    lower_.clear();
    upper_.clear();
  }
  void reserve(std::size_t n) {
    inputs_.reserve(n * dim_in_);
    values_.reserve(n * dim_out_);
    if (bounds_) {
      lower_.reserve(n * dim_out_);
      upper_.reserve(n * dim_out_);
    }
  }
  // Appends one sample; lower and upper are ignored without bounds.
  void push_back(const double* in, const double* val, const double* lo, const double* up) {
    inputs_.insert(inputs_.end(), in, in + dim_in_);
    values_.insert(values_.end(), val, val + dim_out_);
    if (bounds_) {
      lower_.insert(lower_.end(), lo, lo + dim_out_);
      upper_.insert(upper_.end(), up, up + dim_out_);
    }
  }
  // Appends one sample of its value alone: in a block with bounds, the
  // value is its own lower and upper bound.
  void push_back(const double* in, const double* val) { push_back(in, val, val, val); }

  // Appends every sample of v, whose dimensions must match.
  void append(const SampleView& v) {
    inputs_.insert(inputs_.end(), v.inputs.begin(), v.inputs.end());
    values_.insert(values_.end(), v.values.begin(), v.values.end());
    if (bounds_) {
      lower_.insert(lower_.end(), v.lower.begin(), v.lower.end());
      upper_.insert(upper_.end(), v.upper.begin(), v.upper.end());
    }
  }

  std::size_t size() const { return dim_out_ ? values_.size() / dim_out_ : 0; }
  int dim_in() const { return dim_in_; }
  int dim_out() const { return dim_out_; }
  bool has_bounds() const { return bounds_; }

  SampleArray& inputs() { return inputs_; }
  SampleArray& values() { return values_; }
  SampleArray& lower() { return lower_; }
  SampleArray& upper() { return upper_; }
  const SampleArray& inputs() const { return inputs_; }
  const SampleArray& values() const { return values_; }
  const SampleArray& lower() const { return lower_; }
  const SampleArray& upper() const { return upper_; }

  SampleView view() const { return {size(), dim_in_, dim_out_, inputs_, values_, lower_, upper_}; }

 private:
  int dim_in_ = 0;
  int dim_out_ = 0;
  bool bounds_ = false;
  SampleArray inputs_, values_, lower_, upper_;
};

}  // namespace alta::stream
