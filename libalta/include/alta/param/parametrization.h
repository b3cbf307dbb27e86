// Parametrizations of the input space of a BRDF.
//
// A measured or modelled BRDF is a function of two directions: wi, toward
// the light, and wo, toward the viewer, both unit vectors pointing away from
// the surface, in a frame whose normal is +z and whose tangent is +x. A
// parametrization names a coordinate system for that pair (or for a reduced
// version of it, for isotropic or lower-dimensional data), by the names ALTA
// uses. Every directional parametrization converts to and from CARTESIAN
// (the pair itself), and the conversions round-trip: see format/SPEC.md for
// the conventions chosen where a reduced parametrization drops angles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace alta::param {

enum class Parametrization : std::uint8_t {
  kUnknownInput,  // not directional (e.g. NIST Kirby2): no conversion
  kCosTh,
  kCosTk,
  kCosTlv,
  kCosTlr,
  kRusinThTd,
  kCosThTd,
  kIsotropicTvProjDphi,
  kStark2d,
  kNeumann2d,
  kRusinThTdPd,
  kIsotropicTvTlDphi,
  kRusinVh,
  kSchlickVk,
  kIsotropicTlTvProjDphi,
  kSchlickTlTkProjDphi,
  kRetroTlTvlProjDphi,
  kStark3d,
  kNeumann3d,
  kRusinThPhTdPd,
  kRusinThPhTd,
  kRusinVhVd,
  kSchlickTkPk,
  kIsotropicTvTl,
  kIsotropicTdPd,
  kSphericalTlPlTvPv,
  kStereographic,
  kCartesian,
};

// Every parametrization, kUnknownInput first.
std::span<const Parametrization> all_parametrizations();

// ALTA's name, e.g. "RUSIN_TH_TD_PD"; "UNKNOWN_INPUT" for kUnknownInput.
std::string_view name(Parametrization p);

// Looks a name up case-insensitively. Also accepts ALTA's "UNKNOWN" for
// kUnknownInput. Returns nullopt for anything else.
std::optional<Parametrization> parse_parametrization(std::string_view name);

// Number of coordinates per sample; 0 for kUnknownInput, whose dimension is
// whatever the data says.
int dimension(Parametrization p);

// Whether coordinates in p can be converted to directions.
inline bool is_directional(Parametrization p) {
  return p != Parametrization::kUnknownInput;
}

// Number of doubles per sample in CARTESIAN: wi then wo.
inline constexpr int kCartesianDim = 6;

// Converts n samples of coordinates in p (n * dimension(p) doubles,
// sample-major) to direction pairs (n * 6 doubles: wi.xyz, wo.xyz).
// Precondition: is_directional(p).
void to_cartesian(Parametrization p, const double* coords, std::size_t n,
                  double* directions);

// Converts n direction pairs to coordinates in p.
// Precondition: is_directional(p).
void from_cartesian(Parametrization p, const double* directions, std::size_t n,
                    double* coords);

}  // namespace alta::param
