// alta-bench-rational-ls: times rational-ls (alta::rational::fit_least_squares)
// on a MERL-like 3-D dataset, the case ALTA timed for its Chebyshev rational
// fitter (np = 100, nq = 50: 6.8 s, 198 MB).
//
// The data: 68,579 samples in RUSIN_TH_TD_PD (theta_h, theta_d, phi_d), drawn
// uniformly (fixed seed) in [0, pi/2) x [0, pi/2) x [0, pi) and kept when
// both directions are above the horizon, of a smooth BRDF shaped like
// gold metallic paint, per channel c (RGB):
//
//   f_c = kd_c / pi
//       + ks_c * F_c(theta_d) * exp(-tan^2 th / a^2) / (4 pi a^2 cos^4 th)
//       + sheen_c * sin^2 theta_d * (1 + cos phi_d) / 2
//
// with Schlick's Fresnel F_c = F0_c + (1 - F0_c)(1 - cos theta_d)^5 and
// a = 0.35. Or, with --input, the samples of an ALTA text file.
//
// It prints the fit's figures and this process's peak RSS. Time the whole
// process with hyperfine or /usr/bin/time -v (the synthesis takes a few ms).
#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/alta_data.h"
#include "alta/rational/least_squares.h"
#include "alta/stream/sink.h"

namespace {

constexpr double kPi = std::numbers::pi;

struct Options {
  std::size_t samples = 68579;
  int channels = 3;
  std::string input;
  alta::rational::LeastSquaresOptions fit;
};

double brdf(int c, double th, double td, double pd) {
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
bool above_horizon(double th, double td, double pd) {
  const double dx = std::sin(td) * std::cos(pd), dz = std::cos(td);
  // wi = R_y(theta_h) d; wo = 2 (wi . h) h - wi with h = (sin th, 0, cos th).
  const double wix = std::cos(th) * dx + std::sin(th) * dz;
  const double wiz = -std::sin(th) * dx + std::cos(th) * dz;
  const double hx = std::sin(th), hz = std::cos(th);
  const double dot = wix * hx + wiz * hz;
  const double woz = 2 * dot * hz - wiz;
  return wiz > 0 && woz > 0;
}

alta::rational::RationalData synthesize(std::size_t n, int channels) {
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
    for (int c = 0; c < channels; ++c) y[static_cast<std::size_t>(c)] = brdf(c, in[0], in[1], in[2]);
    b.push_back(in, y.data());
  }
  return alta::rational::RationalData::from_samples(h, b);
}

alta::rational::RationalData read(const std::string& path) {
  alta::stream::SampleCollector c;
  alta::io::read_alta_data(path, c);
  auto& d = c.datasets().at(0);
  return alta::rational::RationalData::from_samples(d.header, d.samples);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.fit.numerator_terms = 100;
  o.fit.denominator_terms = 50;
  std::string basis = "chebyshev", gram = "auto";
  CLI::App app{"Times rational-ls on a MERL-like 3-D dataset"};
  app.add_option("--samples", o.samples, "samples to synthesize")->capture_default_str();
  app.add_option("--channels", o.channels, "channels to synthesize (1 to 3)")
      ->check(CLI::Range(1, 3))
      ->capture_default_str();
  app.add_option("--input", o.input, "fit this ALTA text file instead");
  app.add_option("--np", o.fit.numerator_terms, "numerator terms")->capture_default_str();
  app.add_option("--nq", o.fit.denominator_terms, "denominator terms")->capture_default_str();
  app.add_option("--basis", basis, "monomial, legendre, chebyshev")->capture_default_str();
  app.add_option("--threads", o.fit.threads, "threads")->capture_default_str();
  app.add_option("--max-iterations", o.fit.max_iterations, "refinement iterations at most")
      ->capture_default_str();
  app.add_option("--reweighting", o.fit.reweighting_iterations, "linear solves at most")
      ->capture_default_str();
  app.add_option("--gram", gram, "auto, products, moments")
      ->check(CLI::IsMember({"auto", "products", "moments"}))
      ->capture_default_str();
  app.add_option("--tolerance", o.fit.tolerance, "refinement tolerance")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    o.fit.basis = alta::rational::parse_basis(basis);
    o.fit.gram_method = gram == "products"  ? alta::rational::GramMethod::kProducts
                        : gram == "moments" ? alta::rational::GramMethod::kMoments
                                            : alta::rational::GramMethod::kAuto;
    const auto t0 = std::chrono::steady_clock::now();
    const auto data = o.input.empty() ? synthesize(o.samples, o.channels) : read(o.input);
    const double prepare =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto r = alta::rational::fit_least_squares(data, o.fit);
    const auto& s = r.summary;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("data: %zu samples, %d coordinates, %d channels (%.3f s to prepare)\n",
                data.count(), data.dim_in(), data.channels(), prepare);
    std::printf("fit: %s, np %d, nq %d, %d threads\n", basis.c_str(),
                r.function.numerator_terms(), r.function.denominator_terms(), o.fit.threads);
    std::printf("time %.3f s, passes %d, iterations %d (reweighting %d, refinement %d)\n",
                s.seconds, s.passes, s.iterations, s.reweighting_iterations,
                s.refinement_iterations);
    std::printf("L2 %.6g, Linf %.6g, RSS %.6g (after reweighting %.6g)\n", s.l2, s.linf, s.rss,
                s.reweighted_rss);
    std::printf("converged %s: %s\n", s.converged ? "yes" : "no", s.termination.c_str());
    std::printf("peak RSS %.1f MiB\n", static_cast<double>(usage.ru_maxrss) / 1024);
    return 0;
  } catch (const alta::Error& e) {
    std::fprintf(stderr, "alta-bench-rational-ls: error: %s\n", e.what());
    return static_cast<int>(e.code());
  }
}
