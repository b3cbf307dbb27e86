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
//
// A model is integrated over a box of a parametrization's coordinates by
// the Gauss-Legendre product rule at `points` and at 2 `points` nodes per
// coordinate: the figures are the finer rule's, their errors the
// difference of the two. Where the coordinates are directional the model
// counts as zero wherever a direction is not above the horizon, as data has
// no samples there (a measured dataset and its fit integrate alike).
//
// The measure is the coordinates' own by default; Measure::kSolidAngle
// integrates over dwi dwo instead, each node's weight times the
// parametrization's density of it (param/solid_angle.h), for data and
// models alike.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "alta/filter/interpolate.h"
#include "alta/model/model.h"
#include "alta/stream/header.h"
#include "alta/stream/samples.h"

namespace alta::stats {

enum class Measure {
  kCoordinates,  // dx0 dx1 ...
  kSolidAngle,   // dwi dwo
};

struct MomentOptions {
  std::vector<int> dims;  // coordinates of the moments; all when empty
  int max_order = 4;      // 1 to 4
  int resolution = 32;    // grid points per coordinate for scattered data
  filter::InterpolationOptions interpolation;
  bool alta = false;  // ALTA's data2moments (see above)
  Measure measure = Measure::kCoordinates;
  // Gauss-Legendre nodes per coordinate of a model's coarser rule (the
  // finer has twice); 0: 64 in up to 2 coordinates, 32 in 3, 16 in 4.
  int points = 0;

  // Throws UsageError naming the field (dims, max_order, resolution,
  // points, measure).
  void validate(int dim_in) const;
};

// MomentOptions::dims from names: each an index ("0") or a coordinate
// name of p ("theta_h", any case). Throws UsageError naming field dims and
// the parametrization for a name p does not have.
std::vector<int> parse_dims(const std::vector<std::string>& names, param::Parametrization p);

struct Moments {
  std::vector<int> dims;                   // the coordinates, as chosen
  std::vector<std::string> dim_names;      // their names (theta_h, x0, ...)
  std::vector<std::vector<int>> indices;   // per moment, its exponent per dim
  std::vector<double> mu0;                 // per channel
  std::vector<std::vector<double>> mu;     // [moment][channel], normalized by mu0
  std::vector<std::vector<double>> kappa;  // [moment][channel]
  std::size_t nodes = 0;                   // quadrature points
  std::string rule;                        // how it was integrated, in words
  // A model's: the estimated error of each figure (as mu0, mu and kappa);
  // empty for data, whose sum is exact for the grid it is.
  std::vector<double> mu0_error;
  std::vector<std::vector<double>> mu_error, kappa_error;
};

// The box a model is integrated over.
struct IntegrationBox {
  param::Parametrization parametrization = param::Parametrization::kRusinThTdPd;
  std::vector<double> min, max;
};

// The box to integrate `model` over: in `parametrization` (when not given:
// a rational model's own, RUSIN_TH_TD_PD otherwise), between min and max
// (when not given: a rational model's box in its own parametrization, a
// 2-D parametrization's image box (io::default_image_layout), MERL's
// theta_h, theta_d in [0, pi/2] and phi_d in [0, pi] in RUSIN_TH_TD_PD).
// Throws UsageError naming the field (parametrization, min, max) for
// lengths that are not the parametrization's dimension, min >= max, or a
// parametrization without a default box and none given.
IntegrationBox integration_box(const model::Model& model,
                               std::optional<param::Parametrization> parametrization,
                               const std::vector<double>& min, const std::vector<double>& max);

// The moments of one dataset. Throws DataError for an empty dataset, or a
// channel whose mu0 is 0 (nothing to normalize by), and UsageError for
// options its coordinates do not have.
Moments moments(const stream::Header& header, const stream::SampleBlock& samples,
                const MomentOptions& options);

// The moments of a model over a box, with their estimated errors. Throws
// DataError when the model cannot be evaluated in the box's
// parametrization, or a channel's mu0 is 0; UsageError for options the box
// does not have, or a rule of more than 2^26 nodes.
Moments moments(const model::Model& model, const IntegrationBox& box, const MomentOptions& options);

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
