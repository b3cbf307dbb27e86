#include "stream/sniff.h"

#include <cctype>
#include <cstdint>
#include <cstring>

namespace alta::stream {
namespace {

std::uint32_t le32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool mostly_text(std::string_view b) {
  std::size_t printable = 0;
  for (char c : b) {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isprint(u) || std::isspace(u) || u >= 0x80) ++printable;
  }
  return !b.empty() && printable == b.size();
}

// Whether a line of head starts with word, after blanks: a directive, told
// apart from the same word inside a comment or a value (a history entry or
// a note may quote "#FUNC " or "#DIM").
bool has_line_starting(std::string_view head, std::string_view word) {
  for (std::size_t at = 0; at < head.size();) {
    std::size_t end = head.find('\n', at);
    if (end == std::string_view::npos) end = head.size();
    std::size_t i = at;
    while (i < end && (head[i] == ' ' || head[i] == '\t')) ++i;
    if (starts_with(head.substr(i, end - i), word)) return true;
    at = end + 1;
  }
  return false;
}

}  // namespace

ContentGuess guess_content(std::string_view b) {
  if (b.empty()) return ContentGuess::kEmpty;
  if (b.size() >= 12 && le32(b, 0) == 90 && le32(b, 4) == 90 && le32(b, 8) == 180)
    return ContentGuess::kMerlBinary;
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0x76 &&
      static_cast<unsigned char>(b[1]) == 0x2f && static_cast<unsigned char>(b[2]) == 0x31 &&
      static_cast<unsigned char>(b[3]) == 0x01)
    return ContentGuess::kOpenExr;
  if (starts_with(b, "tensor_file")) return ContentGuess::kRglTensor;
  // An alta stream starts with a Cap'n Proto segment table: a small segment
  // count (stored minus one), then the first segment's size in words.
  if (b.size() >= 8 && le32(b, 0) < 512 && le32(b, 4) > 0 && le32(b, 4) < (1u << 28))
    return ContentGuess::kAltaStream;
  // JSON before the text formats, which are told by the words their lines
  // start with: a JSON model's history or metadata may hold "#FUNC " or
  // "#DIM", and no file of those formats starts with '{'.
  std::size_t i = 0;
  while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
  if (i < b.size() && b[i] == '{') return ContentGuess::kJson;
  std::string_view head = b.substr(0, 4096);
  if (has_line_starting(head, "#ALTA FUNC") || has_line_starting(head, "#ALTA_FUNC") ||
      has_line_starting(head, "#FUNC "))
    return ContentGuess::kAltaFunction;
  if (has_line_starting(head, "#FORMAT binary")) return ContentGuess::kAltaBinary;
  if (has_line_starting(head, "#DIM") || starts_with(b, "#ALTA")) return ContentGuess::kAltaText;
  if (has_line_starting(head, "VARS") || starts_with(b, "NAME") ||
      has_line_starting(head, "REFLECTANCE"))
    return ContentGuess::kAstm;
  if (b[0] == '#') return ContentGuess::kAltaText;
  if (mostly_text(head)) return ContentGuess::kOtherText;
  return ContentGuess::kUnknown;
}

std::string describe_guess(ContentGuess g) {
  switch (g) {
    case ContentGuess::kEmpty:
      return "it is empty; did an upstream command fail?";
    case ContentGuess::kAltaStream:
      return "";
    case ContentGuess::kAltaText:
      return "it looks like ALTA text data, try alta-read-text";
    case ContentGuess::kAltaBinary:
      return "it looks like ALTA binary data, try alta-read-text";
    case ContentGuess::kAltaFunction:
      return "it looks like an ALTA function file (a fitted model), not data";
    case ContentGuess::kMerlBinary:
      return "it looks like a MERL binary file, try alta-read-merl";
    case ContentGuess::kAstm:
      return "it looks like an ASTM E1392 text file, try alta-read-astm";
    case ContentGuess::kOpenExr:
      return "it looks like an OpenEXR image";
    case ContentGuess::kRglTensor:
      return "it looks like an RGL tensor (.bsdf) file, try alta-read-rgl";
    case ContentGuess::kJson:
      return "it looks like JSON";
    case ContentGuess::kOtherText:
      return "it looks like text";
    case ContentGuess::kUnknown:
      return "its first bytes are not an alta stream header";
  }
  return "";
}

}  // namespace alta::stream
