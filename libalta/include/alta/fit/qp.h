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
//    in double precision, on Eigen: strictly convex QPs only (H positive
//    definite). It adds violated constraints one by one from the
//    unconstrained minimum, so that the few rows a program really needs are
//    all it ever factors, and it proves infeasibility as it goes. The
//    interval fitters' default for their QPs.
//  - kClp, COIN-OR CLP in double precision: its primal simplex for linear
//    programs (rational-dca's default), its quadratic primal simplex for
//    QPs, after a primal simplex phase that finds a feasible basis. Rows are
//    scaled to unit norm and its tolerances set to 1e-9. Its QPs are not
//    reliable on the interval fitters' programs: on Kirby2 (np = nq = 4,
//    --dt 0.1) it calls feasible programs infeasible, and so does its dual
//    simplex on their constraints alone; kept for linear programs and for
//    comparison, not recommended for QPs.
//  - kCgal, CGAL's QP solver over exact floating-point numbers (CGAL::Gmpzf):
//    the doubles of the problem are taken as exact rationals, so the answer
//    is the problem's true optimum (rounded to double only at the end) and
//    infeasibility is a proof, not a tolerance. It is the reference, as
//    Pacanowski et al. used it; exact arithmetic at every pivot makes it
//    slower as programs grow.
//  - kIpopt, COIN-OR Ipopt's primal-dual interior-point method in double
//    precision (Debian 12: Ipopt 3.11.9, MUMPS as its linear solver), with
//    H and A as its exact, constant Hessian and Jacobian, tolerance 1e-10
//    and the bounds as given (not relaxed). QPs and linear programs. On
//    the interval fitters' programs (Kirby2, 10,000 MERL-like samples) it
//    finds what Goldfarb-Idnani and CGAL find: the same rounds, the
//    coefficients to 1e-8, the same sizes infeasible (found so by its
//    restoration phase), rational-dca's minimax. But it is 170 to 570
//    times slower than Goldfarb-Idnani on the QPs and 2 to 47 times
//    slower than CLP on the LPs. Two variables and three rows take it 4 to
//    8 ms (7 iterations), mostly bookkeeping (timers, allocations, MUMPS'
//    set-up and tear-down), and each of its 20 to 40 iterations on the
//    fitters' programs factors a system of every row, where the active-set
//    method factors the few active ones. Its solves take turns through one
//    lock: MUMPS is not thread-safe, and Ipopt locks it itself only since
//    3.14.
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
