// Model files: a stream holding a model frame (what alta-fit writes), or
// its JSON form (Cap'n Proto's JSON codec on the same schema, for people
// to read and write by hand: {"model": {"channels": 3, "terms": [...]}}).
#pragma once

#include <string>

#include "alta/model/model.h"

namespace alta::model {

// Reads the first model of path ("-" for stdin), in either form. Throws
// NoInputError, or DataError naming what the file is when it holds no model.
Model read_model(const std::string& path);

// Writes model on fd as a closed stream of one model frame (a Model frame,
// then Close).
void write_model(const Model& model, int fd);

// The JSON form of model.
std::string model_to_json(const Model& model);

}  // namespace alta::model
