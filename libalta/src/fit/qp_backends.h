// The QP backends behind solve_qp (qp.h), which has checked the sizes.
#pragma once

#include "alta/fit/qp.h"

namespace alta::fit {

QpSolution solve_qp_goldfarb_idnani(const QuadraticProgram& qp);
QpSolution solve_qp_clp(const QuadraticProgram& qp);
QpSolution solve_qp_cgal(const QuadraticProgram& qp);
QpSolution solve_qp_ipopt(const QuadraticProgram& qp);

}  // namespace alta::fit
