#include "fit/problem.h"

#include <cmath>
#include <thread>

#include "alta/error.h"
#include "alta/fit/loss.h"
#include "alta/io/number_format.h"

namespace alta::fit {

namespace {

// 1 / sigma of channel c of sample s, sigma its interval's half-width in the
// metric's error; 0 where the metric maps the interval to a point (the
// error is then 0 whatever the model).
double inverse_sigma(const stats::MetricDefinition& metric, const FitData& data, std::size_t s,
                     std::size_t c, double cos_i) {
  const double lower = data.lower(s)[c], upper = data.upper(s)[c];
  const auto where = [&] {
    return "sample " + std::to_string(s + 1) + ", channel " + std::to_string(c + 1) +
           ": its interval [" + io::format_double(lower) + ", " + io::format_double(upper) + "]";
  };
  if (!(upper > lower))
    throw DataError(where() + " has no width, and " + field("weights") +
                    " intervals divides each residual by its interval's half-width");
  const double sigma = stats::error_half_width(metric, lower, upper, data.value(s)[c], cos_i);
  if (!std::isfinite(sigma))
    throw DataError(where() + " reaches where the " + metric.name +
                    " metric's error is not defined");
  return sigma > 0 ? 1 / sigma : 0;
}

}  // namespace

Problem::Problem(const model::Model& model, const FitData& data, const FitOptions& options)
    : model_(&model),
      data_(&data),
      metric_(options.metric),
      definition_(&stats::definition(options.metric)),
      loss_(options.loss),
      p_(model.free_count()),
      channels_(static_cast<std::size_t>(std::max(data.channels(), 0))) {
  const double min_cos = stats::min_cos(options.effective_max_theta());
  samples_.reserve(data.count());
  for (std::size_t s = 0; s < data.count(); ++s) {
    const double* d = data.direction(s);
    if (d[2] > min_cos && d[5] > min_cos) samples_.push_back(s);
  }
  if (samples_.empty())
    throw DataError(data.count() == 0
                        ? std::string("the data holds no sample to fit")
                        : "no sample is within " + field("max_theta") + " of the normal");
  const bool by_intervals = options.weights == SampleWeights::kIntervals;
  if (by_intervals && !data.has_intervals())
    throw DataError("the data has no confidence intervals to weigh its samples by (" +
                    field("weights") + " intervals); alta-info shows whether a stream has them");
  if (by_intervals || definition_->cos_o || (definition_->solid_angle && data.has_measures())) {
    root_weight_.resize(samples_.size() * channels_);
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const std::size_t s = samples_[i];
      const double* d = data.direction(s);
      const double w = std::sqrt(stats::sample_weight(*definition_, d[2], data.measure(s)));
      for (std::size_t c = 0; c < channels_; ++c)
        root_weight_[i * channels_ + c] =
            by_intervals ? w * inverse_sigma(*definition_, data, s, c, d[5]) : w;
    }
  }
  lower_.resize(static_cast<std::size_t>(p_));
  upper_.resize(lower_.size());
  model.free_bounds(lower_.data(), upper_.data());
  names_ = model.free_names();
}

std::vector<double> Problem::start() const {
  std::vector<double> x(static_cast<std::size_t>(p_));
  model_->get_free(x.data());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower_[i], upper_[i]);
  return x;
}

bool Problem::sum_of_squares(const double* x, std::size_t begin, std::size_t end,
                             double* ss) const {
  const int channels = data_->channels();
  std::vector<double> f(static_cast<std::size_t>(channels));
  double* out = f.data();
  double sum = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const std::size_t s = samples_[i];
    const auto g = model::Geometry::from_cartesian(data_->direction(s));
    model_->evaluate<double>(x, g, out);
    const double* y = data_->value(s);
    for (int c = 0; c < channels; ++c) {
      const double r = robust_residual(
          loss_, root_weight(i, c) * stats::metric_error(*definition_, out[c], y[c], g.cos_i));
      sum += r * r;
    }
  }
  *ss = sum;
  return std::isfinite(sum);
}

template <class J>
bool Problem::jacobian_columns(const double* x, std::size_t begin, std::size_t end,
                               Eigen::MatrixXd& cols) const {
  const int channels = data_->channels();
  std::vector<J> xj(static_cast<std::size_t>(p_));
  for (int i = 0; i < p_; ++i) xj[static_cast<std::size_t>(i)] = J(x[i], i);
  std::vector<J> f(static_cast<std::size_t>(channels));
  // Same size for every full block: no reallocation from one to the next.
  cols.resize(p_ + 1,
              static_cast<Eigen::Index>((end - begin) * static_cast<std::size_t>(channels)));
  Eigen::Index col = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const std::size_t s = samples_[i];
    const auto g = model::Geometry::from_cartesian(data_->direction(s));
    model_->evaluate<J>(xj.data(), g, f.data());
    const double* y = data_->value(s);
    for (int c = 0; c < channels; ++c, ++col) {
      const J r = robust_residual(
          loss_,
          J(root_weight(i, c) *
            stats::metric_error(*definition_, f[static_cast<std::size_t>(c)], y[c], g.cos_i)));
      // Eigen's packet copy: a loop over k would become a memcpy call per
      // residual, which costs more than the copy.
      cols.col(col).head(p_) = r.v.head(p_);
      cols(p_, col) = r.a;
    }
  }
  return cols.allFinite();
}

