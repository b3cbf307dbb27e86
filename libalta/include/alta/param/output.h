// What the values of a dataset are: their kind (colour space or spectrum)
// and their units.
//
// ALTA folds both into one #PARAM_OUT name (RGB_COLOR, INV_STERADIAN, ...);
// alta keeps them apart so that, say, cosine-weighted RGB can be said. The
// mapping to and from ALTA's names lives here so that every format agrees.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace alta::param {

enum class OutputKind { kUnspecified, kLuminance, kRgb, kXyz, kSpectral };
enum class Units { kUnspecified, kPerSteradian, kPerSteradianCosine, kEnergy };

std::string_view name(OutputKind kind);  // "unspecified", "rgb", ...
std::string_view name(Units units);      // "unspecified", "per-steradian", ...
std::optional<OutputKind> parse_output_kind(std::string_view s);
std::optional<Units> parse_units(std::string_view s);

// The kind and units one ALTA #PARAM_OUT name stands for.
struct OutputDescription {
  OutputKind kind = OutputKind::kUnspecified;
  Units units = Units::kUnspecified;
};

// Reads ALTA's #PARAM_OUT names case-insensitively: INV_STERADIAN,
// INV_STERADIAN_COSINE_FACTOR, ENERGY, RGB_COLOR, XYZ_COLOR, UNKNOWN and
// UNKNOWN_OUTPUT. Also SPECTRAL, which alta writes for spectral data.
std::optional<OutputDescription> parse_alta_output(std::string_view s);

// The #PARAM_OUT name to write for a kind and units, or "" when ALTA's file
// should carry no #PARAM_OUT line (nothing is known about the values).
std::string alta_output_name(OutputKind kind, Units units);

}  // namespace alta::param
