// solve_qp on COIN-OR CLP.
#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "fit/qp_backends.h"

namespace alta::fit {
namespace {

// CLP's feasibility and optimality tolerances, on rows of unit norm. Its
// defaults (1e-7) would let the interval fitters' constraints be broken by
// more than the margin they keep.
constexpr double kTolerance = 1e-9;

double bound_or_infinite(const Eigen::VectorXd& bounds, int j, double infinite) {
  if (bounds.size() == 0 || !std::isfinite(bounds[j])) return infinite;
  return bounds[j];
}

}  // namespace

QpSolution solve_qp_clp(const QuadraticProgram& qp) {
  const int n = qp.variables(), m = qp.rows();
  // Rows scaled to unit norm: CLP's tolerances are absolute, and the
  // fitters' rows differ in scale by the data's values.
  Eigen::VectorXd row_scale(m);
  for (int i = 0; i < m; ++i) {
    const double norm = qp.constraints.row(i).norm();
    row_scale[i] = norm > 0 ? 1 / norm : 1.0;
  }
  std::vector<CoinBigIndex> start(static_cast<std::size_t>(n) + 1, 0);
  std::vector<int> index;
  std::vector<double> value;
  index.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
  value.reserve(index.capacity());
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      const double a = qp.constraints(i, j);
      if (a == 0) continue;
      index.push_back(i);
      value.push_back(a * row_scale[i]);
    }
    start[static_cast<std::size_t>(j) + 1] = static_cast<CoinBigIndex>(index.size());
  }
  std::vector<double> col_lower(static_cast<std::size_t>(n)), col_upper(col_lower.size());
  for (int j = 0; j < n; ++j) {
    col_lower[static_cast<std::size_t>(j)] = bound_or_infinite(qp.variable_lower, j, -COIN_DBL_MAX);
    col_upper[static_cast<std::size_t>(j)] = bound_or_infinite(qp.variable_upper, j, COIN_DBL_MAX);
  }
  std::vector<double> row_lower(static_cast<std::size_t>(m)),
      row_upper(static_cast<std::size_t>(m), COIN_DBL_MAX);
  for (int i = 0; i < m; ++i)
    row_lower[static_cast<std::size_t>(i)] = qp.lower_bounds[i] * row_scale[i];
  const std::vector<double> objective(qp.gradient.data(), qp.gradient.data() + n);

  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(n, m, start.data(), index.empty() ? nullptr : index.data(),
                    value.empty() ? nullptr : value.data(), col_lower.data(), col_upper.data(),
                    objective.data(), row_lower.data(), row_upper.data());
  model.setPrimalTolerance(kTolerance);
  model.setDualTolerance(kTolerance);

  bool quadratic = false;
  std::vector<CoinBigIndex> q_start;
  std::vector<int> q_index;
  std::vector<double> q_value;
  if (qp.hessian.size() != 0) {
    // CLP takes the objective's 1/2 x^T H x as the lower triangle of H,
    // column by column.
    q_start.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        if (qp.hessian(i, j) == 0) continue;
        q_index.push_back(i);
        q_value.push_back(qp.hessian(i, j));
      }
      q_start[static_cast<std::size_t>(j) + 1] = static_cast<CoinBigIndex>(q_index.size());
    }
    quadratic = !q_index.empty();
  }
  if (quadratic) {
    // A feasible basis first, by the primal simplex on the constraints
    // alone, then the quadratic primal simplex from it.
    for (int j = 0; j < n; ++j) model.setObjectiveCoefficient(j, 0);
    model.primal();
    if (model.status() == 0) {
      for (int j = 0; j < n; ++j)
        model.setObjectiveCoefficient(j, objective[static_cast<std::size_t>(j)]);
      model.loadQuadraticObjective(n, q_start.data(), q_index.data(), q_value.data());
      model.primal(1);
    }
  } else {
    model.primal();
  }

  QpSolution s;
  s.iterations = model.numberIterations();
  switch (model.status()) {
    case 0:
      s.status = QpStatus::kOptimal;
      s.message = "optimal";
      break;
    case 1:
      s.status = QpStatus::kInfeasible;
      s.message = "primal infeasible";
      break;
    case 2:
      s.status = QpStatus::kUnbounded;
      s.message = "dual infeasible (unbounded)";
      break;
    case 3:
      s.status = QpStatus::kFailed;
      s.message = "stopped on iterations or time";
      break;
    default:
      s.status = QpStatus::kFailed;
      s.message = "stopped on numerical difficulties";
      break;
  }
  if (s.status != QpStatus::kOptimal) return s;
  const double* x = model.primalColumnSolution();
  const double* y = model.dualRowSolution();
  s.x = Eigen::Map<const Eigen::VectorXd>(x, n);
  s.multipliers.resize(m);
  for (int i = 0; i < m; ++i) s.multipliers[i] = y[i] * row_scale[i];
  return s;
}

}  // namespace alta::fit
