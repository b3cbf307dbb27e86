#include "alta/filter/evaluate.h"

#include "alta/error.h"
#include "alta/stream/sample_check.h"

namespace alta::filter {

void ModelEvaluator::begin(const stream::Header& h) {
  model_.check_reachable_from(h.parametrization, h.dim_in);
  param_ = h.parametrization;
  stream::Header out = h;
  out.dim_out = model_.channels();
  out.output_kind = model_.origin().output_kind;
  out.units = model_.origin().units;
  // A spectral model's values are at the wavelengths of the data it was
  // fitted to; one that does not know them (written before models kept
  // them) gives values of no stated kind rather than invent them.
  out.wavelengths = model_.origin().wavelengths;
  out.confidence = stream::Confidence::kNone;
  if (out.output_kind == param::OutputKind::kSpectral &&
      out.wavelengths.size() != static_cast<std::size_t>(out.dim_out)) {
    out.output_kind = param::OutputKind::kUnspecified;
    out.wavelengths.clear();
  }
  evaluated_ = 0;
  next_.begin(out);
}

void ModelEvaluator::append(const stream::SampleView& v) {
  const int channels = model_.channels();
  values_.resize(v.count * static_cast<std::size_t>(channels));
  model_.evaluate(param_, v.dim_in, v.inputs.data(), v.count, values_.data());
  stream::SampleView out{v.count, v.dim_in, channels, v.inputs, values_, {}, {}};
  // Said here in the model's terms; the writer downstream would refuse the
  // same number without knowing where it came from.
  if (const auto fault = stream::find_fault(out))
    throw DataError("the model is not finite at " + stream::describe(*fault, out, evaluated_) +
                    ": a parameter at the edge of its domain (a zero roughness, say) or a "
                    "denominator that vanishes there; alta streams hold finite numbers only");
  evaluated_ += v.count;
  next_.append(out);
}

}  // namespace alta::filter
