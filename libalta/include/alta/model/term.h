// The parts of a model of analytic terms: a term is a lobe times factors,
// each an instance of a registered component with its named parameters,
// one value per channel or one shared by every channel.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "alta/model/component.h"

namespace alta::model {

struct Parameter {
  std::string name;
  std::vector<double> values;  // one (shared) or one per channel
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool fixed = false;
  bool shared() const { return values.size() == 1; }
};

struct ComponentInstance {
  const Component* component = nullptr;
  std::string label;  // "beckmann", or "beckmann_2" for a second one
  std::vector<Parameter> parameters;
};

struct Term {
  std::vector<ComponentInstance> factors;  // the lobe first, then its factors
};

}  // namespace alta::model
