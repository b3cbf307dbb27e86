// What a user is told of a fit: the summary lines (alta-fit -v), the
// progress line, and the warnings and verdict once the model is written.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "alta/fit/fitter.h"
#include "alta/model/fit_summary.h"
#include "alta/model/model.h"

namespace alta::fit {

using model::FitSummary;

// "fitter ceres, metric l2, 1000 samples: cost 3.2 -> 0.1 in 12 iterations,
// 0.05 s; <termination>", then the errors where measured ("L2 ..., Linf
// ..."), then one line per free parameter ("  beckmann.alpha = 0.12").
std::vector<std::string> report(const model::Model& model);

// Where the fitted model reflects more light than it receives (its
// directional albedo above 1 at an incidence of 0, 10, ..., 80 degrees, by
// more than the quadrature's error estimate), a line each; none for a model
// that cannot be evaluated from directions. alta-fit -v warns of them.
std::vector<std::string> energy_warnings(const model::Model& model);

// A FitHooks::progress that shows "start 2/4, iteration 12, cost 0.0352,
// 1.2 s" (without "start" for one) through show: whenever a start begins,
// and otherwise only when due() says a redraw is due, so that the text is
// not built for every iteration.
std::function<void(const FitProgress&)> progress_line(std::function<bool()> due,
                                                      std::function<void(const std::string&)> show);

// Passes the fitter's warnings to warn; then, for a fit that did not
// converge, warns, or with require_convergence throws the Error of
// ExitCode::kNegativeAnswer.
void conclude(const FitSummary& summary, bool require_convergence,
              const std::function<void(const std::string&)>& warn);

}  // namespace alta::fit
