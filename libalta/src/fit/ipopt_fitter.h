// The ipopt fitter: Ipopt's interior-point method on the sum of squared
// residuals, with the exact gradient 2 J^T r, a limited-memory (L-BFGS)
// Hessian and the model's bounds.
#pragma once

#include "alta/fit/fitter.h"

namespace alta::fit {

model::FitSummary fit_with_ipopt(model::Model& model, const FitData& data,
                                 const FitOptions& options);

}  // namespace alta::fit
