#include "alta/io/fd_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "alta/error.h"

namespace alta::io {

FdWriter::FdWriter(int fd, std::string name, std::size_t capacity)
    : fd_(fd), name_(std::move(name)), buffer_(capacity) {}

void FdWriter::drain() {
  std::size_t done = 0;
  while (done < used_) {
    ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot write " + name_ + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void FdWriter::write(std::string_view bytes) {
  if (bytes.size() > buffer_.size() - used_) drain();
  if (bytes.size() >= buffer_.size()) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw IoError("cannot write " + name_ + ": " + std::strerror(errno));
      }
      done += static_cast<std::size_t>(n);
    }
    return;
  }
  std::memcpy(buffer_.data() + used_, bytes.data(), bytes.size());
  used_ += bytes.size();
}

char* FdWriter::reserve(std::size_t n) {
  if (n > buffer_.size() - used_) drain();
  if (n > buffer_.size()) buffer_.resize(n);
  return buffer_.data() + used_;
}

void FdWriter::flush() { drain(); }

}  // namespace alta::io
