// The ceres fitter: Ceres Solver's Levenberg-Marquardt with parameter
// bounds, evaluated on two threads.
#pragma once

#include "alta/fit/fitter.h"

namespace alta::fit {

model::FitSummary fit_with_ceres(model::Model& model, const FitData& data,
                                 const FitOptions& options);

}  // namespace alta::fit
