// A buffered writer of bytes to a file descriptor, for the text and foreign
// binary formats. Errors are thrown as IoError when they happen, never
// swallowed in a destructor: call flush() before the descriptor is closed.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace alta::io {

class FdWriter {
 public:
  explicit FdWriter(int fd, std::string name = "stdout", std::size_t capacity = 1 << 20);
  FdWriter(const FdWriter&) = delete;
  FdWriter& operator=(const FdWriter&) = delete;

  void write(std::string_view bytes);
  void write(const void* data, std::size_t n) {
    write(std::string_view(static_cast<const char*>(data), n));
  }
  void put(char c) {
    if (used_ == buffer_.size()) drain();
    buffer_[used_++] = c;
  }
  // Room for at least n bytes at the end of the buffer; commit(k) then
  // claims the first k of them. Lets formatters write in place.
  char* reserve(std::size_t n);
  void commit(std::size_t n) { used_ += n; }

  void flush();

 private:
  void drain();
  int fd_;
  std::string name_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace alta::io
