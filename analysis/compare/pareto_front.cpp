#include "compare/pareto_front.hpp"

#include <cmath>
#include <cstddef>

namespace jam::analysis {

namespace {

bool known(const CostAndError& p) {
  return std::isfinite(p.cost) && std::isfinite(p.abs_error);
}

// Whether a beats b: no worse in both, better in one.
bool dominates(const CostAndError& a, const CostAndError& b) {
  return a.cost <= b.cost && a.abs_error <= b.abs_error &&
         (a.cost < b.cost || a.abs_error < b.abs_error);
}

}  // namespace

std::vector<bool> pareto_front(const std::vector<CostAndError>& points) {
  std::vector<bool> front(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!known(points[i])) {
      continue;
    }
    front[i] = true;
    for (std::size_t j = 0; j < points.size() && front[i]; ++j) {
      if (j != i && known(points[j]) && dominates(points[j], points[i])) {
        front[i] = false;
      }
    }
  }
  return front;
}

}  // namespace jam::analysis
