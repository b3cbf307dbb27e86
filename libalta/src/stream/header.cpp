#include "alta/stream/header.h"

#include <cmath>
#include <string>

#include "alta/error.h"
#include "util/text.h"

namespace alta::stream {

const std::string* Header::find_metadata(const std::string& key) const {
  for (const auto& e : metadata)
    if (e.key == key) return &e.value;
  return nullptr;
}

void Header::set_metadata(const std::string& key, const std::string& value) {
  for (auto& e : metadata)
    if (e.key == key) {
      e.value = value;
      return;
    }
  metadata.push_back({key, value});
}

void Header::validate() const {
  const std::string pname(param::name(parametrization));
  if (dim_in < 1 || dim_in > kMaxDimIn)
    throw DataError("input dimension " + std::to_string(dim_in) + " is out of range 1.." +
                    std::to_string(kMaxDimIn));
  if (dim_out < 1 || dim_out > kMaxDimOut)
    throw DataError("output dimension " + std::to_string(dim_out) + " is out of range 1.." +
                    std::to_string(kMaxDimOut));
  if (param::is_directional(parametrization) && param::dimension(parametrization) != dim_in)
    throw DataError("parametrization " + in_quotes(pname) + " has " +
                    std::to_string(param::dimension(parametrization)) +
                    " coordinates, but the data has " + std::to_string(dim_in));
  if (output_kind == param::OutputKind::kSpectral &&
      wavelengths.size() != static_cast<std::size_t>(dim_out))
    throw DataError("spectral data has " + std::to_string(dim_out) + " values but " +
                    std::to_string(wavelengths.size()) + " wavelengths");
  if (output_kind != param::OutputKind::kSpectral && !wavelengths.empty())
    throw DataError("wavelengths are given for data that is not spectral");
  for (std::size_t k = 0; k < wavelengths.size(); ++k)
    if (!(wavelengths[k] > 0) || !std::isfinite(wavelengths[k]))
      throw DataError("wavelength " + std::to_string(k + 1) + " is " +
                      util::shortest_number(wavelengths[k]) +
                      "; a wavelength is a positive, finite number of nanometres");
  if ((output_kind == param::OutputKind::kRgb || output_kind == param::OutputKind::kXyz) &&
      dim_out != 3)
    throw DataError(std::string(param::name(output_kind)) + " data must have 3 values, not " +
                    std::to_string(dim_out));
  if (output_kind == param::OutputKind::kLuminance && dim_out != 1)
    throw DataError("luminance data must have 1 value, not " + std::to_string(dim_out));
}

}  // namespace alta::stream
