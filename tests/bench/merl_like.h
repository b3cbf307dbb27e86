// The benchmarks' MERL-like 3-D dataset, shared by alta-bench-rational-ls and
// alta-bench-rational-qp.
//
// The data: samples in RUSIN_TH_TD_PD (theta_h, theta_d, phi_d), drawn
// uniformly (fixed seed) in [0, pi/2) x [0, pi/2) x [0, pi) and kept when
// both directions are above the horizon, of a smooth BRDF shaped like
// gold metallic paint, per channel c (RGB):
//
//   f_c = kd_c / pi
//       + ks_c * F_c(theta_d) * exp(-tan^2 th / a^2) / (4 pi a^2 cos^4 th)
//       + sheen_c * sin^2 theta_d * (1 + cos phi_d) / 2
//
// with Schlick's Fresnel F_c = F0_c + (1 - F0_c)(1 - cos theta_d)^5 and
// a = 0.35. read() takes the samples of an ALTA text file instead.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "alta/fit/rational_data.h"
#include "alta/io/alta_data_reader.h"
#include "alta/stream/sink.h"

namespace alta_bench {

inline constexpr double kPi = std::numbers::pi;

inline double brdf(int c, double th, double td, double pd) {
  constexpr double kd[3] = {0.06, 0.045, 0.02};
  constexpr double ks[3] = {0.55, 0.42, 0.16};
  constexpr double f0[3] = {0.95, 0.75, 0.35};
  constexpr double sheen[3] = {0.03, 0.025, 0.015};
  constexpr double a = 0.35;
  const double ch = std::cos(th), t = std::tan(th), cd = std::cos(td);
  const double fresnel = f0[c] + (1 - f0[c]) * std::pow(1 - cd, 5);
  const double lobe = std::exp(-t * t / (a * a)) / (4 * kPi * a * a * ch * ch * ch * ch);
  const double sd = std::sin(td);
  return kd[c] / kPi + ks[c] * fresnel * lobe + sheen[c] * sd * sd * (1 + std::cos(pd)) / 2;
}

// Rusinkiewicz's coordinates to the two directions' cosines with the normal.
inline bool above_horizon(double th, double td, double pd) {
  const double dx = std::sin(td) * std::cos(pd), dz = std::cos(td);
  // wi = R_y(theta_h) d; wo = 2 (wi . h) h - wi with h = (sin th, 0, cos th).
  const double wix = std::cos(th) * dx + std::sin(th) * dz;
  const double wiz = -std::sin(th) * dx + std::cos(th) * dz;
  const double hx = std::sin(th), hz = std::cos(th);
  const double dot = wix * hx + wiz * hz;
  const double woz = 2 * dot * hz - wiz;
  return wiz > 0 && woz > 0;
}

inline alta::fit::RationalData synthesize(std::size_t n, int channels) {
  std::mt19937_64 rng(20120501);
  std::uniform_real_distribution<double> u(0, 1);
  alta::stream::Header h;
  h.parametrization = alta::param::Parametrization::kRusinThTdPd;
  h.dim_in = 3;
  h.dim_out = channels;
  alta::stream::SampleBlock b(3, channels, false);
  b.reserve(n);
  std::vector<double> y(static_cast<std::size_t>(channels));
  while (b.size() < n) {
    const double in[3] = {u(rng) * kPi / 2, u(rng) * kPi / 2, u(rng) * kPi};
    if (!above_horizon(in[0], in[1], in[2])) continue;
    for (int c = 0; c < channels; ++c)
      y[static_cast<std::size_t>(c)] = brdf(c, in[0], in[1], in[2]);
    b.push_back(in, y.data());
  }
  return alta::fit::RationalData::from_samples(h, b);
}

inline alta::fit::RationalData read(const std::string& path) {
  alta::stream::SampleCollector c;
  alta::io::read_alta_data(path, c);
  auto& d = c.datasets().at(0);
  return alta::fit::RationalData::from_samples(d.header, d.samples);
}

}  // namespace alta_bench
