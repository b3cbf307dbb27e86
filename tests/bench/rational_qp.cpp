// alta-bench-rational-qp: times the vertical-segment fitters (rational-qp,
// rational-parallel, rational-dca; alta/fit/vertical_segments.h and
// dca.h) with each QP/LP backend.
//
// The data: NIST Kirby2 (151 samples, 1-D; --input FILE for another ALTA
// text file) or, with --merl, merl_like.h's 3-D BRDF (--samples of them).
// Intervals: --dt (absolute half-width) or --dt-relative.
//
//   alta-bench-rational-qp --dt 0.1 --np 4 --nq 4              # Kirby2, every backend
//   alta-bench-rational-qp --merl --samples 5000 --dt-relative 0.05 --np 10 --nq 10
//   alta-bench-rational-qp --fitter parallel --max-total 8 --backend clp
//
// It prints one line per backend: what was found, the figures, the time.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/fit/dca.h"
#include "alta/fit/vertical_segments.h"
#include "merl_like.h"

namespace {

void print(const alta::fit::IntervalFitSummary& s) {
  std::printf(
      "%-17s %-15s np %2d nq %2d  interpolates %-3s violated %6llu  L2 %.6g  Linf %.6g  "
      "programs %4d  active %6llu  %.4f s\n  %s\n",
      s.fitter.c_str(), s.solver.c_str(), s.numerator_terms, s.denominator_terms,
      s.interpolates ? "yes" : "no", static_cast<unsigned long long>(s.violated_intervals), s.l2,
      s.linf, s.iterations, static_cast<unsigned long long>(s.active_samples), s.seconds,
      s.termination.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::string input = std::string(ALTA_SHARED_DATA) + "/alta/Kirby2.dat";
  bool merl = false;
  std::size_t samples = 5000;
  int channels = 1;
  double dt = -1, dt_relative = -1;
  std::string fitter = "qp", backend = "all", basis = "chebyshev";
  alta::fit::VerticalSegmentOptions qp;
  qp.numerator_terms = 4;
  qp.denominator_terms = 4;
  alta::fit::ParallelOptions parallel;
  parallel.max_total_terms = 8;
  int dca_iterations = 100;
  CLI::App app{"Times the vertical-segment rational fitters and their QP/LP backends"};
  app.add_option("--input", input, "an ALTA text file")->capture_default_str();
  app.add_flag("--merl", merl, "synthesize the MERL-like 3-D dataset instead");
  app.add_option("--samples", samples, "MERL-like samples")->capture_default_str();
  app.add_option("--channels", channels, "MERL-like channels (1 to 3)")
      ->check(CLI::Range(1, 3))
      ->capture_default_str();
  app.add_option("--dt", dt, "absolute interval half-width");
  app.add_option("--dt-relative", dt_relative, "relative interval half-width");
  app.add_option("--fitter", fitter, "qp, parallel, dca")
      ->check(CLI::IsMember({"qp", "parallel", "dca"}))
      ->capture_default_str();
  app.add_option("--backend", backend, "goldfarb-idnani, clp, cgal, ipopt, all")
      ->check(CLI::IsMember({"goldfarb-idnani", "clp", "cgal", "ipopt", "all"}))
      ->capture_default_str();
  app.add_option("--basis", basis, "monomial, legendre, chebyshev")->capture_default_str();
  app.add_option("--np", qp.numerator_terms, "numerator terms")->capture_default_str();
  app.add_option("--nq", qp.denominator_terms, "denominator terms")->capture_default_str();
  app.add_option("--min-total", parallel.min_total_terms, "rational-parallel: smallest np + nq")
      ->capture_default_str();
  app.add_option("--max-total", parallel.max_total_terms, "rational-parallel: largest np + nq")
      ->capture_default_str();
  app.add_option("--threads", parallel.threads, "rational-parallel: threads")
      ->capture_default_str();
  app.add_option("--max-rounds", qp.max_rounds, "rounds of a rational-qp fit at most")
      ->capture_default_str();
  app.add_option("--per-round", qp.samples_per_round, "samples added a round (0: np + nq)")
      ->capture_default_str();
  app.add_option("--dca-iterations", dca_iterations, "rational-dca: steps at most")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    qp.basis = alta::rational::parse_basis(basis);
    alta::fit::RationalData data =
        merl ? alta_bench::synthesize(samples, channels) : alta_bench::read(input);
    if (dt >= 0) data.make_intervals(dt, alta::fit::IntervalWidth::kAbsolute);
    if (dt_relative >= 0) data.make_intervals(dt_relative, alta::fit::IntervalWidth::kRelative);
    std::printf("data: %zu samples, %d coordinates, %d channels, intervals %s\n", data.count(),
                data.dim_in(), data.channels(), data.has_intervals() ? "yes" : "no");
    std::vector<alta::fit::QpBackend> backends;
    if (backend == "all")
      backends.assign(alta::fit::all_qp_backends().begin(), alta::fit::all_qp_backends().end());
    else
      backends.push_back(alta::fit::parse_qp_backend(backend));
    for (alta::fit::QpBackend b : backends) {
      // rational-dca solves linear programs, which goldfarb-idnani does not.
      if (fitter == "dca" && b == alta::fit::QpBackend::kGoldfarbIdnani) continue;
      if (fitter == "qp") {
        qp.backend = b;
        print(alta::fit::fit_vertical_segments(data, qp).summary);
      } else if (fitter == "parallel") {
        parallel.fit = qp;
        parallel.fit.backend = b;
        print(alta::fit::fit_vertical_segments_parallel(data, parallel).summary);
      } else {
        alta::fit::DcaOptions d;
        d.basis = qp.basis;
        d.numerator_terms = qp.numerator_terms;
        d.denominator_terms = qp.denominator_terms;
        d.max_iterations = dca_iterations;
        d.backend = b;
        print(alta::fit::fit_dca(data, d).summary);
      }
    }
    return 0;
  } catch (const alta::Error& e) {
    std::fprintf(stderr, "alta-bench-rational-qp: error: %s\n", e.what());
    return static_cast<int>(e.code());
  }
}
