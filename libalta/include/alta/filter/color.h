// Converting a dataset's values between colour kinds: spectral to CIE XYZ,
// linear sRGB or luminance, and RGB and XYZ into each other (color/ holds
// the tables and the formulas).
//
// Every conversion is linear, out = M in, one matrix per dataset: from a
// spectrum the weights of color::spectral_weights (under the chosen
// illuminant), then sRGB's matrix for rgb; luminance is Y. Bounds, where
// the samples carry them, become the bounds of M in over the box [lower,
// upper]: each output's lower bound takes a channel's lower bound where
// M's entry is positive and its upper one where it is negative, so that
// every value the box holds maps inside the new bounds and no tighter box
// does that (a symmetric interval stays symmetric). Values already of the
// requested kind pass unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "alta/color/cie.h"
#include "alta/param/output.h"
#include "alta/stream/sink.h"

namespace alta::filter {

struct ColorOptions {
  param::OutputKind to = param::OutputKind::kXyz;  // xyz, rgb or luminance
  color::Illuminant illuminant = color::Illuminant::kD65;

  // Throws UsageError naming field "to" when it is not xyz, rgb or
  // luminance.
  void validate() const;
};

// What the conversion of one dataset did, for a tool's messages.
struct ColorConversion {
  param::OutputKind from = param::OutputKind::kUnspecified;
  param::OutputKind to = param::OutputKind::kUnspecified;
  bool unchanged = false;  // already of the requested kind
  // For spectral data: its wavelengths' range and widest step (nm), and
  // the share of the illuminant's white in X, Y, Z outside the range.
  int wavelengths = 0;
  double first = 0, last = 0, widest_step = 0;
  std::array<double, 3> missing{};
};

class ColorConverter : public stream::SampleSink {
 public:
  ColorConverter(ColorOptions options, stream::SampleSink& next);

  // Throws DataError when the values are not spectral, rgb or xyz
  // (unspecified ones, whose channels mean nothing known), when luminance
  // is asked to become a colour, and for the wavelengths
  // color::spectral_weights refuses.
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override { next_.finish(); }

  // One entry per dataset begun.
  const std::vector<ColorConversion>& conversions() const { return conversions_; }

 private:
  ColorOptions options_;
  stream::SampleSink& next_;
  bool identity_ = false;
  int rows_ = 0, columns_ = 0;
  std::vector<double> matrix_;  // rows_ x columns_, row-major
  stream::SampleBlock block_;
  std::vector<ColorConversion> conversions_;
};

}  // namespace alta::filter
