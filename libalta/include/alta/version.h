// Which libalta this is, and which stream format it reads and writes.
//
// Tools print these with --version; a program linked against libalta can
// check them at run time. The format's version is the schema's
// (format/alta.capnp): readers reject a major newer than theirs.
#pragma once

#include <string>

namespace alta {

// libalta's version, e.g. "0.1.0".
const char* library_version();

struct FormatVersion {
  int major = 0;
  int minor = 0;
};
// The version of the stream format this libalta writes.
FormatVersion format_version();
// "MAJOR.MINOR".
std::string format_version_string();

}  // namespace alta
