// The GNU Octave / MATLAB export of a model: a function file computing the
// same function as Model::evaluate in double precision, vectorized over
// samples, from the components' translations into Octave.
#pragma once

#include <string>

#include "alta/model/model.h"

namespace alta::exporter {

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
std::string export_matlab(const model::Model& model, const MatlabOptions& options = {});

// The components export_matlab translates.
bool has_matlab_translation(const std::string& component_name);

}  // namespace alta::exporter
