#pragma once
// Strong and mixed imposition of u = g (Fries & Matthies 2004, §6.1) that is not a plain
// integrand: Lagrange multipliers and direct nodal imposition, for any scalar type and C
// components (layout: assembly/integrand.hpp). Nitsche and penalty are integrands
// (physics/diffusion_terms.hpp).
#include <functional>
#include <vector>

#include "assembly/assembler.hpp"
#include "geometry/domain.hpp"

namespace pum {

/// Lagrange multipliers λ on Γ_D. Multiplier space: on every Dirichlet segment, continuous
/// piecewise-linear functions on `pieces` equal sub-intervals, independent from segment to
/// segment, so that the jump of ∂u/∂n at a corner is representable (the patch test needs it).
/// Choose pieces so the sub-intervals are no finer than the PU's supports (inf-sup).
/// `points`: a boundary rule on those segments whose pieces do not straddle multiplier pieces.
/// Adds, per component c, the blocks B (rows: multipliers after the C·dofs unknowns) and Bᵀ, and
/// the constraint right-hand side ∫ g_c μ ds, g(c, q) the datum of component c at boundary point q. The assembler must have been created with
/// extra_rows = C·multiplier_count(...); component c's multipliers follow component c−1's.
/// `constrained(c, segment)`: whether component c is prescribed on that segment (empty: every
/// component everywhere); a free component gets no multipliers there (elastic rollers), and the
/// assembler's extra_rows is then multiplier_count(segments, pieces, C, constrained).
Index multiplier_count(const std::vector<Index>& pieces_per_segment);
using ConstrainedComponent = std::function<bool(int component, Index segment)>;
Index multiplier_count(const std::vector<Index>& segments, const std::vector<Index>& pieces_per_segment, int components,
                       const ConstrainedComponent& constrained);
template <class Scalar>
void add_lagrange_multipliers(Assembler<Scalar>& assembler, const Domain& domain, const std::vector<Index>& segments,
                              const std::vector<Index>& pieces_per_segment,
                              const std::function<Scalar(int, const BoundaryQuadraturePoint&)>& g,
                              const std::vector<BoundaryQuadraturePoint>& points,
                              const ConstrainedComponent& constrained = {});
/// Pieces per segment so that each piece is about `spacing` long (at least one).
std::vector<Index> multiplier_pieces(const Domain& domain, const std::vector<Index>& segments, double spacing);

/// The nodes that lie on the given segments (distance ≤ tolerance·diameter of the domain).
std::vector<Index> nodes_on_segments(const PartitionOfUnity& pu, const Domain& domain,
                                     const std::vector<Index>& segments, double tolerance = 1e-10);

/// Direct imposition u_i = g(x_i) for an interpolating PU with one DOF per node: removes the
/// constrained unknowns `dofs` from the system by moving their columns to the right-hand side and
/// setting identity rows and columns, which keeps K symmetric (and positive definite).
template <class Scalar>
void impose_nodal_values(SystemMatrix<Scalar>& k, SystemVector<Scalar>& f, const std::vector<Index>& dofs,
                         const SystemVector<Scalar>& values);

}  // namespace pum
