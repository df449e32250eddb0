#pragma once
// Boundary conditions of a scalar second-order problem (Fries & Matthies 2004, §6.1).
#include <string>
#include <vector>

#include "core/types.hpp"

namespace pum {

/// How essential (Dirichlet) conditions are imposed.
enum class EssentialMethod {
  nitsche,   ///< symmetric Nitsche; stabilisation β/ρ_local (see nitsche_beta)
  penalty,   ///< penalty α·∫ u v ds with α = penalty/ρ_local
  lagrange,  ///< Lagrange multipliers (multiplier space: see assembly docs)
  direct,    ///< nodal values; only for interpolating PUs (Kronecker delta)
};

struct EssentialOptions {
  EssentialMethod method = EssentialMethod::nitsche;
  double nitsche_beta = 10.0;  ///< dimensionless; scaled by 1/ρ of the supports at the point
  double penalty = 1e6;        ///< dimensionless; scaled by 1/ρ like Nitsche's parameter
};

enum class BoundaryKind { dirichlet, neumann };

/// One condition on a set of boundary segments (Domain::segments() indices). The data
/// (g for Dirichlet, ∂u/∂n for Neumann) come from the problem's exact solution.
struct BoundaryCondition {
  BoundaryKind kind = BoundaryKind::dirichlet;
  std::vector<Index> segments;
};

}  // namespace pum
