// rational-qp and rational-parallel: rational functions through vertical
// segments (Pacanowski et al. 2012, "Rational BRDF", after Salazar Celis,
// Cuyt and Verdonk's rational approximation of vertically segmented data).
//
// Every sample i and channel c has an interval [lo_ic, hi_ic] (the data's
// own, or made by --dt / --dt-relative, rational_data.h). A channel's
// p/q, p = sum_j a_j phi_j and q = sum_j b_j phi_j on the unit box
// (rational_function.h), interpolates the intervals when
// lo_i <= p(u_i) / q(u_i) <= hi_i at every sample. With q > 0 that is linear
// in x = (a, b), the np + nq unknowns:
//
//   p(u_i) - lo_i q(u_i) >= 0,   hi_i q(u_i) - p(u_i) >= 0,   q(u_i) >= c.
//
// The third row, at every sample that is in the program, keeps q positive
// there and excludes x = 0; c > 0 (denominator_floor, default 1) only fixes
// the scale, because the rows are homogeneous otherwise: the solutions for c
// are c times those for 1, the same functions. Of all feasible x, rational-qp
// takes the one of least norm, min |x|^2, a strictly convex quadratic
// program with a unique answer. In the program the intervals are narrowed
// by interval_margin of their width at each end, so that the solver's
// tolerance and the rounding of evaluation cannot put a value outside its
// true interval.
//
// Programs with every sample would be large (68,579 MERL samples make
// 205,737 rows) while few rows are ever active, so rational-qp solves them
// incrementally, as the paper does: a first program with a spread subset of
// the samples (initial_samples, by default 2 (np + nq), chosen by farthest-
// point sampling in the unit box), then rounds that check every interval
// with the function found, add the worst-violated samples (at most
// samples_per_round, by default np + nq; violation is the distance of p/q
// outside the interval relative to its width, q <= 0 counts worst), and
// solve again, until every interval holds (interpolates) or a program is
// infeasible. Infeasibility proves (exactly with the cgal solver, to
// rounding with goldfarb-idnani) that no rational of these sizes whose
// denominator is positive at the samples interpolates the intervals, as
// narrowed by the margin (a q negative at every sample is -q, the same
// function): it is a result (summary.infeasible), not an exception. Running
// out of rounds proves nothing and says so. Whether every interval holds is
// decided at the end from the returned function's own values
// (RationalFunction::evaluate), with no tolerance.
//
// The programs are solved by goldfarb-idnani by default; cgal takes the same
// rounds to the same coefficients exactly, tens to thousands of times
// slower; clp is not reliable on these programs (qp.h, and the figures in
// tests/bench/README.md).
//
// rational-parallel tries the sizes for you: for every total N = np + nq
// from min_total_terms to max_total_terms, every split np, nq >= 1, in
// `threads` threads, and keeps the smallest N at which some split
// interpolates, and at that N the split of least L2 error.
//
//   VerticalSegmentOptions o;
//   o.numerator_terms = 4;
//   o.denominator_terms = 4;
//   data.make_intervals(0.1, IntervalWidth::kAbsolute);
//   IntervalFitResult r = fit_vertical_segments(data, o);
//   if (!r.summary.interpolates) ...
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "alta/fit/qp.h"
#include "alta/fit/rational_data.h"
#include "alta/rational/basis.h"
#include "alta/rational/rational_function.h"

namespace alta::fit {

struct VerticalSegmentOptions {
  rational::Basis basis = rational::Basis::kChebyshev;
  int numerator_terms = 0;    // np >= 1
  int denominator_terms = 0;  // nq >= 1
  // c of q(u_i) >= c at the samples in the program.
  double denominator_floor = 1;
  // Samples in the first program (0: 2 (np + nq)), and samples added a round
  // at most (0: np + nq).
  int initial_samples = 0;
  int samples_per_round = 0;
  int max_rounds = 500;
  // Fraction of each interval's width given up at each end in the programs.
  double interval_margin = 1e-4;
  QpBackend backend = QpBackend::kGoldfarbIdnani;

  // Throws UsageError naming the first bad setting.
  void validate() const;
};

// What an interval fitter did (rational-qp, rational-parallel, rational-dca).
// Errors are e_ic = f_c(u_i) - y_ic of the returned function at every sample
// and channel, evaluated by RationalFunction::evaluate.
struct IntervalFitSummary {
  std::string fitter;
  std::string solver;  // the QP or LP backend (name(QpBackend))
  int numerator_terms = 0, denominator_terms = 0;
  // Every f_c(u_i) lies in [lo_ic, hi_ic] (false for data without intervals).
  bool interpolates = false;
  // A program was infeasible: no rational of these sizes with a denominator
  // positive at the samples interpolates (rational-qp), or none of the sizes
  // tried does (rational-parallel).
  bool infeasible = false;
  std::uint64_t samples = 0;
  std::uint64_t violated_intervals = 0;  // of samples * channels
  double l2 = 0;                         // sqrt(mean over i of sum over c of e_ic^2)
  double linf = 0;                       // max over i and c of |e_ic|
  // Programs solved (QPs for rational-qp and rational-parallel, LPs for
  // rational-dca), over every channel and size.
  int iterations = 0;
  int rounds = 0;                    // rational-qp: the most rounds of any channel
  std::uint64_t active_samples = 0;  // rational-qp: the most samples of any channel's last program
  double seconds = 0;
  std::string termination;
  // rational-dca: every channel's iteration converged (none stopped at
  // the iteration limit or on a program it could not solve), and the
  // L-infinity error over all channels after each step.
  bool converged = false;
  std::vector<double> linf_history;
};

struct IntervalFitResult {
  rational::RationalFunction function;
  IntervalFitSummary summary;
};

// rational-qp. Throws UsageError for bad options, DataError when the data
// has no intervals or fewer samples than np + nq.
IntervalFitResult fit_vertical_segments(const RationalData& data,
                                        const VerticalSegmentOptions& options);

struct ParallelOptions {
  // Everything but the sizes, which the search sets.
  VerticalSegmentOptions fit;
  int min_total_terms = 2;  // N = np + nq, at least 2
  int max_total_terms = 0;  // at least min_total_terms
  int threads = 2;

  void validate() const;
};

// One size rational-parallel tried.
struct SizeAttempt {
  int numerator_terms = 0, denominator_terms = 0;
  bool interpolates = false, infeasible = false;
  std::uint64_t violated_intervals = 0;
  double l2 = 0;
};

struct ParallelResult {
  // The chosen function; when no size interpolates, the one of the largest
  // N tried with the fewest violated intervals (then least L2).
  rational::RationalFunction function;
  IntervalFitSummary summary;         // fitter "rational-parallel"
  std::vector<SizeAttempt> attempts;  // by N, then np
};

// rational-parallel. Throws as fit_vertical_segments does.
ParallelResult fit_vertical_segments_parallel(const RationalData& data,
                                              const ParallelOptions& options);

}  // namespace alta::fit
