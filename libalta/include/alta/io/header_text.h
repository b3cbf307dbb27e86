// The text of ALTA header values (metadata, comments, history) as alta
// writes it: every byte a line could not hold, or that a reader would trim
// or take for the line's structure, written as an escape, so that a value
// read back is the value written, byte for byte. A file that holds escapes
// says so with "#HEADER_ESCAPES backslash" before its values: files of ALTA
// and other writers, which have no such line, are read as they are (a
// backslash in them is a backslash). alta-info shows values in the same
// escaped form, so that no control byte of an input reaches a terminal.
#pragma once

#include <string>
#include <string_view>

namespace alta::io {

// The header line that announces escaped values, without its '#'.
inline constexpr std::string_view kHeaderEscapesKey = "HEADER_ESCAPES";
inline constexpr std::string_view kHeaderEscapesValue = "backslash";

// value with '\' as "\\", newline, carriage return and tab as "\n", "\r",
// "\t", other control bytes (below 0x20, and 0x7f) as "\xHH", and spaces at
// either end as "\x20". Bytes of 0x80 and above are kept (a file holds
// them as they are); for a terminal, with for_display, those that are not
// well-formed UTF-8 are written "\xHH" too.
std::string escape_header_text(std::string_view value, bool for_display = false);

// How read_alta_data uses a header key: not at all (it is metadata), as a
// key a header holds once (a second would override the first: refused), or
// as one it may repeat (#HISTORY, #END_STREAM).
enum class HeaderKeyUse { kMetadata, kOnce, kRepeated };
HeaderKeyUse header_key_use(std::string_view key);

// A metadata key as a header line of escaped values writes it: escaped as
// a value is, every space too (the key ends at the first), and, when it is
// one of the keys that read_alta_data gives a meaning to (DIM, VERSION,
// HISTORY, ...) or one whose line the content guess takes for another
// format's mark (FUNC, ALTA_FUNC, ALTA: a function file's), with its first
// letter written "\xHH", so that it reads back as the metadata it is rather
// than as that key.
std::string escape_header_key(std::string_view key);

// The value escape_header_text was given. Throws DataError (naming `where`)
// for a backslash that starts no escape of that list.
std::string unescape_header_text(std::string_view text, const std::string& where);

}  // namespace alta::io
