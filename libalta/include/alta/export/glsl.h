// The GLSL export of a model: a shader function computing the same function
// as Model::evaluate in single precision, from the components' translations
// into GLSL, with the parameter values as constants or, in a BRDF Explorer
// file, as its adjustable parameters.
#pragma once

#include <string>

#include "alta/model/model.h"

namespace alta::exporter {

struct GlslOptions {
  // A BRDF Explorer .brdf file: the free parameters become its adjustable
  // parameters (uniforms of the shader).
  bool explorer = false;
};

// The GLSL function vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y), without
// the N.L factor. Throws DataError naming a component without a GLSL
// translation, or a model with neither 1 nor 3 channels.
std::string export_glsl(const model::Model& model, const GlslOptions& options = {});

// The components export_glsl translates.
bool has_glsl_translation(const std::string& component_name);

}  // namespace alta::exporter
