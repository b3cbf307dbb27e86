#include "alta/param/solid_angle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"

namespace alta::param {

namespace {

// The coordinates of these fix the pair up to a rotation about the normal:
// they are unchanged by it (tests/unit/solid_angle_test.cpp checks).
bool is_isotropic_triple(Parametrization p) {
  switch (p) {
    case Parametrization::kRusinThTdPd:
    case Parametrization::kIsotropicTvTlDphi:
    case Parametrization::kIsotropicTlTvProjDphi:
    case Parametrization::kSchlickTlTkProjDphi:
    case Parametrization::kRetroTlTvlProjDphi:
    case Parametrization::kStark3d:
    case Parametrization::kNeumann3d:
      return true;
    default:
      return false;
  }
}

bool fixes_the_pair(Parametrization p) {
  return p == Parametrization::kSphericalTlPlTvPv || p == Parametrization::kRusinThPhTdPd ||
         p == Parametrization::kStereographic;
}

}  // namespace

bool has_solid_angle_density(Parametrization p) {
  return is_isotropic_triple(p) || fixes_the_pair(p);
}

void solid_angle_density(Parametrization p, const double* coords, std::size_t n, double* out) {
  if (!has_solid_angle_density(p)) {
    const int d = dimension(p);
    const std::string why =
        d == 6   ? "its 6 coordinates do not lie on the pair of spheres"
        : d >= 3 ? "its coordinates leave part of the pair of directions undetermined"
                 : "a slice of " + std::to_string(d) + " coordinate" + (d == 1 ? "" : "s") +
                       " leaves part of the pair of directions undetermined";
    throw DataError(std::string(name(p)) + " has no solid-angle measure: " + why +
                    " (it exists for the isotropic 3-coordinate parametrizations and for "
                    "RUSIN_TH_PH_TD_PD, SPHERICAL_TL_PL_TV_PV, STEREOGRAPHIC)");
  }
  const int d = dimension(p);
  const auto du = static_cast<std::size_t>(d);
  constexpr double kStep = 1e-5;
  // Per point: the point itself, then x + h e_k and x - h e_k per coordinate.
  const std::size_t per = 1 + 2 * du;
  constexpr std::size_t kBlock = 4096;
  std::vector<double> x(kBlock * per * du), dirs(kBlock * per * kCartesianDim);
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    for (std::size_t i = 0; i < m; ++i) {
      const double* c = coords + (start + i) * du;
      double* row = x.data() + i * per * du;
      for (std::size_t j = 0; j < per; ++j) std::copy(c, c + du, row + j * du);
      for (std::size_t k = 0; k < du; ++k) {
        row[(1 + 2 * k) * du + k] += kStep;
        row[(2 + 2 * k) * du + k] -= kStep;
      }
    }
    to_cartesian(p, x.data(), m * per, dirs.data());
    for (std::size_t i = 0; i < m; ++i) {
      const double* D = dirs.data() + i * per * kCartesianDim;
      Eigen::Matrix<double, 6, 4> J;
      for (std::size_t k = 0; k < du; ++k)
        for (int r = 0; r < 6; ++r)
          J(r, static_cast<int>(k)) =
              (D[(1 + 2 * k) * kCartesianDim + static_cast<std::size_t>(r)] -
               D[(2 + 2 * k) * kCartesianDim + static_cast<std::size_t>(r)]) /
              (2 * kStep);
      double scale = 1;
      if (d == 3) {
        // The rotation about the normal moves the pair along (-y, x, 0) for
        // each direction; a whole turn of it is the 2 pi.
        J.col(3) << -D[1], D[0], 0, -D[4], D[3], 0;
        scale = 2 * std::numbers::pi;
      }
      const double det = (J.transpose() * J).determinant();
      out[start + i] = scale * std::sqrt(std::max(det, 0.0));
    }
  }
}

}  // namespace alta::param
