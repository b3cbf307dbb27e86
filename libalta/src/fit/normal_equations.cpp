#include "fit/normal_equations.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <thread>
#include <utility>

#include "fit/channel_rendezvous.h"

namespace alta::fit {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Beyond these the moments' tables would cost more memory than they save
// time: the products are used instead.
constexpr std::size_t kMaxMomentTerms = 20000;
constexpr std::size_t kMaxIndexTable = std::size_t{1} << 22;
constexpr std::size_t kMaxProductTerms = std::size_t{1} << 24;

// phi_a phi_b = sum of c phi_g over the (g, c) returned, for one coordinate.
std::vector<std::pair<int, double>> product_1d(rational::Basis basis, int a, int b) {
  switch (basis) {
    case rational::Basis::kMonomial:
      return {{a + b, 1.0}};
    case rational::Basis::kChebyshev:
      if (a == 0 || b == 0) return {{a + b, 1.0}};
      return {{a + b, 0.5}, {std::abs(a - b), 0.5}};
    case rational::Basis::kLegendre: {
      // Adams (1878): P_a P_b = sum_k A_{a-k} A_k A_{b-k} / A_{a+b-k}
      //   * (2a + 2b - 4k + 1) / (2a + 2b - 2k + 1) * P_{a+b-2k},
      // A_n = (2n - 1)!! / n!; every coefficient is positive.
      std::vector<double> A(static_cast<std::size_t>(a + b + 1), 1.0);
      for (std::size_t n = 1; n < A.size(); ++n)
        A[n] = A[n - 1] * (2.0 * static_cast<double>(n) - 1) / static_cast<double>(n);
      std::vector<std::pair<int, double>> out;
      for (int k = 0; k <= std::min(a, b); ++k) {
        const auto at = [&](int n) { return A[static_cast<std::size_t>(n)]; };
        const double c = at(a - k) * at(k) * at(b - k) / at(a + b - k) *
                         (2.0 * (a + b - 2 * k) + 1) / (2.0 * (a + b - k) + 1);
        out.emplace_back(a + b - 2 * k, c);
      }
      return out;
    }
  }
  return {};
}

PointCost add(const PointCost& x, const PointCost& y) {
  // Comparisons drop NaN: keep it.
  const double max = std::isnan(x.max) || std::isnan(y.max) ? NAN : std::max(x.max, y.max);
  return {x.sum + y.sum, max, x.samples + y.samples, x.nonpositive + y.nonpositive};
}

// One sample's factors of its row [s phi_a, -s v phi_b | r] (see the
// header): linearized s = 1 / |q|, v = y, r = s y; true s = 1 / q, v = f,
// r = f - y. Adds the sample's true error f - y to cost.
struct RowFactors {
  double s, v, r;
};
// One sample's share of the cost at a point; returns f = p / q.
double add_to_cost(double p, double q, double y, PointCost& cost) {
  const double f = p / q, e = f - y;
  cost.sum += e * e;
  cost.max = std::max(cost.max, std::abs(e));
  ++cost.samples;
  cost.nonpositive += !(q > 0);
  return f;
}

RowFactors row_factors(double p, double q, double y, Linearization kind, PointCost& cost) {
  const double f = add_to_cost(p, q, y, cost), e = f - y;
  if (kind == Linearization::kLinearized) {
    const double s = 1 / std::abs(q);
    return {s, y, s * y};
  }
  return {1 / q, f, e};
}

}  // namespace

bool PointCost::finite() const { return std::isfinite(sum) && std::isfinite(max); }

// What the moments need: the basis up to twice the degree, and for every
// entry of G's lower triangle (unknowns u >= v) the combination of moments
// that makes it.
struct NormalEquations::Moments {
  // The five moments, by weight: s^2, s^2 v, s^2 v^2, s r, s v r.
  static constexpr int kCount = 5;
  rational::BasisFunctions functions;
  // How many terms moment k sums (the degree its products reach).
  std::array<Eigen::Index, kCount> size{};
  // The moments as columns, longest first: column c holds moment
  // moment_of[c], and terms [size of column c + 1, size of column c) need
  // only the first c + 1 columns.
  std::array<int, kCount> moment_of{}, column_of{};
  std::vector<std::size_t> start;  // entry e: terms [start[e], start[e + 1])
  std::vector<int> term;
  std::vector<double> weight;

