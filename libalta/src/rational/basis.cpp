#include "alta/rational/basis.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <numeric>

#include "alta/error.h"
#include "util/text.h"

namespace alta::rational {
namespace {

constexpr std::array<Basis, 3> kBases = {Basis::kMonomial, Basis::kLegendre, Basis::kChebyshev};

// Appends every multi-index of `dim` coordinates and total degree `degree`,
// in descending lexicographic order, until `out` holds `limit` indices.
void append_degree(int dim, int degree, std::size_t limit, std::vector<int>& current,
                   std::vector<std::vector<int>>& out) {
  const int k = static_cast<int>(current.size());
  if (out.size() >= limit) return;
  if (k == dim - 1) {
    current.push_back(degree);
    out.push_back(current);
    current.pop_back();
    return;
  }
  for (int a = degree; a >= 0 && out.size() < limit; --a) {
    current.push_back(a);
    append_degree(dim, degree - a, limit, current, out);
    current.pop_back();
  }
}

}  // namespace

std::span<const Basis> all_bases() { return kBases; }

std::string_view name(Basis basis) {
  switch (basis) {
    case Basis::kMonomial:
      return "monomial";
    case Basis::kLegendre:
      return "legendre";
    case Basis::kChebyshev:
      return "chebyshev";
  }
  return "?";
}

Basis parse_basis(std::string_view s) {
  for (Basis b : kBases)
    if (util::iequals(s, name(b))) return b;
  throw UsageError("unknown basis " + in_quotes(std::string(s)) +
                   "; known: monomial, legendre, chebyshev");
}

std::size_t terms_for_degree(int dim, int degree) {
  if (dim < 1 || degree < 0) return degree < 0 ? 0 : 1;
  // C(degree + i, i) for i = 1 .. dim; each step is exact in integers.
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  std::size_t c = 1;
  for (int i = 1; i <= dim; ++i) {
    const std::size_t f = static_cast<std::size_t>(degree) + static_cast<std::size_t>(i);
    if (c > kMax / f) return kMax;
    c = c * f / static_cast<std::size_t>(i);
  }
  return c;
}

int degree_for_terms(int dim, std::size_t count) {
  int degree = 0;
  while (terms_for_degree(dim, degree) < count) ++degree;
  return degree;
}

BasisFunctions::BasisFunctions(Basis basis, int dim, int size)
    : basis_(basis), dim_(dim), size_(size) {
  if (dim < 1) throw UsageError("a polynomial basis needs at least one coordinate");
  if (size < 1) throw UsageError("a polynomial needs at least one term");
  const std::size_t n = static_cast<std::size_t>(size);
  std::vector<std::vector<int>> indices;
  indices.reserve(n);
  std::vector<int> current;
  for (int degree = 0; indices.size() < n; ++degree) {
    append_degree(dim, degree, n, current, indices);
    max_degree_ = degree;
  }

  std::map<std::vector<int>, int> position;
  exponents_.reserve(n * static_cast<std::size_t>(dim));
  for (std::size_t j = 0; j < n; ++j) {
    position.emplace(indices[j], static_cast<int>(j));
    exponents_.insert(exponents_.end(), indices[j].begin(), indices[j].end());
  }
  // The parent of a term comes earlier (its degree is lower), and is in the
  // set because the set is closed under lowering an exponent.
  parent_.assign(n, 0);
  factor_.assign(n, 0);
  for (std::size_t j = 1; j < n; ++j) {
    std::vector<int> parent = indices[j];
    int k = dim - 1;
    while (parent[static_cast<std::size_t>(k)] == 0) --k;
    factor_[j] = k * (max_degree_ + 1) + parent[static_cast<std::size_t>(k)];
    parent[static_cast<std::size_t>(k)] = 0;
    parent_[j] = position.at(parent);
  }
}

int BasisFunctions::degree(int j) const {
  const auto e = exponents(j);
  return std::accumulate(e.begin(), e.end(), 0);
}

std::vector<double> BasisFunctions::evaluate(const double* t) const {
  std::vector<double> values(static_cast<std::size_t>(size_));
  std::vector<double> workspace(workspace_size());
  evaluate(t, values.data(), workspace.data());
  return values;
}

void BasisFunctions::evaluate_batch(const double* t, std::size_t n, double* values,
                                    double* workspace) const {
  const std::size_t degrees = static_cast<std::size_t>(max_degree_) + 1;
  // The 1-D tables, table[(k * degrees + d) * n + i] = phi_d(t_k of point i),
  // each recurrence step one loop over the points.
  for (int k = 0; k < dim_; ++k) {
    const double* __restrict x = t + static_cast<std::size_t>(k) * n;
    double* table = workspace + static_cast<std::size_t>(k) * degrees * n;
    std::fill(table, table + n, 1.0);
    if (max_degree_ == 0) continue;
    std::copy(x, x + n, table + n);
    for (int d = 1; d < max_degree_; ++d) {
      const double* __restrict previous = table + static_cast<std::size_t>(d - 1) * n;
      const double* __restrict current = table + static_cast<std::size_t>(d) * n;
      double* __restrict next = table + static_cast<std::size_t>(d + 1) * n;
      switch (basis_) {
        case Basis::kMonomial:
          for (std::size_t i = 0; i < n; ++i) next[i] = current[i] * x[i];
          break;
        case Basis::kLegendre: {
          const double a = 2 * d + 1, b = d, c = d + 1;
          for (std::size_t i = 0; i < n; ++i)
            next[i] = (a * x[i] * current[i] - b * previous[i]) / c;
          break;
        }
        case Basis::kChebyshev:
          for (std::size_t i = 0; i < n; ++i) next[i] = 2 * x[i] * current[i] - previous[i];
          break;
      }
    }
  }
  std::fill(values, values + n, 1.0);
  for (int j = 1; j < size_; ++j) {
    const double* __restrict parent =
        values + static_cast<std::size_t>(parent_[static_cast<std::size_t>(j)]) * n;
    const double* __restrict factor =
        workspace + static_cast<std::size_t>(factor_[static_cast<std::size_t>(j)]) * n;
    double* __restrict out = values + static_cast<std::size_t>(j) * n;
    for (std::size_t i = 0; i < n; ++i) out[i] = parent[i] * factor[i];
  }
}

}  // namespace alta::rational
