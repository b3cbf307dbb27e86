#include "alta/version.h"

#include "format/alta.capnp.h"

#ifndef ALTA_VERSION
#define ALTA_VERSION "unknown"
#endif

namespace alta {

const char* library_version() { return ALTA_VERSION; }

FormatVersion format_version() { return {wire::FORMAT_MAJOR, wire::FORMAT_MINOR}; }

std::string format_version_string() {
  const FormatVersion v = format_version();
  return std::to_string(v.major) + "." + std::to_string(v.minor);
}

}  // namespace alta
