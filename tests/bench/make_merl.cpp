// alta-bench-make-merl: writes a full-size MERL BRDF binary file of a known
// analytic BRDF, the input of the benchmarks (tests/bench/run.sh).
//
// It is written apart from libalta on purpose: the benchmarks check that
// alta-read-merl | alta-write-merl gives this file back byte for byte, which
// means something only if the file was not made by the code under test.
//
// The BRDF is Lambert + Beckmann in ALTA's form, per channel c:
//   f_c = kd_c / pi + ks_c * exp((cos^2 th - 1) / (a^2 cos^2 th)) / (4 pi a^2 cos^4 th)
// with th = theta_h and one roughness a shared by the channels. Bin (i, j, k)
// stands for theta_h = (i/90)^2 pi/2, theta_d = j degrees, phi_d = k degrees
// (the lower edges of MERL's bins). Cells where wi or wo is below the horizon
// hold -1, as in MERL's files. Raw numbers are value / scale, with MERL's
// scales 1/1500, 1.15/1500, 1.66/1500, so that raw * scale is the value.
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace {

constexpr int kThetaH = 90, kThetaD = 90, kPhiD = 180;
constexpr std::size_t kCells = std::size_t{kThetaH} * kThetaD * kPhiD;
constexpr double kScale[3] = {1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0};
constexpr double kPi = std::numbers::pi;

struct Options {
  std::string output;
  std::vector<double> kd{0.10, 0.20, 0.30};
  std::vector<double> ks{0.50, 0.40, 0.30};
  double alpha = 0.30;
};

double brdf(const Options& o, int c, double th) {
  const double ct = std::cos(th), c2 = ct * ct, a2 = o.alpha * o.alpha;
  const double spec = std::exp((c2 - 1) / (a2 * c2)) / (4 * kPi * a2 * c2 * c2);
  return o.kd[c] / kPi + o.ks[c] * spec;
}

// Little-endian bytes of a value, whatever the host's byte order.
template <typename T, typename U>
void put_le(unsigned char* p, T value) {
  U bits;
  static_assert(sizeof bits == sizeof value);
  std::memcpy(&bits, &value, sizeof bits);
  for (std::size_t b = 0; b < sizeof bits; ++b) p[b] = static_cast<unsigned char>(bits >> (8 * b));
}

bool write_all(int fd, const unsigned char* p, std::size_t n) {
  while (n) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// The shortest text that reads back as the same double.
std::string shortest(double x) {
  std::array<char, 32> buf;
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), x).ptr;
  return std::string(buf.data(), end);
}

std::string triple(const std::vector<double>& v) {
  return shortest(v[0]) + "," + shortest(v[1]) + "," + shortest(v[2]);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app("Write a full-size MERL BRDF binary file of Lambert + Beckmann (ALTA's form)",
               "alta-bench-make-merl");
  app.add_option("output", o.output, "The MERL file to write ('-' for stdout)")->required();
  app.add_option("--kd", o.kd, "Lambert albedo per channel")
      ->delimiter(',')
      ->expected(3)
      ->type_name("R,G,B")
      ->capture_default_str();
  app.add_option("--ks", o.ks, "Beckmann weight per channel")
      ->delimiter(',')
      ->expected(3)
      ->type_name("R,G,B")
      ->capture_default_str();
  app.add_option("--alpha", o.alpha, "Beckmann roughness, shared by the channels")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<double> raw(3 * kCells);
  std::size_t valid = 0;
  for (int i = 0; i < kThetaH; ++i) {
    const double t = static_cast<double>(i) / kThetaH;
    const double th = t * t * kPi / 2;
    const double h[3] = {std::sin(th), 0, std::cos(th)};
    double f[3];
    for (int c = 0; c < 3; ++c) f[c] = brdf(o, c, th);
    for (int j = 0; j < kThetaD; ++j) {
      const double td = j * kPi / 180;
      for (int k = 0; k < kPhiD; ++k) {
        const double pd = k * kPi / 180;
        const double d[3] = {std::sin(td) * std::cos(pd), std::sin(td) * std::sin(pd),
                             std::cos(td)};
        // wi is d rotated about the binormal y by theta_h; wo mirrors wi about h.
        const double wi[3] = {d[0] * std::cos(th) + d[2] * std::sin(th), d[1],
                              -d[0] * std::sin(th) + d[2] * std::cos(th)};
        const double ih = wi[0] * h[0] + wi[1] * h[1] + wi[2] * h[2];
        const double wo_z = 2 * ih * h[2] - wi[2];
        const std::size_t cell =
            static_cast<std::size_t>(k) + std::size_t{kPhiD} * j + std::size_t{kPhiD} * kThetaD * i;
        const bool below = wi[2] <= 0 || wo_z <= 0;
        if (!below) ++valid;
        for (int c = 0; c < 3; ++c) raw[c * kCells + cell] = below ? -1.0 : f[c] / kScale[c];
      }
    }
  }

  std::vector<unsigned char> bytes(12 + raw.size() * sizeof(double));
  put_le<std::int32_t, std::uint32_t>(bytes.data(), kThetaH);
  put_le<std::int32_t, std::uint32_t>(bytes.data() + 4, kThetaD);
  put_le<std::int32_t, std::uint32_t>(bytes.data() + 8, kPhiD);
  for (std::size_t n = 0; n < raw.size(); ++n)
    put_le<double, std::uint64_t>(bytes.data() + 12 + 8 * n, raw[n]);

  const bool to_stdout = o.output == "-";
  int fd = 1;
  if (!to_stdout) {
    fd = ::open(o.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) {
      std::fprintf(stderr, "alta-bench-make-merl: error: cannot create '%s': %s\n",
                   o.output.c_str(), std::strerror(errno));
      return 73;
    }
  } else if (::isatty(1)) {
    std::fprintf(stderr,
                 "alta-bench-make-merl: error: refusing to write binary data to a "
                 "terminal; redirect it or name a file\n");
    return 73;
  }
  if (!write_all(fd, bytes.data(), bytes.size()) || (!to_stdout && ::close(fd) != 0)) {
    std::fprintf(stderr, "alta-bench-make-merl: error: cannot write '%s': %s\n", o.output.c_str(),
                 std::strerror(errno));
    return 74;
  }

  // The figures the benchmarks check; on stderr when the file went to stdout.
  std::FILE* info = to_stdout ? stderr : stdout;
  std::fprintf(info, "model:   lambert + beckmann (ALTA's form)\n");
  std::fprintf(info, "kd:      %s\n", triple(o.kd).c_str());
  std::fprintf(info, "ks:      %s\n", triple(o.ks).c_str());
  std::fprintf(info, "alpha:   %s\n", shortest(o.alpha).c_str());
  std::fprintf(info, "cells:   %zu\n", kCells);
  std::fprintf(info, "samples: %zu\n", valid);
  std::fprintf(info, "below:   %zu\n", kCells - valid);
  return 0;
}
