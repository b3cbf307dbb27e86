// ALTA's function files ("#ALTA FUNC HEADER" ... "#FUNC nonlinear_function_*"
// blocks), read as models so that ALTA users can bring their fits.
#pragma once

#include "alta/model/model.h"
#include "io/input_file.h"

namespace alta::model {

// Reads an ALTA function file from in, from its first line. Throws
// DataError for a block of a function alta has no component for, naming it.
Model read_alta_function(io::InputFile& in);

}  // namespace alta::model
