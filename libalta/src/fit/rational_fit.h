// The rational fitters behind alta-fit --fitter rational-*: data in, a
// model (model.h's rational kind) out, with what the fit did in its
// FitSummary (fitter, sizes in the termination text, L2, Linf, intervals
// checked and violated, time):
//   rational-ls        least squares (least_squares.h);
//   rational-qp        through every interval, least coefficient norm
//                      (vertical_segments.h);
//   rational-parallel  the smallest np + nq that rational-qp interpolates
//                      with, every split tried on threads;
//   rational-dca       the least maximum error (dca.h).
// An interval fitter's fit "converges" when its function interpolates
// every interval (rational-dca: when its iteration converged).
//
//   RationalFitOptions options;
//   options.fitter = "rational-ls";
//   options.least_squares.numerator_terms = 4;
//   options.least_squares.denominator_terms = 4;
//   model::Model m = fit_rational(data, options);
#pragma once

#include <string>
#include <vector>

#include "alta/fit/least_squares.h"
#include "alta/fit/rational_data.h"
#include "alta/model/model.h"

namespace alta::fit {

struct RationalFitOptions {
  std::string fitter = "rational-ls";
  // Basis, sizes (terms or total degrees), iterations, threads: every
  // rational fitter reads these.
  LeastSquaresOptions least_squares;
  // With dt >= 0, every sample's interval is made from its value with this
  // half-width (--dt, --dt-relative), replacing the data's own.
  double dt = -1;
  IntervalWidth width = IntervalWidth::kAbsolute;
  // rational-qp, rational-parallel, rational-dca: the QP or LP solver
  // (empty: the fitter's default), and c of q(u_i) >= c (negative: the
  // fitter's default, 1 for the vertical segments).
  std::string solver;
  double denominator_floor = -1;
  // rational-parallel: the range of N = np + nq it searches, instead of
  // np and nq.
  int min_total_terms = 2;
  int max_total_terms = 0;

  // Throws UsageError naming the first bad setting (an unknown fitter
  // among them).
  void validate() const;
};

// The rational fitters, by name.
std::vector<std::string> rational_fitter_names();
bool is_rational_fitter(const std::string& name);

// Fits data (which it may give intervals, see RationalFitOptions::dt).
// Throws UsageError for bad options, DataError for data they cannot fit.
model::Model fit_rational(RationalData& data, const RationalFitOptions& options);

}  // namespace alta::fit
