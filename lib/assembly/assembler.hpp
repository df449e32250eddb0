#pragma once
// The one integration loop (MFEM's BilinearForm idea): it owns the loop over integration points,
// evaluates the approximation space there once, and lets integrands add their terms. Every PDE
// term, every PU and every enrichment goes through this loop.
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "assembly/smoothed_integration.hpp"
#include "quadrature/quadrature_point.hpp"
#include "solvers/linear_solver.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// A point at which integrands are evaluated. normal is the outward unit normal on the
/// boundary and zero inside the domain; weight includes the area or length measure.
struct IntegrationPoint {
  Vec2 x;
  double weight = 0.0;
  Vec2 normal = Vec2::Zero();
};

/// One term of a weak form. At a point, add_matrix adds w·a(ψ_b, ψ_a) into local(a, b) and
/// add_vector adds w·l(ψ_a) into local(a), a and b indexing the shapes in `s` (s.dofs).
class Integrand {
 public:
  virtual ~Integrand() = default;
  /// Which derivatives of the shape functions the term needs.
  virtual Derivatives needs() const { return Derivatives::gradients; }
  virtual bool has_matrix() const { return false; }
  virtual bool has_vector() const { return false; }
  virtual void add_matrix(const ShapeEvaluation&, const IntegrationPoint&, Eigen::MatrixXd&) const {}
  virtual void add_vector(const ShapeEvaluation&, const IntegrationPoint&, Eigen::VectorXd&) const {}
};

/// Accumulates a sparse system of `rows` unknowns (≥ the space's DOFs: extra rows hold
/// multipliers). Triplets are flushed into the matrix in chunks so memory stays bounded.
class Assembler {
 public:
  Assembler(const ApproximationSpace& space, Index rows);

  /// Domain integrals over cells (points of one cell share one local matrix).
  void integrate(const std::vector<QuadratureCell>& cells, std::span<const Integrand* const> terms);
  /// Boundary integrals; consecutive points are grouped like cells.
  void integrate(const std::vector<BoundaryQuadraturePoint>& points,
                 std::span<const Integrand* const> terms);
  /// Smoothed (SCNI) domain integrals, one point per smoothing cell (assembly/smoothed_integration.hpp):
  /// the terms see IntegrationPoint{cell.x, cell.area} and one ShapeEvaluation over the union of
  /// the DOFs non-zero on the cell's edge points or at its node, with `gradients` the smoothed
  /// gradients (1/A_L) Σ_q w_q ψ(x_q) n_q and `values` the values at the node (Kronecker delta
  /// for interpolating PUs; zero for DOFs that vanish there). `pu`, `basis` and `hessians` are
  /// left empty: terms that need them (hessians, the local length scale) do not belong here.
  /// Terms needing Hessians throw InputError("integration.scheme").
  void integrate_smoothed(const std::vector<SmoothingCell>& cells, std::span<const Integrand* const> terms);
  /// A single entry (for blocks that are not products of shapes, e.g. multipliers).
  void add(Index row, Index col, double value);
  void add_rhs(Index row, double value) { rhs_[row] += value; }

  /// The assembled matrix (duplicates summed) and right-hand side.
  SparseMatrix matrix();
  const Eigen::VectorXd& rhs() const { return rhs_; }
  Index points() const { return points_; }
  /// Seconds spent evaluating the space (PU + bases) inside integrate().
  double evaluation_seconds() const { return evaluation_seconds_; }

 private:
  void integrate_group(std::span<const IntegrationPoint> group, std::span<const Integrand* const> terms);
  void flush();

  const ApproximationSpace& space_;
  Index rows_;
  std::vector<Eigen::Triplet<double, int>> triplets_;
  SparseMatrix accumulated_;
  Eigen::VectorXd rhs_;
  std::vector<Index> local_of_;  // global DOF -> local index in the current group, −1 if absent
  std::vector<ShapeEvaluation> shapes_;
  Index points_ = 0;
  double evaluation_seconds_ = 0.0;
};

}  // namespace pum
