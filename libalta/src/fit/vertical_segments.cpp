#include "alta/fit/vertical_segments.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "alta/error.h"
#include "fit/interval_support.h"

namespace alta::fit {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class ChannelStatus { kInterpolates, kInfeasible, kStalled, kSolverFailed, kOutOfRounds };

struct ChannelOutcome {
  ChannelStatus status = ChannelStatus::kOutOfRounds;
  Eigen::VectorXd a, b;
  int rounds = 0, solves = 0;
  std::size_t active = 0;
  std::string message;
};

// Farthest-point sampling in the unit box: each next sample is the one
// farthest from all chosen so far, starting from the one nearest the
// centre. Spreads a few samples over the domain whatever their order. Each
// prefix of the order is the subset of its size, so that one order serves
// every channel and every size of rational-parallel.
std::vector<std::size_t> spread_order(const BasisTable& table, std::size_t k) {
  const std::size_t n = table.count();
  k = std::min(k, n);
  std::vector<double> distance(n, kInfinity);
  std::vector<std::size_t> chosen;
  chosen.reserve(k);
  std::size_t next = 0;
  double nearest = kInfinity;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = table.unit_coordinates(i).squaredNorm();
    if (d < nearest) nearest = d, next = i;
  }
  while (chosen.size() < k) {
    chosen.push_back(next);
    const Eigen::RowVectorXd t = table.unit_coordinates(next);
    double farthest = -1;
    for (std::size_t i = 0; i < n; ++i) {
      distance[i] = std::min(distance[i], (table.unit_coordinates(i) - t).squaredNorm());
      if (distance[i] > farthest) farthest = distance[i], next = i;
    }
    if (farthest <= 0) break;  // every sample sits on a chosen one
  }
  return chosen;
}

std::size_t first_program_size(int np, int nq, const VerticalSegmentOptions& o) {
  return o.initial_samples > 0 ? static_cast<std::size_t>(o.initial_samples)
                               : static_cast<std::size_t>(2 * (np + nq));
}

// The program of the samples in `active`: min |x|^2 subject to the three
// rows per sample of the header, on intervals narrowed by the margin.
QuadraticProgram interval_program(const BasisTable& table, const RationalData& data, int channel,
                                  int np, int nq, const std::vector<std::size_t>& active,
                                  const VerticalSegmentOptions& o) {
  const int n = np + nq;
  const auto rows = static_cast<Eigen::Index>(3 * active.size());
  QuadraticProgram qp;
  qp.hessian = 2 * Eigen::MatrixXd::Identity(n, n);
  qp.gradient = Eigen::VectorXd::Zero(n);
  qp.constraints = Eigen::MatrixXd::Zero(rows, n);
  qp.lower_bounds = Eigen::VectorXd::Zero(rows);
  Eigen::Index r = 0;
  for (std::size_t s : active) {
    const double lo = data.lower(s)[channel], hi = data.upper(s)[channel];
    const double shrink = o.interval_margin * (hi - lo);
    const double lo_m = lo + shrink, hi_m = hi - shrink;
    const auto phi = table.row(s);
    qp.constraints.row(r).head(np) = phi.head(np);
    qp.constraints.row(r).segment(np, nq) = -lo_m * phi.head(nq);
    qp.constraints.row(r + 1).head(np) = -phi.head(np);
    qp.constraints.row(r + 1).segment(np, nq) = hi_m * phi.head(nq);
    qp.constraints.row(r + 2).segment(np, nq) = phi.head(nq);
    qp.lower_bounds[r + 2] = o.denominator_floor;
    r += 3;
  }
  return qp;
}

// How far p/q lies outside sample s's interval, relative to its width; 0
// within it, infinite where q is not positive.
double violation(double p, double q, double lo, double hi) {
  if (!(q > 0)) return kInfinity;
  const double f = p / q;
  if (!std::isfinite(f)) return kInfinity;
  if (f >= lo && f <= hi) return 0;
  const double width = hi > lo ? hi - lo : std::max(std::abs(hi), 1.0);
  return (f < lo ? lo - f : f - hi) / width;
}

