// The C++ export of a model: a self-contained header that computes the same
// function as Model::evaluate, with the model's parameter values baked in.
// It embeds the components' own template code (their headers, captured at
// build time), so it evaluates exactly what libalta does.
#pragma once

#include <string>

#include "alta/model/model.h"

namespace alta::exporter {

// A self-contained C++17 header (only <cmath> and <array>) defining
//   namespace alta_export {
//   std::array<double, C> brdf(const double V[3], const double L[3]);
//   }
// for V and L in the model's frame (normal +z, tangent +x).
std::string export_cpp(const model::Model& model);

}  // namespace alta::exporter
