#include "alta/filter/grid.h"

#include "alta/error.h"
#include "alta/io/image_layout.h"
#include "alta/io/merl.h"

namespace alta::filter {

using stream::Confidence;
using stream::Header;
using stream::kChunkSamples;
using stream::SampleBlock;
using stream::SampleSink;

void GridSpec::validate() const {
  if (merl) return;
  const auto dim = static_cast<std::size_t>(param::dimension(parametrization));
  if (!param::is_directional(parametrization))
    throw UsageError("a grid needs a directional parametrization");
  if (resolution.size() != dim || min.size() != dim || max.size() != dim)
    throw UsageError("the grid in " + std::string(param::name(parametrization)) + " needs " +
                     std::to_string(dim) + " values in each of " + field("resolution") + ", " +
                     field("min") + " and " + field("max"));
  for (int r : resolution)
    if (r < 1) throw UsageError("a grid resolution must be at least 1");
}

GridSpec image_grid(param::Parametrization p, int width, int height) {
  const io::ImageLayout layout = io::default_image_layout(p, width, height);
  GridSpec g;
  g.parametrization = p;
  g.resolution = {width, height};
  g.min = {layout.min[0], layout.min[1]};
  g.max = {layout.max[0], layout.max[1]};
  g.cells = true;
  return g;
}

GridSpec grid_spec(const GridRequest& r) {
  GridSpec grid;
  if (r.name == "merl" || r.name == "MERL") {
    grid.merl = true;
    return grid;
  }
  const auto p = param::parse_parametrization(r.name);
  if (!p)
    throw UsageError("unknown " + field("grid") + " " + in_quotes(r.name) +
                     "; give 'merl' or a parametrization ('alta-reparam --list')");
  if (r.min.empty() && r.max.empty()) {
    // An image's grid: ALTA's rectangle of a 2-D parametrization.
    if (param::dimension(*p) != 2)
      throw UsageError(field("grid") + " " + std::string(param::name(*p)) + " needs " +
                       field("min") + " and " + field("max") +
                       "; only 2-D parametrizations have a default, the rectangle of their "
                       "images");
    if (r.resolution.size() != 2)
      throw UsageError(field("resolution") + " needs 2 values, W,H, for " + field("grid") + " " +
                       std::string(param::name(*p)));
    return image_grid(*p, r.resolution[0], r.resolution[1]);
  }
  grid.parametrization = *p;
  grid.resolution = r.resolution;
  grid.min = r.min;
  grid.max = r.max;
  grid.cells = r.cells;
  return grid;
}

void write_grid(const GridSpec& g, const Header& base, SampleSink& sink) {
  g.validate();
  Header h = base;
  h.parametrization = g.merl ? param::Parametrization::kRusinThTdPd : g.parametrization;
  h.dim_in = param::dimension(h.parametrization);
  h.sample_count.reset();
  h.confidence = Confidence::kNone;
  sink.begin(h);
  const int dim = h.dim_in;
  std::vector<double> zeros(static_cast<std::size_t>(h.dim_out), 0.0);
  SampleBlock block(dim, h.dim_out, false);
  block.reserve(kChunkSamples);
  std::vector<double> dirs(6);
  auto emit = [&](const double* x) {
    if (g.upper_hemisphere_only) {
      param::to_cartesian(h.parametrization, x, 1, dirs.data());
      if (!(dirs[2] > 0 && dirs[5] > 0)) return;
    }
    block.push_back(x, zeros.data());
    if (block.size() == kChunkSamples) {
      sink.append(block.view());
      block.clear();
    }
  };
  if (g.merl) {
    double x[3];
    for (int i = 0; i < io::kMerlThetaHBins; ++i)
      for (int j = 0; j < io::kMerlThetaDBins; ++j)
        for (int k = 0; k < io::kMerlPhiDBins; ++k) {
          io::merl_bin_position(i, j, k, x);
          emit(x);
        }
  } else {
    std::vector<int> index(static_cast<std::size_t>(dim), 0);
    std::vector<double> x(static_cast<std::size_t>(dim));
    for (;;) {
      for (int k = 0; k < dim; ++k) {
        const int n = g.resolution[k];
        // Cell centres in io::pixel_position's order of operations, so that
        // an image grid's positions are its pixels' to the bit.
        x[k] = g.cells  ? (index[k] + 0.5) * (g.max[k] - g.min[k]) / n + g.min[k]
               : n == 1 ? g.min[k]
                        : g.min[k] + (g.max[k] - g.min[k]) * index[k] / (n - 1);
      }
      emit(x.data());
      int k = dim - 1;
      while (k >= 0 && ++index[k] == g.resolution[k]) index[k--] = 0;
      if (k < 0) break;
    }
  }
  if (block.size()) sink.append(block.view());
  sink.finish();
}

}  // namespace alta::filter
