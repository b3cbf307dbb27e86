// Helpers shared by the unit tests: temporary files and descriptors.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace alta::test {

// A file under a fresh temporary directory, removed with the object.
class TempFile {
 public:
  explicit TempFile(const std::string& name = "file") {
    char dir[] = "/tmp/alta-test-XXXXXX";
    dir_ = ::mkdtemp(dir);
    path_ = dir_ + "/" + name;
  }
  ~TempFile() {
    ::unlink(path_.c_str());
    ::rmdir(dir_.c_str());
  }
  const std::string& path() const { return path_; }
  int open_for_writing() const { return ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644); }
  void write(const std::string& bytes) const { std::ofstream(path_, std::ios::binary) << bytes; }
  std::string read() const {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string dir_, path_;
};

inline std::string test_data(const std::string& name) {
  return std::string(ALTA_TEST_DATA) + "/" + name;
}

}  // namespace alta::test
