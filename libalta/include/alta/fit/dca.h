// rational-dca: the rational function of least maximum error,
//
//   min over a_c, b_c of  max_i |p_c(u_i) / q_c(u_i) - y_ic|,  each channel c,
//
// by the differential correction algorithm (Cheney and Loeb; Barrodale,
// Powell and Roberts 1972), a Dinkelbach-type iteration: each step solves
// one linear program and lowers the maximum error, and the iteration
// converges to the best approximation from any start with q > 0.
//
// Start: p_0 = the midrange of the values, q_0 = 1, delta_0 its maximum
// error. Step k, given p_k / q_k with q_k(u_i) > 0 at every sample and
// delta_k = max_i |p_k(u_i) / q_k(u_i) - y_i|, solves in (a, b, z)
//
//   min z  subject to, at every sample i,
//     ( p(u_i) - y_i q(u_i) - delta_k q(u_i)) / q_k(u_i) <= z
//     (-p(u_i) + y_i q(u_i) - delta_k q(u_i)) / q_k(u_i) <= z
//     q(u_i) >= denominator_floor
//   and -1 <= b_j <= 1 for q's coefficients (the normalization: p/q is
//   unchanged by scaling both).
//
// p_k / q_k scaled to max_j |b_j| = 1 is feasible with z = 0 (when the
// scaled q_k stays above the floor at the samples), so z* <= 0;
// when z* < 0 the new p/q has |p - y q| < delta_k q at every sample, a
// smaller maximum error delta_{k+1}. Dividing by q_k (the "differential
// correction") is what makes the convergence superlinear. The iteration
// stops when delta stops decreasing by more than `tolerance` of itself,
// when z* >= -tolerance delta_k, or after max_iterations programs; the
// function kept is the one of least maximum error. Each program has np + nq
// + 1 unknowns and 3 rows per sample, solved by CLP's primal simplex (or
// exactly by CGAL's LP solver; goldfarb-idnani solves QPs only).
//
// The values y are fitted; intervals, when the data has them, are only
// counted in the summary (violated_intervals, interpolates).
#pragma once

#include "alta/fit/qp.h"
#include "alta/fit/rational_data.h"
#include "alta/fit/vertical_segments.h"
#include "alta/rational/basis.h"

namespace alta::fit {

struct DcaOptions {
  rational::Basis basis = rational::Basis::kChebyshev;
  int numerator_terms = 0;    // np >= 1
  int denominator_terms = 0;  // nq >= 1
  // q(u_i) >= denominator_floor keeps the denominator away from 0 at the
  // samples, on the scale of max |b_j| = 1.
  double denominator_floor = 1e-6;
  int max_iterations = 100;
  double tolerance = 1e-9;
  QpBackend backend = QpBackend::kClp;  // clp or cgal: linear programs

  // Throws UsageError naming the first bad setting.
  void validate() const;
};

// Fits every channel of data; summary.fitter is "rational-dca",
// summary.linf_history the maximum error over all channels after each step
// (non-increasing). Throws UsageError for bad options, DataError when the
// data has fewer samples than np + nq.
IntervalFitResult fit_dca(const RationalData& data, const DcaOptions& options);

}  // namespace alta::fit
