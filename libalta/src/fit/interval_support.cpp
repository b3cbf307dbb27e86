#include "fit/interval_support.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "alta/error.h"
#include "alta/stats/residuals.h"

namespace alta::fit {

BasisTable::BasisTable(const RationalData& data, rational::Basis basis, int terms) {
  const rational::RationalFunction frame = function_for_data(data, basis, terms, terms);
  const rational::BasisFunctions& functions = frame.basis_functions();
  const auto n = static_cast<Eigen::Index>(data.count());
  phi_.resize(n, terms);
  t_.resize(n, data.dim_in());
  std::vector<double> workspace(functions.workspace_size());
  for (Eigen::Index i = 0; i < n; ++i) {
    frame.to_unit_box(data.input(static_cast<std::size_t>(i)), t_.row(i).data());
    functions.evaluate(t_.row(i).data(), phi_.row(i).data(), workspace.data());
  }
}

void measure_interval_fit(const rational::RationalFunction& f, const RationalData& data,
                          IntervalFitSummary& s) {
  s.numerator_terms = f.numerator_terms();
  s.denominator_terms = f.denominator_terms();
  s.samples = data.count();
  std::vector<double> out(static_cast<std::size_t>(f.channels()));
  stats::Residuals residuals(f.channels());
  for (std::size_t i = 0; i < data.count(); ++i) {
    f.evaluate(data.input(i), out.data());
    if (data.has_intervals())
      residuals.add(out.data(), data.value(i), data.lower(i), data.upper(i));
    else
      residuals.add(out.data(), data.value(i));
  }
  s.l2 = residuals.l2();
  s.linf = residuals.linf();
  s.violated_intervals = residuals.intervals_violated();
  s.interpolates = data.has_intervals() && s.violated_intervals == 0;
}

void check_term_counts(int numerator_terms, int denominator_terms) {
  if (numerator_terms < 1)
    throw UsageError("the numerator needs at least 1 term (np), not " +
                     std::to_string(numerator_terms));
  if (denominator_terms < 1)
    throw UsageError("the denominator needs at least 1 term (nq), not " +
                     std::to_string(denominator_terms));
}

}  // namespace alta::fit
