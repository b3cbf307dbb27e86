#include "alta/param/reparametrize.h"

#include "alta/error.h"

namespace alta::param {

void Reparametrizer::begin(const stream::Header& header) {
  if (!is_directional(to_))
    throw UsageError("cannot convert to UNKNOWN_INPUT: it names no directions");
  if (!is_directional(header.parametrization))
    throw DataError("the data's parametrization is UNKNOWN_INPUT: its inputs are not "
                    "directions, so they cannot be converted to " + std::string(name(to_)));
  from_ = header.parametrization;
  stream::Header out = header;
  out.parametrization = to_;
  out.dim_in = dimension(to_);
  next_.begin(out);
}

void Reparametrizer::append(const stream::SampleView& v) {
  if (from_ == to_) {
    next_.append(v);
    return;
  }
  const int dim = dimension(to_);
  coords_.resize(v.count * static_cast<std::size_t>(dim));
  if (from_ == Parametrization::kCartesian) {
    from_cartesian(to_, v.inputs.data(), v.count, coords_.data());
  } else if (to_ == Parametrization::kCartesian) {
    to_cartesian(from_, v.inputs.data(), v.count, coords_.data());
  } else {
    directions_.resize(v.count * kCartesianDim);
    to_cartesian(from_, v.inputs.data(), v.count, directions_.data());
    from_cartesian(to_, directions_.data(), v.count, coords_.data());
  }
  stream::SampleView out = v;
  out.dim_in = dim;
  out.inputs = std::span<const double>(coords_.data(), v.count * static_cast<std::size_t>(dim));
  next_.append(out);
}

}  // namespace alta::param
