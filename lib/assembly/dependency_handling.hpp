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
  /// perturb where the space shows dependencies that only a QR would find and the system is real
  /// SPD (then with the stiffness screen on), remove elsewhere (problem/pipeline.cpp,
  /// resolved_treatment)
  automatic,
};

/// Detection runs only for enriched spaces (ApproximationSpace::is_plain_pu() false). With
/// options.local and options.global both false nothing is detected, and "remove" removes nothing.
struct DependencyHandling {
  DependencyOptions options;
  DependencyTreatment treatment = DependencyTreatment::automatic;
  PerturbedSolveOptions perturbation;
  /// Set: each enriched node's basis is orthonormalised by the SVD of its local Gram matrix before
  /// the assembly (space/local_orthonormalisation.hpp), truncating relative singular values at or
  /// below the threshold; the detection above then runs on the new space.
  std::optional<OrthonormalisationOptions> orthonormalise;
  /// The default (enrichment.dependencies.screen "stiffness", issue 15 item 4: diagnostics below
  /// the solve's cost): where the global check would begin with a screen that may pass
  /// (screen_may_pass) and the system is real SPD, the solve's own Cholesky factor of K decides
  /// first: when CHOLMOD accepts K with every relative pivot L_jj² / K_pp ≥ screen_margin ·
  /// tolerance², nothing is checked (no Gram matrix, no QR); otherwise the exact check runs and
  /// the solve is repeated without what it removes (problem/pipeline.cpp). With "perturb" no
  /// dependent set is looked for. false (screen true, false or "auto"; also whenever
  /// DependencyOptions::screen is set): the exact check always.
  bool stiffness_screen = true;
};

}  // namespace pum
