// solve_qp on Ipopt, the COIN-OR interior-point solver, as a nonlinear
// program that happens to be a QP: f(x) = 1/2 x^T H x + g^T x, the rows as
// constraints g(x) = A x in [b, +inf), the variable bounds as Ipopt's. The
// Hessian is H itself, constant, and the Jacobian A, constant: Ipopt is
// told so and evaluates each once.
//
// Debian 12's Ipopt is 3.11.9 with MUMPS 5.5 (sequential, libmumps-seq) as
// its only linear solver, which is not thread-safe: every solve runs in a
// util::IpoptSession, which holds the process-wide Ipopt lock
// (util/ipopt_session.h), so rational-parallel's threads take turns for
// theirs.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fit/qp_backends.h"
#include "util/ipopt_session.h"

namespace alta::fit {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt reads bounds at or beyond +-1e19 (nlp_lower_bound_inf,
// nlp_upper_bound_inf, set to it below) as none.
constexpr double kIpoptInfinity = 1e19;

double bound_or_infinite(const Eigen::VectorXd& bounds, Eigen::Index j, double infinite) {
  if (bounds.size() == 0 || !std::isfinite(bounds[j])) return infinite;
  return std::clamp(bounds[j], -kIpoptInfinity, kIpoptInfinity);
}

// A sparse matrix as Ipopt's triplets (row, column, value).
struct Triplets {
  std::vector<Index> rows, cols;
  std::vector<Number> values;
  void add(Eigen::Index i, Eigen::Index j, double v) {
    rows.push_back(static_cast<Index>(i));
    cols.push_back(static_cast<Index>(j));
    values.push_back(v);
  }
  Index size() const { return static_cast<Index>(values.size()); }
};

class QpNlp final : public Ipopt::TNLP {
 public:
  explicit QpNlp(const QuadraticProgram& qp) : qp_(qp) {
    // The rows of the fitters' programs are dense but for the numerator's
    // zeros in q >= floor: only nonzeros are passed.
    for (Eigen::Index i = 0; i < qp.constraints.rows(); ++i)
      for (Eigen::Index j = 0; j < qp.constraints.cols(); ++j)
        if (qp.constraints(i, j) != 0) jacobian_.add(i, j, qp.constraints(i, j));
    // Ipopt takes the Lagrangian's Hessian as its lower triangle.
    for (Eigen::Index i = 0; i < qp.hessian.rows(); ++i)
      for (Eigen::Index j = 0; j <= i; ++j)
        if (qp.hessian(i, j) != 0) hessian_.add(i, j, qp.hessian(i, j));
  }

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_.variables();
    m = qp_.rows();
    nnz_jac_g = jacobian_.size();
    nnz_h_lag = hessian_.size();
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = bound_or_infinite(qp_.variable_lower, j, -kIpoptInfinity);
      x_u[j] = bound_or_infinite(qp_.variable_upper, j, kIpoptInfinity);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = std::clamp(qp_.lower_bounds[i], -kIpoptInfinity, kIpoptInfinity);
      g_u[i] = kIpoptInfinity;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    // The origin; Ipopt moves it inside the variable bounds itself.
    for (Index j = 0; j < n; ++j) x[j] = 0;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    f = qp_.gradient.dot(v);
    if (qp_.hessian.size() != 0) f += 0.5 * v.dot(qp_.hessian * v);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::Map<Eigen::VectorXd> out(grad, n);
    out = qp_.gradient;
    if (qp_.hessian.size() != 0) out.noalias() += qp_.hessian * v;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m).noalias() =
        qp_.constraints * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index nele_jac, Index* i_row, Index* j_col,
                  Number* values) override {
    copy(jacobian_, nele_jac, i_row, j_col, values, 1);
    return true;
  }
  // The constraints are linear: the Lagrangian's Hessian is the
  // objective's, obj_factor H, whatever the multipliers.
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool,
              Index nele_hess, Index* i_row, Index* j_col, Number* values) override {
    copy(hessian_, nele_hess, i_row, j_col, values, obj_factor);
    return true;
  }
  bool get_constraints_linearity(Index m, LinearityType* types) override {
    for (Index i = 0; i < m; ++i) types[i] = LINEAR;
    return true;
  }
  // The point and the rows' multipliers; the status is OptimizeTNLP's.
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

 private:
  // The structure when values is null (Ipopt's first call), else the values
  // times factor.
  static void copy(const Triplets& t, Index count, Index* rows, Index* cols, Number* values,
                   double factor) {
    const std::size_t k = static_cast<std::size_t>(std::min(count, t.size()));
    if (values == nullptr) {
      std::copy_n(t.rows.begin(), k, rows);
      std::copy_n(t.cols.begin(), k, cols);
    } else {
      for (std::size_t i = 0; i < k; ++i) values[i] = factor * t.values[i];
    }
  }

  const QuadraticProgram& qp_;
  Triplets jacobian_, hessian_;
  Eigen::VectorXd x_, lambda_;
};

