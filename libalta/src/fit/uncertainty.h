// The uncertainty of a fit's parameters (private): their covariance from the
// Jacobian at the optimum, into the fit's summary.
#pragma once

#include "alta/fit/fitter.h"
#include "alta/model/fit_summary.h"

namespace alta::fit {

// Fills summary's parameter_names, standard_errors and correlations for
// model at its fitted parameters, on the samples and metric of the fit:
// covariance s^2 (J^T J)^-1 over the parameters not at a bound, s^2 the sum
// of squared residuals over (residuals - those parameters). A parameter at a
// bound, or all of them when J^T J is singular to working precision (a
// parameter the data does not determine) or no degree of freedom is left,
// gets NaN.
void estimate_uncertainty(const model::Model& model, const FitData& data, const FitOptions& options,
                          model::FitSummary& summary);

}  // namespace alta::fit
