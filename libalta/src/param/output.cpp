#include "alta/param/output.h"

#include <array>
#include <utility>

#include "util/text.h"

namespace alta::param {
namespace {

constexpr std::array<std::pair<OutputKind, std::string_view>, 5> kKindNames{{
    {OutputKind::kUnspecified, "unspecified"},
    {OutputKind::kLuminance, "luminance"},
    {OutputKind::kRgb, "rgb"},
    {OutputKind::kXyz, "xyz"},
    {OutputKind::kSpectral, "spectral"},
}};

constexpr std::array<std::pair<Units, std::string_view>, 4> kUnitNames{{
    {Units::kUnspecified, "unspecified"},
    {Units::kPerSteradian, "per-steradian"},
    {Units::kPerSteradianCosine, "per-steradian-cosine"},
    {Units::kEnergy, "energy"},
}};

}  // namespace

std::string_view name(OutputKind kind) {
  for (const auto& [k, n] : kKindNames)
    if (k == kind) return n;
  return "unspecified";
}

std::string_view name(Units units) {
  for (const auto& [u, n] : kUnitNames)
    if (u == units) return n;
  return "unspecified";
}

std::optional<OutputKind> parse_output_kind(std::string_view s) {
  for (const auto& [k, n] : kKindNames)
    if (util::iequals(n, s)) return k;
  return std::nullopt;
}

std::optional<Units> parse_units(std::string_view s) {
  for (const auto& [u, n] : kUnitNames)
    if (util::iequals(n, s)) return u;
  return std::nullopt;
}

std::optional<OutputDescription> parse_alta_output(std::string_view s) {
  using K = OutputKind;
  using U = Units;
  struct Entry {
    std::string_view name;
    OutputDescription description;
  };
  // ALTA's RGB_COLOR and XYZ_COLOR are BRDF values (1/sr) in a colour space.
  static constexpr std::array<Entry, 8> kAltaNames{{
      {"INV_STERADIAN", {K::kUnspecified, U::kPerSteradian}},
      {"INV_STERADIAN_COSINE_FACTOR", {K::kUnspecified, U::kPerSteradianCosine}},
      {"ENERGY", {K::kUnspecified, U::kEnergy}},
      {"RGB_COLOR", {K::kRgb, U::kPerSteradian}},
      {"XYZ_COLOR", {K::kXyz, U::kPerSteradian}},
      {"SPECTRAL", {K::kSpectral, U::kPerSteradian}},
      {"UNKNOWN", {K::kUnspecified, U::kUnspecified}},
      {"UNKNOWN_OUTPUT", {K::kUnspecified, U::kUnspecified}},
  }};
  for (const auto& e : kAltaNames)
    if (util::iequals(e.name, s)) return e.description;
  return std::nullopt;
}

std::string alta_output_name(OutputKind kind, Units units) {
  switch (kind) {
    case OutputKind::kRgb:
      return "RGB_COLOR";
    case OutputKind::kXyz:
      return "XYZ_COLOR";
    case OutputKind::kSpectral:
      return "SPECTRAL";
    case OutputKind::kLuminance:
    case OutputKind::kUnspecified:
      break;
  }
  switch (units) {
    case Units::kPerSteradian:
      return "INV_STERADIAN";
    case Units::kPerSteradianCosine:
      return "INV_STERADIAN_COSINE_FACTOR";
    case Units::kEnergy:
      return "ENERGY";
    case Units::kUnspecified:
      break;
  }
  return "";
}

}  // namespace alta::param