  // Null when the moments would not pay (or not fit).
  static std::unique_ptr<Moments> make(const rational::RationalFunction& shape, GramMethod method);
};

std::unique_ptr<NormalEquations::Moments> NormalEquations::Moments::make(
    const rational::RationalFunction& shape, GramMethod method) {
  if (method == GramMethod::kProducts) return nullptr;
  const int d = shape.dim_in(), np = shape.numerator_terms(), nq = shape.denominator_terms();
  const int dp = rational::degree_for_terms(d, static_cast<std::size_t>(np));
  const int dq = rational::degree_for_terms(d, static_cast<std::size_t>(nq));
  const int top = 2 * std::max(dp, dq);
  const std::size_t big = rational::terms_for_degree(d, top);
  std::size_t table = 1;
  for (int k = 0; k < d && table <= kMaxIndexTable; ++k) table *= static_cast<std::size_t>(top + 1);
  if (big > kMaxMomentTerms || table > kMaxIndexTable) return nullptr;
  auto m = std::make_unique<Moments>();
  m->size = {static_cast<Eigen::Index>(rational::terms_for_degree(d, 2 * dp)),
             static_cast<Eigen::Index>(rational::terms_for_degree(d, dp + dq)),
             static_cast<Eigen::Index>(rational::terms_for_degree(d, 2 * dq)), np, nq};
  std::iota(m->moment_of.begin(), m->moment_of.end(), 0);
  std::stable_sort(m->moment_of.begin(), m->moment_of.end(),
                   [&](int x, int y) { return m->size[x] > m->size[y]; });
  for (int c = 0; c < kCount; ++c) m->column_of[m->moment_of[c]] = c;
  const std::size_t n = static_cast<std::size_t>(np + nq - 1);
  const std::size_t products = n * (n + 1) / 2;
  std::size_t cost = big;
  for (Eigen::Index k : m->size) cost += static_cast<std::size_t>(k);
  if (method == GramMethod::kAuto && 2 * cost >= products) return nullptr;

  m->functions = rational::BasisFunctions(shape.basis(), d, static_cast<int>(big));
  std::vector<int> index(table, -1);
  auto key = [&](const int* e) {
    std::size_t k = 0;
    for (int c = d - 1; c >= 0; --c)
      k = k * static_cast<std::size_t>(top + 1) + static_cast<std::size_t>(e[c]);
    return k;
  };
  for (int j = 0; j < m->functions.size(); ++j) index[key(m->functions.exponents(j).data())] = j;

  std::vector<std::vector<std::vector<std::pair<int, double>>>> one_d(
      static_cast<std::size_t>(top / 2 + 1));
  for (int a = 0; a <= top / 2; ++a)
    for (int b = 0; b <= top / 2; ++b)
      one_d[static_cast<std::size_t>(a)].push_back(product_1d(shape.basis(), a, b));

  // Basis index of unknown u: a_u, then b_1, b_2, ...
  auto basis_index = [&](std::size_t u) {
    return u < static_cast<std::size_t>(np) ? static_cast<int>(u) : static_cast<int>(u) - np + 1;
  };
  m->start.reserve(products + 1);
  std::vector<int> gamma(static_cast<std::size_t>(d));
  std::vector<std::size_t> choice(static_cast<std::size_t>(d));
  for (std::size_t u = 0; u < n; ++u)
    for (std::size_t v = 0; v <= u; ++v) {
      m->start.push_back(m->term.size());
      const auto alpha = m->functions.exponents(basis_index(u));
      const auto beta = m->functions.exponents(basis_index(v));
      std::vector<const std::vector<std::pair<int, double>>*> lists(static_cast<std::size_t>(d));
      for (std::size_t c = 0; c < lists.size(); ++c)
        lists[c] = &one_d[static_cast<std::size_t>(alpha[c])][static_cast<std::size_t>(beta[c])];
      // Every combination of one term per coordinate.
      std::fill(choice.begin(), choice.end(), 0);
      while (true) {
        double w = 1;
        for (std::size_t c = 0; c < lists.size(); ++c) {
          gamma[c] = (*lists[c])[choice[c]].first;
          w *= (*lists[c])[choice[c]].second;
        }
        m->term.push_back(index[key(gamma.data())]);
        m->weight.push_back(w);
        std::size_t c = 0;
        while (c < lists.size() && ++choice[c] == lists[c]->size()) choice[c++] = 0;
        if (c == lists.size()) break;
      }
      if (m->term.size() > kMaxProductTerms) return nullptr;
    }
  m->start.push_back(m->term.size());
  return m;
}