ChannelOutcome fit_channel(const BasisTable& table, const std::vector<std::size_t>& spread,
                           const RationalData& data, int channel, int np, int nq,
                           const VerticalSegmentOptions& o) {
  ChannelOutcome out;
  out.a = Eigen::VectorXd::Zero(np);
  out.b = Eigen::VectorXd::Zero(nq);
  out.b[0] = 1;
  const std::size_t n = data.count();
  const std::size_t first = first_program_size(np, nq, o);
  const std::size_t per_round = o.samples_per_round > 0
                                    ? static_cast<std::size_t>(o.samples_per_round)
                                    : static_cast<std::size_t>(np + nq);
  std::vector<std::size_t> active(
      spread.begin(), spread.begin() + static_cast<std::ptrdiff_t>(std::min(first, spread.size())));
  std::vector<char> is_active(n, 0);
  for (std::size_t s : active) is_active[s] = 1;
  std::vector<std::pair<double, std::size_t>> violated;
  for (int round = 1; round <= o.max_rounds; ++round) {
    out.rounds = round;
    ++out.solves;
    out.active = active.size();
    const QpSolution sol =
        solve_qp(interval_program(table, data, channel, np, nq, active, o), o.backend);
    if (sol.status == QpStatus::kInfeasible) {
      out.status = ChannelStatus::kInfeasible;
      out.message = "no rational with " + std::to_string(np) + " + " + std::to_string(nq) +
                    " terms interpolates the intervals of " + std::to_string(active.size()) +
                    " samples (the program is infeasible)";
      return out;
    }
    if (sol.status != QpStatus::kOptimal) {
      out.status = ChannelStatus::kSolverFailed;
      out.message = "the QP solver failed: " + sol.message;
      return out;
    }
    out.a = sol.x.head(np);
    out.b = sol.x.segment(np, nq);
    const Eigen::VectorXd p = table.numerators(out.a), q = table.denominators(out.b);
    violated.clear();
    bool stalled = false;
    for (std::size_t s = 0; s < n; ++s) {
      const double v = violation(p[static_cast<Eigen::Index>(s)], q[static_cast<Eigen::Index>(s)],
                                 data.lower(s)[channel], data.upper(s)[channel]);
      if (v == 0) continue;
      if (is_active[s])
        stalled = true;
      else
        violated.emplace_back(v, s);
    }
    if (violated.empty()) {
      out.status = stalled ? ChannelStatus::kStalled : ChannelStatus::kInterpolates;
      out.message = stalled ? "samples in the program stay outside their intervals by rounding "
                              "(widen interval_margin)"
                            : "every interval holds";
      return out;
    }
    const std::size_t take = std::min(per_round, violated.size());
    std::partial_sort(violated.begin(), violated.begin() + static_cast<std::ptrdiff_t>(take),
                      violated.end(), [](const auto& x, const auto& y) {
                        return x.first > y.first || (x.first == y.first && x.second < y.second);
                      });
    for (std::size_t k = 0; k < take; ++k) {
      active.push_back(violated[k].second);
      is_active[violated[k].second] = 1;
    }
  }
  out.status = ChannelStatus::kOutOfRounds;
  out.message = "the round limit (" + std::to_string(o.max_rounds) + ") was reached with " +
                std::to_string(violated.size()) +
                " intervals still violated; that proves nothing about these sizes";
  return out;
}

void check_data(const RationalData& data, int unknowns) {
  if (!data.has_intervals())
    throw DataError(
        "the data has no intervals (vertical segments): give them in the data, or make them "
        "with " +
        field("dt") + " or " + field("dt_relative"));
  if (data.count() < static_cast<std::size_t>(unknowns))
    throw DataError("the data has " + std::to_string(data.count()) + " samples, fewer than the " +
                    std::to_string(unknowns) + " coefficients (np + nq) of each channel");
}

// rational-qp at one size, on a table of at least max(np, nq) terms.
IntervalFitResult fit_with_table(const BasisTable& table, const std::vector<std::size_t>& spread,
                                 const RationalData& data, int np, int nq,
                                 const VerticalSegmentOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  IntervalFitResult r;
  r.function = function_for_data(data, o.basis, np, nq);
  IntervalFitSummary& s = r.summary;
  s.fitter = "rational-qp";
  s.solver = std::string(name(o.backend));
  bool all_interpolate = true;
  std::string first_failure;
  for (int c = 0; c < data.channels(); ++c) {
    const ChannelOutcome out = fit_channel(table, spread, data, c, np, nq, o);
    std::copy(out.a.begin(), out.a.end(), r.function.numerator(c).begin());
    std::copy(out.b.begin(), out.b.end(), r.function.denominator(c).begin());
    s.iterations += out.solves;
    s.rounds = std::max(s.rounds, out.rounds);
    s.active_samples = std::max<std::uint64_t>(s.active_samples, out.active);
    if (out.status == ChannelStatus::kInfeasible) s.infeasible = true;
    if (out.status != ChannelStatus::kInterpolates && all_interpolate) {
      all_interpolate = false;
      first_failure =
          (data.channels() > 1 ? "channel " + std::to_string(c + 1) + ": " : "") + out.message;
    }
  }
  measure_interval_fit(r.function, data, s);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (s.interpolates)
    s.termination =
        "every interval holds (np " + std::to_string(np) + ", nq " + std::to_string(nq) + ")";
  else if (all_interpolate)
    s.termination = std::to_string(s.violated_intervals) +
                    " values fall outside their intervals by rounding (widen interval_margin)";
  else
    s.termination = first_failure;
  return r;
}

}  // namespace

