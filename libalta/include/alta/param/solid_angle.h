// The solid-angle measure dwi dwo in a parametrization's coordinates.
//
// A pair of directions lives on the product of two hemispheres, whose
// measure is dwi dwo. In coordinates x of a parametrization that fixes the
// pair (4 coordinates: SPHERICAL_TL_PL_TV_PV, RUSIN_TH_PH_TD_PD,
// STEREOGRAPHIC) it is density(x) dx, the volume that a unit box of x
// sweeps on the pair of spheres. In coordinates of an isotropic BRDF (3
// coordinates that fix the pair up to a rotation about the normal:
// RUSIN_TH_TD_PD, ISOTROPIC_TV_TL_DPHI, ...) the rotation is integrated out:
// density(x) dx is the measure of every rotated copy of the pair, 2 pi times
// the volume swept by x and the rotation together. In RUSIN_TH_TD_PD that
// is 8 pi cos(theta_d) sin(theta_h) sin(theta_d); in SPHERICAL_TL_PL_TV_PV
// sin(theta_l) sin(theta_v).
//
// Other parametrizations carry no such density: a slice (2 coordinates, or
// RUSIN_TH_PH_TD, which drops phi_d) leaves part of the pair undetermined,
// and CARTESIAN and RUSIN_VH_VD spend 6 coordinates on 4 dimensions.
#pragma once

#include <cstddef>

#include "alta/param/parametrization.h"

namespace alta::param {

// Whether solid_angle_density accepts p.
bool has_solid_angle_density(Parametrization p);

// The density at n points (n * dimension(p) coordinates) into out (n
// values), from p's conversion to directions by central differences (to
// about 1e-9 relative). Throws DataError naming p and saying why when
// !has_solid_angle_density(p).
void solid_angle_density(Parametrization p, const double* coords, std::size_t n, double* out);

}  // namespace alta::param
