#pragma once
// The one contract every partition of unity fulfils (Shepard, MLS, FE hats, Sibson, Laplace):
// evaluate at a point x, get the nodes whose functions are non-zero there, their values and,
// on request, gradients and Hessians. Everything above (spaces, assembly, enrichment) sees
// only this interface, so any PU combines with any local basis.
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/types.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// The non-zero PU functions at one point. Shapes: n = nodes.size();
/// values n, gradients n×2 (∂x, ∂y), hessians n×3 (∂xx, ∂xy, ∂yy).
/// Only what was asked for (Derivatives) is filled in; the rest is left sized 0.
/// The exact support of one PU function, for geometric tests (does a crack cut it, does it hold
/// a tip). `box` contains the support for every shape. circle: {|x − centre| < radius};
/// box: the open box itself; polygon: the open polygon `polygon` (counter-clockwise, open ring),
/// e.g. the union of an FE node's elements. The default of PartitionOfUnity::support_geometry
/// is the support box: exact for rectangular supports, conservative (too large) otherwise.
struct SupportGeometry {
  enum class Shape { circle, box, polygon };
  Shape shape = Shape::box;
  Box box;
  Vec2 centre{0.0, 0.0};       ///< circle
  double radius = 0.0;         ///< circle
  std::vector<Vec2> polygon;   ///< polygon
};

struct PuEvaluation {
  std::vector<Index> nodes;
  Eigen::VectorXd values;
  Eigen::MatrixX2d gradients;
  Eigen::MatrixX3d hessians;
  Index size() const { return static_cast<Index>(nodes.size()); }
  /// The Kronecker-delta limit at a node: φ = 1 for nodes[local], 0 for the others, and zero
  /// derivatives (values, gradients, hessians already sized as the caller asked).
  void set_kronecker_delta(Index local) {
    values.setZero();
    values(local) = 1.0;
    gradients.setZero();
    hessians.setZero();
  }
};

class PartitionOfUnity {
 public:
  virtual ~PartitionOfUnity() = default;

  /// Evaluates all PU functions that are non-zero at x. `out` is overwritten (its storage is
  /// reused, so pass the same object in a loop). Throws PartitionOfUnityError where the PU
  /// cannot be formed at x (too few neighbours, singular moment matrix, outside the mesh).
  /// Thread-safe: const and without shared scratch.
  virtual void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const = 0;

  /// Cell-wise neighbour search: one tree query per integration cell, then a cheap filter per
  /// point. Candidate nodes for every point of `box`: ascending, a superset of the nodes whose
  /// functions are non-zero anywhere in the box. Empty: this PU has no cell-wise search
  /// (evaluate searches per point), or no support reaches the box; the per-point evaluate is
  /// right in both cases.
  virtual void candidates(const Box& /*box*/, std::vector<Index>& out) const { out.clear(); }
  /// evaluate(x, what, out) with the neighbour search restricted to `candidates` (from
  /// candidates() of a box that contains x). Same nodes in the same order and the same numbers
  /// as evaluate(x, what, out). A point outside that box is the caller's error and is not
  /// detected: the result is then the PU of the candidates only (nodes may be missing).
  /// The default ignores `candidates` and calls evaluate(x, what, out). Thread-safe alike.
  virtual void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out,
                        std::span<const Index> /*candidates*/) const {
    evaluate(x, what, out);
  }

  virtual Index node_count() const = 0;
  virtual const Vec2& node(Index i) const = 0;
  /// A box that contains the support of node i (for integration and enrichment Gram matrices).
  virtual Box support_box(Index i) const = 0;
  /// The support of node i as exactly as the PU knows it (SupportGeometry); the default is
  /// support_box(i). Circles for circular MLS/Shepard supports, polygons for FE hats.
  virtual SupportGeometry support_geometry(Index i) const {
    SupportGeometry g;
    g.box = support_box(i);
    return g;
  }
  /// Kronecker-delta property φ_i(x_j) = δ_ij: essential BCs may be imposed directly.
  virtual bool is_interpolating() const = 0;
  /// Highest derivative the functions have almost everywhere (FE P1 hats: 1 with zero Hessian).
  virtual Derivatives smoothness() const { return Derivatives::hessians; }
  /// How far inside the domain (along the inward normal, in the nodes' length unit) the boundary
  /// flux must be evaluated: 0 when the gradient on the boundary is the one-sided limit (every PU
  /// but the natural-neighbour ones, whose gradient on the hull is tangential only, see
  /// natural_neighbour.hpp). The Nitsche terms and their β estimate take their points there.
  virtual double boundary_flux_inset() const { return 0.0; }
  /// Polynomial degree the PU reproduces exactly (Shepard 0, MLS n, P1/Q1 1, Sibson/Laplace 1).
  virtual int consistency_order() const = 0;
  /// Integration on the PU's own mesh: one cell per element with a rule exact to `degree`
  /// (FE hats). Empty: the PU is meshfree and is integrated on background cells.
  virtual std::vector<QuadratureCell> element_quadrature(int degree) const {
    (void)degree;
    return {};
  }
  /// The Voronoi cells of the nodes (counter-clockwise polygons, clipped to the hull), for
  /// stabilised nodal integration (natural-neighbour PUs). Empty: not offered.
  virtual std::vector<std::vector<Vec2>> voronoi_cells() const { return {}; }
  /// A short name for reports, e.g. "mls(order=2, weight=cubic_spline)".
  virtual std::string name() const = 0;
};

}  // namespace pum
