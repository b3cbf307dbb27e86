// The eigen fitter: Eigen's Levenberg-Marquardt (MINPACK's lmder, in
// unsupported/Eigen/NonLinearOptimization), which has no bounds: the
// model's bounds are kept by a change of variables.
#pragma once

#include "alta/fit/fitter.h"

namespace alta::fit {

model::FitSummary fit_with_eigen(model::Model& model, const FitData& data,
                                 const FitOptions& options);

}  // namespace alta::fit
