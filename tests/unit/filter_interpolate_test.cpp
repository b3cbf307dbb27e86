#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "alta/error.h"
#include "alta/filter/interpolate.h"
#include "alta/stream/sink.h"

namespace alta::filter {
namespace {

using param::Parametrization;

stream::Header header(Parametrization p, int dim_in, int dim_out) {
  stream::Header h;
  h.parametrization = p;
  h.dim_in = dim_in;
  h.dim_out = dim_out;
  return h;
}

stream::SampleBlock block(int dim_in, int dim_out, const std::vector<double>& in,
                          const std::vector<double>& values) {
  stream::SampleBlock b(dim_in, dim_out, false);
  const std::size_t n = values.size() / static_cast<std::size_t>(dim_out);
  for (std::size_t i = 0; i < n; ++i)
    b.push_back(in.data() + i * static_cast<std::size_t>(dim_in),
                values.data() + i * static_cast<std::size_t>(dim_out));
  return b;
}

std::vector<double> at(const Interpolant& f, Parametrization p, int dim,
                       const std::vector<double>& x, std::vector<char>* kept = nullptr) {
  const std::size_t n = x.size() / static_cast<std::size_t>(dim);
  std::vector<double> v(n * static_cast<std::size_t>(f.channels()));
  std::vector<char> k;
  f.evaluate(p, dim, x.data(), n, v.data(), k);
  if (kept) *kept = k;
  return v;
}

// f(x) = x sampled at 0 and 1: at 0.25 the two neighbours weigh 1/d^p,
// worked out by hand: power 1 gives (0 * 4 + 1 * 4/3) / (16/3) = 1/4,
// power 2 (0 * 16 + 1 * 16/9) / (160/9) = 1/10.
TEST(Interpolant, WeighsTheNearestSamplesByInverseDistance) {
  const auto h = header(Parametrization::kUnknownInput, 1, 1);
  const auto b = block(1, 1, {0, 1}, {0, 1});
  InterpolationOptions o;
  o.neighbours = 2;
  o.power = 1;
  EXPECT_DOUBLE_EQ(at(Interpolant(h, b, o), Parametrization::kUnknownInput, 1, {0.25})[0], 0.25);
  o.power = 2;
  EXPECT_DOUBLE_EQ(at(Interpolant(h, b, o), Parametrization::kUnknownInput, 1, {0.25})[0], 0.1);
  // k = 1 is the nearest sample's value.
  o.neighbours = 1;
  EXPECT_EQ(at(Interpolant(h, b, o), Parametrization::kUnknownInput, 1, {0.4, 0.6}),
            (std::vector<double>{0, 1}));
}

TEST(Interpolant, GivesASamplesValueAtItsPositionAndTheMeanOfCoincidentOnes) {
  const auto h = header(Parametrization::kUnknownInput, 2, 2);
  const auto b = block(2, 2, {0, 0, 1, 0, 1, 0, 0, 1}, {1, 10, 2, 20, 4, 40, 8, 80});
  const Interpolant f(h, b, {});
  EXPECT_EQ(at(f, Parametrization::kUnknownInput, 2, {0, 0, 1, 0, 0, 1}),
            (std::vector<double>{1, 10, 3, 30, 8, 80}));
}

TEST(Interpolant, TreatsPositionsOutsideTheSourcesBoxAsTold) {
  const auto h = header(Parametrization::kUnknownInput, 1, 1);
  const auto b = block(1, 1, {0, 1, 2}, {5, 6, 7});
  InterpolationOptions o;
  o.neighbours = 3;
  std::vector<char> kept;
  o.outside = Outside::kDrop;
  const auto dropped =
      at(Interpolant(h, b, o), Parametrization::kUnknownInput, 1, {-1, 1, 3}, &kept);
  EXPECT_EQ(kept, (std::vector<char>{0, 1, 0}));
  EXPECT_EQ(dropped[1], 6);
  o.outside = Outside::kNearest;
  EXPECT_EQ(at(Interpolant(h, b, o), Parametrization::kUnknownInput, 1, {-1, 3}, &kept),
            (std::vector<double>{5, 7}));
  EXPECT_EQ(kept, (std::vector<char>{1, 1}));
  o.outside = Outside::kZero;
  EXPECT_EQ(at(Interpolant(h, b, o), Parametrization::kUnknownInput, 1, {-1, 3}),
            (std::vector<double>{0, 0}));
}

// A smooth function of the half and difference angles sampled at random
// positions. An inverse distance weighted value is a convex combination of
// its k neighbours' values, each within L d_k of f(x), with L = 1.6 > |grad
// f| and d_k the distance to the k-th nearest sample (found here by brute
// force): the bound holds at every query, in the coordinates' distances
// and the value in CARTESIAN distances stays among its neighbours'. A second
// interpolant of the same source gives the same bits.
TEST(Interpolant, StaysWithinTheLipschitzBoundOfItsNeighbours) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, std::numbers::pi / 2);
  const auto f = [](double th, double td) { return std::cos(th) * (1 + 0.5 * std::sin(td)); };
  std::vector<double> in, values;
  for (int i = 0; i < 2000; ++i) {
    const double th = u(rng), td = u(rng);
    in.insert(in.end(), {th, td});
    values.push_back(f(th, td));
  }
  const auto h = header(Parametrization::kRusinThTd, 2, 1);
  const auto b = block(2, 1, in, values);
  std::vector<double> q;
  for (double th = 0.2; th < 1.3; th += 0.1)
    for (double td = 0.2; td < 1.3; td += 0.1) q.insert(q.end(), {th, td});
  const std::size_t n = q.size() / 2;
  // The k-th smallest distance from query i to the samples, in the
  // coordinates given (2 or 6 per point).
  const auto kth = [&](const std::vector<double>& pts, const std::vector<double>& qs, int dim,
                       std::size_t i) {
    std::vector<double> d;
    for (std::size_t j = 0; j < 2000; ++j) {
      double s = 0;
      for (int c = 0; c < dim; ++c) {
        const double e = pts[j * dim + c] - qs[i * dim + c];
        s += e * e;
      }
      d.push_back(std::sqrt(s));
    }
    std::nth_element(d.begin(), d.begin() + 7, d.end());
    return d[7];
  };
  const auto got = at(Interpolant(h, b, {}), Parametrization::kRusinThTd, 2, q);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_LE(std::abs(got[i] - f(q[2 * i], q[2 * i + 1])), 1.6 * kth(in, q, 2, i)) << i;
  EXPECT_EQ(at(Interpolant(h, b, {}), Parametrization::kRusinThTd, 2, q), got);

