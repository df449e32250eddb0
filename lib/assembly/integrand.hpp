#pragma once
// One term of a weak form, generic in the system scalar (double, std::complex<double>) and in the
// number of field components (MFEM's integrators). The approximation space stays real and scalar:
// a vector or complex problem uses the same PU × basis functions ψ_a for every component.
//
// DOF layout of a system with C components over a space of n DOFs (component-blocked):
//   global unknown of (component c, space DOF d) = c·n + d, multipliers (if any) after C·n;
//   local index at a point with m non-zero shapes = c·m + a, a indexing ShapeEvaluation::dofs.
// Blocking by component keeps every component's block the scalar problem's matrix, so dependency
// removal and direct imposition act on the same space DOFs in every component.
#include <complex>

#include <Eigen/Dense>

#include "space/approximation_space.hpp"

namespace pum {

template <class Scalar>
using LocalMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <class Scalar>
using LocalVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// A point at which integrands are evaluated. `weight` includes the area or length measure;
/// `normal` is the outward unit normal on the boundary and zero inside; `segment` is the boundary
/// segment (Domain::segments()) of a boundary point, −1 inside; `region` the tag of the cell it
/// belongs to (QuadratureCell::region, 0 unless the rule sets one).
struct IntegrationPoint {
  Vec2 x;
  double weight = 0.0;
  Vec2 normal = Vec2::Zero();
  Index segment = -1;
  int region = 0;
};

/// At a point, add_matrix adds w·a(ψ_b e_d, ψ_a e_c) into local(c·m + a, d·m + b) and add_vector
/// adds w·l(ψ_a e_c) into local(c·m + a); the blocks are sized (C·m)² and C·m by the assembler
/// (C = components(), m = s.size()). Integrands are const and called from several threads at once:
/// they must not keep scratch in members.
template <class Scalar>
class Integrand {
 public:
  virtual ~Integrand() = default;
  /// Which derivatives of the shape functions the term needs.
  virtual Derivatives needs() const { return Derivatives::gradients; }
  virtual bool has_matrix() const { return false; }
  virtual bool has_vector() const { return false; }
  virtual void add_matrix(const ShapeEvaluation&, const IntegrationPoint&, LocalMatrix<Scalar>&) const {}
  virtual void add_vector(const ShapeEvaluation&, const IntegrationPoint&, LocalVector<Scalar>&) const {}
};

using RealIntegrand = Integrand<double>;
using ComplexIntegrand = Integrand<std::complex<double>>;

}  // namespace pum
