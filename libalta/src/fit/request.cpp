#include "alta/fit/request.h"

#include <algorithm>
#include <cctype>
#include <numbers>
#include <utility>

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "fit/request_options.h"

namespace alta::fit {
namespace {

// The fields that only one family of fitters reads, each with whether the
// request sets it, in the order they are checked.
std::vector<std::pair<const char*, bool>> analytic_only(const FitRequest& r) {
  return {{"model", r.model.has_value()},
          {"algorithm", r.algorithm.has_value()},
          {"multistart", r.multistart.has_value()},
          {"no_global", r.no_global.has_value()},
          {"init", r.init.has_value()},
          {"metric", r.metric.has_value()},
          {"loss", r.loss.has_value()},
          {"loss_scale", r.loss_scale.has_value()},
          {"weights", r.weights.has_value()},
          {"max_theta", r.max_theta.has_value()},
          {"fix", !r.fix.empty()},
          {"shared", !r.shared.empty()},
          {"per_channel", !r.per_channel.empty()}};
}

std::vector<std::pair<const char*, bool>> rational_only(const FitRequest& r) {
  return {{"numerator_terms", r.numerator_terms.has_value()},
          {"denominator_terms", r.denominator_terms.has_value()},
          {"numerator_degree", r.numerator_degree.has_value()},
          {"denominator_degree", r.denominator_degree.has_value()},
          {"basis", r.basis.has_value()},
          {"raw_coordinates", r.raw_coordinates.has_value()},
          {"dt", r.dt.has_value()},
          {"dt_relative", r.dt_relative.has_value()},
          {"solver", r.solver.has_value()},
          {"denominator_floor", r.denominator_floor.has_value()},
          {"min_total_terms", r.min_total_terms.has_value()},
          {"max_total_terms", r.max_total_terms.has_value()},
          {"allow_poles", r.allow_poles.has_value()}};
}

std::string lower_case(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// What the rational fitters' own options cannot tell: which fields were
// set, not only their values.
void validate_rational(const FitRequest& r) {
  for (const auto& [name, value] : {std::pair{"numerator_terms", r.numerator_terms},
                                    std::pair{"denominator_terms", r.denominator_terms}})
    if (value) check_terms(name, *value);
  if (r.dt && r.dt_relative)
    throw UsageError("give " + field("dt") + " or " + field("dt_relative") + ", not both");
  for (const auto& [name, value] : {std::pair{"dt", r.dt}, std::pair{"dt_relative", r.dt_relative}})
    if (value && !(*value >= 0))
      throw UsageError(field(name) + " must be a non-negative half-width");
  const std::string fitter = lower_case(r.fitter.value_or(""));
  const bool parallel = fitter == "rational-parallel";
  for (const auto& [name, value] : {std::pair{"numerator_terms", r.numerator_terms},
                                    std::pair{"denominator_terms", r.denominator_terms},
                                    std::pair{"numerator_degree", r.numerator_degree},
                                    std::pair{"denominator_degree", r.denominator_degree}})
    if (parallel && value)
      throw UsageError(field(name) +
                       " does not apply to rational-parallel, which searches the sizes: give " +
                       field("min_total_terms") + " and " + field("max_total_terms"));
  for (const auto& [name, value] : {std::pair{"min_total_terms", r.min_total_terms},
                                    std::pair{"max_total_terms", r.max_total_terms}})
    if (!parallel && value) throw UsageError(field(name) + " applies to rational-parallel only");
  if (r.allow_poles.value_or(false) && fitter != "rational-ls")
    throw UsageError(field("allow_poles") +
                     " applies to rational-ls only: the interval fitters keep q >= " +
                     field("denominator_floor") + " at the samples");
}

}  // namespace

std::vector<std::string> known_fitters() {
  auto names = fitter_names();
  for (auto& n : rational_fitter_names()) names.push_back(std::move(n));
  return names;
}

bool FitRequest::rational() const { return is_rational_fitter(fitter.value_or("ceres")); }

void FitRequest::validate() const {
  const bool is_rational = rational();
  for (const auto& [name, set] : is_rational ? analytic_only(*this) : rational_only(*this))
    if (set)
      throw UsageError(field(name) +
                       (is_rational ? " applies to the analytic fitters, not to "
                                    : " applies to the rational fitters, not to ") +
                       fitter.value_or(""));
  if (is_rational) {
    const auto options = rational_options(*this);  // parses the basis
    validate_rational(*this);
    options.validate();
    return;
  }
  parse_metric(metric.value_or("l2"));
  parse_weights(weights.value_or("metric"));
  const Loss::Kind loss_kind = parse_loss(loss.value_or("squared"));
  if (loss_kind != Loss::Kind::kSquared && !loss_scale)
    throw UsageError(field("loss") + " " + *loss + " needs " + field("loss_scale") +
                     " S: the size of a residual (in the metric's units) beyond which it counts "
                     "less");
  if (loss_kind == Loss::Kind::kSquared && loss_scale)
    throw UsageError(field("loss_scale") + " is for " + field("loss") + " huber or cauchy");
  if (max_theta && !(*max_theta > 0 && *max_theta <= 90))
    throw UsageError(field("max_theta") + " must be in (0, 90] degrees, not " +
                     io::format_double(*max_theta));
  analytic_options(*this).validate();
  if (model.value_or("").empty() && init.value_or("").empty())
    throw UsageError(field("model") + " EXPR is required (or " + field("init") +
                     " MODEL to refit a model)");
}

FitOptions analytic_options(const FitRequest& r) {
  FitOptions o;
  o.fitter = r.fitter.value_or("ceres");
  o.algorithm = r.algorithm.value_or("");
  if (r.multistart) o.multistart = *r.multistart;
  o.global = !r.no_global.value_or(false);
  o.metric = parse_metric(r.metric.value_or("l2"));
  o.loss.kind = parse_loss(r.loss.value_or("squared"));
  if (r.loss_scale) o.loss.scale = *r.loss_scale;
  o.weights = parse_weights(r.weights.value_or("metric"));
  if (r.max_theta) o.max_theta = *r.max_theta * std::numbers::pi / 180;
  if (r.max_iterations) o.max_iterations = *r.max_iterations;
  o.threads = r.threads;
  return o;
}

RationalFitOptions rational_options(const FitRequest& r) {
  RationalFitOptions o;
  o.fitter = lower_case(r.fitter.value_or(""));
  auto& ls = o.least_squares;
  ls.basis = rational::parse_basis(r.basis.value_or("chebyshev"));
  ls.rescale_inputs = !r.raw_coordinates.value_or(false);
  if (r.max_iterations) ls.max_iterations = *r.max_iterations;
  ls.threads = r.threads;
  ls.numerator_terms = r.numerator_terms.value_or(0);
  ls.denominator_terms = r.denominator_terms.value_or(0);
  ls.numerator_degree = r.numerator_degree.value_or(-1);
  ls.denominator_degree = r.denominator_degree.value_or(-1);
  ls.keep_denominator_sign = !r.allow_poles.value_or(false);
  if (r.dt_relative) {
    o.dt = *r.dt_relative;
    o.width = IntervalWidth::kRelative;
  } else if (r.dt) {
    o.dt = *r.dt;
  }
  o.solver = r.solver.value_or("");
  o.denominator_floor = r.denominator_floor.value_or(-1);
  o.min_total_terms = r.min_total_terms.value_or(2);
  o.max_total_terms = r.max_total_terms.value_or(0);
  return o;
}

}  // namespace alta::fit