// One lane's scratch, and its partial sums of every request of a pass.
struct NormalEquations::Lane {
  std::vector<double> t, phi, workspace, p, q;
  RowMajor rows;            // products: block_ x (unknowns + 1)
  Eigen::MatrixXd weights;  // moments: block_ x kCount, as Moments' columns
  struct Sums {
    PointCost cost;
    Eigen::MatrixXd gram;  // products
    Eigen::MatrixXd sums;  // moments, as Moments' columns
    double rr = 0;         // moments: sum r^2
  };
  std::vector<Sums> slots;  // one per request
};

NormalEquations::NormalEquations(const RationalData& data, const rational::RationalFunction& shape,
                                 int threads, GramMethod method)
    : data_(data),
      shape_(shape),
      threads_(std::clamp(threads, 1, kLanes)),
      np_(shape.numerator_terms()),
      nq_(shape.denominator_terms()),
      moments_(Moments::make(shape, method)),
      block_(moments_ ? kMomentBlock : kProductBlock) {
  for (std::size_t b = 0; b < data.block_count(); ++b) {
    const std::size_t n = data.block(b).count;
    for (std::size_t first = 0; first < n; first += block_)
      pieces_.push_back({b, first, std::min(block_, n - first)});
  }
}

// Here, where Moments is complete (and Rendezvous, from channel_rendezvous.h).
NormalEquations::~NormalEquations() = default;

bool NormalEquations::gram(int channel, const double* a, const double* b, Linearization kind,
                           Eigen::MatrixXd& g, PointCost& cost) {
  Request r;
  r.gram = true;
  r.channel = channel;
  r.a = a;
  r.b = b;
  r.kind = kind;
  r.g = &g;
  submit(r);
  cost = r.cost;
  return cost.finite() && g.allFinite();
}

PointCost NormalEquations::cost(int channel, const double* a, const double* b) {
  Request r;
  r.channel = channel;
  r.a = a;
  r.b = b;
  submit(r);
  return r.cost;
}

