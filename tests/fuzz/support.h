// What the fuzz targets share: the input as a file for readers that take a
// path, a sink that consumes every sample and checks what the readers
// promise of what they push, and the way a broken promise is reported.
//
// A target catches alta::Error and nothing else: it is how libalta refuses
// an input (the tools turn it into a message and an exit code). Any other
// exception, a sanitizer report or a broken promise (fail()) ends the
// process, which libFuzzer reports as a finding with the input that did it.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/stream/sink.h"

namespace alta::fuzz {

// A finding that no sanitizer sees: a reader broke one of its promises.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "alta fuzz: %s\n", what.c_str());
  std::abort();
}

// Keeps a value computed from what was read, so that the reads are not
// optimized away before AddressSanitizer sees them.
inline volatile double kept;
inline void keep(double x) { kept = x; }

// Bit for bit, so that a NaN is the same as itself.
inline bool same_doubles(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Headers, their wavelengths bit for bit (readers take NaN for one).
inline bool same_header(const stream::Header& a, const stream::Header& b) {
  stream::Header x = a, y = b;
  x.wavelengths.clear();
  y.wavelengths.clear();
  return x == y && same_doubles(a.wavelengths, b.wavelengths);
}

// A file in memory (memfd_create), made once per process and rewritten for
// each input: the readers open it by name (/proc/self/fd/N) as they open a
// user's file, and see a regular file that can be mapped, read, sought in
// and sized, without the disk or a directory to clean up.
class MemoryFile {
 public:
  explicit MemoryFile(const char* name) : fd_(::memfd_create(name, MFD_CLOEXEC)) {
    if (fd_ < 0) fail("memfd_create failed");
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  // Makes the file hold exactly bytes; returns its name.
  const std::string& write(const void* bytes, std::size_t size) {
    empty();
    if (size && ::pwrite(fd_, bytes, size, 0) != static_cast<ssize_t>(size))
      fail("cannot write the input to its memory file");
    return path_;
  }
  const std::string& write(const std::string& bytes) { return write(bytes.data(), bytes.size()); }

  // Empties the file and returns a descriptor positioned at its start, for
  // writers that take one.
  int empty() {
    if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0)
      fail("cannot empty the memory file");
    return fd_;
  }

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

// What a sink may be told to check beyond the calls' order and the views'
// sizes, which every reader owes.
struct SampleChecks {
  bool finite = false;          // the format's reader refuses numbers that are not finite
  bool ordered_bounds = false;  // and bounds with lower > upper
};

// Consumes every sample (each double is read, so that a view pointing past
// its buffer is seen by AddressSanitizer) and checks that begin(), append()
// and finish() come in order, that each view holds what its header says,
// and that a dataset announcing its sample count holds that many. Passes
// everything on to next when given one.
class CheckingSink : public stream::SampleSink {
 public:
  explicit CheckingSink(SampleChecks checks = {}, stream::SampleSink* next = nullptr)
      : checks_(checks), next_(next) {}

  void begin(const stream::Header& header) override {
    if (open_) fail("begin() inside a dataset");
    try {
      header.validate();
    } catch (const Error& e) {
      fail(std::string("a reader passed on a header it should have refused: ") + e.what());
    }
    header_ = header;
    open_ = true;
    samples_ = 0;
    ++datasets_;
    if (next_) next_->begin(header);
  }

  void append(const stream::SampleView& v) override {
    if (!open_) fail("append() outside a dataset");
    const std::size_t din = static_cast<std::size_t>(header_.dim_in);
    const std::size_t dout = static_cast<std::size_t>(header_.dim_out);
    if (v.dim_in != header_.dim_in || v.dim_out != header_.dim_out)
      fail("a view's dimensions are not its header's");
    if (v.inputs.size() != v.count * din || v.values.size() != v.count * dout)
      fail("a view's arrays do not hold its count of samples");
    const std::size_t nb = header_.has_bounds() ? v.count * dout : 0;
    if (v.lower.size() != nb || v.upper.size() != nb)
      fail("a view's bounds do not match its header's confidence");
    for (double x : v.inputs) consume(x);
    for (double x : v.values) consume(x);
    for (std::size_t i = 0; i < nb; ++i) {
      consume(v.lower[i]);
      consume(v.upper[i]);
      if (checks_.ordered_bounds && v.lower[i] > v.upper[i]) fail("a lower bound above its upper");
    }
    samples_ += v.count;
    if (next_) next_->append(v);
  }

  void finish() override {
    if (!open_) fail("finish() outside a dataset");
    if (header_.sample_count && *header_.sample_count != samples_)
      fail("a dataset's sample count is not its header's");
    open_ = false;
    if (next_) next_->finish();
  }

  int datasets() const { return datasets_; }
  std::uint64_t samples() const { return samples_; }
  // Whether the last dataset was finished.
  bool closed() const { return !open_; }
  // The sum of everything read, for keep().
  double checksum() const { return sum_; }

 private:
  void consume(double x) {
    if (checks_.finite && !std::isfinite(x)) fail("a number that is not finite");
    sum_ += x;
  }

  SampleChecks checks_;
  stream::SampleSink* next_;
  stream::Header header_;
  bool open_ = false;
  int datasets_ = 0;
  std::uint64_t samples_ = 0;
  double sum_ = 0;
};

}  // namespace alta::fuzz
