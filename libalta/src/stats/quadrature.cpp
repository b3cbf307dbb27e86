#include "quadrature.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace alta::stats::detail {

// Newton's method on the Legendre polynomial from the Chebyshev-like first
// guesses.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0);
  w.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1;
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (1 - z);                // onto [0, 1]
    w[static_cast<std::size_t>(i)] = 1 / ((1 - z * z) * dp * dp);  // 2/((1-z^2)p'^2) / 2
  }
}

}  // namespace alta::stats::detail
