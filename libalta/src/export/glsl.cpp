// alta-export-glsl's shader: the translations of the model's components
// into GLSL functions of their parameters and of the geometry (glsl/*.glsl,
// see README.md), and BRDF() summing the terms' products per channel in
// the plan's order.
//
// The shader computes in single precision, where agreeing to the last bit
// with Model::evaluate is out of reach: it evaluates every factor with each
// channel's values, without the shape cache.
#include "alta/export/glsl.h"

#include <algorithm>
#include <cmath>

#include "alta/error.h"
#include "export/plan.h"
#include "export/rational.h"
#include "export/translations.h"

namespace alta::exporter {
namespace {

std::string float_literal(double v, const std::string& what) {
  return parameter_literal(v, what, Digits::kSeventeen, Point::kPoint);
}

// The component's translation; a DataError when it has none.
const Function& translation(const model::ComponentInfo& info) {
  const Function* f = Translations::glsl().component(info);
  if (!f) throw DataError("component " + in_quotes(info.name) + " has no GLSL translation");
  return *f;
}

}  // namespace

bool has_glsl_translation(const std::string& component_name) {
  return Translations::glsl().component(component_name) != nullptr;
}

std::string export_glsl(const model::Model& model, const GlslOptions& options) {
  if (model.rational()) return rational_glsl(model, options);
  const Plan plan = plan_of(model);
  if (plan.channels != 1 && plan.channels != 3)
    throw DataError("the model has " + std::to_string(plan.channels) +
                    " channels: GLSL export needs 1 (luminance) or 3 (RGB)");
  // Every registered component has a translation (the tests check it), but
  // a program linking libalta can build a Model of its own Component with
  // Model::from_terms.
  std::vector<const Function*> functions;
  for (const model::ComponentInfo* info : plan.components) functions.push_back(&translation(*info));

  std::string parameters, constants;
  std::vector<std::string> channel_sum(static_cast<std::size_t>(plan.channels));
  for (const auto& term : plan.terms) {
    std::vector<std::string> products(static_cast<std::size_t>(plan.channels));
    for (const Factor& f : term) {
      for (const Value& v : f.values) {
        if (options.explorer && !v.fixed) {
          const double span = std::max(1.0, 2.0 * std::fabs(v.value));
          const double lo = std::isfinite(v.lower) ? v.lower : v.value - span;
          const double hi = std::isfinite(v.upper) ? v.upper : v.value + span;
          parameters += "float " + v.id + " " + float_literal(lo, v.what) + " " +
                        float_literal(hi, v.what) + " " + float_literal(v.value, v.what) + "\n";
        } else {
          constants += "const float " + v.id + " = " + float_literal(v.value, v.what) + ";  // " +
                       v.what + (v.fixed ? " (fixed)" : "") + "\n";
        }
      }
      for (int c = 0; c < plan.channels; ++c) {
        std::string call = function_name(f.component->name) + "(";
        for (const auto& id : f.arguments[static_cast<std::size_t>(c)]) call += id + ", ";
        call += "g)";
        auto& prod = products[static_cast<std::size_t>(c)];
        prod += (prod.empty() ? "" : " * ") + call;
      }
    }
    for (int c = 0; c < plan.channels; ++c) {
      auto& sum = channel_sum[static_cast<std::size_t>(c)];
      sum += (sum.empty() ? "" : "\n      + ") + products[static_cast<std::size_t>(c)];
    }
  }

  std::string shader = "// alta-export-glsl: the model '" + plan.expression + "' (" +
                       channel_count(plan.channels) + "), without the N.L factor.\n";
  shader += Translations::glsl().preamble();
  if (!constants.empty()) shader += "\n" + constants;
  shader += "\n";
  for (const Function* h : Translations::glsl().helpers_called_by(functions))
    shader += h->text() + "\n";
  for (const Function* f : functions) shader += f->text() + "\n";
  shader +=
      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
      "  AltaGeometry g = alta_geometry(vec3(dot(V, X), dot(V, Y), dot(V, N)),\n"
      "                                 vec3(dot(L, X), dot(L, Y), dot(L, N)));\n";
  for (int c = 0; c < plan.channels; ++c)
    shader +=
        "  float c" + std::to_string(c) + " = " + channel_sum[static_cast<std::size_t>(c)] + ";\n";
  shader += plan.channels == 3 ? "  return vec3(c0, c1, c2);\n" : "  return vec3(c0);\n";
  shader += "}\n";
  if (!options.explorer) return shader;
  return "analytic\n\n::begin parameters\n" + parameters + "::end parameters\n\n::begin shader\n" +
         shader + "::end shader\n";
}

}  // namespace alta::exporter
