#pragma once
// What a solve does about linearly dependent shape functions of an enriched space
// (Fries & Matthies 2004, §5.7 and §6.7): detect them (space/linear_dependency.hpp), then either
// remove them from the system or keep them and solve the semi-definite system with Babuška's
// perturbation (solvers/perturbed_solver.hpp).
#include "solvers/perturbed_solver.hpp"
#include <optional>

#include "space/linear_dependency.hpp"
#include "space/local_orthonormalisation.hpp"

namespace pum {

enum class DependencyTreatment {
  remove,   ///< drop the dependent functions from the system (their coefficients are 0)
  perturb,  ///< keep them: K + ε diag(K) with iterative refinement (needs a positive semi-definite K)
};

/// Detection runs only for enriched spaces (ApproximationSpace::is_plain_pu() false). With
/// options.local and options.global both false nothing is detected, and "remove" removes nothing.
struct DependencyHandling {
  DependencyOptions options;
  DependencyTreatment treatment = DependencyTreatment::remove;
  PerturbedSolveOptions perturbation;
  /// Set: each enriched node's basis is orthonormalised by the SVD of its local Gram matrix before
  /// the assembly (space/local_orthonormalisation.hpp), truncating relative singular values at or
  /// below the threshold; the detection above then runs on the new space.
  std::optional<OrthonormalisationOptions> orthonormalise;
};

}  // namespace pum