void NormalEquations::pass(const std::vector<Request*>& requests) {
  ++passes_;
  bool any_gram = false;
  for (const Request* r : requests) any_gram = any_gram || r->gram;
  // The moments' basis begins with the shape's terms, in the same order.
  const rational::BasisFunctions& functions =
      moments_ && any_gram ? moments_->functions : shape_.basis_functions();
  std::vector<Lane> lanes(kLanes);
  for (Lane& lane : lanes) lane.slots.resize(requests.size());
  auto run = [&](int first_lane) {
    for (int l = first_lane; l < kLanes; l += threads_) {
      Lane& lane = lanes[static_cast<std::size_t>(l)];
      for (std::size_t w = static_cast<std::size_t>(l); w < pieces_.size(); w += kLanes) {
        const Piece& piece = pieces_[w];
        evaluate_basis(lane, piece, functions);
        for (std::size_t k = 0; k < requests.size(); ++k) {
          const Request& r = *requests[k];
          evaluate_parts(lane, r.a, r.b);
          if (!r.gram)
            add_cost(lane, piece, r, k);
          else if (moments_)
            add_moments(lane, piece, r, k);
          else
            add_products(lane, piece, r, k);
        }
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int k = 1; k < threads_; ++k) pool.emplace_back(run, k);
    run(0);
  }
  for (std::size_t k = 0; k < requests.size(); ++k) {
    Request& r = *requests[k];
    r.cost = {};
    for (const Lane& lane : lanes) r.cost = add(r.cost, lane.slots[k].cost);
    if (!r.gram) continue;
    if (moments_)
      finish_moments(lanes, k, r);
    else
      finish_products(lanes, k, r);
  }
}

void NormalEquations::evaluate_basis(Lane& lane, const Piece& piece,
                                     const rational::BasisFunctions& functions) const {
  const std::size_t d = static_cast<std::size_t>(shape_.dim_in());
  const std::size_t terms = static_cast<std::size_t>(functions.size());
  lane.t.resize(d * block_);
  lane.phi.resize(terms * block_);
  lane.workspace.resize(functions.batch_workspace_size(block_));
  const stream::SampleView v = data_.block(piece.block);
  double u[stream::kMaxDimIn];
  for (std::size_t i = 0; i < block_; ++i) {
    if (i < piece.count)
      shape_.to_unit_box(v.input(piece.first + i), u);
    else
      std::fill(u, u + d, 0.0);
    for (std::size_t k = 0; k < d; ++k) lane.t[k * block_ + i] = u[k];
  }
  functions.evaluate_batch(lane.t.data(), block_, lane.phi.data(), lane.workspace.data());
}

void NormalEquations::evaluate_parts(Lane& lane, const double* a, const double* b) const {
  lane.p.resize(block_);
  lane.q.resize(block_);
  // Eight samples at a time, so that their sums stay in registers.
  constexpr std::size_t kStrip = 8;
  static_assert(kProductBlock % kStrip == 0 && kMomentBlock % kStrip == 0);
  const int terms_pq = std::max(np_, nq_);
  for (std::size_t i0 = 0; i0 < block_; i0 += kStrip) {
    double p[kStrip] = {}, q[kStrip] = {};
    for (int j = 0; j < terms_pq; ++j) {
      const double* __restrict phi = lane.phi.data() + static_cast<std::size_t>(j) * block_ + i0;
      const double aj = j < np_ ? a[j] : 0.0, bj = j < nq_ ? b[j] : 0.0;
      for (std::size_t i = 0; i < kStrip; ++i) {
        p[i] += aj * phi[i];
        q[i] += bj * phi[i];
      }
    }
    std::copy(p, p + kStrip, lane.p.data() + i0);
    std::copy(q, q + kStrip, lane.q.data() + i0);
  }
}

void NormalEquations::add_cost(Lane& lane, const Piece& piece, const Request& request,
                               std::size_t slot) const {
  const stream::SampleView v = data_.block(piece.block);
  PointCost& cost = lane.slots[slot].cost;
  for (std::size_t i = 0; i < piece.count; ++i)
    add_to_cost(lane.p[i], lane.q[i], v.value(piece.first + i)[request.channel], cost);
}

void NormalEquations::add_products(Lane& lane, const Piece& piece, const Request& request,
                                   std::size_t slot) const {
  const int n = unknowns();
  Lane::Sums& sums = lane.slots[slot];
  if (sums.gram.rows() != n + 1) sums.gram = Eigen::MatrixXd::Zero(n + 1, n + 1);
  if (lane.rows.cols() != n + 1) lane.rows.resize(static_cast<Eigen::Index>(block_), n + 1);
  const stream::SampleView v = data_.block(piece.block);
  for (std::size_t i = 0; i < piece.count; ++i) {
    const RowFactors k = row_factors(
        lane.p[i], lane.q[i], v.value(piece.first + i)[request.channel], request.kind, sums.cost);
    const double sv = -k.s * k.v;
    double* row = lane.rows.data() + static_cast<Eigen::Index>(i) * (n + 1);
    const double* phi = lane.phi.data() + i;
    for (int j = 0; j < np_; ++j) row[j] = k.s * phi[static_cast<std::size_t>(j) * block_];
    for (int j = 1; j < nq_; ++j) row[np_ + j - 1] = sv * phi[static_cast<std::size_t>(j) * block_];
    row[n] = k.r;
  }
  // One rank-k update per block: a level-3 product, much faster than a
  // rank-one update per sample.
  sums.gram.selfadjointView<Eigen::Lower>().rankUpdate(
      lane.rows.topRows(static_cast<Eigen::Index>(piece.count)).transpose());
}

void NormalEquations::finish_products(std::vector<Lane>& lanes, std::size_t slot,
                                      Request& request) const {
  const int n = unknowns();
  Eigen::MatrixXd& g = *request.g;
  g = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (const Lane& lane : lanes)
    if (lane.slots[slot].gram.rows() == n + 1) g += lane.slots[slot].gram;
  g = g.selfadjointView<Eigen::Lower>();
}

void NormalEquations::add_moments(Lane& lane, const Piece& piece, const Request& request,
                                  std::size_t slot) const {
  const Moments& m = *moments_;
  Lane::Sums& sums = lane.slots[slot];
  if (sums.sums.rows() != m.functions.size())
    sums.sums = Eigen::MatrixXd::Zero(m.functions.size(), Moments::kCount);
  if (lane.weights.rows() != static_cast<Eigen::Index>(block_))
    lane.weights = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(block_), Moments::kCount);
  const stream::SampleView v = data_.block(piece.block);
  double* w[Moments::kCount];
  for (int k = 0; k < Moments::kCount; ++k) w[k] = &lane.weights(0, m.column_of[k]);
  for (std::size_t i = 0; i < piece.count; ++i) {
    const auto [s, value, r] = row_factors(
        lane.p[i], lane.q[i], v.value(piece.first + i)[request.channel], request.kind, sums.cost);
    const double s2 = s * s;
    w[0][i] = s2;
    w[1][i] = s2 * value;
    w[2][i] = s2 * value * value;
    w[3][i] = s * r;
    w[4][i] = s * value * r;
    sums.rr += r * r;
  }
  // The padding of a short block weighs nothing.
  if (piece.count < block_)
    lane.weights.bottomRows(static_cast<Eigen::Index>(block_ - piece.count)).setZero();
  // sums += phi^T weights, each range of terms with the columns that reach
  // it: a few thin matrix products, every term's values read once, each
  // entry a dot product of two contiguous runs (lazyProduct: with at most
  // five columns, a general product spends more time packing its operands
  // than multiplying them).
  const Eigen::Map<const RowMajor> phi(lane.phi.data(), m.functions.size(),
                                       static_cast<Eigen::Index>(block_));
  for (int c = 0; c < Moments::kCount; ++c) {
    const Eigen::Index end = m.size[m.moment_of[c]];
    const Eigen::Index begin = c + 1 < Moments::kCount ? m.size[m.moment_of[c + 1]] : 0;
    if (end > begin)
      sums.sums.block(begin, 0, end - begin, c + 1).noalias() +=
          phi.middleRows(begin, end - begin).lazyProduct(lane.weights.leftCols(c + 1));
  }
}

