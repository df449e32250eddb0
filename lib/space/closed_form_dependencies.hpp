#pragma once
// The linear dependencies of FE P1 hats × the full polynomial space P_p on every node, in closed
// form (issue 15, item 4: dependency detection that costs less than the solve).
//
// The space: N_I the P1 hats of a triangulation (structured FiniteElementHats P1 or an unstructured
// TriangleMeshHats), every node carrying a basis of P_p (PolynomialBasis of degree p with the
// constant, any family: shifted monomials, Legendre; PUM form, Fries & Matthies 2004, §5.7), so
// V = {Σ_I N_I q_I : q_I ∈ P_p}. Its dependencies are the coefficient tuples (q_I) with Σ_I N_I q_I = 0.
//
// Theorem. Let Q(x, y) = A(x) + B1(x) y1 + B2(x) y2 with A, B1, B2 ∈ P_p (degree ≤ p in x, affine
// in y) and Q(x, x) ≡ 0. Then q_I = Q(·, x_I) is a dependency, and on a mesh whose triangles are
// connected through shared edges every dependency is of this form, for exactly one Q. So the
// nullity is m(p) = 3·dim P_p − dim P_{p+1} = p(p + 2) (p = 1: 3, the
// rigid-motion-like relations Σ N_I (x − x_I) = 0, ...; p = 2: 8; p = 8: 80), on any such mesh.
// Proof.
//  - Sufficiency: hats reproduce linears, Σ_I N_I(x) = 1 and Σ_I N_I(x) x_I = x, and Q is affine
//    in y, so Σ_I N_I(x) Q(x, x_I) = Q(x, Σ_I N_I(x) x_I) = Q(x, x) = 0.
//  - One triangle T, vertices a, b, c, barycentrics λ_a = N_a on T: any triple (q_a, q_b, q_c) of
//    P_p is (Q(·, x_a), Q(·, x_b), Q(·, x_c)) for exactly one Q affine in y (the vertices are
//    affinely independent: interpolate each coefficient affinely), and Σ λ_a q_a = Q(x, x) as
//    above; so the triples with Σ λ_a q_a = 0 on T (a polynomial identity: T is open) are exactly
//    the Q with Q(x, x) = 0. The map (A, B1, B2) ↦ A + x1 B1 + x2 B2 from P_p³ onto P_{p+1} is
//    onto (every monomial of degree p + 1 is x1 or x2 times one of degree p), so these Q form a
//    space of dimension m(p).
//  - Gluing: a dependency restricted to a triangle T is a triple with Σ λ_a q_a = 0 on T, i.e. some
//    Q_T. Two triangles sharing the edge (b, c) give Q_T − Q_T' vanishing at y = x_b and y = x_c
//    for every x; being affine in y, it is γ(x) ℓ(y) with ℓ the affine function zero on the line
//    through x_b, x_c, and (Q_T − Q_T')(x, x) = γ(x) ℓ(x) = 0 forces γ = 0. So on an edge-connected
//    mesh Q_T is one Q, and q_I = Q(·, x_I) at every node (every node lies in a triangle).
//  - Discrete check: the exact check works in L2 over the quadrature. Σ_I N_I q_I has degree p + 1
//    on each triangle, so with a rule of positive weights exact for degree 2p + 2 on each triangle
//    (the assembly default) it vanishes at every point exactly when it vanishes on T: the L2 kernel
//    over the points is the kernel above.
// What the code checks before it relies on the theorem (otherwise the exact check runs): the PU is
// P1 hats with one quadrature cell per triangle, each with ≥ dim P_{p+1} points of positive weight
// (necessary for the rule above); every node's basis is a PolynomialBasis with the constant and the
// same degree p ≥ 1; every node lies in a triangle, and the triangles are edge-connected. Q1 hats
// have their own closed form (below); MLS, Shepard, Sibson, and on P1 enrichment on a subset of
// nodes, mixed or orthonormalised bases and the hp-cloud form keep the exact check. What it does not look for: near-dependencies
// that are not exact (residual below the exact check's tolerance without being 0): none on the
// measured spaces (kept residuals ≥ 1e-5 at Legendre degree 8, DependencyOptions::tolerance), and
// the exact check (dependencies.method "exact") is there for them.
//
// Which functions are removed (ClosedFormChoice):
//  - pivoted (the default): K (m × n) holds the coefficients of a basis of the dependencies (row r:
//    Q_r(·, x_I) in node I's basis, from Q's monomial coefficients by the binomial shift to x_I and
//    an interpolation on a unisolvent lattice per basis object), scaled as the exact check scales B
//    (column j times ‖ψ_j‖_L2 over the cells: one evaluation of the space at every point, no
//    matrix) and with orthonormal rows. A column-pivoted QR over the enrichment functions (k ≥ 1:
//    the PU functions, the constants, stay) picks m columns J with a well-conditioned block K_J,
//    and σ_min of the kept columns of B is then ≥ σ_{n−m}(B)·σ_min(K_J). Measured on a CGAL mesh
//    (tests/space/test_closed_form_dependencies.cpp): 0.29–0.67 of σ_{n−m}(B), the best any m
//    columns can keep, against 7e-5..6e-3 of it for the greedy choice below — which is why the
//    closed form does not copy the exact check's set: FE P1 × P4 at 24,000 DOFs solves to an energy
//    error of 1.3e-9 with the pivoted choice, 6.7e-9 with the exact check's (COLAMD) set and
//    1.5e-7 with the greedy one (docs/benchmarks.md).
//  - greedy: the exact check's (k, node) choice (a function is dependent when it lies in the span
//    of the functions before it), from the kernel instead of from B: column j is dependent exactly
//    when some dependency has its last non-zero coefficient at j. Scanning the columns from the
//    last, S ⊂ R^m holds the α whose dependency αᵀK vanishes on the columns scanned so far; column
//    j is dependent when α ↦ αᵀK_j does not vanish on S (‖P_S K_j‖ > 1e-8 · ‖K_j‖), and S then
//    loses that direction; after m columns S = {0}. It equals the exact check's set wherever that
//    keeps the greedy order (n ≤ greedy_limit or the dense path) up to degree 7 in the tests (at 8
//    the exact check's own choice rounds differently): a check of K, kept for that.
//  Neither removes a PU function: a dependency with only k = 0 coefficients would be Σ c_I N_I = 0.
//
// Residual (DependentFunction::residual): for the dependency that removes function j (pivoted:
// the one with coefficient 1 at j and 0 at the other removed functions; greedy: the α ∈ S with the
// largest αᵀK_j) the relative cancellation of Σ_I N_I q_I at the centroid of every triangle,
// max |Σ_I N_I q_I| / max Σ_I N_I |q_I|: round-off when the closed form is right (measured
// ≤ 2e-12 up to degree 5, growing ~10× per degree to 9e-9 at 8), O(1) when a coefficient is
// wrong. A residual ≥ the tolerance makes the detector fall back to the exact check. It checks
// the implementation, not the theorem: that no other dependency exists is the theorem's part.
//
// Cost: O(N·(dim P_p)²·m) for the coefficients, O(n·m²) for the QR of K, the space evaluated once
// at every quadrature point (the norms) and at every centroid (the residuals): no evaluation matrix
// B, no Gram matrix, no sparse QR. Measured 0.01–0.3 s against 2–28 s for the exact check
// (docs/benchmarks.md, "Closed form").
//
// Q1 hats on a tensor grid (FiniteElementHats q1_quadrilateral, nodes x_i × y_j, Nx × Ny ≥ 2 × 2;
// N_ij(x) = N_i(x1) M_j(x2), 1D hats N_i, M_j) × polynomial bases: node (i, j) carries a basis of
// a subspace W_ij ⊂ P_p (ξ-polynomials: PolynomialBasis with or without the constant, the hp-cloud
// form's {1} + degrees 2..p, ConstantBasis on a node without enrichment, any CompositeBasis of
// these; p the largest degree). Dependencies: tuples (q_ij ∈ W_ij) with Σ N_ij q_ij = 0.
// Theorem (PUM form, every W_ij = P_p). Every dependency is
//     q_ij(x) = (x2 − y_j) δ_i(x) + (x1 − x_i) ε_j(x),    δ_i, ε_j ∈ P_{p−1},
// one δ per vertical grid line and one ε per horizontal one; (δ_i, ε_j) and
// (δ_i + (x1 − x_i)φ, ε_j − (x2 − y_j)φ), φ ∈ P_{p−2}, give the same q and nothing else does, so
// the nullity is (Nx + Ny)·dim P_{p−1} − dim P_{p−2} = (Nx + Ny)·p(p + 1)/2 − p(p − 1)/2 (P1:
// Nx + Ny, one per grid line, e.g. Σ_i N_i(x1)M_j(x2)(x1 − x_i) = 0 for each j; P2: 3(Nx + Ny) − 1;
// P4: 10(Nx + Ny) − 6): it grows with the grid, unlike P1's p(p + 2).
// Proof.
//  - Sufficiency: Σ_j M_j(x2)(x2 − y_j) = 0 (1D hats reproduce affine functions), so
//    Σ_ij N_i M_j (x2 − y_j) δ_i = Σ_i N_i δ_i · 0 = 0; the same for ε in x1.
//  - Completeness: write Q(x; s, t) = Σ_ij q_ij(x) N_i(s) M_j(t), an element of P_p ⊗ (S_x ⊗ S_y)
//    (S_x, S_y the 1D piecewise linears; (q_ij) ↦ Q is one-to-one), so Σ N_ij(x) q_ij(x) = Q(x; x1, x2).
//    Expand Q in the bases {1, s, (s − x_i)_+ : 0 < i < Nx − 1} ⊗ {1, t, (t − y_j)_+}. Across the
//    interior line x1 = x_i, inside one row of elements, the piecewise polynomial Q(x; x1, x2)
//    jumps by (x1 − x_i)·Σ_β c_{iβ}(x) b_β(x2) (c_{iβ} the coefficients of (s − x_i)_+ b_β(t)); a
//    dependency vanishes on both elements, so Σ_β c_{iβ}(x) b_β(x2) = 0 on every row, and the
//    same jump argument across the lines x2 = y_j gives c_{i,(t−y_j)+} = 0 and c_{i,1} + x2 c_{i,t} = 0:
//    the (s − x_i)_+ part is (s − x_i)_+ (t − x2) δ_i(x), δ_i ∈ P_{p−1}. Likewise the (t − y_j)_+
//    part is (t − y_j)_+ (s − x1) ε_j(x), and the rest A + sB + tC + stD (A..D ∈ P_p) must satisfy
//    A + x1 B + x2 C + x1 x2 D = 0: the kernel of P_p⁴ → P_{p+1} ⊕ span{x1^a x2^b : a + b = p + 2,
//    a, b ≥ 1}, which is onto, of dimension 4 dim P_p − dim P_{p+1} − (p + 1) = p(3p + 5)/2. Total
//    (Nx − 2 + Ny − 2)·dim P_{p−1} + p(3p + 5)/2 = the count above, which the (δ, ε) family
//    attains (its only redundancy being φ): so it is all of them.
//  - Any W_ij ⊂ P_p (hp-cloud, partial enrichment, mixed degrees): a dependency of the smaller
//    space is one of the PUM space with q_ij ∈ W_ij, so the kernel is {(δ, ε) : q_ij ∈ W_ij ∀ ij}:
//    2 linear conditions per node for the hp-cloud form (W = P_p minus the two degree-1 functions:
//    ∇q(x_ij) = 0 with monomials; the Legendre coefficients of ξ, η zero with Legendre), dim P_p − 1
//    for a node with {1}. No count in closed form is claimed for these: the kernel is the null space
//    of these conditions (column-pivoted QR of the equilibrated constraint matrix, at most
//    2·Nx·Ny × (Nx + Ny)·dim P_{p−1} for hp-cloud). Measured: monomial hp-cloud P_p,
//    Nx, Ny ≥ p: (Nx + Ny − 1)·p(p − 1)/2 (q_ij = (x1 − x_i)(x2 − y_j)(φ_i + ψ_j), φ, ψ ∈ P_{p−2});
//    Legendre hp-cloud P4: 4(Nx + Ny) + 2 from 6 × 6 nodes on (130 on 16 × 16, the k60_p4 case),
//    P3: 2(Nx + Ny) − 3 from 5 × 5 on; P2 as monomial (Nx + Ny − 1).
//  - Discrete check: Σ N_ij q_ij is on each element in P_{p+1} ⊕ span{x1^a x2^b : a + b = p + 2,
//    a, b ≥ 1} (degree ≤ p + 1 in each variable), so a rule of positive weights exact for degree
//    2p + 2 per variable (the assembly's tensor Gauss rule) sees exactly this kernel.
// What the code checks (otherwise the exact check runs): Q1 FiniteElementHats, one cell per element
// with ≥ dim P_{p+1} + p + 1 points of positive weight, every node's basis one of the polynomial
// kinds above with independent functions, the dense work within limits (the constraints' QR
// ≤ 4e9 flops, a dense K ≤ 3e7 entries, the sparse one's m³ ≤ 1e10: PUM Q1 × P2 up to ~7·10⁵
// DOFs). The removed functions: the pivoted choice above (the PU functions, k = 0, stay).
// Residual: every kernel column's relative cancellation at two points per element (centre and
// (0.31, 0.73) of it), measured ≤ 5e-14 up to p = 3, ≤ 1.2e-12 at p = 4, 4e-10 at hp-cloud p = 6;
// ≥ tolerance falls back to the exact check.
// Cost. PUM form: K is sparse (node (i, j)'s functions are touched by δ_i and ε_j only: ≤ 2 dim P_{p−1}
// non-zeros per row), stored sparse, and the pivoted QR runs as a greedy in K's own coordinates
// (Q_a · Q_b = k_a G⁻¹ k_bᵀ with G = K̃ᵀK̃, m × m: O(m³) in matrix products, no Q; the rows' residuals
// brought up to date lazily from a heap): the same pivots as the dense QR of Q, ties between rows
// equal by the grid's symmetry broken by a fixed rule instead of by round-off (so the set can differ
// from the dense QR's, not its volume |det Q_J|). Q1 × P2 at 10,086 DOFs (m = 245): 0.04–0.10 s
// against 1.0–1.3 s for the dense QR of Q and 12 s for the exact check; 0.37–0.71 s at 39,366 DOFs
// (m = 485; the dense QR: 18.8 s), 1.3 s at 99,846 (m = 773; the solve 5–7 s); Q1 × P4 at 100,860
// DOFs (m = 1,634): 6 s under load 6 (12 s on an idle machine before the panels and the heap;
// the solve 20–35 s, the system being numerically singular there). With constraints (hp-cloud, partial, mixed) K = (per node) a dense null space: K dense,
// the dense QR as for P1, 0.07–0.14 s on k60_p4 (m = 130) against 2 s (docs/benchmarks.md).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "quadrature/quadrature_point.hpp"
#include "space/approximation_space.hpp"
#include "space/linear_dependency.hpp"

