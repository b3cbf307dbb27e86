// Where the samples of a 2-D dataset lie on an image: the grid an image
// writer (OpenEXR, PNG) works out from the samples' positions.
//
// Three kinds of grid are recognised, the first that holds every sample
// chosen:
//   - ALTA's layout of the parametrization (image_layout.h), when the
//     samples' lattice spans its whole rectangle;
//   - the samples' own regular lattice: a common step along each
//     coordinate, the edges half a step beyond the first and last values;
//   - a rectilinear grid: one column per distinct value of x0 and one row
//     per distinct value of x1, at any spacing (MERL's square-root binning
//     of theta_h, a table of measured angles). It is taken only when every
//     column and every row holds two samples or more (or all there can be),
//     so that one sample off a regular lattice is refused as such rather
//     than given a column of its own.
// Each column and row has one position, recorded when it is not the
// layout's formula (always for a rectilinear grid), so that an image
// reader gives every sample its position back to the bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "alta/io/image_layout.h"
#include "alta/param/parametrization.h"
#include "alta/stream/header.h"

namespace alta::io {

// The largest grid placed: columns, rows, and pixels.
inline constexpr int kMaxGridSide = 1 << 16;
inline constexpr std::uint64_t kMaxGridPixels = std::uint64_t{1} << 24;

enum class GridKind { kAltaLayout, kRegular, kRectilinear };

struct SampleGrid {
  GridKind kind = GridKind::kRegular;
  // The image's rectangle and size; for a rectilinear grid its edges are
  // half a gap beyond the first and last columns and rows.
  ImageLayout layout;
  std::vector<double> columns;  // layout.width positions of x0, increasing
  std::vector<double> rows;     // layout.height positions of x1, increasing
  // The positions are not those of the layout's formula: an image records
  // them value by value.
  bool axes_recorded = false;
  // Samples within tolerance of their column's (or row's) position, not on
  // it to the bit.
  std::size_t moved = 0;
  // Per pixel (i, j), at j * width + i with row 0 at the bottom: the index
  // of its sample + 1, or 0 when no sample reaches it.
  std::vector<std::uint32_t> owner;
  std::size_t empty = 0;  // pixels no sample reaches

  int width() const { return layout.width; }
  int height() const { return layout.height; }
  std::uint32_t owner_of(int i, int j) const {
    return owner[static_cast<std::size_t>(j) * layout.width + i];
  }
};

// Places the samples (two coordinates each, in p) on a grid of one of the
// kinds above. Throws DataError, its message starting with what ("cannot
// write an OpenEXR image"), when there is no sample, when the samples are
// on no such grid (naming the first off it and how far off it is), or when
// two samples fall on one pixel (naming both).
SampleGrid place_on_grid(param::Parametrization p, const std::vector<double>& coords,
                         const std::string& what);

// The parametrization of an image of the dataset h: its own, or `given`
// (a writer's --param) for UNKNOWN_INPUT data, which must then agree.
// Throws DataError, its message starting with `holds` ("an OpenEXR image
// holds"), when the two disagree, when UNKNOWN_INPUT data has no `given`,
// or when the parametrization has other than 2 coordinates.
param::Parametrization image_parametrization(const stream::Header& h,
                                             std::optional<param::Parametrization> given,
                                             const std::string& holds);

// A phrase naming a grid for messages: "ALTA's layout of STARK_2D", "the
// samples' own grid", "the samples' rectilinear grid".
std::string describe_grid(const SampleGrid& grid);

}  // namespace alta::io
