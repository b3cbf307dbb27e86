// Moments and cumulants of a BRDF over its coordinates (ALTA's
// data2moments), per channel.
//
// A dataset is a density f over the box of its coordinates, the measure
// being the coordinates' own (dx0 dx1 ...). Its moments over chosen
// coordinates (dims) are, for every multi-index a of total order 1 to 4,
//
//   mu0 = integral f,   mu_a = integral f x^a / mu0,
//
// and its cumulants kappa_a the joint cumulants of those coordinates under
// f / mu0 (order 1 the means, 2 the covariances, 3 the co-skewness, 4 the
// co-kurtosis), from the moments by the partition formula
// kappa = sum over partitions P of (|P| - 1)! (-1)^(|P| - 1) prod_B mu_B.
//
// The integral is a sum over the data's grid: a dataset whose samples lie
// on a rectilinear grid (a slice, MERL's bins) is a value per node times
// the measure of the node's cell, reaching halfway to each neighbour (and
// as far past an end node as inside: an image's pixels weigh the same); a
// missing node counts as zero. A scattered dataset is first interpolated
// (inverse distance, the interpolation's options) onto a regular grid of
// `resolution` points per coordinate spanning its samples, and summed there
// the same way.
//
// ALTA's data2moments is reproduced by `alta`: 100 points per coordinate
// at min + (max - min) i / 100 (a left Riemann sum) over the box of the
// parametrization's images (io::default_image_layout; [0, 1]^2 for
// STARK_2D), each the value of the nearest sample, less the smallest value
// of the data, times the box's volume / 100^d.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "alta/filter/interpolate.h"
#include "alta/stream/header.h"
#include "alta/stream/samples.h"

namespace alta::stats {

struct MomentOptions {
  std::vector<int> dims;  // coordinates of the moments; all when empty
  int max_order = 4;      // 1 to 4
  int resolution = 32;    // grid points per coordinate for scattered data
  filter::InterpolationOptions interpolation;
  bool alta = false;  // ALTA's data2moments (see above)

  // Throws UsageError naming the field (dims, max_order, resolution).
  void validate(int dim_in) const;
};

struct Moments {
  std::vector<int> dims;                   // the coordinates, as chosen
  std::vector<std::string> dim_names;      // their names (theta_h, x0, ...)
  std::vector<std::vector<int>> indices;   // per moment, its exponent per dim
  std::vector<double> mu0;                 // per channel
  std::vector<std::vector<double>> mu;     // [moment][channel], normalized by mu0
  std::vector<std::vector<double>> kappa;  // [moment][channel]
  std::size_t nodes = 0;                   // quadrature points
  std::string rule;                        // how it was integrated, in words
};

// The moments of one dataset. Throws DataError for an empty dataset, or a
// channel whose mu0 is 0 (nothing to normalize by), and UsageError for
// options its coordinates do not have.
Moments moments(const stream::Header& header, const stream::SampleBlock& samples,
                const MomentOptions& options);

// "x0^2 x1", the name of a moment's multi-index.
std::string moment_name(const Moments& m, std::size_t k);

// The joint cumulant of the coordinates listed (repeats allowed: {0, 0, 1}
// for xxy) from the raw moments: raw(list) is E[prod of the listed
// coordinates]. At most 4 coordinates.
double joint_cumulant(const std::vector<int>& coordinates,
                      const std::function<double(const std::vector<int>&)>& raw);

// An aligned table (a row per moment and cumulant, a column per channel),
// and the same as one JSON object.
std::string format_moments(const Moments& m);
std::string moments_json(const Moments& m);

}  // namespace alta::stats
