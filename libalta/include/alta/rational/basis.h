// Polynomial bases of a rational function: which polynomials, in what order.
//
// A numerator or denominator is a combination of tensor-product polynomials
// phi_alpha(t) = phi_{alpha_0}(t_0) * ... * phi_{alpha_{d-1}}(t_{d-1}) of the
// coordinates t in [-1, 1]^d, one 1-D family (monomials, Legendre or
// Chebyshev polynomials) for every coordinate. The multi-indices alpha are
// enumerated by total degree, then in descending lexicographic order within a
// degree (ALTA's order), so that the first n of them always form a set closed
// under lowering any exponent. In 2-D the first six are
//
//   (0,0); (1,0), (0,1); (2,0), (1,1), (0,2)
//
// and in 3-D degree 1 is (1,0,0), (0,1,0), (0,0,1). A sum of the first
// terms_for_degree(d, n) = C(d + n, d) terms is a full polynomial of degree n.
//
// Evaluating all the functions at a point is the inner loop of every fit and
// of every evaluation of a fitted function: BasisFunctions runs each
// coordinate's three-term recurrence once up to the largest exponent, then
// makes every term with one multiplication (phi_alpha = phi_parent *
// phi_{alpha_k}(t_k), where parent is alpha with its last non-zero exponent
// set to zero, an earlier term).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace alta::rational {

enum class Basis {
  kMonomial,   // t^n
  kLegendre,   // P_n: orthogonal on [-1, 1]
  kChebyshev,  // T_n(cos x) = cos(n x): orthogonal for 1/sqrt(1 - t^2)
};

std::span<const Basis> all_bases();
// "monomial", "legendre", "chebyshev".
std::string_view name(Basis basis);
// Parses those names, case-insensitively. Throws UsageError listing them.
Basis parse_basis(std::string_view name);

// Number of terms of total degree at most `degree` in `dim` coordinates,
// C(dim + degree, dim).
std::size_t terms_for_degree(int dim, int degree);
// The smallest total degree whose terms hold the first `count` ones.
int degree_for_terms(int dim, std::size_t count);

// phi_0(t) ... phi_max_degree(t) of one coordinate, into values, by the
// family's three-term recurrence (inline: it runs for every coordinate of
// every sample).
inline void evaluate_1d(Basis basis, double t, int max_degree, double* values) {
  values[0] = 1;
  if (max_degree == 0) return;
  values[1] = t;
  switch (basis) {
    case Basis::kMonomial:
      for (int n = 1; n < max_degree; ++n) values[n + 1] = values[n] * t;
      break;
    case Basis::kLegendre:
      // (n + 1) P_{n+1} = (2n + 1) t P_n - n P_{n-1}
      for (int n = 1; n < max_degree; ++n)
        values[n + 1] = ((2 * n + 1) * t * values[n] - n * values[n - 1]) / (n + 1);
      break;
    case Basis::kChebyshev:
      // T_{n+1} = 2 t T_n - T_{n-1}
      for (int n = 1; n < max_degree; ++n) values[n + 1] = 2 * t * values[n] - values[n - 1];
      break;
  }
}

// The first `size` functions of a basis in `dim` coordinates.
class BasisFunctions {
 public:
  BasisFunctions() = default;
  // Throws UsageError unless dim >= 1 and size >= 1.
  BasisFunctions(Basis basis, int dim, int size);

  Basis basis() const { return basis_; }
  int dim() const { return dim_; }
  int size() const { return size_; }
  // Largest total degree of a term (the last one's).
  int max_degree() const { return max_degree_; }
  // Exponents of term j, one per coordinate.
  std::span<const int> exponents(int j) const {
    return {exponents_.data() + static_cast<std::size_t>(j) * dim_, static_cast<std::size_t>(dim_)};
  }
  int degree(int j) const;
  // How evaluate() builds term j >= 1: term parent(j) times the 1-D
  // function of degree factor_degree(j) of coordinate factor_coordinate(j).
  int parent(int j) const { return parent_[static_cast<std::size_t>(j)]; }
  int factor_coordinate(int j) const {
    return factor_[static_cast<std::size_t>(j)] / (max_degree_ + 1);
  }
  int factor_degree(int j) const {
    return factor_[static_cast<std::size_t>(j)] % (max_degree_ + 1);
  }

  // Doubles of workspace evaluate() needs: the 1-D tables.
  std::size_t workspace_size() const { return static_cast<std::size_t>(dim_) * (max_degree_ + 1); }

  // values[j] = phi_j(t) for j < size(); t holds dim() coordinates, normally
  // in [-1, 1] (outside, the polynomials are simply extrapolated).
  void evaluate(const double* t, double* values, double* workspace) const {
    for (int k = 0; k < dim_; ++k)
      evaluate_1d(basis_, t[k], max_degree_,
                  workspace + static_cast<std::size_t>(k) * (max_degree_ + 1));
    values[0] = 1;
    const int* parent = parent_.data();
    const int* factor = factor_.data();
    for (int j = 1; j < size_; ++j) values[j] = values[parent[j]] * workspace[factor[j]];
  }
  // The same with a workspace of its own (one allocation per call).
  std::vector<double> evaluate(const double* t) const;

  // The same at n points at once, in the layout that vectorizes across
  // points: t coordinate-major (t[k * n + i] is coordinate k of point i),
  // values term-major (values[j * n + i] = phi_j(point i)). The workspace
  // holds batch_workspace_size(n) doubles.
  std::size_t batch_workspace_size(std::size_t n) const { return workspace_size() * n; }
  void evaluate_batch(const double* t, std::size_t n, double* values, double* workspace) const;

 private:
  Basis basis_ = Basis::kMonomial;
  int dim_ = 0, size_ = 0, max_degree_ = 0;
  std::vector<int> exponents_;  // size_ x dim_
  // Term j is term parent_[j] times workspace[factor_[j]].
  std::vector<int> parent_, factor_;
};

}  // namespace alta::rational
