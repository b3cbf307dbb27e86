#include "alta/fit/dca.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "alta/error.h"
#include "fit/interval_support.h"

namespace alta::fit {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string format(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// max_i |p_i / q_i - y_i|, infinite when some q_i is not positive.
double max_error(const Eigen::VectorXd& p, const Eigen::VectorXd& q, const Eigen::VectorXd& y) {
  double worst = 0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!(q[i] > 0)) return kInfinity;
    const double e = std::abs(p[i] / q[i] - y[i]);
    if (!(e <= worst)) worst = std::isnan(e) ? kInfinity : e;
  }
  return worst;
}

struct ChannelOutcome {
  Eigen::VectorXd a, b;
  std::vector<double> deltas;  // delta_0, then after each accepted step
  int solves = 0;
  bool converged = false;  // the iteration converged (not stopped)
  std::string message;
};

// The linear program of one step (the header's formulation); unknowns
// (a, b, z).
QuadraticProgram step_program(const BasisTable& table, const Eigen::VectorXd& y,
                              const Eigen::VectorXd& q_k, double delta, int np, int nq,
                              double floor) {
  const int n = np + nq + 1;
  const Eigen::Index samples = y.size();
  QuadraticProgram lp;
  lp.gradient = Eigen::VectorXd::Zero(n);
  lp.gradient[n - 1] = 1;
  lp.constraints = Eigen::MatrixXd::Zero(3 * samples, n);
  lp.lower_bounds = Eigen::VectorXd::Zero(3 * samples);
  lp.variable_lower = Eigen::VectorXd::Constant(n, -kInfinity);
  lp.variable_upper = Eigen::VectorXd::Constant(n, kInfinity);
  lp.variable_lower.segment(np, nq).setConstant(-1);
  lp.variable_upper.segment(np, nq).setConstant(1);
  for (Eigen::Index i = 0; i < samples; ++i) {
    const auto phi = table.row(static_cast<std::size_t>(i));
    const double w = 1 / q_k[i];
    const Eigen::Index r = 3 * i;
    // z - (p - y q - delta q) / q_k >= 0
    lp.constraints.row(r).head(np) = -w * phi.head(np);
    lp.constraints.row(r).segment(np, nq) = (y[i] + delta) * w * phi.head(nq);
    lp.constraints(r, n - 1) = 1;
    // z + (p - y q + delta q) / q_k >= 0
    lp.constraints.row(r + 1).head(np) = w * phi.head(np);
    lp.constraints.row(r + 1).segment(np, nq) = (delta - y[i]) * w * phi.head(nq);
    lp.constraints(r + 1, n - 1) = 1;
    // q >= floor
    lp.constraints.row(r + 2).segment(np, nq) = phi.head(nq);
    lp.lower_bounds[r + 2] = floor;
  }
  return lp;
}

