// ALTA's data files, text and binary.
//
// Text: '#KEY value' header lines (optionally between #ALTA_BEGIN_HEADER and
// #ALTA_END_HEADER), then one sample per line: inputs, values, and with
// '#VS 1' a half-width per channel or with '#VS 2' a lower and an upper
// bound per channel. Binary: the same header with '#FORMAT binary', then
// '#SAMPLE_COUNT' rows of inputs and values as IEEE-754 doubles. Header keys
// alta does not interpret are kept, in order, as metadata and written back;
// '#HISTORY' lines carry the stream's history. See format/SPEC.md.
#pragma once

#include <string>

#include "alta/stream/sink.h"

namespace alta::io {

// Reads one dataset of ALTA text or binary data (told apart by
// '#FORMAT binary') from path ("-" for stdin) into sink. Throws DataError
// naming the line and the fix for anything malformed: no #DIM, a row with
// too few or too many numbers, a number that is not finite, bounds with
// lower > upper, an unknown #PARAM_IN.
void read_alta_data(const std::string& path, stream::SampleSink& sink);

}  // namespace alta::io
