// The header of one dataset in an alta stream.
//
// A Header says what every sample of the dataset means: the parametrization
// and dimension of its inputs, the kind, units and dimension of its values,
// whether it carries confidence intervals, and where it came from (metadata
// and the history of tools it went through).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "alta/param/output.h"
#include "alta/param/parametrization.h"

namespace alta::stream {

// Whether samples carry bounds [lower, upper] on their values (ALTA's
// vertical segments), and how the source wrote them.
enum class Confidence { kNone, kSymmetric, kAsymmetric };

struct MetadataEntry {
  std::string key;
  std::string value;
  bool operator==(const MetadataEntry&) const = default;
};

struct Header {
  param::Parametrization parametrization = param::Parametrization::kUnknownInput;
  int dim_in = 0;
  param::OutputKind output_kind = param::OutputKind::kUnspecified;
  param::Units units = param::Units::kUnspecified;
  int dim_out = 0;
  std::vector<double> wavelengths;  // nm, one per value for spectral data
  Confidence confidence = Confidence::kNone;
  std::optional<std::uint64_t> sample_count;
  std::vector<MetadataEntry> metadata;
  std::vector<std::string> history;

  bool has_bounds() const { return confidence != Confidence::kNone; }

  // The first value for key, if any.
  const std::string* find_metadata(const std::string& key) const;
  // Replaces the first entry for key, or appends one.
  void set_metadata(const std::string& key, const std::string& value);

  // Throws DataError naming the first inconsistency: a dimension that
  // disagrees with the parametrization, a spectral dataset whose wavelengths
  // do not match dim_out, dimensions out of range.
  void validate() const;

  bool operator==(const Header&) const = default;
};

// Largest dimensions a header may declare; beyond them the data is not
// plausible and readers reject it rather than allocate.
inline constexpr int kMaxDimIn = 64;
inline constexpr int kMaxDimOut = 4096;

}  // namespace alta::stream