ChannelOutcome fit_channel(const BasisTable& table, const RationalData& data, int channel,
                           const DcaOptions& o) {
  const int np = o.numerator_terms, nq = o.denominator_terms;
  const auto n = static_cast<Eigen::Index>(data.count());
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) y[i] = data.value(static_cast<std::size_t>(i))[channel];
  ChannelOutcome out;
  // phi_0 = 1 in every basis: p_0 is the constant midrange, q_0 = 1.
  out.a = Eigen::VectorXd::Zero(np);
  out.b = Eigen::VectorXd::Zero(nq);
  out.a[0] = (y.maxCoeff() + y.minCoeff()) / 2;
  out.b[0] = 1;
  Eigen::VectorXd p = table.numerators(out.a), q = table.denominators(out.b);
  double delta = max_error(p, q, y);
  out.deltas.push_back(delta);
  if (delta == 0) {
    out.converged = true;
    out.message = "the values are constant: an exact fit";
    return out;
  }
  for (int k = 0; k < o.max_iterations; ++k) {
    ++out.solves;
    const QpSolution sol =
        solve_qp(step_program(table, y, q, delta, np, nq, o.denominator_floor), o.backend);
    if (sol.status != QpStatus::kOptimal) {
      out.message =
          "the linear program of step " + std::to_string(k + 1) + " was not solved: " + sol.message;
      return out;
    }
    const double z = sol.x[np + nq];
    if (z >= -o.tolerance * delta) {
      out.converged = true;
      out.message = "converged: no step lowers the maximum error (" + format(delta) + ")";
      return out;
    }
    const Eigen::VectorXd a = sol.x.head(np), b = sol.x.segment(np, nq);
    const Eigen::VectorXd p_new = table.numerators(a), q_new = table.denominators(b);
    const double next = max_error(p_new, q_new, y);
    if (!(next < delta)) {
      out.converged = true;
      out.message = "converged: the maximum error (" + format(delta) +
                    ") stopped decreasing to working precision";
      return out;
    }
    out.a = a;
    out.b = b;
    p = p_new;
    q = q_new;
    const bool small = next >= delta * (1 - o.tolerance);
    delta = next;
    out.deltas.push_back(delta);
    if (small) {
      out.converged = true;
      out.message = "converged: the maximum error (" + format(delta) +
                    ") decreased by less than the tolerance";
      return out;
    }
  }
  out.message = "maximum number of iterations (" + std::to_string(o.max_iterations) +
                ") reached at maximum error " + format(delta);
  return out;
}

}  // namespace

void DcaOptions::validate() const {
  check_term_counts(numerator_terms, denominator_terms);
  if (!(denominator_floor > 0 && denominator_floor < 1))
    throw UsageError(
        "the denominator floor of rational-dca must lie in (0, 1), with q's "
        "coefficients in [-1, 1]");
  if (max_iterations < 1)
    throw UsageError("the iteration limit must be at least 1, not " +
                     std::to_string(max_iterations));
  if (!(tolerance >= 0 && tolerance < 1)) throw UsageError("the tolerance must lie in [0, 1)");
  if (backend == QpBackend::kGoldfarbIdnani)
    throw UsageError(
        "rational-dca solves linear programs: its solver is clp or cgal, not "
        "goldfarb-idnani (strictly convex QPs only)");
}

IntervalFitResult fit_dca(const RationalData& data, const DcaOptions& options) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  const int np = options.numerator_terms, nq = options.denominator_terms;
  if (data.count() < static_cast<std::size_t>(np + nq))
    throw DataError("the data has " + std::to_string(data.count()) + " samples, fewer than the " +
                    std::to_string(np + nq) + " coefficients (np + nq) of each channel");
  const BasisTable table(data, options.basis, std::max(np, nq));
  IntervalFitResult r;
  r.function = function_for_data(data, options.basis, np, nq);
  IntervalFitSummary& s = r.summary;
  s.fitter = "rational-dca";
  s.solver = std::string(name(options.backend));
  std::vector<std::vector<double>> deltas;
  s.converged = true;
  for (int c = 0; c < data.channels(); ++c) {
    ChannelOutcome out = fit_channel(table, data, c, options);
    std::copy(out.a.begin(), out.a.end(), r.function.numerator(c).begin());
    std::copy(out.b.begin(), out.b.end(), r.function.denominator(c).begin());
    s.iterations += out.solves;
    s.rounds = std::max(s.rounds, out.solves);
    s.converged = s.converged && out.converged;
    if (!s.termination.empty()) s.termination += "; ";
    if (data.channels() > 1) s.termination += "channel " + std::to_string(c + 1) + ": ";
    s.termination += out.message;
    deltas.push_back(std::move(out.deltas));
  }
  // The maximum over channels after step k, each channel staying at its
  // last value once it has stopped.
  std::size_t steps = 0;
  for (const auto& d : deltas) steps = std::max(steps, d.size());
  for (std::size_t k = 0; k < steps; ++k) {
    double worst = 0;
    for (const auto& d : deltas) worst = std::max(worst, d[std::min(k, d.size() - 1)]);
    s.linf_history.push_back(worst);
  }
  measure_interval_fit(r.function, data, s);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace alta::fit
