// What the C++, GLSL and Octave exports of a model share: the names they
// give its parts, its numbers as literals, and its evaluation as
// Model::evaluate performs it (the terms' sums of the factors' products per
// channel, and the shape cache), so that each printer only spells it.
#pragma once

#include <string>
#include <vector>

#include "alta/model/component.h"
#include "alta/model/model.h"

namespace alta::exporter {

// The function a GLSL or Octave export defines for a component:
// "alta_" and its name with '-' as '_' ("alta_smith_ggx").
std::string function_name(const std::string& component);

// The identifier an export gives one parameter value: "beckmann_ks_0" for
// channel 0 of beckmann.ks, "beckmann_alpha" for a shared one (channel -1);
// characters other than letters and digits become '_'.
std::string parameter_identifier(const std::string& label, const std::string& name, int channel);

// "1 channel", "3 channels".
std::string channel_count(int channels);

// How a literal spells a finite double.
enum class Digits {
  kSeventeen,  // printf's %.17g
  kShortest,   // the shortest form that reads back as the value
};
enum class Point {
  kAsIs,
  kPointOrExponent,  // ".0" appended when there is neither (C++: a double)
  kPoint,            // ".0" before any exponent when there is no point (GLSL: a float)
};
std::string literal(double v, Digits digits, Point point);

// literal(), after checking that v is finite: a DataError names the
// parameter value `what` otherwise.
std::string parameter_literal(double v, const std::string& what, Digits digits, Point point);

// One value of a parameter: one per channel, or one shared by all.
struct Value {
  std::string id;    // parameter_identifier()
  std::string what;  // "beckmann.ks[0]", "beckmann.alpha"
  double value, lower, upper;
  bool fixed;
};

// How Model::evaluate computes a factor.
enum class Evaluation {
  // Scaled by its first parameter, the others shared, and among the first
  // kMaxCachedShapes factors: its shape (the component with a scale of 1
  // and channel 0's other values) is evaluated once and multiplied by each
  // channel's scale, which rounds differently from evaluating it per channel.
  kScaledShape,
  // Every parameter shared (or none): the same in every channel.
  kOnce,
  // Evaluated with each channel's values.
  kPerChannel,
};

struct Factor {
  const model::ComponentInfo* component;
  std::string label;
  std::size_t index;  // in model order, over all terms
  Evaluation evaluation;
  std::vector<std::string> parameters;  // their names
  std::vector<Value> values;            // their values, in parameter order
  // Per channel, the identifiers of the values the component takes, in
  // parameter order.
  std::vector<std::vector<std::string>> arguments;
};

// A model without a rational function, as its exports compute it: each
// channel is the sum of the terms, in order, each the product of its
// factors, in order.
struct Plan {
  std::string expression;
  int channels = 0;
  std::vector<std::vector<Factor>> terms;
  // The distinct components, in the order of their first use.
  std::vector<const model::ComponentInfo*> components;
};

Plan plan_of(const model::Model& model);

}  // namespace alta::exporter
