// The file behind -o FILE, made the way careful tools make one: written
// under a temporary name beside FILE and renamed over it only when the tool
// succeeds.
//
// The temporary file is created exclusively (O_EXCL: a file or link planted
// under its name makes the creation fail instead of being followed), under
// an unpredictable name (mkostemp), in FILE's directory so that the rename
// is atomic. It gets FILE's mode (and owner, where the process may set it),
// or 0666 less the umask for a new FILE. It is removed when the tool fails,
// and when SIGINT, SIGTERM, SIGHUP or SIGPIPE ends the process, which then
// dies of the signal as it would have. When FILE is a symbolic link, the file
// it points to is replaced and the link kept; a link to nothing is refused.
// A FILE that exists and is not a regular file (a device, a FIFO) is
// written in place: there is nothing to rename over.
#pragma once

#include <string>

namespace alta::cli {

class OutputFile {
 public:
  // Opens the output for path; throws CannotCreateError naming path when
  // it cannot be created.
  explicit OutputFile(const std::string& path);
  ~OutputFile();  // discard() unless commit() was called
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  int fd() const { return fd_; }

  // Closes the file and puts it in place. Throws IoError when the close
  // reports a write error, CannotCreateError when the rename fails; the
  // temporary file is gone either way.
  void commit();
  // Closes the file and removes the temporary one: FILE stays as it was.
  void discard();

 private:
  std::string path_;    // what the user named
  std::string target_;  // the file replaced: path_, or where its link points
  std::string temp_;    // empty when written in place
  int fd_ = -1;
};

}  // namespace alta::cli
