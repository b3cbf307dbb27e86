// solve_qp by Goldfarb and Idnani's dual active-set method ("A numerically
// stable dual method for solving strictly convex quadratic programs",
// Mathematical Programming 27, 1983), dense, on Eigen.
//
// It starts at the unconstrained minimum -H^-1 g and adds violated
// constraints one at a time, keeping the dual feasible (multipliers >= 0)
// and the active constraints satisfied, dropping a constraint whenever its
// multiplier would turn negative. A violated constraint that can be reached
// neither by a primal step nor by dropping one is a proof of infeasibility,
// which is why the method suits the interval fitters: their programs are
// infeasible exactly when no function of the sizes exists. The active set's
// factorization is kept as J = L^-T Q and R with H = L L^T and
// L^-1 N_active = Q [R; 0], updated by Givens rotations.
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "fit/qp_backends.h"

namespace alta::fit {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// The rotation [c s; -s c] taking (a, b) to (hypot(a, b), 0).
struct Givens {
  double c = 1, s = 0;
  static Givens zeroing(double a, double b) {
    const double h = std::hypot(a, b);
    if (h == 0) return {};
    return {a / h, b / h};
  }
  // x <- c x + s y, y <- -s x + c y.
  template <typename X, typename Y>
  void apply(X&& x, Y&& y) const {
    const Eigen::VectorXd old = x;
    x = c * old + s * y;
    y = -s * old + c * y;
  }
};

class ActiveSet {
 public:
  ActiveSet(const Eigen::MatrixXd& j) : j_(j), r_(Eigen::MatrixXd::Zero(j.rows(), j.rows())) {}

  int size() const { return static_cast<int>(rows_.size()); }
  const std::vector<int>& rows() const { return rows_; }
  Eigen::VectorXd& multipliers() { return u_; }

  // d = J^T n: the new normal in the factorization's coordinates.
  Eigen::VectorXd coordinates(const Eigen::VectorXd& normal) const {
    return j_.transpose() * normal;
  }
  // The primal direction z = J_2 d_2 (moves along the active constraints)
  // and the dual one r = R^-1 d_1.
  Eigen::VectorXd primal_direction(const Eigen::VectorXd& d) const {
    const int q = size(), n = static_cast<int>(d.size());
    return j_.rightCols(n - q) * d.tail(n - q);
  }
  Eigen::VectorXd dual_direction(const Eigen::VectorXd& d) const {
    const int q = size();
    return r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solve(d.head(q));
  }

  void add(int row, Eigen::VectorXd d, double multiplier) {
    const int q = size(), n = static_cast<int>(d.size());
    for (int i = n - 1; i > q; --i) {
      const Givens g = Givens::zeroing(d[i - 1], d[i]);
      d[i - 1] = std::hypot(d[i - 1], d[i]);
      d[i] = 0;
      g.apply(j_.col(i - 1), j_.col(i));
    }
    r_.col(q).head(q + 1) = d.head(q + 1);
    rows_.push_back(row);
    u_.conservativeResize(q + 1);
    u_[q] = multiplier;
  }

  void drop(int k) {
    const int q = size();
    for (int c = k; c < q - 1; ++c) r_.col(c) = r_.col(c + 1);
    r_.col(q - 1).setZero();
    // Columns k .. q-2 now have one entry below the diagonal.
    for (int c = k; c < q - 1; ++c) {
      const Givens g = Givens::zeroing(r_(c, c), r_(c + 1, c));
      g.apply(r_.row(c).transpose(), r_.row(c + 1).transpose());
      r_(c + 1, c) = 0;
      g.apply(j_.col(c), j_.col(c + 1));
    }
    rows_.erase(rows_.begin() + k);
    for (int c = k; c < q - 1; ++c) u_[c] = u_[c + 1];
    u_.conservativeResize(q - 1);
  }

 private:
  Eigen::MatrixXd j_, r_;
  std::vector<int> rows_;
  Eigen::VectorXd u_;
};

}  // namespace