void NormalEquations::finish_moments(std::vector<Lane>& lanes, std::size_t slot,
                                     Request& request) const {
  const Moments& m = *moments_;
  const int n = unknowns();
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(m.functions.size(), Moments::kCount);
  double rr = 0;
  for (const Lane& lane : lanes) {
    const Lane::Sums& part = lane.slots[slot];
    if (part.sums.rows() != m.functions.size()) continue;
    sums += part.sums;
    rr += part.rr;
  }
  const auto moment = [&](int k) { return sums.col(m.column_of[k]).data(); };
  Eigen::MatrixXd& g = *request.g;
  g.resize(n + 1, n + 1);
  std::size_t e = 0;
  for (int u = 0; u < n; ++u)
    for (int v = 0; v <= u; ++v, ++e) {
      // u >= v: both numerator, u denominator and v numerator, or both
      // denominator unknowns.
      const bool u_q = u >= np_, v_q = v >= np_;
      const double* moments = moment(!u_q ? 0 : !v_q ? 1 : 2);
      double sum = 0;
      for (std::size_t t = m.start[e]; t < m.start[e + 1]; ++t)
        sum += m.weight[t] * moments[m.term[t]];
      g(u, v) = g(v, u) = u_q && !v_q ? -sum : sum;
    }
  for (int u = 0; u < n; ++u) g(u, n) = g(n, u) = u < np_ ? moment(3)[u] : -moment(4)[u - np_ + 1];
  g(n, n) = rr;
}

}  // namespace alta::fit
