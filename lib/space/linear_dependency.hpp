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
// The pipeline's defaults call this only where it is needed (problem/pipeline.cpp): the stiffness
// screen lets the solve's Cholesky factor of K decide first where a screen may pass
// (screen_may_pass), and treatment "auto" perturbs instead of removing where the space shows its
// dependencies and no closed form gives them; docs/benchmarks.md, "The defaults decided".
// Cost (issue 15): SPQR on B itself cost up to 30× the solve (reference BLAS: Sibson × P10 on 5×5
// nodes, MLS 2 with the cut-off crack functions, Q1 × degree 4 at k = 60). The global check now
// runs in three stages, each exact in what it decides:
//  1. Gram screen. G = BᵀB of the checked columns has unit diagonal. If CHOLMOD (dense: Eigen's
//     LLT) factorises G − screen_margin · tolerance² · I, then λ_min(G) > screen_margin · tolerance²
//     (Sylvester's law of inertia) and nothing is dependent: the greedy residual r_j of column j
//     against any set S of columns before it has r_j² = 1/(G_{S∪j}⁻¹)_jj ≥ λ_min(G_{S∪j}) ≥
//     λ_min(G) (interlacing), in any order. The test squares the tolerance (1e-12) only to *skip*
//     the QR: a G nearer to singular than 100·tol² goes on to stage 2, so the screen can skip a QR
//     that would find nothing, never hide a dependency; the margin 100 covers the factorisation's
//     round-off (a backward error of a few ε‖G‖, solvers' smallest_eigenvalue_exceeds). (Until
//     session 13 a Lanczos run on G⁻¹ estimated λ_min instead; on a G as ill-conditioned as
//     Shepard 6 × 6 × P6's, λ_min ≈ 7e-16, it overestimated by ~10⁵ and passed.) Most enriched
//     spaces have no dependency at all (cracks, plane waves): their check costs one Cholesky.
//     Which spaces are screened (DependencyOptions::screen unset, the default): all, except those
//     where the screen must fail, because there its Cholesky is pure overhead
//     (1.3× the check with OpenBLAS on the high-degree spaces, docs/benchmarks.md):
//      (a) the PU reproduces linear polynomials (consistency_order() ≥ 1: FE hats, MLS n ≥ 1,
//          Sibson/Laplace) and every node's basis spans ξ and η (a polynomial or harmonic basis
//          of degree ≥ 1 from degree ≤ 1 on: PUM form). Then Σ_i φ_i (x − x_i) = x − x = 0, i.e.
//          Σ_i ρ_i φ_i ξ_i = 0 (and the same in y): G is singular in exact arithmetic, its λ_min
//          at round-off, far below screen_margin · tolerance²;
//      (b) the local check kept a function whose residual against its node's kept functions is
//          below √screen_margin · tolerance: that residual r is ‖Bx‖ for an x with x_j = 1, so
//          λ_min(G) ≤ ‖Bx‖²/‖x‖² ≤ r² < screen_margin · tolerance² (G_SS is a principal
//          submatrix of G: the node's kept functions are all among the global columns).
//      (c) an order-0 PU (Shepard) with the full polynomials of degree ≥ 6 on every node, and
//          the Gram matrix of a two-node patch (the node with the smallest x + y, a corner of
//          the cloud, and its nearest node: their functions, over the points in their support
//          boxes) has an eigenvalue below screen_margin · tolerance² / 2: it is a principal
//          submatrix of G, so λ_min(G) is below the floor too (interlacing). Shepard × P_p has
//          near-dependencies from p ≈ 6 on, worst at the corners, where the supports are cut
//          (p_enrichment's 5 × 5 rectangles × P8: the patch's λ_min 6e-16; Shepard 6 × 6 circles
//          × P6: 1.5e-12, G's own 7e-16). Decided before the assembly, so that M is not summed
//          for a screen that fails, and again on B (without the local check's removals).
//     Either way the QR runs, as it would after the failed screen; and where a screen would pass,
//     the QR finds nothing (every residual ≥ √λ_min(G) > tolerance). So the choice moves the
//     time, never the dependent set. (a) also covers Q1 hats (which reproduce xy on their
//     rectangles) with ξη on every node, e.g. the hp-cloud form adding degrees 2..p:
//     Σ_i φ_i (x − x_i)(y − y_i) = xy − 2xy + xy = 0.
//  2. Up to dense_limit columns, when the rows of B touch ≥ 5 % of them on average (SPQR's fronts
//     would be dense anyway): the greedy pass on an exact row compression of B. ‖Bx‖ is all the
//     greedy test sees, so B may be replaced by any C with CᵀC = BᵀB: consecutive rows (points of
//     neighbouring cells) are grouped and each group replaced by the R of its Householder QR,
//     merged pairwise up a tree (TSQR), and the result triangularised by LAPACK's blocked QR (dgeqrf): an
//     upper-triangular R (n × n) with RᵀR = BᵀB to round-off ε‖B‖ (Householder QR is backward
//     stable, the same order as SPQR's own). The greedy Householder pass with Heath's dead-column
//     test then runs on R in the (k, node) order, always (greedy_limit does not apply): since R is
//     triangular, a reflector spans only the rows between the live count and its column, so the
//     pass costs about (dead columns) × n² instead of n³. The residuals are the tails it tested.
//     Where B's rows touch > 10 % of the columns the compression does not pay (grouped by
//     identical column sets, Sibson × P10's 10,816 rows would only become 9,328) and B's columns
//     go straight into dgeqrf's array (no sparse copy of them, memory advised for huge pages).
//  3. Otherwise: SPQR as before (COLAMD, then the fixed order up to greedy_limit), on the
//     row-compressed B where that has fewer non-zeros (rows of ≥ 32 entries), else on B.
// Above greedy_limit (stages 2 and 3) the dead set is then replaced by a subset selection on the
// null space (DependencyOptions::greedy_limit): the same span, a well-conditioned kept basis (on
// the dense path its residuals against the kept columns come from R, RᵀR = BᵀB, not from B: the
// greedy pass on R's kept columns, a staircase, with the removed ones forced dead).
// Not done: the greedy on G = BᵀB itself (a Cholesky with column deletion, 40× fewer flops than
// B's QR). G rounded to double moves r² by ~ε(1 + ‖x‖)², x the coefficients on the kept
// columns, and with the ill-conditioned kept bases of high degrees that is above tol²: measured,
// it misses exact dependencies from Sibson × P4 on and removes genuine functions of Shepard × P8
// (docs/benchmarks.md, "Spaces with dependencies where the QR must run").
// The residuals the greedy tests agree with SPQR on B to 1e-8 relative where they exceed 1e-10,
// and are both below 1e-10 where they do not (tests/space/test_linear_dependency.cpp, "issue 15");
// the dead sets are the same on every space there; dependencies whose residuals are round-off amplified by ill-conditioned kept
// functions (Legendre degree 8, ~1e-7) may round differently, the count below the tolerance does
// not change. Old variant: screen = false, dense_limit = 0, compress_rows = false.
// Closed form (DependencyOptions::method automatic, the default): FE P1 hats × the full P_p on
// every node, and Q1 hats on their tensor grid × polynomial bases (PUM, hp-cloud, partial or mixed
// degrees), skip all of the above; the dependencies are known there (P1: p(p + 2) of them on any
// edge-connected mesh; Q1: one family per grid line; space/closed_form_dependencies.hpp has the
// theorems and which functions go).
// method exact keeps the checks above for those spaces too.
// Measured in docs/benchmarks.md, "Dependency detection".
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "quadrature/quadrature_point.hpp"
#include "solvers/linear_solver.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// Which check found a dependent function.
enum class DependencyCheck { local, global };

