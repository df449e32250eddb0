#pragma once
// Boundary conditions of a scalar second-order problem (Fries & Matthies 2004, §6.1).
#include <string>
#include <vector>

#include "core/types.hpp"

namespace pum {

/// How essential (Dirichlet) conditions are imposed.
enum class EssentialMethod {
  nitsche,   ///< symmetric Nitsche; stabilisation from the space (physics/nitsche_parameter.hpp) or β/ρ_local
  penalty,   ///< penalty α·∫ u v ds with α = penalty/ρ_local
  lagrange,  ///< Lagrange multipliers (multiplier space: see assembly docs)
  direct,    ///< nodal values; only for interpolating PUs (Kronecker delta)
};

struct EssentialOptions {
  EssentialMethod method = EssentialMethod::nitsche;
  /// Dimensionless, scaled by 1/ρ at the point; ≤ 0 (the default): γ from a local eigenproblem per
  /// boundary patch (physics/nitsche_parameter.hpp).
  double nitsche_beta = 0.0;
  double penalty = 1e6;        ///< dimensionless; scaled by 1/ρ like Nitsche's parameter
};

/// dirichlet u = g; neumann ∂u/∂n = h; impedance (Helmholtz only, first-order absorbing)
/// ∂u/∂n − i·k·u = g (WeakForm::impedance_terms).
enum class BoundaryKind { dirichlet, neumann, impedance };

/// One condition on a set of boundary segments (Domain::segments() indices). The data
/// (g for Dirichlet, ∂u/∂n for Neumann) come from the problem's exact solution.
struct BoundaryCondition {
  BoundaryKind kind = BoundaryKind::dirichlet;
  std::vector<Index> segments;
};

}  // namespace pum
