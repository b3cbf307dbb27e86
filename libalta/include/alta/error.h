// Errors that end a tool, each carrying the exit code alta(7) documents.
//
// libalta reports every failure the user can cause (bad options, bad data,
// files that cannot be opened or written) by throwing one of these. The tool
// skeleton in alta::cli turns them into one line on stderr and the exit code;
// nothing in libalta prints or exits by itself.
#pragma once

#include <stdexcept>
#include <string>

namespace alta {

// sysexits(3)-style codes, as documented in alta(7).
enum class ExitCode : int {
  kSuccess = 0,
  kNegativeAnswer = 1,  // e.g. a comparison over tolerance
  kUsage = 64,          // bad command line
  kDataError = 65,      // bad, truncated or incompatible data
  kNoInput = 66,        // an input that cannot be opened
  kInternal = 70,       // a bug in alta
  kCannotCreate = 73,   // an output that cannot be created
  kIoError = 74,        // a read or write error
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// A bad command line: unknown names, malformed option values.
struct UsageError : Error {
  explicit UsageError(const std::string& m) : Error(ExitCode::kUsage, m) {}
};
// Input that is not what it claims to be, is truncated, or does not fit.
struct DataError : Error {
  explicit DataError(const std::string& m) : Error(ExitCode::kDataError, m) {}
};
// An input file that cannot be opened.
struct NoInputError : Error {
  explicit NoInputError(const std::string& m) : Error(ExitCode::kNoInput, m) {}
};
// An output file that cannot be created, or a refused destination.
struct CannotCreateError : Error {
  explicit CannotCreateError(const std::string& m) : Error(ExitCode::kCannotCreate, m) {}
};
// A failed read or write on an open file.
struct IoError : Error {
  explicit IoError(const std::string& m) : Error(ExitCode::kIoError, m) {}
};

// Quotes a subject for a message: 'value'.
inline std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

}  // namespace alta
