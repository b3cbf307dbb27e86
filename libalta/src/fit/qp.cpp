#include "alta/fit/qp.h"

#include <array>
#include <string>

#include "alta/error.h"
#include "fit/qp_backends.h"
#include "util/text.h"

namespace alta::fit {
namespace {

constexpr std::array<QpBackend, 4> kBackends = {QpBackend::kGoldfarbIdnani, QpBackend::kClp,
                                                QpBackend::kCgal, QpBackend::kIpopt};

void check_sizes(const QuadraticProgram& qp) {
  const Eigen::Index n = qp.gradient.size();
  auto bad = [](const std::string& what, Eigen::Index got, Eigen::Index want) {
    throw UsageError("a quadratic program with " + std::to_string(want) + " " + what + " has " +
                     std::to_string(got));
  };
  if (qp.hessian.size() != 0 && (qp.hessian.rows() != n || qp.hessian.cols() != n))
    bad("variables: rows and columns of its Hessian", qp.hessian.rows(), n);
  if (qp.constraints.cols() != n && qp.constraints.rows() != 0)
    bad("variables: columns of its constraints", qp.constraints.cols(), n);
  if (qp.lower_bounds.size() != qp.constraints.rows())
    bad("constraints: right-hand sides", qp.lower_bounds.size(), qp.constraints.rows());
  if (qp.variable_lower.size() != 0 && qp.variable_lower.size() != n)
    bad("variables: lower bounds", qp.variable_lower.size(), n);
  if (qp.variable_upper.size() != 0 && qp.variable_upper.size() != n)
    bad("variables: upper bounds", qp.variable_upper.size(), n);
  if (n == 0) throw UsageError("a quadratic program needs at least one variable");
}

// NaN or infinite coefficients are a caller's bug that the solvers do not
// all survive: CLP aborts on an infinite or NaN gradient.
void check_values(const QuadraticProgram& qp) {
  auto finite = [](const std::string& what, const auto& m) {
    if (!m.allFinite())
      throw UsageError("a quadratic program's " + what + " has a value that is not finite");
  };
  finite("Hessian", qp.hessian);
  finite("gradient", qp.gradient);
  finite("constraint matrix", qp.constraints);
  finite("right-hand side", qp.lower_bounds);
  if (qp.variable_lower.hasNaN() || qp.variable_upper.hasNaN())
    throw UsageError("a quadratic program's variable bounds hold a NaN");
}

// The first variable whose lower bound is above its upper one, or -1.
Eigen::Index crossed_bounds(const QuadraticProgram& qp) {
  if (qp.variable_lower.size() == 0 || qp.variable_upper.size() == 0) return -1;
  for (Eigen::Index j = 0; j < qp.variable_lower.size(); ++j)
    if (qp.variable_lower[j] > qp.variable_upper[j]) return j;
  return -1;
}

}  // namespace

std::span<const QpBackend> all_qp_backends() { return kBackends; }

std::string_view name(QpBackend backend) {
  switch (backend) {
    case QpBackend::kGoldfarbIdnani:
      return "goldfarb-idnani";
    case QpBackend::kClp:
      return "clp";
    case QpBackend::kCgal:
      return "cgal";
    case QpBackend::kIpopt:
      return "ipopt";
  }
  return "?";
}

QpBackend parse_qp_backend(std::string_view s) {
  for (QpBackend b : kBackends)
    if (util::iequals(s, name(b))) return b;
  throw UsageError("unknown QP solver " + in_quotes(std::string(s)) +
                   "; known: goldfarb-idnani, clp, cgal, ipopt");
}

QpSolution solve_qp(const QuadraticProgram& qp, QpBackend backend) {
  check_sizes(qp);
  check_values(qp);
  // Infeasible whatever the rows, and answered here: CGAL's solver, whose
  // precondition crossed bounds break, calls such a program optimal, and
  // Ipopt throws on them.
  if (const Eigen::Index j = crossed_bounds(qp); j >= 0) {
    QpSolution s;
    s.status = QpStatus::kInfeasible;
    s.message = "infeasible: the bounds of variable " + std::to_string(j) + " cross";
    return s;
  }
  switch (backend) {
    case QpBackend::kGoldfarbIdnani:
      return solve_qp_goldfarb_idnani(qp);
    case QpBackend::kClp:
      return solve_qp_clp(qp);
    case QpBackend::kCgal:
      return solve_qp_cgal(qp);
    case QpBackend::kIpopt:
      return solve_qp_ipopt(qp);
  }
  throw UsageError("unknown QP solver");
}

}  // namespace alta::fit