namespace pum {

/// Which m functions are removed (the header): `pivoted`, the default, a well-conditioned choice
/// among the enrichment functions; `greedy`, the exact check's (k, node) choice (for comparisons).
enum class ClosedFormChoice { pivoted, greedy };

/// m(p) = 3·dim P_p − dim P_{p+1} = p(p + 2): the number of dependencies of P1 hats × P_p on an
/// edge-connected mesh (p ≥ 0).
Index closed_form_dependency_count(int degree);

/// The degree p when `space` and `cells` meet the hypotheses above (P1 hats, one cell per triangle
/// with ≥ dim P_{p+1} points of positive weight, P_p with the constant on every node, p ≥ 1, every
/// node in a triangle, edge-connected), else nullopt.
std::optional<int> closed_form_degree(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells);

/// The PUM nullity of Q1 hats on an nx_nodes × ny_nodes tensor grid × the full P_p on every node
/// (the Q1 theorem above): (Nx + Ny)·dim P_{p−1} − dim P_{p−2} = (Nx + Ny)·p(p + 1)/2 − p(p − 1)/2.
Index q1_pum_dependency_count(Index nx_nodes, Index ny_nodes, int degree);

/// The degree p when `space` and `cells` meet the Q1 hypotheses (structured Q1 hats, one cell per
/// element with ≥ dim P_{p+1} + p + 1 points of positive weight, every node's basis polynomial in
/// ξ — ConstantBasis, PolynomialBasis or a CompositeBasis of these — of degree ≤ p, p ≥ 1 the
/// largest), else nullopt.
std::optional<int> q1_closed_form_degree(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells);

/// The closed form's kernel (dof_count × m, column r: dependency r's coefficient of every function)
/// when the P1 or the Q1 hypotheses hold, else nullopt: for the tests that compare its span with B's
/// null space.
std::optional<Eigen::MatrixXd> closed_form_kernel(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells);

/// The dependent functions of `space` from the closed form (report.closed_form = true, functions,
/// dependent, tolerance = `tolerance`; seconds left 0), or nullopt when the hypotheses do not hold
/// or a residual is not below `tolerance` (then the exact check must run).
std::optional<DependencyReport> closed_form_dependencies(const ApproximationSpace& space,
                                                         const std::vector<QuadratureCell>& cells, double tolerance,
                                                         ClosedFormChoice choice = ClosedFormChoice::pivoted);

}  // namespace pum
