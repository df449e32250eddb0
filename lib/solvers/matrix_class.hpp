#pragma once
// What the weak form knows about its system matrix before it is solved: the class picks the
// direct solver (solve_system, solvers/linear_solver.hpp) and the condition estimate
// (estimate_condition, solvers/condition_estimate.hpp).
#include <string>

namespace pum {

/// Algebraic class of a square system matrix A (real or complex). The class is the caller's
/// statement, not a test: only spd is checked, by CHOLMOD's factorisation itself, which falls
/// back to LU when A is not positive definite. S below is the Jacobi-scaled D^-1/2 A D^-1/2.
enum class MatrixClass {
  /// Symmetric (complex: Hermitian) positive (semi-)definite: Poisson, elasticity, Gram matrices.
  /// Solver: CHOLMOD -> UMFPACK -> SPQR (SolverKind::automatic).
  /// Condition: κ₂ = λ_max/λ_min of S, dense eigenvalues or Lanczos (real only; a complex
  /// Hermitian A gets the LU-class estimate below, which equals κ₂ on the dense path).
  spd,
  /// Real symmetric (complex: Hermitian) indefinite: Helmholtz K − k²M with real k, saddle
  /// points [K Bᵀ; B 0]. Solver: UMFPACK LU; SPQR when UMFPACK rejects A (singular, rcond or
  /// residual); never CHOLMOD. Condition: κ₂ of S by dense SVD, or κ₁ by LU + Hager–Higham.
  symmetric_indefinite,
  /// Complex symmetric, A = Aᵀ ≠ Aᴴ: Helmholtz with impedance or absorbing boundaries,
  /// K − k²M + ik R. Solver and condition as symmetric_indefinite (complex LU). A real matrix
  /// of this class is real symmetric and is treated as symmetric_indefinite.
  complex_symmetric,
  /// Anything else: convection, Petrov–Galerkin, unsymmetric enrichments.
  /// Solver and condition as symmetric_indefinite.
  general,
};

/// "spd", "symmetric_indefinite", "complex_symmetric" or "general".
std::string to_string(MatrixClass cls);

}  // namespace pum
