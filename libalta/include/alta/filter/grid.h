// Regular grids of positions, for evaluating a model without data
// (ALTA's brdf2data): MERL's bins, or a box in any parametrization.
#pragma once

#include <vector>

#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"

namespace alta::filter {

struct GridSpec {
  param::Parametrization parametrization = param::Parametrization::kRusinThTdPd;
  std::vector<int> resolution;        // points per coordinate
  std::vector<double> min, max;       // inclusive ends per coordinate
  bool merl = false;                  // MERL's bins, above the horizon only
  bool upper_hemisphere_only = true;  // drop positions whose directions are below

  // Throws UsageError when the lengths disagree with the parametrization or
  // a resolution is below 1.
  void validate() const;
};

// Writes the grid's positions as one dataset of dim_out zero values into
// sink, in chunks (a model evaluator replaces the values).
void write_grid(const GridSpec& grid, const stream::Header& base, stream::SampleSink& sink);

}  // namespace alta::filter
