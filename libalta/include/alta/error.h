// Errors that end a tool, each carrying the exit code alta(7) documents.
//
// libalta reports every failure the user can cause (bad options, bad data,
// files that cannot be opened or written) by throwing one of these. The tool
// skeleton in alta::cli turns them into one line on stderr and the exit code;
// nothing in libalta prints or exits by itself.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace alta {

// Settings in messages. libalta names a setting by the field of the struct
// that holds it, marked with field("numerator_terms"), never by a program's
// flag: a program that reads the setting from a flag of its own renders the
// message with a table of its names (FieldNames{{"numerator_terms", "--np"}},
// cli::Tool::set_field_names), and every other reader sees the field's name.
using FieldNames = std::map<std::string, std::string, std::less<>>;

// The mark of a field's name inside a message (two control characters
// around the name, which no message holds otherwise).
// (Built by appending: GCC 12 warns, wrongly, of overlapping copies in the
// concatenation of a literal and a temporary.)
inline std::string field(std::string_view name) {
  std::string s;
  s.reserve(name.size() + 2);
  s += '\x1e';
  s += name;
  s += '\x1f';
  return s;
}

// text with every field mark replaced by the field's name in names, or by
// the field's own name where names has none.
inline std::string with_field_names(std::string_view text, const FieldNames& names = {}) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t open = text.find('\x1e', i);
    const std::size_t close = open == text.npos ? open : text.find('\x1f', open);
    if (close == text.npos) {
      out.append(text.substr(i));
      break;
    }
    out.append(text.substr(i, open - i));
    const std::string_view name = text.substr(open + 1, close - open - 1);
    const auto it = names.find(name);
    out.append(it == names.end() ? name : std::string_view(it->second));
    i = close + 1;
  }
  return out;
}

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

// what() names settings by their fields; message(names) by a program's
// names for them.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message)
      : std::runtime_error(with_field_names(message)), code_(code), text_(message) {}
  ExitCode code() const { return code_; }
  std::string message(const FieldNames& names) const { return with_field_names(text_, names); }

 private:
  ExitCode code_;
  std::string text_;  // with the marks of field()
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
