#pragma once
// Finite-element hat functions on a structured mesh of a box as a partition of unity
// (Fries & Matthies 2004, §4.1): P1 triangles (each cell split along its diagonal from lower left
// to upper right) or Q1 quadrilaterals. Interpolating (Kronecker delta), consistency order 1.
#include <span>
#include <vector>

#include "geometry/node_cloud.hpp"
#include "pu/fe_element.hpp"
#include "pu/partition_of_unity.hpp"

namespace pum {

class FiniteElementHats final : public PartitionOfUnity {
 public:
  /// `box`: the meshed rectangle (positive width and height, length units); `nx`, `ny` ≥ 1 cells
  /// per direction (InputError "pu.cells"). Nodes: (nx+1)(ny+1), node (i, j) is j(nx+1) + i,
  /// exactly regular_grid(box, nx+1, ny+1).
  FiniteElementHats(const Box& box, Index nx, Index ny, FeElement element);

  /// The 3 (P1) or 4 (Q1) hats of the element holding x. A point on an edge shared by several
  /// elements belongs to the element of locate(). Outside the closed box: PartitionOfUnityError.
  /// Hessians: zero for P1; for Q1 only ∂xy ≠ 0 inside an element.
  void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const override;
  using PartitionOfUnity::evaluate;  // the candidates overload: no cell-wise search here

  Index node_count() const override { return nodes_.size(); }
  const Vec2& node(Index i) const override { return nodes_.points[static_cast<std::size_t>(i)]; }
  /// The union of the cells around node i.
  Box support_box(Index i) const override;
  /// Q1: the support box (exact). P1: the union of the node's triangles as a counter-clockwise
  /// polygon — the hexagon of its six neighbours inside the mesh, cut where the node lies on the
  /// boundary (then the node itself is a vertex).
  SupportGeometry support_geometry(Index i) const override;
  bool is_interpolating() const override { return true; }
  Derivatives smoothness() const override { return Derivatives::gradients; }
  int consistency_order() const override { return 1; }
  /// One cell per element (pu/fe_quadrature.hpp).
  std::vector<QuadratureCell> element_quadrature(int degree) const override;
  std::string name() const override;

  /// Elements for integration: nx·ny quads or 2·nx·ny triangles. Triangles 2c and 2c+1 split
  /// cell c = j·nx + i: 2c below the diagonal (ξ ≥ η), 2c+1 above.
  Index element_count() const { return element_count_; }
  /// Node indices of element e, counter-clockwise (3 for P1, 4 for Q1, starting at the lower left).
  std::span<const Index> element_vertices(Index e) const;
  /// The cell that holds element e (for a P1 triangle: its bounding box).
  Box element_box(Index e) const;
  /// The element holding x: the cell by floor((x − lo)/h) clamped to the mesh, so points on an
  /// edge or vertex go to the cell above/right of it (the last cell on the upper/right boundary),
  /// and, inside a cell, the lower triangle for ξ ≥ η. Throws PartitionOfUnityError outside the box.
  Index locate(const Vec2& x) const;

  FeElement element() const { return element_; }
  const Box& box() const { return box_; }
  Index cells_x() const { return nx_; }
  Index cells_y() const { return ny_; }
  const NodeCloud& nodes() const { return nodes_; }

 private:
  Box box_;
  Index nx_, ny_;
  FeElement element_;
  double hx_, hy_;
  NodeCloud nodes_;
  Index element_count_;
  int vertices_per_element_;
  std::vector<Index> connectivity_;  // element_count × vertices_per_element
};

}  // namespace pum
