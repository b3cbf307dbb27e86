// The exports of rational models (Model::rational()): the same arithmetic
// as RationalFunction::evaluate and param::from_cartesian, in C++, GLSL or
// GNU Octave. export_cpp, export_glsl and export_matlab hand rational models
// here: their plan is the statements rational.cpp writes once and spells
// per language.
#pragma once

#include <string>

#include "alta/export/glsl.h"
#include "alta/export/matlab.h"
#include "alta/model/model.h"

namespace alta::exporter {

std::string rational_cpp(const model::Model& model);
std::string rational_glsl(const model::Model& model, const GlslOptions& options);
std::string rational_matlab(const model::Model& model, const MatlabOptions& options);

}  // namespace alta::exporter
