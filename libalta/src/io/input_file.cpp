#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "alta/error.h"

namespace alta::io {

std::string file_stem(const std::string& path) {
  std::string stem = path == "-" ? std::string("stdin") : path.substr(path.rfind('/') + 1);
  if (auto dot = stem.rfind('.'); dot != std::string::npos && dot > 0) stem.resize(dot);
  return stem;
}

// The buffer starts at 64 KiB, and doubles only for a line longer than
// itself (fill()): reading a small file, or a model file's first bytes,
// does not cost the zeroing of a large buffer, and a large file is still
// read in pieces large enough for the parsing to dominate.
InputFile::InputFile(const std::string& path) : buffer_(std::size_t{64} << 10) {
  // An empty name is a mistake (an unset shell variable), not stdin.
  if (path.empty()) throw NoInputError("cannot open '': the file name is empty");
  if (path == "-") {
    name_ = "stdin";
  } else {
    name_ = path;
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw NoInputError("cannot open " + in_quotes(path) + ": " + std::strerror(errno));
    owned_ = true;
  }
  struct stat st {};
  if (::fstat(fd_, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      if (owned_) ::close(fd_);
      throw NoInputError("cannot read " + in_quotes(path) + ": it is a directory");
    }
    if (S_ISREG(st.st_mode)) size_ = static_cast<long long>(st.st_size);
  }
}

InputFile::~InputFile() {
  if (owned_) ::close(fd_);
}

bool InputFile::fill() {
  if (eof_) return false;
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
  for (;;) {
    ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot read " + name_ + ": " + std::strerror(errno));
    }
    if (n == 0) {
      eof_ = true;
      return false;
    }
    end_ += static_cast<std::size_t>(n);
    return true;
  }
}

bool InputFile::next_line(std::string_view& line) {
  const auto too_long = [&] {
    return DataError(name_ + " line " + std::to_string(line_number_ + 1) + " is longer than " +
                     std::to_string(max_line_) + " bytes; is it a text file with line ends?");
  };
  std::size_t scanned = begin_;
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const void* nl = std::memchr(buffer_.data() + scanned, '\n', end_ - scanned);
    if (nl) {
      const char* e = static_cast<const char*>(nl);
      std::size_t len = static_cast<std::size_t>(e - start);
      if (max_line_ && len > max_line_) throw too_long();
      begin_ += len + 1;
      if (len && start[len - 1] == '\r') --len;
      line = std::string_view(start, len);
      ++line_number_;
      return true;
    }
    scanned = end_ - begin_;
    if (max_line_ && scanned > max_line_) throw too_long();
    if (!fill()) {
      if (begin_ == end_) return false;
      std::size_t len = end_ - begin_;
      const char* s = buffer_.data() + begin_;
      begin_ = end_;
      if (len && s[len - 1] == '\r') --len;
      line = std::string_view(s, len);
      ++line_number_;
      return true;
    }
    // fill() moved the unread bytes to the front of the buffer.
    scanned += begin_;
  }
}

std::size_t InputFile::read(void* dst, std::size_t n) {
  char* out = static_cast<char*>(dst);
  std::size_t done = std::min(n, end_ - begin_);
  std::memcpy(out, buffer_.data() + begin_, done);
  begin_ += done;
  while (done < n && !eof_) {
    ssize_t got = ::read(fd_, out + done, n - done);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot read " + name_ + ": " + std::strerror(errno));
    }
    if (got == 0) eof_ = true;
    done += static_cast<std::size_t>(got);
  }
  return done;
}

bool InputFile::pread_exact(void* dst, std::size_t n, std::size_t offset) {
  if (size_ < 0) return false;
  char* out = static_cast<char*>(dst);
  std::size_t done = 0;
  while (done < n) {
    ssize_t got = ::pread(fd_, out + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot read " + name_ + ": " + std::strerror(errno));
    }
    if (got == 0) throw IoError("cannot read " + name_ + ": it shrank while being read");
    done += static_cast<std::size_t>(got);
  }
  return true;
}

std::string_view InputFile::peek(std::size_t n) {
  while (end_ - begin_ < n && fill()) {
  }
  return {buffer_.data() + begin_, std::min(n, end_ - begin_)};
}

}  // namespace alta::io
