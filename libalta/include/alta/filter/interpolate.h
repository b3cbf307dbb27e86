// Values of a measured dataset at other positions (ALTA's
// data_interpolant_flann): the k nearest samples, weighted by inverse
// distance.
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
// the box its samples span in the distance coordinates (by more than 1e-9
// of the box's size), are treated as the options say: dropped (the
// default), given the nearest sample's value, or zero.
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

struct InterpolationOptions {
  int neighbours = 8;  // k; fewer when the source has fewer samples
  double power = 2;    // of the inverse distance weights
  // Where distances are measured; the source's parametrization if none.
  std::optional<param::Parametrization> distance_parametrization;
  Outside outside = Outside::kDrop;

  // Throws UsageError naming the field (neighbours, power,
  // distance_parametrization).
  void validate() const;
};

class Interpolant {
 public:
  // Copies what it needs of the source dataset. Throws DataError for an
  // empty source, or one whose parametrization cannot be converted to the
  // distance parametrization.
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
