// The nlopt fitter: any of NLopt's algorithms, by name, minimizing the sum
// of squared residuals with its exact gradient 2 J^T r (from Jets, over
// options.threads threads) within the model's bounds.
#pragma once

#include <string>

#include "alta/fit/fitter.h"

namespace alta::fit {

// Throws UsageError unless name (case-insensitive, NLOPT_ prefix optional)
// is an algorithm this NLopt offers; empty is the default, LD_LBFGS.
void check_nlopt_algorithm(const std::string& name);

model::FitSummary fit_with_nlopt(model::Model& model, const FitData& data,
                                 const FitOptions& options);

}  // namespace alta::fit