std::string describe(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "optimal";
    case Ipopt::Solved_To_Acceptable_Level:
      return "stopped at an acceptable point, not at the tolerance";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible (converged to a point of least infeasibility)";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "the search direction became too small";
    case Ipopt::Diverging_Iterates:
      return "the iterates diverge (unbounded)";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "reached the iteration limit";
    case Ipopt::Restoration_Failed:
      return "the restoration phase failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in the step computation";
    case Ipopt::Invalid_Number_Detected:
      return "a value of the program is not finite";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "too few degrees of freedom";
    case Ipopt::Insufficient_Memory:
      return "out of memory";
    default:
      return "failed (Ipopt status " + std::to_string(static_cast<int>(status)) + ")";
  }
}

}  // namespace

QpSolution solve_qp_ipopt(const QuadraticProgram& qp) {
  QpSolution s;
  const Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(qp);
  util::IpoptSession session;
  auto o = session.options();
  o->SetNumericValue("nlp_lower_bound_inf", -kIpoptInfinity);
  o->SetNumericValue("nlp_upper_bound_inf", kIpoptInfinity);
  o->SetStringValue("hessian_constant", "yes");
  o->SetStringValue("jac_c_constant", "yes");
  o->SetStringValue("jac_d_constant", "yes");
  // The constraints as given: Ipopt would otherwise widen every bound by
  // 1e-8 relative (bound_relax_factor), and its optimum break them by that.
  o->SetNumericValue("bound_relax_factor", 0);
  // 1e-10 costs 2 more iterations than 1e-8 on the fitters' programs and
  // gives the exact solvers' points to 1e-9; at 1e-12 Ipopt stops at
  // "acceptable" points instead.
  o->SetNumericValue("tol", 1e-10);
  // The adaptive barrier parameter (its quality-function oracle) keeps the
  // filter line search and its restoration phase, which is how Ipopt
  // finds a program infeasible. On Kirby2's three programs at np = nq = 4
  // it takes 85 iterations, the default monotone one 263. Mehrotra's
  // predictor-corrector (mehrotra_algorithm), Ipopt's advice for convex
  // QPs, takes 62, but it drops the line search and with it the
  // restoration phase: it never declares a program infeasible, and runs to
  // the iteration limit instead (3000 iterations, 1.7 s, on two variables
  // and two contradictory rows), while most of rational-parallel's programs
  // are infeasible.
  o->SetStringValue("mu_strategy", "adaptive");
  // MUMPS' work space is its estimate plus 1000% by default: allocating
  // and freeing that for every small program cost 15-20% of the time.
  o->SetIntegerValue("mumps_mem_percent", 10);
  if (!session.initialize()) {
    s.message = "Ipopt could not be initialized";
    return s;
  }
  Ipopt::IpoptApplication& app = session.app();
  const Ipopt::ApplicationReturnStatus status =
      app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
  if (Ipopt::IsValid(app.Statistics())) s.iterations = app.Statistics()->IterationCount();
  s.message = describe(status);
  switch (status) {
    case Ipopt::Solve_Succeeded:
      s.status = QpStatus::kOptimal;
      break;
    // Ipopt says "locally infeasible": its restoration phase converged to
    // a least violation that is not zero. The rows are linear, so the
    // violation is convex and that least violation the global one, to
    // Ipopt's tolerances (a finding, not an exact proof like CGAL's).
    case Ipopt::Infeasible_Problem_Detected:
      s.status = QpStatus::kInfeasible;
      return s;
    // The iterates grow beyond 1e20 (diverging_iterates_tol): on a convex
    // program, along a feasible direction of descent without end.
    case Ipopt::Diverging_Iterates:
      s.status = QpStatus::kUnbounded;
      return s;
    default:
      s.status = QpStatus::kFailed;
      return s;
  }
  s.x = nlp->x();
  // Ipopt's Lagrangian is f + g^T lambda, so a row held at its lower bound
  // has lambda <= 0: ours is its opposite.
  s.multipliers = -nlp->lambda();
  return s;
}

}  // namespace alta::fit
