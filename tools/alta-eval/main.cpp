// alta-eval: evaluate a model at the positions of a stream.
#include <vector>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/model/model_file.h"
#include "alta/param/parametrization.h"

namespace {

struct Options {
  std::string model_path;
};

// Replaces each dataset's values by the model's, at the same positions.
class Evaluator : public alta::stream::SampleSink {
 public:
  Evaluator(const alta::model::Model& model, alta::stream::SampleSink& next)
      : model_(model), next_(next) {}
  void begin(const alta::stream::Header& h) override {
    if (!alta::param::is_directional(h.parametrization))
      throw alta::DataError("the data's parametrization is UNKNOWN_INPUT: a BRDF model needs "
                            "directions");
    param_ = h.parametrization;
    alta::stream::Header out = h;
    out.dim_out = model_.channels();
    out.output_kind = model_.origin().output_kind;
    out.units = model_.origin().units;
    out.wavelengths.clear();
    out.confidence = alta::stream::Confidence::kNone;
    if (out.output_kind == alta::param::OutputKind::kSpectral)
      out.output_kind = alta::param::OutputKind::kUnspecified;
    next_.begin(out);
  }
  void append(const alta::stream::SampleView& v) override {
    const int channels = model_.channels();
    directions_.resize(v.count * alta::param::kCartesianDim);
    values_.resize(v.count * static_cast<std::size_t>(channels));
    alta::param::to_cartesian(param_, v.inputs.data(), v.count, directions_.data());
    for (std::size_t i = 0; i < v.count; ++i) {
      const auto g = alta::model::Geometry::from_cartesian(directions_.data() + 6 * i);
      model_.evaluate(g, values_.data() + i * static_cast<std::size_t>(channels));
    }
    alta::stream::SampleView out{v.count, v.dim_in, channels, v.inputs, values_, {}, {}};
    next_.append(out);
  }
  void finish() override { next_.finish(); }

 private:
  const alta::model::Model& model_;
  alta::stream::SampleSink& next_;
  alta::param::Parametrization param_{};
  std::vector<double> directions_, values_;
};

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-eval", "Evaluate a model at the positions of a stream");
  Options options;
  tool.app()
      .add_option("model", options.model_path, "Model file (alta-fit's output, or JSON)")
      ->required()
      ->type_name("FILE");
  return tool.run(argc, argv, [&] {
    const auto model = alta::model::read_model(options.model_path);
    Evaluator eval(model, tool.output());
    if (alta::stream::copy_datasets(tool.input_stream(), eval) == 0)
      throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  });
}
