// Guessing what a file is from its first bytes, so that a tool handed the
// wrong kind of input can say what it got and which tool reads it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace alta::stream {

enum class ContentGuess {
  kEmpty,
  kAltaStream,
  kAltaText,
  kAltaBinary,
  kAltaFunction,
  kMerlBinary,
  kAstm,
  kOpenExr,
  kRglTensor,
  kJson,
  kOtherText,
  kUnknown,
};

ContentGuess guess_content(std::string_view first_bytes);

// "it looks like ALTA text data, try alta-read-text", or "" for kAltaStream.
std::string describe_guess(ContentGuess guess);

}  // namespace alta::stream
