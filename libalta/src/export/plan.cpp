#include "export/plan.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "alta/error.h"
#include "alta/io/number_format.h"

namespace alta::exporter {

std::string function_name(const std::string& component) {
  std::string s = "alta_" + component;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

std::string parameter_identifier(const std::string& label, const std::string& name, int channel) {
  std::string s = label + "_" + name;
  if (channel >= 0) s += "_" + std::to_string(channel);
  for (char& c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) c = '_';
  return s;
}

std::string channel_count(int channels) {
  return std::to_string(channels) + (channels == 1 ? " channel" : " channels");
}

std::string literal(double v, Digits digits, Point point) {
  std::string s;
  if (digits == Digits::kShortest) {
    s = io::format_double(v);
  } else {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    s = buf;
  }
  switch (point) {
    case Point::kAsIs:
      break;
    case Point::kPointOrExponent:
      if (s.find_first_of(".e") == std::string::npos) s += ".0";
      break;
    case Point::kPoint:
      if (s.find('.') == std::string::npos) {
        const std::size_t e = s.find('e');
        s.insert(e == std::string::npos ? s.size() : e, ".0");
      }
      break;
  }
  return s;
}

std::string parameter_literal(double v, const std::string& what, Digits digits, Point point) {
  if (!std::isfinite(v))
    throw DataError("parameter " + in_quotes(what) + " is not finite: it cannot be exported");
  return literal(v, digits, point);
}

Plan plan_of(const model::Model& model) {
  Plan plan;
  plan.expression = model.expression();
  plan.channels = model.channels();
  std::set<std::string> seen;
  std::size_t index = 0;
  for (const auto& term : model.terms()) {
    auto& factors = plan.terms.emplace_back();
    for (const auto& inst : term.factors) {
      const model::ComponentInfo& info = inst.component->info();
      if (seen.insert(info.name).second) plan.components.push_back(&info);
      Factor factor{&info, inst.label, index++, Evaluation::kPerChannel, {}, {}, {}};
      factor.arguments.resize(static_cast<std::size_t>(plan.channels));
      bool all_shared = true;
      for (std::size_t k = 0; k < inst.parameters.size(); ++k) {
        const model::Parameter& p = inst.parameters[k];
        factor.parameters.push_back(p.name);
        all_shared &= p.shared();
        for (std::size_t v = 0; v < p.values.size(); ++v) {
          const int channel = p.shared() ? -1 : static_cast<int>(v);
          factor.values.push_back(
              {parameter_identifier(inst.label, p.name, channel),
               inst.label + "." + p.name + (channel >= 0 ? "[" + std::to_string(v) + "]" : ""),
               p.values[v], p.lower, p.upper, p.fixed});
        }
        for (int c = 0; c < plan.channels; ++c)
          factor.arguments[static_cast<std::size_t>(c)].push_back(
              parameter_identifier(inst.label, p.name, p.shared() ? -1 : c));
      }
      if (model.caches_shape(factor.index))
        factor.evaluation = Evaluation::kScaledShape;
      else if (all_shared)
        factor.evaluation = Evaluation::kOnce;
      factors.push_back(std::move(factor));
    }
  }
  return plan;
}

}  // namespace alta::exporter
