#include "assembly/boundary_conditions.hpp"

namespace pum {

double default_nitsche_beta(int order) {
  constexpr double beta[] = {40.0, 40.0, 80.0, 160.0};
  return order < 0 ? beta[0] : order > 3 ? beta[3] : beta[order];
}

}  // namespace pum