/// What the Gram screen of the global check did.
enum class ScreenOutcome {
  none,     ///< no global check (a plain PU, detect "local"/"none", nothing to check)
  skipped,  ///< not run: DependencyOptions::screen false, or unset and the space shows it must fail
  passed,   ///< G certainly regular: no QR, nothing dependent
  failed,   ///< G not certified: the QR ran
  /// Not run, and no QR: the solve's Cholesky factor of the system matrix K had every relative
  /// pivot above the floor (DependencyHandling::stiffness_screen, problem/pipeline.cpp)
  stiffness,
  /// Not run: treatment "perturb" solves the semi-definite system without knowing the dependent
  /// set, and the stiffness screen (the default) does not look for it
  perturbed,
};

/// "none", "skipped", "passed", "failed", "stiffness", "perturbed" (result.json's
/// dependencies.screen).
constexpr const char* screen_outcome_name(ScreenOutcome o) {
  switch (o) {
    case ScreenOutcome::skipped: return "skipped";
    case ScreenOutcome::passed: return "passed";
    case ScreenOutcome::failed: return "failed";
    case ScreenOutcome::stiffness: return "stiffness";
    case ScreenOutcome::perturbed: return "perturbed";
    case ScreenOutcome::none: break;
  }
  return "none";
}

/// How detect_linear_dependencies decides (enrichment.dependencies.method).
enum class DependencyMethod {
  automatic,  ///< the closed form where it applies (space/closed_form_dependencies.hpp), else exact
  exact,      ///< always the numerical checks above (local, screen, QR)
};

