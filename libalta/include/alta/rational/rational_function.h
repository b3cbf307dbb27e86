// A rational function of the data's coordinates, one ratio per channel:
//
//   f_c(u) = p_c(t) / q_c(t),  p_c = sum_i a_ci phi_i,  q_c = sum_j b_cj phi_j,
//
// where t_k = (2 u_k - (min_k + max_k)) / (max_k - min_k) maps the box
// [min, max] the function was fitted on to [-1, 1]^d, and phi are the first
// numerator_terms() (for p) and denominator_terms() (for q) functions of the
// basis, in basis.h's order. Mapping to [-1, 1] is what keeps the fit well
// conditioned: Legendre and Chebyshev polynomials are orthogonal there, and
// even monomials of t stay within [-1, 1]. A box of [-1, 1] per coordinate
// makes t = u, the raw coordinates.
//
// Where q_c(t) = 0 the value is what IEEE division gives, +-inf (NaN when
// p_c vanishes too): nothing is clamped or hidden, so a pole shows in the
// figures of whoever evaluates it. Outside the box the polynomials are
// extrapolated. A fit normally leaves b_c0 = 1, which fixes the ratio's
// scale (p/q and (k p)/(k q) are the same function).
#pragma once

#include <span>
#include <vector>

#include "alta/rational/basis.h"

namespace alta::rational {

class RationalFunction {
 public:
  RationalFunction() = default;
  // A function that is 0 everywhere (p = 0, q = 1). Throws DataError
  // unless the sizes are at least 1 and every box is finite with min < max.
  RationalFunction(Basis basis, int dim_in, int channels, int numerator_terms,
                   int denominator_terms, std::vector<double> input_min,
                   std::vector<double> input_max);

  Basis basis() const { return basis_; }
  int dim_in() const { return dim_in_; }
  int channels() const { return channels_; }
  int numerator_terms() const { return np_; }
  int denominator_terms() const { return nq_; }
  const std::vector<double>& input_min() const { return min_; }
  const std::vector<double>& input_max() const { return max_; }

  // Coefficients a_c (numerator_terms()) and b_c (denominator_terms()).
  std::span<double> numerator(int channel) {
    return {a_.data() + offset(channel, np_), span_size(np_)};
  }
  std::span<double> denominator(int channel) {
    return {b_.data() + offset(channel, nq_), span_size(nq_)};
  }
  std::span<const double> numerator(int channel) const {
    return {a_.data() + offset(channel, np_), span_size(np_)};
  }
  std::span<const double> denominator(int channel) const {
    return {b_.data() + offset(channel, nq_), span_size(nq_)};
  }

  // The first max(numerator_terms(), denominator_terms()) basis functions:
  // p uses the first numerator_terms() of them, q the first
  // denominator_terms().
  const BasisFunctions& basis_functions() const { return functions_; }
  // The box's centre and 2 / width per coordinate: t = (u - centre) *
  // inverse_half_width.
  const std::vector<double>& center() const { return center_; }
  const std::vector<double>& inverse_half_width() const { return inverse_half_width_; }
  // t of coordinates u, both dim_in() long.
  void to_unit_box(const double* u, double* t) const {
    for (int k = 0; k < dim_in_; ++k) t[k] = (u[k] - center_[k]) * inverse_half_width_[k];
  }

  // out[c] = f_c(u) for every channel: u holds dim_in() coordinates, out
  // channels() values. Allocates nothing after its first call in a thread.
  void evaluate(const double* u, double* out) const;
  // p_c(u) and q_c(u) for every channel, into p and q (channels() values
  // each): evaluate() is their ratio, and where q is 0 or changes sign
  // between samples the function has a pole among them.
  void evaluate_parts(const double* u, double* p, double* q) const;
  // The same for `count` samples, sample-major (inputs[i * dim_in() + k]).
  void evaluate(const double* inputs, std::size_t count, double* out) const;

  // The same function in another basis and on another box, with the same
  // numbers of terms: exact up to rounding, because the terms' set is
  // closed under lowering exponents (which an affine change of each
  // coordinate and a change of 1-D basis preserve). Rounding grows with the
  // degree and with how much the boxes differ. With a box of [-1, 1] and the
  // monomial basis, the coefficients are those of the raw coordinates.
  RationalFunction rebased(Basis basis, std::vector<double> input_min,
                           std::vector<double> input_max) const;
  // Divides each channel's coefficients by its denominator's constant
  // coefficient, b_c0, so that it becomes 1 (channels whose b_c0 is 0 are
  // left as they are).
  void normalize();

 private:
  std::size_t offset(int channel, int terms) const {
    return static_cast<std::size_t>(channel) * static_cast<std::size_t>(terms);
  }
  static std::size_t span_size(int terms) { return static_cast<std::size_t>(terms); }

  Basis basis_ = Basis::kMonomial;
  int dim_in_ = 0, channels_ = 0, np_ = 0, nq_ = 0;
  std::vector<double> min_, max_, center_, inverse_half_width_;
  std::vector<double> a_, b_;  // channel-major
  BasisFunctions functions_;
};

}  // namespace alta::rational
