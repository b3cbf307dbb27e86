// Where a model's values live (output kind, units) and where it came from
// (the history and metadata of the data it was fitted to), carried into
// the streams it is evaluated to.
#pragma once

#include <string>
#include <vector>

#include "alta/param/output.h"
#include "alta/stream/header.h"

namespace alta::model {

struct ModelOrigin {
  param::OutputKind output_kind = param::OutputKind::kUnspecified;
  param::Units units = param::Units::kUnspecified;
  // nm, one per channel, for a model of spectral data; empty otherwise.
  std::vector<double> wavelengths;
  std::vector<std::string> history;
  std::vector<stream::MetadataEntry> metadata;
};

}  // namespace alta::model
