// Reading a foreign-format file (or stdin) in blocks: lines for the text
// formats, raw bytes for the binary ones, never the whole file at once.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace alta::io {

// The file's name without its directory and last extension ("stdin" for
// "-"): the SAMPLE a reader names a dataset after when its file says none.
std::string file_stem(const std::string& path);

class InputFile {
 public:
  // path "-" is standard input. Throws NoInputError.
  explicit InputFile(const std::string& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // The next line without its end (\n or \r\n); false at end of file.
  // Throws DataError for a line longer than set_max_line() allows.
  bool next_line(std::string_view& line);
  std::size_t line_number() const { return line_number_; }
  // Bounds the lines next_line() takes (0: any length), so that a file
  // with no line ends costs at most about twice the bound, not its size.
  void set_max_line(std::size_t bytes) { max_line_ = bytes; }

  // Reads up to n bytes; returns how many were read (less only at end).
  std::size_t read(void* dst, std::size_t n);
  // Reads n bytes at offset when the input is a regular file; returns false
  // when it is not seekable.
  bool pread_exact(void* dst, std::size_t n, std::size_t offset);

  // Up to n bytes from the start, for guessing the content of a file that
  // turns out not to be what was expected. Only valid before reading.
  std::string_view peek(std::size_t n);

  // Size of a regular file, or -1.
  long long size() const { return size_; }
  const std::string& name() const { return name_; }

 private:
  bool fill();
  int fd_ = 0;
  bool owned_ = false;
  std::string name_;
  long long size_ = -1;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  std::size_t line_number_ = 0;
  std::size_t max_line_ = 0;
};

}  // namespace alta::io
