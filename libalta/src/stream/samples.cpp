#include "alta/stream/samples.h"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace alta::stream::detail {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}

void* allocate_large_array(std::size_t bytes) {
  // Whole huge pages, aligned to one, so that every page of the array can
  // be one; madvise is a hint, and where the kernel declines it the array
  // is ordinary memory.
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  if (rounded < bytes) throw std::bad_alloc();
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_large_array(void* p) { std::free(p); }

}  // namespace alta::stream::detail
