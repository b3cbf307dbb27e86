// A FitRequest as the settings of the fitters that carry it out.
#pragma once

#include "alta/fit/fitter.h"
#include "alta/fit/request.h"
#include "fit/rational_fit.h"

namespace alta::fit {

// For an analytic request; max_theta in radians, no progress callback.
FitOptions analytic_options(const FitRequest& request);
// For a rational request; the fitter's name in lower case.
RationalFitOptions rational_options(const FitRequest& request);

}  // namespace alta::fit
