// Quadrature rules the figures of stats/ integrate with (private).
#pragma once

#include <vector>

namespace alta::stats::detail {

// The n-point Gauss-Legendre rule on [0, 1]: nodes x and weights w, exact
// for polynomials of degree 2n - 1.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w);

}  // namespace alta::stats::detail
