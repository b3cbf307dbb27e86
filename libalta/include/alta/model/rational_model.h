// A model that is a rational function p/q of a parametrization's
// coordinates (rational/rational_function.h), in place of analytic terms.
#pragma once

#include "alta/param/parametrization.h"
#include "alta/rational/rational_function.h"

namespace alta::model {

struct RationalModel {
  param::Parametrization parametrization = param::Parametrization::kUnknownInput;
  rational::RationalFunction function;
};

}  // namespace alta::model
