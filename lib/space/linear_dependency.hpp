#pragma once
// Detection of linearly dependent shape functions of an enriched partition-of-unity space.
//
// The phenomenon (Fries & Matthies 2004, §5.7 last paragraphs and §6.7; Strouboulis, Babuška &
// Copps 2000, "The design and analysis of the Generalized Finite Element Method", CMAME 181):
// the products ψ_ik = φ_i L_ik need not be linearly independent. With a PU that reproduces
// polynomials of degree n and polynomial local bases, the span of Σ_i φ_i p(x) for p of degree
// ≤ n is met twice: e.g. P1 hats × {1, ξ, η} satisfy Σ_i φ_i (x − x_i) = 0, Σ_i φ_i (y − y_i) = 0
// and Σ_i φ_i (x y_i − x_i y) = 0, so the Galerkin matrix is singular (nullity 3 on any mesh;
// Q1 hats, products φ_a(x)φ_b(y), even have one per grid line: (nx + 1) + (ny + 1)).
// Meshfree PUs (MLS) are rational, so the same combinations vanish only "nearly" (to the MLS
// consistency residual), and a node carrying two bases with a common function (a constant in
// both a polynomial and a corner basis) duplicates that function outright.
//
// The test is in L2 over a quadrature: B_qj = sqrt(w_q) ψ_j(x_q) / ‖ψ_j‖_L2, so BᵀB is the
// diagonally scaled Gram matrix, and the columns of B are processed greedily left to right:
// ψ_j is dependent when the part of it outside the span of the columns kept before it has a
// relative L2 norm below the tolerance. Two checks, each a greedy pass:
//  - local: per node, its own functions φ_i L_i0, φ_i L_i1, ... (dense, over the points where
//    φ_i ≠ 0), in the order k = 0, 1, ...: catches a duplicated function in one node's basis (e.g.
//    a constant in both a polynomial and a corner basis). Classical Gram–Schmidt applied twice
//    against the kept columns only: Householder QR without pivoting would use the dependent
//    columns' round-off residuals as pivots and pass that noise on to the later columns.
//  - global: all remaining columns, ordered by (k, node), so that every node's first function (the
//    PU function itself when the basis starts with the constant) is kept before any enrichment
//    function is looked at: a rank-revealing sparse QR (SuiteSparseQR through Eigen's SPQR,
//    SPQR_ORDERING_FIXED so that the columns are not reordered, Heath's pivot test with threshold =
//    tolerance on the unit-norm columns); the reported residual of a dead column is the tail of
//    Qᵀ b_j below the rows of the live columns before it. Removing the dependent columns leaves
//    the span unchanged (up to the tolerance) and a space of full rank (which may still be
//    ill-conditioned: σ_min/σ_max ≈ 1e-12 for P1 × Legendre degree 8). The global check takes
//    only the enriched nodes' functions and the PU functions that overlap them (at a quadrature
//    point): for a locally linearly independent PU every dependency lies among these (the
//    argument is at the code), so enriching a few nodes costs a QR of their neighbourhood.
// Cost: the (k, node) order puts all PU functions first, and the projection of the enrichment
// columns onto the complement of the PU's span is dense (it involves the inverse of the PU mass
// matrix), so R has a dense block of order dof_count − node_count: P1 33×33 cells × {1, ξ, η}
// takes ≈ 30 s in SPQR (nnz(R) = 4.1e6, reference BLAS), where SPQR's default COLAMD ordering
// takes 0.26 s (nnz(R) = 2.3e5) but does not make the greedy (k, node) choice.
#include <vector>

#include "quadrature/quadrature_point.hpp"
#include "solvers/linear_solver.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// Which check found a dependent function.
enum class DependencyCheck { local, global };

