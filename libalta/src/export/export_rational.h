// The exports of rational models (Model::rational()): the same arithmetic
// as RationalFunction::evaluate and param::from_cartesian, in C++, GLSL or
// GNU Octave. export_cpp, export_glsl and export_matlab hand rational models
// here.
#pragma once

#include <string>

#include "alta/export/export.h"
#include "alta/model/model.h"

namespace alta::model {

std::string export_rational_cpp(const Model& model);
std::string export_rational_glsl(const Model& model, const GlslOptions& options);
std::string export_rational_matlab(const Model& model, const MatlabOptions& options);

}  // namespace alta::model
