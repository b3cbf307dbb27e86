// Regular grids of positions, for evaluating a model without data
// (ALTA's brdf2data): MERL's bins, or a box in any parametrization.
#pragma once

#include <string>
#include <vector>

#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"

namespace alta::filter {

struct GridSpec {
  param::Parametrization parametrization = param::Parametrization::kRusinThTdPd;
  std::vector<int> resolution;   // points per coordinate
  std::vector<double> min, max;  // inclusive ends per coordinate
  // min and max are instead the edges of resolution equal cells per
  // coordinate, each position the centre of its cell, as
  // io::pixel_position places an image's pixels: the grid an image of a
  // 2-D parametrization is made from.
  bool cells = false;
  bool merl = false;                  // MERL's bins, above the horizon only
  bool upper_hemisphere_only = true;  // drop positions whose directions are below

  // Throws UsageError when the lengths disagree with the parametrization or
  // a resolution is below 1.
  void validate() const;
};

// The grid of an image of width x height pixels in ALTA's layout of a 2-D
// parametrization (io::default_image_layout): its cells' centres. Throws
// DataError for a parametrization without two coordinates.
GridSpec image_grid(param::Parametrization p, int width, int height);

// A grid as a tool's options describe it: name "merl" (any case: MERL's
// bins) or a parametrization's; resolution, min and max per coordinate;
// without min and max, a 2-D parametrization's image rectangle (cells of
// its ALTA layout, resolution W,H). The fields are named in messages.
struct GridRequest {
  std::string name;
  std::vector<int> resolution;
  std::vector<double> min, max;
  bool cells = false;
};

// The grid the request describes. Throws UsageError for an unknown name
// (pointing at alta-reparam --list), a grid of more than two dimensions
// without min and max, or an image grid without two resolutions.
GridSpec grid_spec(const GridRequest& request);

// Writes the grid's positions as one dataset of dim_out zero values into
// sink, in chunks (a model evaluator replaces the values).
void write_grid(const GridSpec& grid, const stream::Header& base, stream::SampleSink& sink);

}  // namespace alta::filter