void VerticalSegmentOptions::validate() const {
  check_term_counts(numerator_terms, denominator_terms);
  if (!(denominator_floor > 0) || !std::isfinite(denominator_floor))
    throw UsageError("the denominator floor c of q >= c must be a finite number above 0");
  if (initial_samples < 0 || samples_per_round < 0)
    throw UsageError("initial samples and samples per round must be at least 0 (0: automatic)");
  if (max_rounds < 1)
    throw UsageError("the round limit must be at least 1, not " + std::to_string(max_rounds));
  if (!(interval_margin >= 0 && interval_margin < 0.5))
    throw UsageError("the interval margin is a fraction of the width in [0, 0.5)");
}

void ParallelOptions::validate() const {
  if (min_total_terms < 2)
    throw UsageError("the smallest total size np + nq must be at least 2, not " +
                     std::to_string(min_total_terms));
  if (max_total_terms < min_total_terms)
    throw UsageError("the largest total size np + nq (" + std::to_string(max_total_terms) +
                     ") is below the smallest (" + std::to_string(min_total_terms) + ")");
  if (threads < 1) throw UsageError("threads must be at least 1, not " + std::to_string(threads));
  VerticalSegmentOptions sized = fit;
  sized.numerator_terms = sized.denominator_terms = 1;
  sized.validate();
}

IntervalFitResult fit_vertical_segments(const RationalData& data,
                                        const VerticalSegmentOptions& options) {
  options.validate();
  const int np = options.numerator_terms, nq = options.denominator_terms;
  check_data(data, np + nq);
  const BasisTable table(data, options.basis, std::max(np, nq));
  return fit_with_table(table, spread_order(table, first_program_size(np, nq, options)), data, np,
                        nq, options);
}

ParallelResult fit_vertical_segments_parallel(const RationalData& data,
                                              const ParallelOptions& options) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  check_data(data, options.min_total_terms);
  const int largest = std::min<int>(options.max_total_terms,
                                    static_cast<int>(std::min<std::size_t>(data.count(), 1 << 20)));
  const BasisTable table(data, options.fit.basis, std::max(1, largest - 1));
  const std::vector<std::size_t> spread =
      spread_order(table, first_program_size(1, largest - 1, options.fit));
  ParallelResult result;
  IntervalFitSummary& s = result.summary;
  int solves = 0;
  bool found = false;
  for (int total = options.min_total_terms; total <= largest && !found; ++total) {
    const int splits = total - 1;  // np = 1 .. total - 1
    std::vector<IntervalFitResult> fits(static_cast<std::size_t>(splits));
    std::atomic<int> next{0};
    {
      std::vector<std::jthread> workers;
      const int t = std::min(options.threads, splits);
      for (int w = 0; w < t; ++w)
        workers.emplace_back([&] {
          for (int k = next++; k < splits; k = next++)
            fits[static_cast<std::size_t>(k)] =
                fit_with_table(table, spread, data, k + 1, total - k - 1, options.fit);
        });
    }
    // The best of this size: interpolating first, then fewest violations,
    // then least L2. Kept when it interpolates, or as the fallback of the
    // largest size.
    const IntervalFitResult* best = nullptr;
    for (const IntervalFitResult& f : fits) {
      const IntervalFitSummary& fs = f.summary;
      solves += fs.iterations;
      result.attempts.push_back({f.function.numerator_terms(), f.function.denominator_terms(),
                                 fs.interpolates, fs.infeasible, fs.violated_intervals, fs.l2});
      if (!best) {
        best = &f;
        continue;
      }
      const IntervalFitSummary& bs = best->summary;
      if (fs.interpolates != bs.interpolates) {
        if (fs.interpolates) best = &f;
      } else if (fs.violated_intervals != bs.violated_intervals) {
        if (fs.violated_intervals < bs.violated_intervals) best = &f;
      } else if (fs.l2 < bs.l2) {
        best = &f;
      }
    }
    found = best->summary.interpolates;
    result.function = best->function;
    s = best->summary;
  }
  bool all_infeasible = true;
  for (const SizeAttempt& a : result.attempts) all_infeasible = all_infeasible && a.infeasible;
  s.fitter = "rational-parallel";
  s.iterations = solves;
  s.infeasible = !found && all_infeasible;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string range =
      std::to_string(options.min_total_terms) + " to " + std::to_string(largest);
  if (found)
    s.termination = "the smallest interpolating size: N = " +
                    std::to_string(s.numerator_terms + s.denominator_terms) + " (np " +
                    std::to_string(s.numerator_terms) + ", nq " +
                    std::to_string(s.denominator_terms) + ") of " +
                    std::to_string(result.attempts.size()) + " sizes tried";
  else
    s.termination = std::string("no rational with np + nq from ") + range +
                    " interpolates every interval" +
                    (s.infeasible ? " (every program was infeasible)"
                                  : " (not every size was proved infeasible)") +
                    "; the best shown is np " + std::to_string(s.numerator_terms) + ", nq " +
                    std::to_string(s.denominator_terms) + " with " +
                    std::to_string(s.violated_intervals) + " intervals violated";
  return result;
}

}  // namespace alta::fit
