#include "alta/io/header_text.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include "alta/error.h"
#include "util/text.h"

namespace alta::io {
namespace {

// "\xHH" for byte c.
std::string hex_escape(unsigned char c) {
  constexpr char kHex[] = "0123456789abcdef";
  return {'\\', 'x', kHex[c >> 4], kHex[c & 15]};
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

HeaderKeyUse header_key_use(std::string_view key) {
  static constexpr std::pair<std::string_view, HeaderKeyUse> kKeys[] = {
      {"DIM", HeaderKeyUse::kOnce},
      {"PARAM_IN", HeaderKeyUse::kOnce},
      {"PARAM_OUT", HeaderKeyUse::kOnce},
      {"VS", HeaderKeyUse::kOnce},
      {"FORMAT", HeaderKeyUse::kOnce},
      {"SAMPLE_COUNT", HeaderKeyUse::kOnce},
      {"ENDIAN", HeaderKeyUse::kOnce},
      {"PRECISION", HeaderKeyUse::kOnce},
      {"VERSION", HeaderKeyUse::kOnce},
      {"OUTPUT_KIND", HeaderKeyUse::kOnce},
      {"UNITS", HeaderKeyUse::kOnce},
      {"WAVELENGTHS", HeaderKeyUse::kOnce},
      {"ALTA_BEGIN_HEADER", HeaderKeyUse::kOnce},
      {"ALTA_END_HEADER", HeaderKeyUse::kOnce},
      {"BEGIN_STREAM", HeaderKeyUse::kOnce},
      {kHeaderEscapesKey, HeaderKeyUse::kOnce},
      {"HISTORY", HeaderKeyUse::kRepeated},
      {"END_STREAM", HeaderKeyUse::kRepeated},
  };
  for (const auto& [name, use] : kKeys)
    if (name == key) return use;
  return HeaderKeyUse::kMetadata;
}

std::string escape_header_key(std::string_view key) {
  std::string out;
  for (const char c : escape_header_text(key)) {
    if (c == ' ')
      out += hex_escape(' ');
    else
      out += c;
  }
  // The keys whose lines mark another format to the content guess
  // (stream/sniff.cpp: ALTA's function files start "#ALTA FUNC",
  // "#ALTA_FUNC" or "#FUNC "): written as they are, a data file with such
  // metadata (an ASTM header line "FUNC x") would read back as a model.
  static constexpr std::string_view kFormatMarks[] = {"ALTA", "ALTA_FUNC", "FUNC"};
  const bool marks_a_format =
      std::find(std::begin(kFormatMarks), std::end(kFormatMarks), key) != std::end(kFormatMarks);
  if (header_key_use(key) != HeaderKeyUse::kMetadata || marks_a_format)
    out.replace(0, 1, hex_escape(static_cast<unsigned char>(key[0])));
  return out;
}

std::string escape_header_text(std::string_view value, bool for_display) {
  std::string out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const auto c = static_cast<unsigned char>(value[i]);
    const bool edge = i == 0 || i + 1 == value.size();
    if (c >= 0x80) {
      const std::size_t n = for_display ? util::utf8_length(value, i) : 1;
      if (n == 0) {
        out += hex_escape(c);
      } else {
        out.append(value.substr(i, n));
        i += n - 1;
      }
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f || (c == ' ' && edge)) {
      out += hex_escape(c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string unescape_header_text(std::string_view text, const std::string& where) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      out += text[i];
      continue;
    }
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (next == '\\' || next == 'n' || next == 'r' || next == 't') {
      out += next == 'n' ? '\n' : next == 'r' ? '\r' : next == 't' ? '\t' : '\\';
      ++i;
    } else if (next == 'x' && i + 3 < text.size() && hex_digit(text[i + 2]) >= 0 &&
               hex_digit(text[i + 3]) >= 0) {
      out += static_cast<char>(hex_digit(text[i + 2]) * 16 + hex_digit(text[i + 3]));
      i += 3;
    } else {
      throw DataError(where +
                      ": a backslash that starts no escape (\\\\, \\n, \\r, \\t or \\xHH)"
                      " in a header of escaped values");
    }
  }
  return out;
}

}  // namespace alta::io
