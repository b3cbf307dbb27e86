// What to fit and how: one request for both families of fitters, the
// analytic ones (a model expression, fitted by ceres, eigen, ipopt or nlopt)
// and the rational ones (rational-ls, -qp, -parallel, -dca: a rational
// function of the data's own coordinates), which fit.h's fit() carries out.
//
// An unset optional field takes the fitter's default. A field that only the
// other family reads is an error when set, not ignored. Errors name the
// fields (error.h's field()): a program shows its own names for them.
//
//   FitRequest r;
//   r.model = "lambert + beckmann";
//   r.validate();  // throws UsageError naming the field
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace alta::fit {

struct FitRequest {
  // ceres (the default, when unset), eigen, ipopt, nlopt; rational-ls,
  // rational-qp, rational-parallel, rational-dca (any case).
  std::optional<std::string> fitter;

  // Analytic fitters. The model's expression ("lambert + beckmann"); by
  // default the init model's.
  std::optional<std::string> model;
  // A model file whose parameters the fit starts from (those the model
  // shares with it, by label.name, reshaped to the model's channels).
  std::optional<std::string> init;
  std::optional<std::string> algorithm;  // FitOptions::algorithm
  std::optional<int> multistart;         // FitOptions::multistart
  // Skips the global stage (FitOptions::global): the fit starts from the
  // model's values (--init's) only.
  std::optional<bool> no_global;
  std::optional<std::string> metric;  // stats/metric.h's names; l2 by default
  // A robust loss (squared, the default; huber, cauchy) and its scale,
  // which huber and cauchy need (FitOptions::loss).
  std::optional<std::string> loss;
  std::optional<double> loss_scale;
  // metric (the default: each residual weighed by the metric alone) or
  // intervals (and divided by its sample's confidence interval's
  // half-width, which the data must have: FitOptions::weights).
  std::optional<std::string> weights;
  // Leaves out samples with theta_i or theta_o above this, in degrees, in
  // (0, 90] (default: the metric's cut-off, 80 for cosine and ngan2005,
  // none otherwise).
  std::optional<double> max_theta;
  // Parameters (label.name) kept at their values, fitted as one value for
  // every channel, fitted per channel.
  std::vector<std::string> fix, shared, per_channel;

  // Both families: the iteration limit (default: the fitter's), and threads.
  std::optional<int> max_iterations;
  int threads = 2;

  // Rational fitters: sizes of p and q as numbers of terms, or total
  // degrees; the basis (chebyshev by default, legendre, monomial); the raw
  // coordinates instead of the data's box mapped to [-1, 1].
  std::optional<int> numerator_terms, denominator_terms;
  std::optional<int> numerator_degree, denominator_degree;
  std::optional<std::string> basis;
  std::optional<bool> raw_coordinates;
  // rational-ls: let q change sign among the samples.
  std::optional<bool> allow_poles;
  // Every sample's interval made from its value with this half-width,
  // absolute or relative to |value| (at most one of them).
  std::optional<double> dt, dt_relative;
  // rational-qp, -parallel, -dca: the QP or LP solver, and c of q >= c at
  // the samples.
  std::optional<std::string> solver;
  std::optional<double> denominator_floor;
  // rational-parallel: the range of np + nq it searches (max required).
  std::optional<int> min_total_terms, max_total_terms;

  // The model's origin: appended to the data's history in the model.
  std::string command_line;

  // Whether fitter names a rational fitter.
  bool rational() const;
  // Throws UsageError naming the first bad field (in the order a reader of
  // the fields would meet them); reads no file.
  void validate() const;
};

// Every fitter fit() knows: the analytic ones, then the rational ones.
std::vector<std::string> known_fitters();

}  // namespace alta::fit
