// Code exports of a model: source text in another language that computes
// the same function as Model::evaluate, with the model's parameter values
// baked in (C++) or declared as adjustable parameters (BRDF Explorer).
//
// The C++ export embeds the components' own template code (their headers,
// captured at build time), so it evaluates exactly what libalta does; the
// GLSL export translates each component by hand, and names the component
// it cannot translate.
#pragma once

#include <string>

#include "alta/model/model.h"

namespace alta::model {

// A self-contained C++17 header (only <cmath> and <array>) defining
//   namespace alta_export {
//   std::array<double, C> brdf(const double V[3], const double L[3]);
//   }
// for V and L in the model's frame (normal +z, tangent +x).
std::string export_cpp(const Model& model);

struct GlslOptions {
  // A BRDF Explorer .brdf file: the free parameters become its adjustable
  // parameters (uniforms of the shader).
  bool explorer = false;
};

// The GLSL function vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y), without
// the N.L factor. Throws DataError naming a component without a GLSL
// translation, or a model with neither 1 nor 3 channels.
std::string export_glsl(const Model& model, const GlslOptions& options = {});

// The identifier an export gives one parameter value: "beckmann_ks_0" for
// channel 0 of beckmann.ks, "beckmann_alpha" for a shared one (channel -1);
// characters other than letters, digits and '_' become '_'.
std::string parameter_identifier(const std::string& label, const std::string& name, int channel);

// The components export_glsl translates.
bool has_glsl_translation(const std::string& component_name);

}  // namespace alta::model

namespace alta::model {

struct MatlabOptions {
  // The function's name; GNU Octave and MATLAB find a function in the file
  // of its name, NAME.m.
  std::string name = "alta_brdf";

  // Throws UsageError when name is not an identifier (a letter, then
  // letters, digits or '_', at most 63 characters), is a keyword, or is the
  // name of a function the file defines for itself.
  void validate() const;
};

// A GNU Octave / MATLAB function file defining
//   function rho = NAME(V, L)
// for V and L N-by-3 matrices whose rows are directions in the model's
// frame (normal +z, tangent +x); rho is N-by-C, one column per channel,
// computed with element-wise operations over the rows. The parameter
// values are baked in, in their shortest round-trip form. Throws DataError
// naming a component without a translation, or a value that is not finite.
std::string export_matlab(const Model& model, const MatlabOptions& options = {});

// The components export_matlab translates.
bool has_matlab_translation(const std::string& component_name);

}  // namespace alta::model
