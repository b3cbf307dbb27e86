// The errors of a function's values against reference values, sample by
// sample: the one measurement behind a fit's figures (L2, Linf, the
// intervals it misses) and alta-compare's.
//
// Sums are kept per sample (the sum over channels of e^2) and per channel,
// within blocks of stream::kChunkSamples samples, the blocks of the
// fitters' sample store (alta/fit/sample_blocks.h); each full block's sums
// are then added to the total. A caller that measures in parallel keeps
// one Residuals per block and merges them in block order: the figures are
// the same bits as those of one Residuals given every sample in turn,
// whatever the thread count, so that a fit's L2 is alta-compare's.
#pragma once

#include <cstdint>
#include <vector>

namespace alta::stats {

class Residuals {
 public:
  explicit Residuals(int channels = 0);

  // One sample: the function's values and the reference values, one per
  // channel; e_c = value_c - reference_c.
  void add(const double* value, const double* reference);
  // The same, and each value checked against its interval [lower_c,
  // upper_c] of the reference (NaN counts as outside).
  void add(const double* value, const double* reference, const double* lower, const double* upper);
  // The sums of one block of samples that follow this one's, when this one
  // holds whole blocks (each block of a parallel measurement, merged in
  // order into an empty Residuals).
  void merge(const Residuals& later);

  int channels() const { return static_cast<int>(total_.channel_sq.size()); }
  std::uint64_t samples() const { return samples_; }
  // Sum over samples and channels of e^2.
  double sum_of_squares() const { return total_.sum_sq + block_.sum_sq; }
  // sqrt(mean over samples of the sum over channels of e^2); 0 without samples.
  double l2() const;
  // max over samples and channels of |e|; NaN if any e is NaN, so that no
  // tolerance accepts it.
  double linf() const { return linf_; }
  // sqrt(mean over samples of e_c^2) for channel c.
  double channel_rms(int c) const;
  // Sample-channel pairs checked against an interval, and those outside it.
  std::uint64_t intervals_checked() const { return intervals_checked_; }
  std::uint64_t intervals_violated() const { return intervals_violated_; }

 private:
  struct Sums {
    std::vector<double> channel_sq;
    double sum_sq = 0;
    void add(const Sums& s);
  };
  void add_linf(double e);
  Sums total_, block_;  // the full blocks', and the current block's
  std::uint64_t in_block_ = 0;
  double linf_ = 0;
  std::uint64_t samples_ = 0;
  std::uint64_t intervals_checked_ = 0;
  std::uint64_t intervals_violated_ = 0;
};

}  // namespace alta::stats
