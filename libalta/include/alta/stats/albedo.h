// Directional albedo: the fraction of light from one direction that a BRDF
// sends back into the hemisphere,
//
//   rho(theta_i) = integral over the outgoing hemisphere of f(wi, wo) cos(theta_o) dwo,
//
// at a sweep of incidence angles (the light at azimuth 0; for an
// anisotropic BRDF that is the one azimuth measured), and the white-sky
// albedo, rho under uniform light from the whole hemisphere:
// (1/pi) integral rho(theta_i) cos(theta_i) dwi = 2 integral rho sin cos dtheta_i.
// Energy is conserved where rho <= 1.
//
// The hemisphere is integrated by a product rule: Gauss-Legendre in
// cos(theta_o) (on [0, 1], where f cos is smooth for diffuse and rough
// lobes) times the trapezoid rule in phi_o (periodic: spectrally accurate),
// at n and at 2n points per coordinate; the value is the finer rule's and
// the error estimate the difference of the two. A sharp peak (a mirror-like
// lobe) needs more points than the estimate can see at small n: the points
// are an option.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "alta/model/model.h"

namespace alta::stats {

// The BRDF's values at n direction pairs given in SPHERICAL_TL_PL_TV_PV
// (theta_l, phi_l, theta_v, phi_v per pair), n * channels into out.
using BrdfValues = std::function<void(const double* spherical, std::size_t n, double* out)>;

struct AlbedoOptions {
  std::vector<double> theta_i;  // radians, each in [0, pi/2)
  int points = 64;              // the coarser rule's per coordinate; the finer has twice
  // Throws UsageError naming the field (theta_i, points).
  void validate() const;
};

struct Albedo {
  std::vector<double> theta_i;
  std::vector<std::vector<double>> rho, error;  // [angle][channel]
  std::vector<double> white_sky;                // per channel
  std::vector<double> white_sky_error;          // per channel
  int channels = 0;
};

// The white-sky albedo is integrated over the incident hemisphere by its
// own Gauss-Legendre rule in cos(theta_i), whatever the sweep.
Albedo albedo(const BrdfValues& f, int channels, const AlbedoOptions& options);
// The same of a model, evaluated through SPHERICAL_TL_PL_TV_PV. Throws
// DataError when the model cannot be evaluated from directions.
Albedo albedo(const model::Model& model, const AlbedoOptions& options);

// An aligned table (theta_i in degrees, rho and its error per channel),
// then the white-sky albedo; and a line per angle and channel where rho
// exceeds 1 by more than its error.
std::string format_albedo(const Albedo& a);
std::vector<std::string> energy_warnings(const Albedo& a);

}  // namespace alta::stats