struct DependencyOptions {
  /// ψ_j is dependent when the part of it outside the span of the functions kept before it has a
  /// relative L2 norm below `tolerance` (relative to ‖ψ_j‖; in (0, 1), else InputError
  /// "tolerance"). Default 1e-6, from the residuals measured in tests/space/test_linear_dependency.cpp:
  ///  - exact dependencies (FE hats × polynomials, duplicated functions, MLS order 1 × {1, ξ, η}):
  ///    ≤ 1.3e-13 for polynomial degree ≤ 3, but up to 1e-7..1e-6 for P1 (5×5 cells) × Legendre
  ///    degree 8, where round-off is amplified by the conditioning of the kept functions
  ///    (σ_min/σ_max ≈ 1.2e-12 after the removal); 1e-8 leaves 7 of its 80 exact dependencies;
  ///  - genuine (kept) functions: ≥ 2e-3 (MLS, Shepard × {1, ξ, η}), ≥ 2e-2 (P1/Q1 × degree ≤ 3),
  ///    ≥ 1e-5 for Legendre degree 8 (1e-5 and 1e-6 find the same 80).
  /// So 1e-6 separates every measured case, with a margin of only ~10 at degree 8: high-degree
  /// bases are where the tolerance matters.
  double tolerance = 1e-6;
  bool local = true;   ///< per node: the node's own functions φ_i L_ik over its support
  bool global = true;  ///< all functions: rank-revealing sparse QR (SPQR)
  /// Up to this many columns the global check keeps SPQR's fixed column order (the greedy choice:
  /// PU functions are never the ones removed); above it, COLAMD's fill-reducing order (about 100×
  /// faster at 3500 functions), whose dead set is another basis of the same span: which functions
  /// are removed then depends on the ordering, the span and the count do not.
  Index greedy_limit = 1200;
};

struct DependentFunction {
  Index node = 0;
  int basis_index = 0;  ///< k within node's local basis
  Index dof = 0;        ///< global DOF = space.first_dof(node) + basis_index
  DependencyCheck found_by = DependencyCheck::global;
  double residual = 0.0;  ///< the relative norm that was below the tolerance (0 for ‖ψ_j‖ = 0)
};

struct DependencyReport {
  Index functions = 0;                       ///< dof_count of the space
  std::vector<DependentFunction> dependent;  ///< ascending dof, no repeats
  Index local_count() const;
  Index global_count() const;
  double tolerance = 0.0;
  double seconds = 0.0;
  /// The DOFs that are kept, ascending (functions − dependent.size() entries).
  std::vector<Index> kept_dofs() const;
};

/// Detects linearly dependent shape functions of `space` in L2 over the quadrature `cells` (points
/// in the space's length unit, weights = area measure; the assembly rule is the natural choice: it
/// must integrate ψ_i ψ_j well enough that the Gram matrix is not rank deficient by
/// under-integration). A plain PU (space.is_plain_pu()) returns at once with nothing dependent: a PU
/// alone has no extrinsic dependencies (its own near-dependencies are the PU's business, §4.6).
/// Otherwise every function with ‖ψ_j‖ = 0 over the points (a node without points, an empty
/// `cells`) is dependent with residual 0. Throws InputError("tolerance") for a tolerance outside
/// (0, 1), what the PU throws at a point where it cannot be formed (PartitionOfUnityError), and
/// SolverError if SPQR fails.
DependencyReport detect_linear_dependencies(const ApproximationSpace& space,
                                            const std::vector<QuadratureCell>& cells,
                                            const DependencyOptions& options = {});

/// The column-scaled evaluation matrix B (total_points(cells) × dof_count): one row per quadrature
/// point q (cells in order, points in order), B_qj = sqrt(w_q) ψ_j(x_q) / ‖ψ_j‖_L2 with
/// ‖ψ_j‖² = Σ_q w_q ψ_j(x_q)², so BᵀB is the diagonally scaled Gram (mass) matrix. Columns with
/// ‖ψ_j‖ = 0 (a function vanishing at every point) stay zero (and are dependent). Points with
/// w_q ≤ 0 (only the fallback fans of background_cell_quadrature have them) give zero rows. Exact
/// zeros are not stored.
/// The unscaled evaluation matrix sqrt(w_q) ψ_j(x_q) (rows as scaled_evaluation_matrix) and its
/// column norms ‖ψ_j‖_L2 (`norms`, dof_count).
SparseMatrix weighted_evaluation_matrix(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                        Eigen::VectorXd& norms);

SparseMatrix scaled_evaluation_matrix(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells);

}  // namespace pum
