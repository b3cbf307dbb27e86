#include "alta/rational/qp.h"

#include <array>
#include <string>

#include "alta/error.h"
#include "rational/qp_backends.h"
#include "util/text.h"

namespace alta::rational {
namespace {

constexpr std::array<QpBackend, 3> kBackends = {QpBackend::kGoldfarbIdnani, QpBackend::kClp,
                                                QpBackend::kCgal};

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
  }
  return "?";
}

QpBackend parse_qp_backend(std::string_view s) {
  for (QpBackend b : kBackends)
    if (util::iequals(s, name(b))) return b;
  throw UsageError("unknown QP solver " + in_quotes(std::string(s)) +
                   "; known: goldfarb-idnani, clp, cgal");
}

QpSolution solve_qp(const QuadraticProgram& qp, QpBackend backend) {
  check_sizes(qp);
  switch (backend) {
    case QpBackend::kGoldfarbIdnani:
      return solve_qp_goldfarb_idnani(qp);
    case QpBackend::kClp:
      return solve_qp_clp(qp);
    case QpBackend::kCgal:
      return solve_qp_cgal(qp);
  }
  throw UsageError("unknown QP solver");
}

}  // namespace alta::rational
