#include "alta/stream/sample_check.h"

#include <charconv>
#include <cmath>

#include "alta/error.h"
#include "util/text.h"

namespace alta::stream {
namespace {

using util::shortest_number;

// Index of the first non-finite number of a, or a.size().
std::size_t first_not_finite(std::span<const double> a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(a[i])) return i;
  return a.size();
}

}  // namespace

std::optional<SampleFault> find_fault(const SampleView& v) {
  const std::size_t din = static_cast<std::size_t>(v.dim_in);
  const std::size_t dout = static_cast<std::size_t>(v.dim_out);
  // The earliest sample wins whichever array holds its fault.
  std::optional<SampleFault> best;
  const auto consider = [&](std::size_t at, std::size_t width, SampleFault::Kind kind) {
    if (width == 0) return;
    const SampleFault f{at / width, kind, static_cast<int>(at % width)};
    if (!best || f.sample < best->sample) best = f;
  };
  std::size_t at = first_not_finite(v.inputs.first(v.count * din));
  if (at < v.count * din) consider(at, din, SampleFault::Kind::kCoordinate);
  at = first_not_finite(v.values.first(v.count * dout));
  if (at < v.count * dout) consider(at, dout, SampleFault::Kind::kValue);
  if (v.has_bounds()) {
    at = first_not_finite(v.lower.first(v.count * dout));
    if (at < v.count * dout) consider(at, dout, SampleFault::Kind::kLower);
    at = first_not_finite(v.upper.first(v.count * dout));
    if (at < v.count * dout) consider(at, dout, SampleFault::Kind::kUpper);
    const std::size_t end = best ? best->sample * dout : v.count * dout;
    for (std::size_t i = 0; i < end; ++i)
      if (v.lower[i] > v.upper[i]) {
        consider(i, dout, SampleFault::Kind::kInvertedBounds);
        break;
      }
  }
  return best;
}

std::string describe(const SampleFault& f, const SampleView& v, std::size_t before) {
  std::string s = "sample " + std::to_string(before + f.sample + 1) + " (at ";
  const double* x = v.input(f.sample);
  for (int k = 0; k < v.dim_in; ++k) s += (k ? ", " : "") + shortest_number(x[k]);
  s += "): ";
  const std::size_t c =
      f.sample * static_cast<std::size_t>(v.dim_out) + static_cast<std::size_t>(f.index);
  const std::string channel = " in channel " + std::to_string(f.index + 1);
  switch (f.kind) {
    case SampleFault::Kind::kCoordinate:
      return s + "its coordinate " + std::to_string(f.index + 1) + " is " +
             shortest_number(x[f.index]);
    case SampleFault::Kind::kValue:
      return s + "its value" + channel + " is " + shortest_number(v.values[c]);
    case SampleFault::Kind::kLower:
      return s + "its lower bound" + channel + " is " + shortest_number(v.lower[c]);
    case SampleFault::Kind::kUpper:
      return s + "its upper bound" + channel + " is " + shortest_number(v.upper[c]);
    case SampleFault::Kind::kInvertedBounds:
      return s + "its lower bound" + channel + ", " + shortest_number(v.lower[c]) +
             ", is above its upper bound, " + shortest_number(v.upper[c]);
  }
  return s;
}

void check_samples(const SampleView& v, std::size_t before, const std::string& context,
                   const std::string& holder) {
  const auto f = find_fault(v);
  if (!f) return;
  throw DataError(context + ": " + describe(*f, v, before) + "; " + holder +
                  (f->kind == SampleFault::Kind::kInvertedBounds
                       ? " cannot hold a lower bound above its upper bound"
                       : " hold finite numbers only"));
}

}  // namespace alta::stream
