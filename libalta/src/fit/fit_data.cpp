#include "alta/fit/fit_data.h"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>

#include "alta/error.h"
#include "alta/stream/sink.h"
#include "alta/param/parametrization.h"

namespace alta::fit {

void FitData::begin(const stream::Header& header) {
  if (!param::is_directional(header.parametrization))
    throw DataError("the data's parametrization is UNKNOWN_INPUT: analytic models need "
                    "directions; " +
                    field("fitter") + " rational-ls fits any coordinates");
  header_ = header;
  count_ = 0;
  directions_.clear();
  values_.clear();
}

void FitData::BlockFree::operator()(double* p) const { std::free(p); }

FitData::Block FitData::new_block(std::size_t doubles) {
  // Whole 2 MiB pages, aligned to them, so that the kernel may back them
  // with huge pages (transparent huge pages in "madvise" mode); where it
  // does not, the memory is ordinary.
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  const std::size_t bytes = (doubles * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (!p) throw std::bad_alloc();
  ::madvise(p, bytes, MADV_HUGEPAGE);
  return Block(static_cast<double*>(p));
}

void FitData::append(const stream::SampleView& v) {
  const std::size_t channels = static_cast<std::size_t>(v.dim_out);
  std::size_t done = 0;
  while (done < v.count) {
    const std::size_t at = count_ % stream::kChunkSamples;
    if (at == 0) {
      directions_.push_back(new_block(6 * stream::kChunkSamples));
      values_.push_back(new_block(channels * stream::kChunkSamples));
    }
    const std::size_t n = std::min(stream::kChunkSamples - at, v.count - done);
    const double* y = v.values.data() + done * channels;
    for (std::size_t i = 0; i < n * channels; ++i)
      if (!std::isfinite(y[i]))
        throw DataError("sample " + std::to_string(count_ + i / channels + 1) +
                        " has a value that is not finite; clip or fix the data before fitting");
    param::to_cartesian(header_.parametrization, v.inputs.data() + done * v.dim_in, n,
                        directions_.back().get() + 6 * at);
    std::copy(y, y + n * channels, values_.back().get() + channels * at);
    count_ += n;
    done += n;
  }
}

bool FitData::read(stream::StreamReader& reader) { return stream::copy_dataset(reader, *this); }

FitData FitData::from_samples(const stream::Header& header, const stream::SampleBlock& samples) {
  FitData d;
  stream::copy_dataset(header, samples, d);
  return d;
}

}  // namespace alta::fit