bool Problem::columns(const double* x, std::size_t begin, std::size_t end,
                      Eigen::MatrixXd& cols) const {
  // The narrowest Jet that holds every free parameter.
  if (p_ <= 4) return jacobian_columns<model::Jet4>(x, begin, end, cols);
  if (p_ <= 8) return jacobian_columns<model::Jet8>(x, begin, end, cols);
  if (p_ <= 16) return jacobian_columns<model::Jet16>(x, begin, end, cols);
  if (p_ <= 32) return jacobian_columns<model::Jet32>(x, begin, end, cols);
  return jacobian_columns<model::Jet64>(x, begin, end, cols);
}

bool Problem::gram(const double* x, std::size_t begin, std::size_t end,
                   Eigen::MatrixXd& gram) const {
  // A block's columns take (P + 1) x 3 x kBlockSamples doubles, past
  // malloc's mmap threshold: one buffer per thread, not an mmap and page
  // faults per block.
  thread_local Eigen::MatrixXd cols;
  if (!columns(x, begin, end, cols)) return false;
  // One product over the whole block: much faster than a rank-one update
  // per residual.
  gram = Eigen::MatrixXd::Zero(p_ + 1, p_ + 1);
  gram.selfadjointView<Eigen::Upper>().rankUpdate(cols);
  gram = gram.selfadjointView<Eigen::Upper>();
  return gram.allFinite();
}

bool Problem::gradient(const double* x, std::size_t begin, std::size_t end, double* ss,
                       double* grad) const {
  thread_local Eigen::MatrixXd cols;  // see gram
  if (!columns(x, begin, end, cols)) return false;
  const Eigen::VectorXd g = 2.0 * (cols.topRows(p_) * cols.row(p_).transpose());
  for (int i = 0; i < p_; ++i) grad[i] = g[i];
  *ss = cols.row(p_).squaredNorm();
  return std::isfinite(*ss) && g.allFinite();
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn) {
  const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n);
  if (t <= 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::jthread> pool;
  pool.reserve(t - 1);
  for (std::size_t k = 1; k < t; ++k)
    pool.emplace_back([&, k] {
      for (std::size_t i = k; i < n; i += t) fn(i);
    });
  for (std::size_t i = 0; i < n; i += t) fn(i);
}

void Problem::for_each_block(int threads, const std::function<void(std::size_t)>& fn) const {
  parallel_for(blocks(), threads, fn);
}

bool Problem::cost(const double* x, int threads, double* sum) const {
  std::vector<double> part(blocks());
  std::vector<char> ok(blocks());
  for_each_block(threads, [&](std::size_t b) {
    ok[b] = sum_of_squares(x, block_begin(b), block_end(b), &part[b]);
  });
  double total = 0;
  for (std::size_t b = 0; b < part.size(); ++b) {
    if (!ok[b]) return false;
    total += part[b];
  }
  *sum = total;
  return true;
}

bool Problem::cost_and_gradient(const double* x, int threads, double* sum, double* grad) const {
  const std::size_t n = blocks(), p = static_cast<std::size_t>(p_);
  std::vector<double> part(n), grads(n * p);
  std::vector<char> ok(n);
  for_each_block(threads, [&](std::size_t b) {
    ok[b] = gradient(x, block_begin(b), block_end(b), &part[b], &grads[b * p]);
  });
  double total = 0;
  for (std::size_t i = 0; i < p; ++i) grad[i] = 0;
  for (std::size_t b = 0; b < n; ++b) {
    if (!ok[b]) return false;
    total += part[b];
    for (std::size_t i = 0; i < p; ++i) grad[i] += grads[b * p + i];
  }
  *sum = total;
  return true;
}

bool Problem::total_gram(const double* x, int threads, Eigen::MatrixXd& total) const {
  std::vector<Eigen::MatrixXd> part(blocks());
  std::vector<char> ok(blocks());
  for_each_block(threads,
                 [&](std::size_t b) { ok[b] = gram(x, block_begin(b), block_end(b), part[b]); });
  total = Eigen::MatrixXd::Zero(p_ + 1, p_ + 1);
  for (std::size_t b = 0; b < part.size(); ++b) {
    if (!ok[b]) return false;
    total += part[b];
  }
  return true;
}

std::vector<double> Problem::jacobi_scale(const double* x, int threads) const {
  std::vector<double> d(static_cast<std::size_t>(p_), 1.0);
  Eigen::MatrixXd g;
  if (!total_gram(x, threads, g)) return d;
  for (int i = 0; i < p_; ++i) {
    const double h = std::sqrt(2 * g(i, i));
    if (std::isfinite(h) && h > 0) d[static_cast<std::size_t>(i)] = h;
  }
  return d;
}

void compressed_residual(const Eigen::MatrixXd& gram, Eigen::MatrixXd& r) {
  // The root of D^-1 G D^-1, D = sqrt(diag G), then R = root D. An eigen
  // solver's error is relative to the matrix's norm: unscaled, a Jacobian
  // column of 1e10 (a scale next to a needle-thin lobe) would swamp a cost
  // of 1e3, and the cost the fitter sees, r^T r, would be noise.
  const Eigen::Index n = gram.rows();
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double g = gram(i, i);
    d[i] = g > 0 && std::isfinite(g) ? std::sqrt(g) : 1.0;
  }
  const Eigen::MatrixXd scaled =
      d.cwiseInverse().asDiagonal() * gram * d.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const Eigen::VectorXd root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  r = root.asDiagonal() * eig.eigenvectors().transpose() * d.asDiagonal();
}
}  // namespace alta::fit
