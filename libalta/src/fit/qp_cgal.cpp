// solve_qp on CGAL's QP solver, in exact arithmetic.
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <cmath>

#include "fit/qp_backends.h"

namespace alta::fit {
namespace {

// Every double is an exact Gmpzf: the solver works on the very problem it
// was given.
using Exact = CGAL::Gmpzf;
using Program = CGAL::Quadratic_program<double>;
using Solution = CGAL::Quadratic_program_solution<Exact>;

}  // namespace

QpSolution solve_qp_cgal(const QuadraticProgram& qp) {
  const int n = qp.variables(), m = qp.rows();
  // Rows are A x >= b, variables free unless bounded.
  Program program(CGAL::LARGER, false, 0, false, 0);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j)
      if (qp.constraints(i, j) != 0) program.set_a(j, i, qp.constraints(i, j));
    program.set_b(i, qp.lower_bounds[i]);
    program.set_r(i, CGAL::LARGER);
  }
  for (int j = 0; j < n; ++j) {
    if (qp.variable_lower.size() != 0 && std::isfinite(qp.variable_lower[j]))
      program.set_l(j, true, qp.variable_lower[j]);
    if (qp.variable_upper.size() != 0 && std::isfinite(qp.variable_upper[j]))
      program.set_u(j, true, qp.variable_upper[j]);
    program.set_c(j, qp.gradient[j]);
  }
  // CGAL minimizes x^T D x + c^T x and is given 2D, which is our H.
  bool quadratic = false;
  for (int i = 0; i < qp.hessian.rows(); ++i)
    for (int j = 0; j <= i; ++j)
      if (qp.hessian(i, j) != 0) {
        program.set_d(i, j, qp.hessian(i, j));
        quadratic = true;
      }
  const Solution solution = quadratic ? CGAL::solve_quadratic_program(program, Exact())
                                      : CGAL::solve_linear_program(program, Exact());
  QpSolution s;
  s.iterations = solution.number_of_iterations();
  if (solution.is_infeasible()) {
    s.status = QpStatus::kInfeasible;
    s.message = "infeasible (exact)";
    return s;
  }
  if (solution.is_unbounded()) {
    s.status = QpStatus::kUnbounded;
    s.message = "unbounded (exact)";
    return s;
  }
  if (!solution.is_optimal()) {
    s.status = QpStatus::kFailed;
    s.message = "no solution";
    return s;
  }
  s.status = QpStatus::kOptimal;
  s.message = "optimal (exact)";
  s.x.resize(n);
  int j = 0;
  for (auto it = solution.variable_values_begin(); it != solution.variable_values_end(); ++it)
    s.x[j++] = CGAL::to_double(*it);
  // CGAL's certificate has lambda <= 0 on >= rows (c + 2 D x + A^T lambda
  // vanishes on free variables): ours is its opposite.
  s.multipliers.resize(m);
  int i = 0;
  for (auto it = solution.optimality_certificate_begin();
       it != solution.optimality_certificate_end() && i < m; ++it)
    s.multipliers[i++] = -CGAL::to_double(*it);
  return s;
}

}  // namespace alta::fit