struct DependencyOptions {
  /// ψ_j is dependent when the part of it outside the span of the functions kept before it has a
  /// relative L2 norm below `tolerance` (relative to ‖ψ_j‖; in (0, 1), else InputError
  /// "tolerance"). Default 1e-6, from the residuals measured in tests/space/test_linear_dependency.cpp:
  ///  - exact dependencies (FE hats × polynomials, duplicated functions, MLS order 1 × {1, ξ, η}):
  ///    ≤ 1.3e-13 for polynomial degree ≤ 3, but up to 1e-7..1e-6 for P1 (5×5 cells) × Legendre
  ///    degree 8, where round-off is amplified by the conditioning of the kept functions
  ///    (σ_min/σ_max ≈ 1.2e-12 after the removal); 1e-8 leaves 3 of its 80 exact dependencies
  ///    (the dense greedy on the compressed rows; 7 with SPQR on B);
  ///  - genuine (kept) functions: ≥ 2e-3 (MLS, Shepard × {1, ξ, η}), ≥ 2e-2 (P1/Q1 × degree ≤ 3),
  ///    ≥ 1e-5 for Legendre degree 8 (1e-5 and 1e-6 find the same 80).
  /// So 1e-6 separates every measured case, with a margin of only ~10 at degree 8: high-degree
  /// bases are where the tolerance matters. The closed form (method automatic, FE P1 × P_p) does
  /// not test against it: it bounds only the closed form's own residuals (above it: the exact check).
  double tolerance = 1e-6;
  bool local = true;   ///< per node: the node's own functions φ_i L_ik over its support
  bool global = true;  ///< all functions: rank-revealing sparse QR (SPQR)
  /// Up to this many columns the global check keeps SPQR's fixed column order (the greedy choice:
  /// PU functions are never the ones removed); above it, COLAMD's fill-reducing order (about 100×
  /// faster at 3500 functions). Above it the removed set is any basis complement of the span, and
  /// it is chosen for the conditioning of what is kept (issue 15, the speed_k60 regression), on
  /// both the sparse and the dense path: from the null space N the QR gives, the rows S of N that
  /// QR with column pivoting on Nᵀ picks (σ_min(B_kept) ≥ σ_min(N_S) · σ_r(B), σ_r the smallest
  /// non-zero singular value of B); the greedy or COLAMD order's own choice can keep a basis far
  /// worse than the span (Q1 × Legendre 6 on 6 × 6 cells: σ_min/σ_max 7e-11 kept against 7e-7 for
  /// σ_r; the k = 60 Helmholtz system on it was singular). The residuals reported are then those
  /// against the span of all kept functions (SPQR on the kept columns); where one is not below
  /// the tolerance, the order's dead set stands. The count is the order's, unless N came out
  /// inaccurate (R_LL ill-conditioned) and the kept columns are still rank deficient: then
  /// Heath's test on them removes a few more, each below the tolerance against the rest (Q1 ×
  /// Legendre 6 on 15 × 15 cells: 377 instead of 373).
  Index greedy_limit = 1200;
  /// Global check, first stage: when the Gram matrix G = BᵀB of the checked columns is certainly
  /// regular (CHOLMOD factorises G − screen_margin · tolerance² · I: λ_min(G) above that), no
  /// function can be dependent and the QR is skipped. false: always the QR; true: always the
  /// screen first; unset (the default): the screen unless the space shows that it must fail
  /// (stage 1 of the header, cases (a), (b), (c): a PU reproducing linears times ξ, η on every
  /// node, a local residual below √screen_margin · tolerance, or Shepard × degree ≥ 6 with a
  /// corner patch's Gram matrix below the floor). The choice decides only the time, never the
  /// dependent set: a screen that passes certifies that the QR finds nothing.
  std::optional<bool> screen;
  double screen_margin = 100.0;
  /// Up to this many checked columns, and when B's rows touch on average ≥ 5 % of them, the greedy
  /// QR is dense, on the exact row compression of B (always the greedy (k, node) order:
  /// greedy_limit does not apply); otherwise SPQR on B.
  Index dense_limit = 2500;
  /// Above dense_limit, SPQR runs on the row-compressed B where that has fewer non-zeros; false:
  /// on B itself. screen = false, dense_limit = 0, compress_rows = false is the check as it was
  /// before issue 15 (SPQR on B), kept for the tests that compare the two.
  bool compress_rows = true;
  /// automatic (the default): FE P1 hats × the full P_p on every node and Q1 hats × polynomial
  /// bases take the closed form (space/closed_form_dependencies.hpp: the theorems, no B, no QR of
  /// B; the same count, a better-conditioned removed set) when `global` is on; every other space
  /// the exact check.
  DependencyMethod method = DependencyMethod::automatic;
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
  ScreenOutcome screen = ScreenOutcome::none;
  /// The closed form decided (space/closed_form_dependencies.hpp; screen is then none).
  bool closed_form = false;
  /// The stiffness screen ran (problem/pipeline.cpp): the solve's Cholesky factor of K, its
  /// smallest relative pivot L_jj² / K_pp (NaN when CHOLMOD did not complete a factor), the DOF
  /// and component of column p, and whether it passed (then screen is `stiffness` and nothing
  /// else ran; else the exact check above followed, and screen is its outcome).
  struct StiffnessScreen {
    double smallest_pivot = 0.0;
    double floor = 0.0;  ///< screen_margin · tolerance²
    Index dof = -1;
    int component = 0;
    bool passed = false;
    std::string reason;  ///< why it did not pass: CHOLMOD's reason, or the pivot below the floor
  };
  std::optional<StiffnessScreen> stiffness;
  /// The DOFs that are kept, ascending (functions − dependent.size() entries).
  std::vector<Index> kept_dofs() const;
  /// The dependent DOFs, ascending.
  std::vector<Index> dependent_dofs() const;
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
/// `gram` (optional): the Gram matrix M_ij = Σ_q w_q ψ_i(x_q) ψ_j(x_q) over the points of `cells`
/// with w_q > 0 (Assembler::collect_gram sums it from the assembly's own evaluations; only the
/// lower triangle i ≥ j is read, so the assembler's lower triangle or the full M will do). With it,
/// the local check and a screen that passes need no B (the space is not evaluated again): the
/// local greedy pass runs on each node's block of D⁻¹MD⁻¹ (a Cholesky factor grown column by
/// column; residuals below ~1e-8 read as ~1e-8), the screen on the global columns' block. Where the
/// QR must run (screen skipped or failed), B is built and everything runs as without `gram`.
DependencyReport detect_linear_dependencies(const ApproximationSpace& space,
                                            const std::vector<QuadratureCell>& cells,
                                            const DependencyOptions& options = {}, const SparseMatrix* gram = nullptr);

/// Whether a Gram matrix from the assembly can spare detect_linear_dependencies the evaluation
/// matrix B: the space is enriched, a check is on, and either only the local check is, or the
/// global check's screen runs (not the closed form, not the header's case (a), options.screen not
/// false) and, with the screen unset, is not expected to fail or fails cheaper on M than on B (no
/// node basis of polynomial degree ≥ 6, or at most dense_limit functions). Case (b) shows only
/// after the local check: there the Gram matrix was summed in vain.
bool gram_screen_applies(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                         const DependencyOptions& options);

/// Whether detect_linear_dependencies takes the closed form (space/closed_form_dependencies.hpp):
/// an enriched space, options.global on, method automatic, and FE P1 hats × the full P_p on every
/// node or Q1 hats on their grid × polynomial bases.
bool closed_form_applies(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                         const DependencyOptions& options);

/// Whether the global check of detect_linear_dependencies would begin with a screen that may
/// pass: the space is enriched, options.global is on, the closed form does not apply, and
/// options.screen is true, or unset and the space does not show that the screen must fail (the
/// header's cases (a) and (c); case (b) shows only after the local check). Where it holds, most
/// spaces have no dependency at all, and the pipeline's stiffness screen lets the solve's own
/// Cholesky factor decide first (problem/pipeline.cpp).
bool screen_may_pass(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                     const DependencyOptions& options);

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

/// Columns first .. first + count − 1 of b as a dense block over the rows where any of them is
/// non-zero (in the order the columns meet them): a node's functions over its support.
/// `row_slot` (b.rows() entries, all −1) is scratch and is left all −1.
Eigen::MatrixXd dense_columns(const SparseMatrix& b, Index first, Index count, std::vector<Index>& row_slot);

}  // namespace pum
