#include "alta/filter/reparametrize.h"

#include "alta/error.h"

namespace alta::filter {

using param::from_cartesian;
using param::kCartesianDim;
using param::Parametrization;
using param::to_cartesian;

void Reparametrizer::begin(const stream::Header& header) {
  if (!param::is_directional(to_))
    throw UsageError("cannot convert to UNKNOWN_INPUT: it names no directions");
  if (!param::is_directional(header.parametrization))
    throw DataError(
        "the data's parametrization is UNKNOWN_INPUT: its inputs are not "
        "directions, so they cannot be converted to " +
        std::string(param::name(to_)));
  from_ = header.parametrization;
  stream::Header out = header;
  out.parametrization = to_;
  out.dim_in = param::dimension(to_);
  next_.begin(out);
}

void Reparametrizer::append(const stream::SampleView& v) {
  if (from_ == to_) {
    next_.append(v);
    return;
  }
  const int dim = param::dimension(to_);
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

}  // namespace alta::filter
