#include "alta/stats/albedo.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "quadrature.h"
#include "text_table.h"

namespace alta::stats {

using detail::gauss_legendre;

void AlbedoOptions::validate() const {
  if (theta_i.empty()) throw UsageError("no incidence angle (" + field("theta_i") + ")");
  for (double t : theta_i)
    if (!(t >= 0) || !(t < std::numbers::pi / 2))
      throw UsageError("an incidence angle of " + io::format_double(t * 180 / std::numbers::pi) +
                       " degrees; they lie in [0, 90) (" + field("theta_i") + ")");
  if (points < 4 || points > 2048)
    throw UsageError("the hemisphere's rule takes 4 to 2048 points per coordinate (" +
                     field("points") + ")");
}

namespace {

// rho at one incidence for every channel, with n points per coordinate.
std::vector<double> rho_at(const BrdfValues& f, int channels, double theta_i, int n) {
  std::vector<double> mu, wmu;
  gauss_legendre(n, mu, wmu);
  const int m = 2 * n;  // azimuths
  std::vector<double> pairs;
  std::vector<double> weights;
  pairs.reserve(static_cast<std::size_t>(n * m) * 4);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double phi = 2 * std::numbers::pi * j / m;
      pairs.insert(pairs.end(), {theta_i, 0.0, std::acos(mu[static_cast<std::size_t>(i)]), phi});
      // cos(theta_o) dwo = mu dmu dphi
      weights.push_back(mu[static_cast<std::size_t>(i)] * wmu[static_cast<std::size_t>(i)] * 2 *
                        std::numbers::pi / m);
    }
  const std::size_t count = weights.size();
  std::vector<double> values(count * static_cast<std::size_t>(channels));
  f(pairs.data(), count, values.data());
  std::vector<double> rho(static_cast<std::size_t>(channels), 0.0);
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t c = 0; c < rho.size(); ++c) rho[c] += weights[k] * values[k * rho.size() + c];
  return rho;
}

}  // namespace

Albedo albedo(const BrdfValues& f, int channels, const AlbedoOptions& o) {
  o.validate();
  Albedo a;
  a.channels = channels;
  a.theta_i = o.theta_i;
  const auto ch = static_cast<std::size_t>(channels);
  for (double t : o.theta_i) {
    const auto coarse = rho_at(f, channels, t, o.points);
    const auto fine = rho_at(f, channels, t, 2 * o.points);
    std::vector<double> err(ch);
    for (std::size_t c = 0; c < ch; ++c) err[c] = std::abs(fine[c] - coarse[c]);
    a.rho.push_back(fine);
    a.error.push_back(err);
  }
  // White sky: 2 integral of rho(mu_i) mu_i dmu_i over [0, 1], Gauss-Legendre
  // in mu_i = cos(theta_i) too, coarse with the coarse hemisphere, fine with
  // the fine one; a quarter as many incidences as hemisphere points.
  const auto white = [&](int n) {
    std::vector<double> mu, w;
    gauss_legendre(std::max(4, n / 4), mu, w);
    std::vector<double> total(ch, 0.0);
    for (std::size_t k = 0; k < mu.size(); ++k) {
      const auto rho = rho_at(f, channels, std::acos(mu[k]), n);
      for (std::size_t c = 0; c < ch; ++c) total[c] += 2 * w[k] * mu[k] * rho[c];
    }
    return total;
  };
  const auto coarse = white(o.points), fine = white(2 * o.points);
  a.white_sky = fine;
  a.white_sky_error.resize(ch);
  for (std::size_t c = 0; c < ch; ++c) a.white_sky_error[c] = std::abs(fine[c] - coarse[c]);
  return a;
}

Albedo albedo(const model::Model& model, const AlbedoOptions& o) {
  const auto p = param::Parametrization::kSphericalTlPlTvPv;
  model.check_reachable_from(p, 4);
  return albedo(
      [&](const double* x, std::size_t n, double* out) { model.evaluate(p, 4, x, n, out); },
      model.channels(), o);
}

std::string format_albedo(const Albedo& a) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> head = {"theta_i"};
  for (int c = 0; c < a.channels; ++c) {
    head.push_back("rho[" + std::to_string(c) + "]");
    head.push_back("error[" + std::to_string(c) + "]");
  }
  rows.push_back(head);
  char buf[64];
  for (std::size_t k = 0; k < a.theta_i.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6g", a.theta_i[k] * 180 / std::numbers::pi);
    std::vector<std::string> r = {buf};
    for (std::size_t c = 0; c < static_cast<std::size_t>(a.channels); ++c) {
      std::snprintf(buf, sizeof buf, "%.9g", a.rho[k][c]);
      r.push_back(buf);
      std::snprintf(buf, sizeof buf, "%.2g", a.error[k][c]);
      r.push_back(buf);
    }
    rows.push_back(r);
  }
  std::vector<std::string> white = {"white-sky"};
  for (std::size_t c = 0; c < static_cast<std::size_t>(a.channels); ++c) {
    std::snprintf(buf, sizeof buf, "%.9g", a.white_sky[c]);
    white.push_back(buf);
    std::snprintf(buf, sizeof buf, "%.2g", a.white_sky_error[c]);
    white.push_back(buf);
  }
  rows.push_back(white);
  return detail::aligned_table(rows, false);
}

std::vector<std::string> energy_warnings(const Albedo& a) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < a.theta_i.size(); ++k)
    for (std::size_t c = 0; c < static_cast<std::size_t>(a.channels); ++c)
      if (a.rho[k][c] - a.error[k][c] > 1) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "channel %zu reflects %.6g of the light at theta_i = %.6g degrees: more "
                      "than it receives",
                      c, a.rho[k][c], a.theta_i[k] * 180 / std::numbers::pi);
        out.push_back(buf);
      }
  return out;
}

}  // namespace alta::stats
