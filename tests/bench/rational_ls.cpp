// alta-bench-rational-ls: times rational-ls (alta::fit::fit_least_squares)
// on a MERL-like 3-D dataset, the case ALTA timed for its Chebyshev rational
// fitter (np = 100, nq = 50: 6.8 s, 198 MB).
//
// The data: 68,579 samples of merl_like.h's BRDF, or, with --input, the
// samples of an ALTA text file.
//
// It prints the fit's figures and this process's peak RSS. Time the whole
// process with hyperfine or /usr/bin/time -v (the synthesis takes a few ms).
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>

#include "alta/error.h"
#include "alta/fit/least_squares.h"
#include "merl_like.h"

namespace {

struct Options {
  std::size_t samples = 68579;
  int channels = 3;
  std::string input;
  alta::fit::LeastSquaresOptions fit;
};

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
    o.fit.gram_method = gram == "products"  ? alta::fit::GramMethod::kProducts
                        : gram == "moments" ? alta::fit::GramMethod::kMoments
                                            : alta::fit::GramMethod::kAuto;
    const auto t0 = std::chrono::steady_clock::now();
    const auto data =
        o.input.empty() ? alta_bench::synthesize(o.samples, o.channels) : alta_bench::read(o.input);
    const double prepare =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto r = alta::fit::fit_least_squares(data, o.fit);
    const auto& s = r.summary;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("data: %zu samples, %d coordinates, %d channels (%.3f s to prepare)\n",
                data.count(), data.dim_in(), data.channels(), prepare);
    std::printf("fit: %s, np %d, nq %d, %d threads\n", basis.c_str(), r.function.numerator_terms(),
                r.function.denominator_terms(), o.fit.threads);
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