QpSolution solve_qp_goldfarb_idnani(const QuadraticProgram& qp) {
  QpSolution s;
  const int n = qp.variables(), m = qp.rows();
  if (qp.hessian.size() == 0) {
    s.message = "the Goldfarb-Idnani method needs a positive definite Hessian (a QP, not an LP)";
    return s;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(qp.hessian);
  if (llt.info() != Eigen::Success) {
    s.message = "the Hessian is not positive definite";
    return s;
  }
  // The rows, scaled to unit norm (tolerances are then comparable), and the
  // variables' finite bounds as rows of their own.
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> rhs, scale;
  for (int i = 0; i < m; ++i) {
    const double norm = qp.constraints.row(i).norm();
    if (norm == 0) {
      if (qp.lower_bounds[i] > 0) {
        s.status = QpStatus::kInfeasible;
        s.message = "a constraint 0 >= b with b > 0";
        return s;
      }
      normals.push_back(Eigen::VectorXd::Zero(n));
      rhs.push_back(-kInfinity);  // never violated
      scale.push_back(1);
      continue;
    }
    normals.push_back(qp.constraints.row(i).transpose() / norm);
    rhs.push_back(qp.lower_bounds[i] / norm);
    scale.push_back(1 / norm);
  }
  for (int j = 0; j < n; ++j) {
    if (qp.variable_lower.size() != 0 && std::isfinite(qp.variable_lower[j])) {
      normals.push_back(Eigen::VectorXd::Unit(n, j));
      rhs.push_back(qp.variable_lower[j]);
    }
    if (qp.variable_upper.size() != 0 && std::isfinite(qp.variable_upper[j])) {
      normals.push_back(-Eigen::VectorXd::Unit(n, j));
      rhs.push_back(-qp.variable_upper[j]);
    }
  }
  const int rows = static_cast<int>(normals.size());
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  ActiveSet active(llt.matrixU().solve(identity));  // J = L^-T
  Eigen::VectorXd x = -llt.solve(qp.gradient);
  std::vector<char> is_active(static_cast<std::size_t>(rows), 0);
  // Each pivot adds or drops one constraint; a program that needs more
  // than this is cycling on rounding.
  const int max_iterations = 10 * (rows + n) + 100;

  while (true) {
    // Step 1: the most violated constraint, if any.
    const double tolerance = 1e-12 * (1 + x.lpNorm<Eigen::Infinity>());
    int p = -1;
    double worst = -tolerance;
    for (int i = 0; i < rows; ++i) {
      if (is_active[static_cast<std::size_t>(i)]) continue;
      const double slack =
          normals[static_cast<std::size_t>(i)].dot(x) - rhs[static_cast<std::size_t>(i)];
      if (slack < worst) worst = slack, p = i;
    }
    if (p < 0) break;
    const Eigen::VectorXd& np = normals[static_cast<std::size_t>(p)];
    double u_p = 0;
    // Step 2: move until p is satisfied, dropping constraints on the way.
    while (true) {
      if (++s.iterations > max_iterations) {
        s.message = "the iteration limit was reached (cycling on rounding)";
        return s;
      }
      const Eigen::VectorXd d = active.coordinates(np);
      const Eigen::VectorXd z = active.primal_direction(d);
      const Eigen::VectorXd r = active.dual_direction(d);
      // The partial (dual) step: the largest t keeping every multiplier >= 0.
      double t1 = kInfinity;
      int k = -1;
      for (int j = 0; j < active.size(); ++j)
        if (r[j] > 0 && active.multipliers()[j] / r[j] < t1)
          t1 = active.multipliers()[j] / r[j], k = j;
      // The full (primal) step: the t making p's slack 0. z'n_p = |d_2|^2,
      // zero (to rounding) when n_p depends on the active normals.
      const double zn = z.dot(np);
      const double slack = np.dot(x) - rhs[static_cast<std::size_t>(p)];
      const double t2 = zn > 1e3 * kEpsilon * d.squaredNorm() ? -slack / zn : kInfinity;
      if (t1 == kInfinity && t2 == kInfinity) {
        s.status = QpStatus::kInfeasible;
        s.message =
            "infeasible: a violated constraint depends on active ones with no multiplier "
            "to give way";
        return s;
      }
      const double t = std::min(t1, t2);
      if (t2 < kInfinity) x += t * z;
      active.multipliers() -= t * r;
      u_p += t;
      if (t2 <= t1) {
        active.add(p, d, u_p);
        is_active[static_cast<std::size_t>(p)] = 1;
        break;
      }
      is_active[static_cast<std::size_t>(active.rows()[static_cast<std::size_t>(k)])] = 0;
      active.drop(k);
    }
  }
  s.status = QpStatus::kOptimal;
  s.message = "optimal";
  s.x = x;
  s.multipliers = Eigen::VectorXd::Zero(m);
  for (int j = 0; j < active.size(); ++j) {
    const int row = active.rows()[static_cast<std::size_t>(j)];
    if (row < m)
      s.multipliers[row] =
          std::max(0.0, active.multipliers()[j]) * scale[static_cast<std::size_t>(row)];
  }
  return s;
}

}  // namespace alta::fit
