// ALTA's function files ("#ALTA FUNC HEADER" ... "#FUNC nonlinear_function_*"
// blocks), read as models so that ALTA users can bring their fits.
#pragma once

#include <string>

#include "alta/model/model.h"

namespace alta::model {

// Reads the ALTA function file at path. Throws DataError for a block of a
// function alta has no component for, naming it.
Model read_alta_function(const std::string& path);

}  // namespace alta::model
