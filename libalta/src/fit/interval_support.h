// What the interval fitters (rational-qp, rational-parallel, rational-dca)
// share: the basis values of every sample, computed once per fit, and the
// summary's figures of a finished function.
#pragma once

#include <Eigen/Dense>
#include <cstddef>

#include "alta/fit/rational_data.h"
#include "alta/fit/vertical_segments.h"
#include "alta/rational/rational_function.h"

namespace alta::fit {

// phi_j(t_i), j < terms, for every sample i, with t_i the sample's
// coordinates mapped to the unit box of function_for_data. The
// bases are nested (basis.h), so p uses the first np columns and q the
// first nq, whatever the split.
class BasisTable {
 public:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  BasisTable(const RationalData& data, rational::Basis basis, int terms);

  std::size_t count() const { return static_cast<std::size_t>(phi_.rows()); }
  int terms() const { return static_cast<int>(phi_.cols()); }
  auto row(std::size_t i) const { return phi_.row(static_cast<Eigen::Index>(i)); }
  auto unit_coordinates(std::size_t i) const { return t_.row(static_cast<Eigen::Index>(i)); }
  // p or q at every sample, from its coefficients.
  Eigen::VectorXd numerators(const Eigen::VectorXd& a) const { return phi_.leftCols(a.size()) * a; }
  Eigen::VectorXd denominators(const Eigen::VectorXd& b) const {
    return phi_.leftCols(b.size()) * b;
  }

 private:
  RowMatrix phi_, t_;
};

// Throws UsageError unless np and nq are at least 1 (the interval fitters'
// options' validate()).
void check_term_counts(int numerator_terms, int denominator_terms);

// Fills the summary's sizes, samples, l2, linf, violated_intervals and
// interpolates from function's values at data's samples, by
// RationalFunction::evaluate.
void measure_interval_fit(const rational::RationalFunction& function, const RationalData& data,
                          IntervalFitSummary& summary);

}  // namespace alta::fit
