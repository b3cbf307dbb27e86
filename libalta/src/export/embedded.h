// Text files compiled into libalta (libalta/CMakeLists.txt's alta_embed):
// the component headers the C++ export copies, and the GLSL and Octave
// translations of the components. Each set is one generated source file.
#pragma once

#include <span>

namespace alta::exporter::embedded {

struct File {
  const char* path;  // relative to the source tree
  const char* text;
};

// libalta/include/alta/model/geometry.h, then libalta/src/model/components/*.h.
extern const std::span<const File> kComponentHeaders;
// libalta/src/export/glsl/*.glsl.
extern const std::span<const File> kGlslTranslations;
// libalta/src/export/matlab/*.m.
extern const std::span<const File> kMatlabTranslations;

}  // namespace alta::exporter::embedded
