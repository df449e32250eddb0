#include "assembly/boundary_conditions.hpp"

#include <algorithm>

namespace pum {

double default_nitsche_beta(int order, int enrichment_degree) {
  constexpr double beta[] = {40.0, 40.0, 80.0, 160.0};
  const double plain = order < 0 ? beta[0] : order > 3 ? beta[3] : beta[order];
  // An enriched space has traces of degree order + p: the inverse trace inequality constant, and
  // with it the coercivity bound, grows like the square of the degree (Warburton & Hesthaven 2003).
  const double p = std::max(0, enrichment_degree);
  return plain * std::max(1.0, 0.25 * (p + 1) * (p + 1));
}

}  // namespace pum
