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

/// Default Nitsche stabilisation β for a PU reproducing polynomials of degree `order`, with
/// the default dilatations (docs/problem-format.md). Coercivity needs β above the constant of
/// the inverse estimate ‖∂v/∂n‖²_Γ ≤ (C/ρ)‖∇v‖²_Ω, which grows with the order; measured on
/// the unit square (MLS, cubic spline, circular supports, 9² to 33² nodes) K stops being
/// positive definite below β ≈ 5 (order 1), 10–20 (order 2) and 20–40 (order 3). The defaults
/// keep a factor of about four: 40, 40, 80, 160 for orders 0, 1, 2, 3 (and 160 above).
/// With local bases of polynomial degree p (enrichment) the value is multiplied by
/// max(1, (p + 1)²/4). The one place this default is set: the parser and build_problem call it.
double default_nitsche_beta(int order, int enrichment_degree = 0);

struct EssentialOptions {
  EssentialMethod method = EssentialMethod::nitsche;
  double nitsche_beta = 0.0;   ///< dimensionless, scaled by 1/ρ at the point; ≤ 0: default_nitsche_beta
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
