// Measured BSDFs of the RGL/EPFL material database (Dupuy and Jakob, "An
// Adaptive Parameterization for Efficient Material Acquisition and
// Rendering", SIGGRAPH Asia 2018), stored as tensor files (tensor_file.h).
//
// A material was measured at a few incident directions, the nodes of
// theta_i x phi_i (one phi_i for an isotropic material). For each, the
// reflected light was measured on a 2-D grid of points u in [0, 1]^2 that
// the material's own visible-normal distribution (the "vndf" table, a
// density over the square of microfacet normals) warps onto the sphere of
// half vectors: u -> u_m = (sqrt(2 theta_m / pi), (phi_m + pi) / 2 pi),
// with phi_m taken from phi_i for an isotropic material; the outgoing
// direction is the incident one reflected about the half vector m. The
// grid is dense where the material reflects most. The value tables ("rgb",
// "spectra" with "wavelengths", and "luminance") hold, per incident node
// and grid point, the BSDF times the cosine of the outgoing direction,
// divided by the warp's factor D(m) / (4 sigma(wi)), with D the "ndf" table
// (over u_m) and sigma the microsurface's projected area ("sigma", over the
// incident direction's u); the "jacobian" flag says whether that factor is
// to be multiplied back. Every table is interpolated the way the format's
// own readers do: bilinearly over its 2-D grid and linearly between
// incident nodes, the warp through the inverse of its piecewise-bilinear
// density's marginal and conditional distributions.
//
// alta gives the BSDF without the cosine, per steradian: value x D(m) /
// (4 sigma(wi) cos theta_o). The "valid" field, one bit per grid point
// (first bit the most significant), marks the points that hold a
// measurement; in the database's published files its bits are set where
// the outgoing direction is below the horizon, inverted, so the reader
// checks which way round it is (RglValidMask).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "alta/io/tensor_file.h"
#include "alta/param/output.h"
#include "alta/param/parametrization.h"
#include "alta/stream/header.h"
#include "alta/stream/sink.h"

namespace alta::io {

// Which table gives the values. kAuto: rgb when the file has it, else the
// spectra.
enum class RglValues { kAuto, kRgb, kSpectral, kLuminance };

// How to read the valid mask. kAuto compares its bits with where the
// outgoing directions fall: bits set where they are below the horizon mean
// an inverted mask.
enum class RglValidMask { kAuto, kAsIs, kInverted, kIgnore };

class RglBsdf {
 public:
  // Checks every field the evaluation reads: present, of the format's
  // types, shapes that agree with one another, finite numbers, parameter
  // nodes in increasing order, densities that can be normalized. Throws
  // DataError naming the file and the field.
  explicit RglBsdf(const TensorFile& file, RglValues values = RglValues::kAuto);
  ~RglBsdf();
  RglBsdf(RglBsdf&&) noexcept;
  RglBsdf& operator=(RglBsdf&&) noexcept;

  const std::string& description() const;
  bool isotropic() const;
  // 1, or 2 or 4 for an anisotropic file whose phi_i nodes cover half or a
  // quarter of the circle, the rest being its mirror image.
  int reduction() const;
  bool jacobian() const;
  param::OutputKind output_kind() const;
  int channels() const;
  const std::vector<double>& wavelengths() const;  // spectral files only
  const std::vector<double>& theta_i() const;      // the incident nodes, radians
  const std::vector<double>& phi_i() const;
  int grid_width() const;   // points of the value grid along u.x (theta_m)
  int grid_height() const;  // and along u.y (phi_m)
  bool has_valid_mask() const;

  // The BSDF (1/sr, no cosine) for light from wi seen from wo, unit vectors
  // with z the normal, one value per channel in out; zero when wi is at
  // or below the horizon, or wo less than 1e-4 above it (cos theta_o <=
  // 1e-4), where the tensor's f cos theta_o divided by the cosine says
  // nothing.
  void eval(const double wi[3], const double wo[3], double* out) const;

  // The measurement at incident node (phi_index, theta_index) and grid
  // point (x, y): its incident and outgoing directions and its values (as
  // eval gives them), and the mask's bit there (set or not; nothing
  // without a mask).
  struct Measurement {
    double wi[3];
    double wo[3];
    std::optional<bool> mask_bit;
  };
  Measurement measurement(int phi_index, int theta_index, int x, int y, double* out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct RglReadOptions {
  RglValues values = RglValues::kAuto;
  RglValidMask valid = RglValidMask::kAuto;
};

struct RglReadSummary {
  std::string description;
  bool isotropic = true;
  int reduction = 1;
  bool jacobian = false;
  param::OutputKind output_kind = param::OutputKind::kUnspecified;
  int channels = 0;
  int incident = 0;  // incident directions (theta_i x phi_i nodes)
  int grid_width = 0, grid_height = 0;
  std::uint64_t samples = 0;        // written
  std::uint64_t below_horizon = 0;  // grid points whose outgoing direction is not above it
  std::uint64_t masked = 0;         // grid points above it that the mask calls invalid
  bool has_mask = false;
  // How the mask was read, and, for kAuto, what decided it: of the grid
  // points clearly above or below the horizon, how many bits agree with
  // "set means valid" and how many with "set means below the horizon".
  RglValidMask mask_reading = RglValidMask::kIgnore;
  std::uint64_t mask_as_is_votes = 0, mask_inverted_votes = 0;
};

// The header of a dataset of f's values: kind, units, wavelengths, and the
// metadata SAMPLE (the file's name without directory and extension),
// DESCRIPTION (the file's) and ORIGIN.
stream::Header rgl_header(const RglBsdf& f, const std::string& path);

// Reads the file at path ("-" for stdin) as one dataset of its measured
// samples, in SPHERICAL_TL_PL_TV_PV (theta_i, phi_i of the light, theta_o,
// phi_o of the view): every incident node, and every grid point whose
// outgoing direction is above the horizon (cos theta_o > 1e-4: the points
// the warp puts on the horizon itself are left out) and which the mask
// (read as options say) calls valid. Throws DataError for a malformed file, a
// value that overflows once multiplied by its factor, and when kAuto cannot
// tell which way round the mask is.
RglReadSummary read_rgl(const std::string& path, stream::SampleSink& sink,
                        const RglReadOptions& options = {});

// A filter that gives every dataset it receives f's values at its
// positions (any directional parametrization), in f's output kind.
class RglEvaluator : public stream::SampleSink {
 public:
  // f must outlive the filter.
  RglEvaluator(const RglBsdf& f, stream::SampleSink& next) : f_(f), next_(next) {}
  // Throws DataError for a parametrization that is not directional;
  // append() when a value overflows, naming the sample.
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override { next_.finish(); }

 private:
  const RglBsdf& f_;
  stream::SampleSink& next_;
  param::Parametrization param_{};
  std::vector<double> directions_, values_;
  std::size_t evaluated_ = 0;  // samples of the current dataset
};

}  // namespace alta::io
