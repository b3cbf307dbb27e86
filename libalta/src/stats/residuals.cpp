#include "alta/stats/residuals.h"

#include <cmath>
#include <limits>

#include "alta/error.h"
#include "alta/stream/samples.h"

namespace alta::stats {

Residuals::Residuals(int channels) {
  total_.channel_sq.assign(static_cast<std::size_t>(channels), 0.0);
  block_.channel_sq = total_.channel_sq;
}

void Residuals::Sums::add(const Sums& s) {
  for (std::size_t c = 0; c < channel_sq.size(); ++c) channel_sq[c] += s.channel_sq[c];
  sum_sq += s.sum_sq;
}

void Residuals::add_linf(double e) {
  // std::max would drop a NaN; once NaN, Linf stays NaN.
  if (std::isnan(e))
    linf_ = std::numeric_limits<double>::quiet_NaN();
  else if (!std::isnan(linf_) && std::abs(e) > linf_)
    linf_ = std::abs(e);
}

void Residuals::add(const double* value, const double* reference) {
  double norm = 0;
  for (std::size_t c = 0; c < block_.channel_sq.size(); ++c) {
    const double e = value[c] - reference[c];
    norm += e * e;
    block_.channel_sq[c] += e * e;
    add_linf(e);
  }
  block_.sum_sq += norm;
  ++samples_;
  if (++in_block_ == stream::kChunkSamples) {
    total_.add(block_);
    block_ = Sums{std::vector<double>(block_.channel_sq.size(), 0.0), 0};
    in_block_ = 0;
  }
}

void Residuals::add(const double* value, const double* reference, const double* lower,
                    const double* upper) {
  const std::size_t channels = block_.channel_sq.size();
  for (std::size_t c = 0; c < channels; ++c)
    if (!(value[c] >= lower[c] && value[c] <= upper[c])) ++intervals_violated_;
  intervals_checked_ += channels;
  add(value, reference);
}

void Residuals::merge(const Residuals& later) {
  if (total_.channel_sq.size() != later.total_.channel_sq.size())
    throw Error(ExitCode::kInternal, "Residuals::merge: different channel counts");
  if (in_block_ != 0) throw Error(ExitCode::kInternal, "Residuals::merge after a partial block");
  if (later.samples_ > stream::kChunkSamples)
    throw Error(ExitCode::kInternal, "Residuals::merge of more than one block");
  // later holds one block, full (in its total_) or not (in its block_):
  // the sums are those of adding its samples here in turn.
  total_.add(later.total_);
  block_ = later.block_;
  in_block_ = later.in_block_;
  add_linf(later.linf_);
  samples_ += later.samples_;
  intervals_checked_ += later.intervals_checked_;
  intervals_violated_ += later.intervals_violated_;
}

double Residuals::l2() const {
  return samples_ ? std::sqrt(sum_of_squares() / static_cast<double>(samples_)) : 0;
}

double Residuals::channel_rms(int c) const {
  const auto k = static_cast<std::size_t>(c);
  return samples_ ? std::sqrt((total_.channel_sq[k] + block_.channel_sq[k]) /
                              static_cast<double>(samples_))
                  : 0;
}

}  // namespace alta::stats
