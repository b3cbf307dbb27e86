// The passes over the data every rational least-squares stage is made of.
//
// One channel's unknowns are x = [a_0 .. a_{np-1}, b_1 .. b_{nq-1}] (b_0 is
// fixed at 1), and every stage solves a linear least-squares problem in them
// whose rows, one per sample, are
//
//   [ s phi_0 .. s phi_{np-1},  -s v phi_1 .. -s v phi_{nq-1} | r ]
//
// with phi the basis values at the sample and, at the current point (a, b)
// with p, q its numerator and denominator and f = p / q:
//
//   linearized (stages 1, 2):  s = 1 / |q|, v = y, r = s y
//       (the weighted residual of p - y q; q = 1 at the start);
//   true (stage 3):            s = 1 / q,   v = f, r = f - y
//       (the Jacobian of p/q - y and the residual itself).
//
// A pass accumulates the Gram matrix G = [J r]^T [J r] of those rows (never
// the rows of all samples at once), and the true cost sum (f - y)^2 at the
// current point on the way, in one of two ways:
//
//  - products: the rows of a block of samples, then G += rows^T rows, a
//    level-3 product: (np + nq)^2 / 2 multiply-adds per sample;
//  - moments: every entry of G is a sum over samples of a weight times a
//    product phi_alpha phi_beta, and such a product is a short combination
//    of basis functions of degree up to |alpha| + |beta| (monomials:
//    t^alpha t^beta = t^(alpha+beta); Chebyshev: T_a T_b = (T_{a+b} +
//    T_|a-b|) / 2; Legendre: Adams' formula), so G follows from the five
//    weighted moments sum_i w_i phi_gamma(u_i), w in {s^2, s^2 v, s^2 v^2,
//    s r, s v r}, over the terms up to twice the degree: in few coordinates
//    many fewer operations (3-D, np = 100, nq = 50: 1,600 instead of 11,000
//    per sample).
//
// Blocks of samples go to kLanes partial sums (block k to lane k mod
// kLanes), each summed in block order, and the lanes are added in lane
// order: the same result whatever the number of threads, which share the
// lanes out.
//
// The channels of the data are fitted each by its own sequence of passes,
// at its own points; for_each_channel runs them side by side so that one
// pass serves them all: each channel's gram() or cost() waits for the other
// channels' next requests (or their end), and the pass then evaluates the
// basis at every sample once for all of them. What a channel gets is the
// same, bit for bit, as from a pass of its own.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "alta/fit/least_squares.h"
#include "alta/fit/rational_data.h"
#include "alta/rational/rational_function.h"

namespace alta::fit {

enum class Linearization { kLinearized, kTrue };

// The true errors at a point: sum of squares and largest magnitude; and
// how many samples it has, and at how many of them the denominator is not
// positive.
struct PointCost {
  double sum = 0;
  double max = 0;
  std::uint64_t samples = 0, nonpositive = 0;
  bool finite() const;
  // Samples where q has the sign it has at fewer of them: 0 when q keeps
  // one sign at the samples (f = p / q = -p / -q), else a pole lies
  // between some of them.
  std::uint64_t sign_changes() const { return std::min(nonpositive, samples - nonpositive); }
};

class NormalEquations {
 public:
  // Samples per block: a product's rank-k update, or a moments' batch of
  // basis values (which then has 2-3 times more terms).
  static constexpr std::size_t kProductBlock = 256;
  static constexpr std::size_t kMomentBlock = 64;
  static constexpr int kLanes = 4;

  // shape gives the basis, the sizes and the box; its coefficients are not
  // used. data and shape must outlive this.
  NormalEquations(const RationalData& data, const rational::RationalFunction& shape, int threads,
                  GramMethod method);
  ~NormalEquations();

  // Unknowns per channel: np + nq - 1.
  int unknowns() const { return np_ + nq_ - 1; }
  // Passes over the data so far (one serves every channel that asked).
  int passes() const { return passes_; }
  bool uses_moments() const { return moments_ != nullptr; }

  // G ((unknowns() + 1) square, both triangles) of channel c's rows at (a, b),
  // and the true cost there. False when something is not finite (q = 0 at
  // a sample).
  bool gram(int channel, const double* a, const double* b, Linearization kind, Eigen::MatrixXd& g,
            PointCost& cost);
  // The true cost of channel c at (a, b) alone.
  PointCost cost(int channel, const double* a, const double* b);

  // Runs fit(c) for every channel c, each on a thread of its own, with the
  // passes their gram() and cost() calls ask for shared (at most `threads`
  // of them compute between passes). Rethrows the first exception a
  // channel threw, once every channel has ended.
  void for_each_channel(int channels, const std::function<void(int)>& fit);

 private:
  struct Piece {
    std::size_t block, first, count;
  };
  struct Lane;
  struct Moments;
  struct Request;
  class Rendezvous;
  // One pass over the data for every request.
  void pass(const std::vector<Request*>& requests);
  // Passes the request alone, or waits for the other channels' requests.
  void submit(Request& request);
  // The basis values of `functions` (term-major) at a piece's samples, into
  // the lane's buffers; a short piece is padded with t = 0.
  void evaluate_basis(Lane& lane, const Piece& piece,
                      const rational::BasisFunctions& functions) const;
  // p and q at the piece's samples from the lane's basis values.
  void evaluate_parts(Lane& lane, const double* a, const double* b) const;
  void add_products(Lane& lane, const Piece& piece, const Request& request, std::size_t slot) const;
  void add_moments(Lane& lane, const Piece& piece, const Request& request, std::size_t slot) const;
  void add_cost(Lane& lane, const Piece& piece, const Request& request, std::size_t slot) const;
  // G from the lanes' sums, into request.g.
  void finish_products(std::vector<Lane>& lanes, std::size_t slot, Request& request) const;
  void finish_moments(std::vector<Lane>& lanes, std::size_t slot, Request& request) const;

  const RationalData& data_;
  const rational::RationalFunction& shape_;
  int threads_;
  int np_, nq_;
  std::vector<Piece> pieces_;
  std::unique_ptr<Moments> moments_;
  std::size_t block_;
  int passes_ = 0;
  std::unique_ptr<Rendezvous> rendezvous_;  // during for_each_channel
};

}  // namespace alta::fit
