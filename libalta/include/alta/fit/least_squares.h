// rational-ls: the least-squares rational function of data,
//
//   min over a_c, b_c of  sum_i (p_c(u_i) / q_c(u_i) - y_ic)^2,  each channel c,
//
// found in three stages, each starting from the last:
//
//  1. the linearized problem min sum_i (p(u_i) - y_i q(u_i))^2, which is
//     linear in the coefficients; the zero solution is excluded by fixing
//     the denominator's constant coefficient b_0 = 1. That is a choice of
//     scale, not a restriction, for any q without a pole in the box: b_0 is
//     q's mean over the box (Legendre), its mean for the Chebyshev weight, or
//     its value at the centre (monomials), none of which can be 0 when q
//     keeps one sign. It keeps a definite linear least-squares problem
//     (rather than a smallest-eigenvector one whose answer depends on how
//     the coefficients are scaled), and it is NIST's normalization;
//  2. Sanathanan-Koerner (Loeb) reweighting: the linearized problem again,
//     each sample weighted by 1 / q_prev(u_i)^2 with q_prev from the last
//     solve, which turns its residuals into the true ones as q settles;
//  3. Levenberg-Marquardt on the true residuals p/q - y (b_0 still 1), so
//     that the result is a true least-squares optimum, not the reweighting's
//     fixed point.
//
// By default the result has no pole among the samples: q keeps one sign at
// them (see LeastSquaresOptions::keep_denominator_sign).
//
// Memory stays bounded whatever the number of samples: every stage sees the
// data only through normal equations (Gram matrices of the design [J r]),
// accumulated blockwise, a few hundred samples at a time, from basis values
// computed on the fly. The Gram matrices are equilibrated (unit diagonal)
// before they are solved: the linear stages by a truncated eigen-
// decomposition, which gives the minimum-norm solution when coefficients are
// redundant (a coordinate that does not vary, p and q with a common factor),
// the refinement by a Cholesky (LDLT) factorization of the damped system.
// The samples' blocks are summed in a fixed order over a fixed number of
// partial sums, so the result is the same, bit for bit, whatever the number
// of threads. The channels are fitted side by side, each pass over the data
// serving every channel's next step (the basis evaluated once per sample
// for all), and each channel's result is, bit for bit, the one it gets
// when fitted alone.
//
//   LeastSquaresOptions options;
//   options.numerator_terms = 100;
//   options.denominator_terms = 50;
//   LeastSquaresResult r = fit_least_squares(data, options);
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "alta/fit/rational_data.h"
#include "alta/rational/basis.h"
#include "alta/rational/rational_function.h"

namespace alta::fit {

// How the passes over the data accumulate the normal equations: from the
// products of every sample's basis values, (np + nq)^2 / 2 multiply-adds a
// sample, or from weighted moments of the basis functions up to twice the
// degree, which the bases' product formulas (phi_a phi_b as a sum of phi_c)
// turn into the same matrices with far fewer operations in few coordinates
// (3-D, np = 100, nq = 50: 1,600 instead of 11,000). The results agree to
// rounding; kAuto takes moments when they are much cheaper.
enum class GramMethod { kAuto, kProducts, kMoments };

struct LeastSquaresOptions {
  rational::Basis basis = rational::Basis::kChebyshev;
  // Sizes of p and q: a number of terms, or (when the number of terms is 0)
  // a total degree, which means terms_for_degree(dim_in, degree) terms.
  int numerator_terms = 0;
  int denominator_terms = 0;
  int numerator_degree = -1;
  int denominator_degree = -1;
  // Maps the data's box to [-1, 1] (see rational_function.h). Without it the
  // polynomials are of the raw coordinates: for checks against published
  // coefficients, at the price of conditioning.
  bool rescale_inputs = true;
  // Reweighted linear solves at most (stage 2; the first solve, stage 1,
  // counts as one), and Levenberg-Marquardt iterations at most (stage 3;
  // 0 skips the refinement).
  int reweighting_iterations = 10;
  int max_iterations = 100;
  // Refinement stops when an accepted step lowers the cost by less than
  // this fraction, or changes the coefficients by less than this fraction
  // of their norm.
  double tolerance = 1e-10;
  // Keep q of one sign at the samples (q > 0 at all of them, or q < 0:
  // p / q = -p / -q). Without it the least-squares optimum can put poles
  // among the samples (q changes sign between neighbours, and the function
  // passes through infinity there), which lowers the cost at the samples
  // and ruins the function between them. With it, a channel whose
  // refinement ends with such poles is refined again from the best point
  // without them that the stages met (the polynomial fit, q = 1, at worst),
  // rejecting every step that would give q's minority sign to a sample.
  // refine_least_squares, with it, rejects the steps that give the
  // minority sign to more samples than at its start. False is the plain
  // least-squares problem (alta-fit --allow-poles).
  bool keep_denominator_sign = true;
  int threads = 2;
  GramMethod gram_method = GramMethod::kAuto;

  // Throws UsageError naming the first bad setting.
  void validate() const;
  // The number of terms of p and q for data with dim_in coordinates.
  int numerator_count(int dim_in) const;
  int denominator_count(int dim_in) const;
};

// The one check of a size given as a number of terms (field: the name of
// the field that holds it): throws UsageError unless terms is at least 1.
void check_terms(std::string_view field, int terms);

// What a fit did. Errors are of the returned function, over every sample
// and channel: e_ic = f_c(u_i) - y_ic.
struct LeastSquaresSummary {
  std::string fitter = "rational-ls";
  std::string termination;
  bool converged = false;  // every channel's refinement met the tolerance
  int iterations = 0;      // reweighting_iterations + refinement_iterations
  int reweighting_iterations = 0;
  int refinement_iterations = 0;
  int passes = 0;  // passes over the data, each serving every channel that asked
  std::uint64_t samples = 0;
  double reweighted_rss = 0;  // sum of squares where the refinement started
  double rss = 0;             // sum over i and c of e_ic^2
  double l2 = 0;              // sqrt(mean over i of sum over c of e_ic^2)
  double linf = 0;            // max over i and c of |e_ic|
  // Of the data's intervals, if it has any: how many values f_c(u_i) lie
  // within [lower_ic, upper_ic], of samples * channels.
  std::uint64_t within_intervals = 0;
  // Sample-channel pairs where q_c(u_i) <= 0, with the most frequent sign
  // of q_c taken as its own: nonzero means a pole among the samples.
  std::uint64_t denominator_sign_changes = 0;
  double seconds = 0;
};

struct LeastSquaresResult {
  rational::RationalFunction function;
  LeastSquaresSummary summary;
};

// Fits every channel of data. Throws UsageError for bad options, DataError
// when the data has fewer samples than a channel has unknowns
// (numerator_terms + denominator_terms - 1).
LeastSquaresResult fit_least_squares(const RationalData& data, const LeastSquaresOptions& options);

// Runs the refinement only (stage 3), from function's coefficients, which
// it replaces; the basis, sizes and box are the function's, and of options
// only the iteration limit, tolerance, keep_denominator_sign and threads
// count. Each channel's
// denominator is first normalized to b_0 = 1 (a channel whose b_0 is 0 is
// refined from p = 0, q = 1). Throws DataError when function does not fit
// the data's dimensions.
LeastSquaresSummary refine_least_squares(rational::RationalFunction& function,
                                         const RationalData& data,
                                         const LeastSquaresOptions& options);

}  // namespace alta::fit
