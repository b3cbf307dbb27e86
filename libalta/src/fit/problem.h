// The least-squares problem every fitter solves: the samples a fit uses
// (those within the metric's --max-theta), in blocks, and the metric's
// residuals of those samples at a vector x of the model's free parameters
// (sqrt(w_s) e(f, y), stats/metric.h, over sigma when weighted by
// intervals), through the robust loss if any (loss.h).
//
// A block is evaluated either as a plain sum of squares (doubles: a line
// search, a trial step) or with its Jacobian, from Jets, as the block's
// Gram matrix G = [J r]^T [J r], whose last column holds J^T r (half the
// gradient) and whose corner holds r^T r (the cost). Fitters never see the
// millions of residuals themselves: a gradient method takes 2 J^T r, a
// Gauss-Newton method a (P + 1)-row residual whose Gram matrix is G (see
// compressed_residual).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "alta/fit/fitter.h"

namespace alta::fit {

// Runs fn(i) for every i in [0, n) on up to `threads` std::threads, the
// indices dealt round-robin (for work items that cost about the same).
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn);

class Problem {
 public:
  static constexpr std::size_t kBlockSamples = 2048;

  // Keeps the samples of data that options' --max-theta lets in. Throws
  // DataError when none is left.
  Problem(const model::Model& model, const FitData& data, const FitOptions& options);

  const model::Model& model() const { return *model_; }
  const FitData& data() const { return *data_; }
  Metric metric() const { return metric_; }
  const stats::MetricDefinition& definition() const { return *definition_; }
  // The factor of channel c's error in the fit's i-th sample's residual
  // (the residuals are sqrt(w_s) e / sigma): sqrt(w_s), the sample's
  // measure and cos theta_o as the metric asks (stats/metric.h), over
  // sigma, with FitOptions::weights intervals the interval's half-width
  // in the metric's error (stats::error_half_width), else 1.
  double root_weight(std::size_t i, int c) const {
    return root_weight_.empty() ? 1.0 : root_weight_[i * channels_ + static_cast<std::size_t>(c)];
  }
  // The index in data() of the fit's i-th sample.
  std::size_t sample(std::size_t i) const { return samples_[i]; }
  int parameters() const { return p_; }
  std::size_t samples() const { return samples_.size(); }
  std::size_t blocks() const { return (samples_.size() + kBlockSamples - 1) / kBlockSamples; }
  std::size_t block_begin(std::size_t b) const { return b * kBlockSamples; }
  std::size_t block_end(std::size_t b) const {
    return std::min(samples_.size(), (b + 1) * kBlockSamples);
  }

  // The free parameters' bounds, and the model's values clamped into them.
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  std::vector<double> start() const;
  // "lambert.kd[0]", for messages.
  const std::string& parameter_name(int i) const { return names_[static_cast<std::size_t>(i)]; }

  // The sum of squared residuals of samples [begin, end) of the fit at x.
  // False when it is not finite.
  bool sum_of_squares(const double* x, std::size_t begin, std::size_t end, double* ss) const;
  // Overwrites gram ((P + 1) x (P + 1), both triangles) with [J r]^T [J r]
  // of samples [begin, end). False when it is not finite.
  bool gram(const double* x, std::size_t begin, std::size_t end, Eigen::MatrixXd& gram) const;
  // 2 J^T r and r^T r of samples [begin, end), without the rest of the Gram
  // matrix. False when not finite.
  bool gradient(const double* x, std::size_t begin, std::size_t end, double* ss,
                double* grad) const;

  // The whole problem, its blocks spread over `threads` threads. Blocks are
  // summed in order, so the result does not depend on the thread count.
  bool cost(const double* x, int threads, double* sum) const;
  bool cost_and_gradient(const double* x, int threads, double* sum, double* grad) const;
  bool total_gram(const double* x, int threads, Eigen::MatrixXd& gram) const;

  // sqrt(2 (J^T J)_ii) at x: the root of the Gauss-Newton Hessian's
  // diagonal, by which a fitter without a Hessian of its own can scale the
  // parameters (1 where it is zero or not finite).
  std::vector<double> jacobi_scale(const double* x, int threads) const;

  // Runs fn(b) for every block b, on up to `threads` std::threads.
  void for_each_block(int threads, const std::function<void(std::size_t)>& fn) const;

 private:
  // [J r] of samples [begin, end) as columns: rows 0..P-1 the Jacobian,
  // row P the residuals; one column per residual.
  template <class J>
  bool jacobian_columns(const double* x, std::size_t begin, std::size_t end,
                        Eigen::MatrixXd& cols) const;
  bool columns(const double* x, std::size_t begin, std::size_t end, Eigen::MatrixXd& cols) const;

  const model::Model* model_;
  const FitData* data_;
  Metric metric_;
  const stats::MetricDefinition* definition_;
  Loss loss_;
  int p_;
  std::vector<std::size_t> samples_;  // indices of the samples in the fit
  std::size_t channels_;
  std::vector<double> root_weight_;  // per sample in the fit and channel; empty when all are 1
  std::vector<double> lower_, upper_;
  std::vector<std::string> names_;
};

// The residual of P + 1 numbers that stands for a set of residuals with
// Gram matrix gram = [J r]^T [J r]: a square R with R^T R = gram, whose
// column P is the residual and columns 0..P-1 the Jacobian. It has the same
// cost r^T r, the same J^T J and J^T r, hence the same Gauss-Newton model
// ||J d + r||^2, as the residuals it stands for. R is the symmetric square
// root, robust where J is rank-deficient (a parameter without effect) and
// Cholesky would fail.
void compressed_residual(const Eigen::MatrixXd& gram, Eigen::MatrixXd& r);

}  // namespace alta::fit