  // In CARTESIAN, a convex combination still: within the values of the 8
  // pairs nearest in CARTESIAN, found by brute force.
  std::vector<double> pin(2000 * 6), pq(n * 6);
  param::to_cartesian(Parametrization::kRusinThTd, in.data(), 2000, pin.data());
  param::to_cartesian(Parametrization::kRusinThTd, q.data(), n, pq.data());
  InterpolationOptions cartesian;
  cartesian.distance_parametrization = Parametrization::kCartesian;
  const auto c = at(Interpolant(h, b, cartesian), Parametrization::kRusinThTd, 2, q);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = kth(pin, pq, 6, i);
    double lo = 1e300, hi = -1e300;
    for (std::size_t j = 0; j < 2000; ++j) {
      double s = 0;
      for (int k = 0; k < 6; ++k) s += std::pow(pin[j * 6 + k] - pq[i * 6 + k], 2);
      if (std::sqrt(s) <= r * (1 + 1e-12)) {
        lo = std::min(lo, values[j]);
        hi = std::max(hi, values[j]);
      }
    }
    EXPECT_GE(c[i], lo - 1e-12) << i;
    EXPECT_LE(c[i], hi + 1e-12) << i;
  }
}

// A bilinear function is reproduced exactly by bilinear interpolation, on
// nodes in any spacing; a missing node leaves its cell to the others
// (weights renormalized), and the nearest-node method takes the heaviest.
TEST(Interpolant, InterpolatesAGridMultilinearly) {
  const auto f = [](double x, double y) { return 1 + 2 * x + 3 * y + 4 * x * y; };
  const std::vector<double> xs = {0, 0.1, 0.5, 2}, ys = {-1, 0, 3};
  std::vector<double> in, values;
  for (double x : xs)
    for (double y : ys) {
      in.insert(in.end(), {x, y});
      values.push_back(f(x, y));
    }
  const auto h = header(Parametrization::kUnknownInput, 2, 1);
  InterpolationOptions o;
  o.method = InterpolationMethod::kMultilinear;
  const Interpolant g(h, block(2, 1, in, values), o);
  const std::vector<double> q = {0.05, -0.5, 0.3, 2.9, 1.7, 1, 2, 3};
  const auto got = at(g, Parametrization::kUnknownInput, 2, q);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(got[i], f(q[2 * i], q[2 * i + 1]), 1e-13) << i;
  // Without node (0.5, 0): the cell [0.1, 0.5] x [-1, 0] at (0.3, -0.5)
  // weighs its three other corners 1/4 each, renormalized to 1/3.
  std::vector<double> in3, values3;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (in[2 * i] == 0.5 && in[2 * i + 1] == 0) continue;
    in3.insert(in3.end(), {in[2 * i], in[2 * i + 1]});
    values3.push_back(values[i]);
  }
  const Interpolant holed(h, block(2, 1, in3, values3), o);
  EXPECT_NEAR(at(holed, Parametrization::kUnknownInput, 2, {0.3, -0.5})[0],
              (f(0.1, -1) + f(0.1, 0) + f(0.5, -1)) / 3, 1e-13);
  o.method = InterpolationMethod::kNearestNode;
  const Interpolant nearest(h, block(2, 1, in, values), o);
  EXPECT_EQ(at(nearest, Parametrization::kUnknownInput, 2, {0.12, 2.5})[0], f(0.1, 3));
  // Outside the grid: dropped by default.
  std::vector<char> kept;
  at(g, Parametrization::kUnknownInput, 2, {3, 0}, &kept);
  EXPECT_EQ(kept, (std::vector<char>{0}));
}

