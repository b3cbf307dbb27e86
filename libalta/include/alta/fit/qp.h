// Convex quadratic (and linear) programs, and the solvers behind the
// interval fitters:
//
//   min over x of  1/2 x^T H x + g^T x
//   subject to     A x >= b              (one row per constraint)
//                  lower <= x <= upper   (entries may be -inf / +inf)
//
// with H symmetric positive semi-definite, or empty for a linear program.
// Four backends solve it:
//
//  - kGoldfarbIdnani, Goldfarb and Idnani's dual active-set method, dense,
//    in double precision: strictly convex QPs only (H positive definite).
//    It factors only the constraints a program really needs and proves
//    infeasibility as it goes. The interval fitters' default for their QPs.
//  - kClp, COIN-OR CLP in double precision: its primal simplex for linear
//    programs (rational-dca's default) and its quadratic simplex for QPs,
//    which is not reliable on the interval fitters' programs (it may call
//    feasible ones infeasible): meant for linear programs and comparison.
//  - kCgal, CGAL's QP solver over exact floating-point numbers: the
//    problem's doubles taken as exact rationals, so the answer is its true
//    optimum and infeasibility a proof, not a tolerance. The reference;
//    slower as programs grow.
//  - kIpopt, COIN-OR Ipopt's primal-dual interior-point method in double
//    precision, for QPs and linear programs: it finds what Goldfarb-Idnani
//    and CGAL find, far more slowly.
//
// tests/bench/README.md has how they were measured against each other.
//
// Infeasible problems are a status, not an exception: the interval fitters
// read them as "no function of these sizes", a result.
#pragma once

#include <Eigen/Dense>
#include <span>
#include <string>
#include <string_view>

namespace alta::fit {

enum class QpBackend { kGoldfarbIdnani, kClp, kCgal, kIpopt };

std::span<const QpBackend> all_qp_backends();
// "goldfarb-idnani", "clp", "cgal", "ipopt".
std::string_view name(QpBackend backend);
// Parses those names, case-insensitively. Throws UsageError listing them.
QpBackend parse_qp_backend(std::string_view name);

struct QuadraticProgram {
  Eigen::MatrixXd hessian;       // H, n x n, or 0 x 0 for a linear program
  Eigen::VectorXd gradient;      // g, n
  Eigen::MatrixXd constraints;   // A, m x n
  Eigen::VectorXd lower_bounds;  // b, m: A x >= b
  // Bounds of the variables, n each; empty means free variables.
  Eigen::VectorXd variable_lower, variable_upper;

  int variables() const { return static_cast<int>(gradient.size()); }
  int rows() const { return static_cast<int>(constraints.rows()); }
};

enum class QpStatus {
  kOptimal,
  kInfeasible,  // no x satisfies the constraints
  kUnbounded,   // the objective has no lower bound on them
  kFailed,      // the solver gave up (numerical trouble, iteration limit)
};

struct QpSolution {
  QpStatus status = QpStatus::kFailed;
  Eigen::VectorXd x;  // when kOptimal
  // When kOptimal: the rows' Lagrange multipliers lambda >= 0, so that
  // H x + g = A^T lambda + (the variable bounds' multipliers), and
  // lambda_i (A x - b)_i = 0.
  Eigen::VectorXd multipliers;
  int iterations = 0;   // the solver's pivots (Ipopt: its iterations)
  std::string message;  // the solver's own word on how it ended
};

// Solves qp with one backend. Throws UsageError when the sizes of qp's
// parts disagree or a coefficient is not finite; everything the solver
// itself finds is in the status. Variable bounds that cross make the
// program kInfeasible, whatever the backend.
// Safe to call from several threads at once, each with its own problem:
// every backend builds its solver's state per call (rational-parallel runs
// each backend in two threads), and Ipopt's solves take turns through a
// process-wide lock.
QpSolution solve_qp(const QuadraticProgram& qp, QpBackend backend);

}  // namespace alta::fit
