#include "cli/output_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "alta/error.h"

namespace alta::cli {
namespace {

// The temporary file the signal handler removes: a fixed buffer, since a
// handler may only call async-signal-safe functions (unlink, sigaction,
// raise) and read what it finds in memory set before it was armed.
char g_temp[PATH_MAX + 1];
volatile std::sig_atomic_t g_armed = 0;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
struct sigaction g_previous[sizeof kSignals / sizeof kSignals[0]];

extern "C" void remove_temporary_and_die(int sig) {
  if (g_armed) ::unlink(g_temp);
  g_armed = 0;
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
}

void arm(const std::string& temp) {
  if (temp.size() > PATH_MAX) return;  // mkostemp would have failed first
  std::memcpy(g_temp, temp.c_str(), temp.size() + 1);
  g_armed = 1;
  for (std::size_t i = 0; i < std::size(kSignals); ++i) {
    struct sigaction now {};
    ::sigaction(kSignals[i], nullptr, &now);
    g_previous[i] = now;
    // A signal the parent ignores (nohup's SIGHUP) stays ignored.
    if (now.sa_handler == SIG_IGN) continue;
    struct sigaction handler {};
    handler.sa_handler = remove_temporary_and_die;
    sigemptyset(&handler.sa_mask);
    for (int s : kSignals) sigaddset(&handler.sa_mask, s);
    ::sigaction(kSignals[i], &handler, nullptr);
  }
}

void disarm() {
  for (std::size_t i = 0; i < std::size(kSignals); ++i)
    ::sigaction(kSignals[i], &g_previous[i], nullptr);
  g_armed = 0;
}

std::string directory_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

[[noreturn]] void cannot_create(const std::string& path, int err) {
  throw CannotCreateError("cannot create " + in_quotes(path) + ": " + std::strerror(err));
}

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path), target_(path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    char* resolved = ::realpath(path.c_str(), nullptr);
    if (!resolved)
      throw CannotCreateError(in_quotes(path) +
                              " is a symbolic link to a file that cannot be reached (" +
                              std::strerror(errno) + "); remove the link or name its target");
    target_ = resolved;
    std::free(resolved);
  }
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or a FIFO (-o /dev/null) is written in place.
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0)
      throw CannotCreateError("cannot open " + in_quotes(path) + ": " + std::strerror(errno));
    return;
  }
  std::string name = directory_of(target_) + "/." + base_of(target_) + ".XXXXXX";
  fd_ = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd_ < 0) cannot_create(path, errno);
  temp_ = name;
  arm(temp_);
  // mkostemp makes the file 0600; give it what FILE has, or would get.
  if (exists) {
    if (::fchown(fd_, st.st_uid, st.st_gid) != 0) {
      // Not allowed to give the file away: the group alone, if that.
      [[maybe_unused]] const int ignored = ::fchown(fd_, static_cast<uid_t>(-1), st.st_gid);
    }
  }
  if (::fchmod(fd_, exists ? st.st_mode & 07777 : new_file_mode()) != 0) {
    const int err = errno;
    discard();
    cannot_create(path, err);
  }
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (fd >= 0 && ::close(fd) != 0) {
    const int err = errno;
    discard();
    throw IoError("cannot write " + in_quotes(path_) + ": " + std::strerror(err));
  }
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    discard();
    cannot_create(path_, err);
  }
  temp_.clear();
  disarm();
}

void OutputFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (temp_.empty()) return;
  ::unlink(temp_.c_str());
  temp_.clear();
  disarm();
}

}  // namespace alta::cli