// MERL's grid of phi_d covers half a turn, [0, pi) in steps of pi/180: a
// position at phi_d + pi is the same configuration (light and view
// exchanged) and gets the same value, and one between the last node and pi
// interpolates between the last node and the first, a half turn on.
TEST(Interpolant, WrapsAzimuthsAndPhiDsHalfTurn) {
  std::vector<double> in, values;
  const double step = std::numbers::pi / 180;
  for (double th : {0.1, 0.2})
    for (double td : {0.3, 0.4})
      for (int k = 0; k < 180; ++k) {
        in.insert(in.end(), {th, td, k * step});
        values.push_back(std::cos(2 * k * step) + th + td);  // period pi in phi_d
      }
  const auto h = header(Parametrization::kRusinThTdPd, 3, 1);
  InterpolationOptions o;
  o.method = InterpolationMethod::kMultilinear;
  const Interpolant g(h, block(3, 1, in, values), o);
  const auto a = at(g, Parametrization::kRusinThTdPd, 3,
                    {0.15, 0.35, 0.7, 0.15, 0.35, 0.7 + std::numbers::pi});
  EXPECT_NEAR(a[0], a[1], 1e-12);
  const double last = 179 * step, mid = last + step / 2;
  const auto w = at(g, Parametrization::kRusinThTdPd, 3, {0.1, 0.3, mid});
  EXPECT_NEAR(w[0], 0.5 * (std::cos(2 * last) + 0.4) + 0.5 * (1 + 0.4), 1e-12);
  // Not a grid: two samples at one position.
  in.insert(in.end(), {0.1, 0.3, 0});
  values.push_back(1);
  EXPECT_THROW(Interpolant(h, block(3, 1, in, values), o), DataError);
}

TEST(Interpolant, RefusesWhatItCannotDo) {
  const auto h = header(Parametrization::kUnknownInput, 1, 1);
  EXPECT_THROW(Interpolant(h, block(1, 1, {}, {}), {}), DataError);
  InterpolationOptions o;
  o.neighbours = 0;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.power = -1;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.distance_parametrization = Parametrization::kCartesian;
  // Positions without directions cannot be measured in CARTESIAN.
  EXPECT_THROW(Interpolant(h, block(1, 1, {0}, {1}), o), DataError);
}

}  // namespace
}  // namespace alta::filter
