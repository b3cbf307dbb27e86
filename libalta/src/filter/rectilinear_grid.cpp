#include "alta/filter/rectilinear_grid.h"

#include <algorithm>

namespace alta::filter {

std::optional<RectilinearGrid> find_rectilinear_grid(const double* points, std::size_t n, int dim,
                                                     std::size_t max_nodes_per_sample,
                                                     std::string* why) {
  const auto d = static_cast<std::size_t>(dim);
  RectilinearGrid g;
  g.axes.assign(d, {});
  std::size_t nodes = 1;
  constexpr std::size_t kMaxNodes = std::size_t{64} << 20;
  for (std::size_t c = 0; c < d; ++c) {
    auto& a = g.axes[c];
    a.reserve(n);
    for (std::size_t i = 0; i < n; ++i) a.push_back(points[i * d + c]);
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    a.shrink_to_fit();
    nodes *= a.size();
    if (nodes > kMaxNodes || nodes > max_nodes_per_sample * n) {
      if (why)
        *why = "its coordinates take so many distinct values that a grid of them would have " +
               std::string(nodes > kMaxNodes ? "more than 64 million nodes"
                                             : "more than " + std::to_string(max_nodes_per_sample) +
                                                   " nodes per sample");
      return std::nullopt;
    }
  }
  g.node_sample.assign(nodes, -1);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t node = 0;
    for (std::size_t c = 0; c < d; ++c) {
      const auto& a = g.axes[c];
      const auto k = static_cast<std::size_t>(
          std::lower_bound(a.begin(), a.end(), points[i * d + c]) - a.begin());
      node = node * a.size() + k;
    }
    if (g.node_sample[node] >= 0) {
      if (why)
        *why = "samples " + std::to_string(g.node_sample[node] + 1) + " and " +
               std::to_string(i + 1) + " are at one position";
      return std::nullopt;
    }
    g.node_sample[node] = static_cast<std::int64_t>(i);
  }
  return g;
}

}  // namespace alta::filter
