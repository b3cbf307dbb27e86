// Values of a measured dataset at other positions: the k nearest samples
// weighted by inverse distance (ALTA's data_interpolant_flann), or, when
// the samples lie on a grid, multilinear interpolation between its nodes or
// the nearest node.
//
// A grid is rectilinear in the source's own coordinates: one axis per
// coordinate, the distinct values the samples take there, in any spacing
// (MERL's square-root theta_h bins are nodes like any other), every sample
// on its own node; nodes may be missing (MERL's cells below the horizon),
// and a cell's missing corners are left out of its weights. A position is
// first brought into the grid's range: an azimuth by whole turns, and
// phi_d, where the grid spans half a turn or less (MERL's [0, pi)), by half
// turns, the same configuration with light and view exchanged.
//
// Distances are Euclidean in the coordinates of one parametrization, the
// source's own by default or any directional one (CARTESIAN measures them
// between the direction pairs themselves); azimuths count as numbers there,
// not modulo a turn. The search is FLANN's exact k-d tree on one thread:
// the same source and positions give the same bits on every run. A
// position closer than 1e-12 to samples takes their mean; otherwise the
// value is sum(w_i y_i) / sum(w_i), w_i = 1 / d_i^power.
//
// Positions outside the source's reach, below the horizon (either
// direction under the surface, when no sample of the source is) or outside
// the box its samples span in the distance coordinates (by more than 1e-4
// of the box's size: a grid's ends typed to four decimals are inside), are
// treated as the options say: dropped (the default), given the nearest
// sample's value, or zero.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "alta/param/parametrization.h"
#include "alta/stream/header.h"
#include "alta/stream/samples.h"
#include "alta/stream/sink.h"

namespace alta::filter {

enum class Outside { kDrop, kNearest, kZero };
std::optional<Outside> parse_outside(std::string_view name);  // drop, nearest, zero
std::string_view name(Outside o);

enum class InterpolationMethod { kInverseDistance, kMultilinear, kNearestNode };
std::optional<InterpolationMethod> parse_method(std::string_view name);  // idw, linear, nearest

struct InterpolationOptions {
  InterpolationMethod method = InterpolationMethod::kInverseDistance;
  int neighbours = 8;  // k; fewer when the source has fewer samples
  double power = 2;    // of the inverse distance weights
  // Where distances are measured (inverse distance only); the source's
  // parametrization if none.
  std::optional<param::Parametrization> distance_parametrization;
  Outside outside = Outside::kDrop;

  // Throws UsageError naming the field (neighbours, power,
  // distance_parametrization).
  void validate() const;
};

class Interpolant {
 public:
  // Copies what it needs of the source dataset. Throws DataError for an
  // empty source, one whose parametrization cannot be converted to the
  // distance parametrization, or, for the grid methods, one whose samples
  // are not on a grid (two on one node, or more than 64 million nodes or
  // eight per sample).
  Interpolant(const stream::Header& source_header, const stream::SampleBlock& source,
              const InterpolationOptions& options);
  ~Interpolant();
  Interpolant(const Interpolant&) = delete;
  Interpolant& operator=(const Interpolant&) = delete;

  const stream::Header& source_header() const;
  int channels() const;

  // The values at n positions of dimension dim in parametrization p:
  // values gets n * channels() numbers, kept[i] whether position i is kept
  // (false only where the options drop it; its values are then 0).
  // Throws DataError when p cannot be converted to the distance
  // parametrization.
  void evaluate(param::Parametrization p, int dim, const double* positions, std::size_t n,
                double* values, std::vector<char>& kept) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A filter: every dataset it receives leaves with the positions the
// interpolant keeps and its values there, in the source's output kind,
// units and wavelengths. Confidence intervals are dropped.
class InterpolatingFilter : public stream::SampleSink {
 public:
  InterpolatingFilter(const Interpolant& interpolant, stream::SampleSink& next)
      : interpolant_(interpolant), next_(next) {}

  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override { next_.finish(); }

  std::size_t kept() const { return kept_; }
  std::size_t dropped() const { return dropped_; }

 private:
  const Interpolant& interpolant_;
  stream::SampleSink& next_;
  param::Parametrization param_{};
  std::vector<double> values_, inputs_;
  std::vector<char> kept_flags_;
  std::size_t kept_ = 0, dropped_ = 0;
};

}  // namespace alta::filter
