#pragma once
// Finite-element P1 hat functions on an unstructured triangle mesh as a partition of unity
// (Fries & Matthies 2004, §4.1: φ_i is the hat of node i, linear on each triangle): FE hats on any
// polygonal domain, from a generated mesh (geometry/mesh_generation.hpp) or a Gmsh file
// (geometry/gmsh_reader.hpp). Interpolating, consistency order 1, gradients piecewise constant.
// The element of a point is found with a Boost.Geometry rtree of the triangles' boxes and a
// barycentric test: no index arithmetic, so any mesh works.
#include <memory>
#include <string>
#include <vector>

#include "geometry/triangle_mesh.hpp"
#include "pu/partition_of_unity.hpp"

namespace pum {

class TriangleMeshHats final : public PartitionOfUnity {
 public:
  /// The nodes of the PU are the mesh's nodes, in its order. `description` goes into name()
  /// (e.g. "generated, size=0.1" or the file name).
  explicit TriangleMeshHats(TriangleMesh mesh, std::string description = "");
  ~TriangleMeshHats() override;
  TriangleMeshHats(TriangleMeshHats&&) noexcept;

  /// The three hats of the triangle locate(x) returns: barycentric coordinates, their constant
  /// gradients, zero Hessians. Outside the mesh (further than 1e-10 in barycentric coordinates
  /// from every triangle): PartitionOfUnityError.
  void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const override;
  using PartitionOfUnity::evaluate;  // the candidates overload: the rtree query is the search

  Index node_count() const override { return mesh_.node_count(); }
  const Vec2& node(Index i) const override { return mesh_.node(i); }
  /// The bounding box of node i's triangles.
  Box support_box(Index i) const override;
  /// The union of node i's triangles as one counter-clockwise polygon (its link, closed through i
  /// for a boundary node; collinear vertices kept). A node whose triangles meet only at the node
  /// (a pinched, non-manifold vertex) gets its support box instead, which contains the support.
  SupportGeometry support_geometry(Index i) const override;
  bool is_interpolating() const override { return true; }
  Derivatives smoothness() const override { return Derivatives::gradients; }
  int consistency_order() const override { return 1; }
  /// One cell per triangle (triangle_quadrature), exact to `degree`: the hats' kinks lie on the
  /// cell edges.
  std::vector<QuadratureCell> element_quadrature(int degree) const override;
  std::string name() const override;

  /// The triangle holding x: the lowest index of the triangles whose barycentric coordinates at x
  /// are all ≥ −1e-14·(1 + |v0|/h) (rounding), so a point on an edge shared by two triangles gets the
  /// lower-indexed one whatever the rounding; failing that, the triangle with the largest
  /// smallest coordinate if that is ≥ −1e-10 (just outside the mesh boundary); else −1.
  Index locate(const Vec2& x) const;
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  /// λ_k(x) = λ_k(v0) + g_k·(x − v0) for triangle e: v0 and the gradients g_0..g_2.
  struct Affine {
    Vec2 origin;
    Eigen::Matrix<double, 3, 2> gradients;
    double rounding = 0.0;  ///< barycentric slack of a point on an edge
  };
  Eigen::Vector3d barycentric(Index e, const Vec2& x) const;

  TriangleMesh mesh_;
  std::string description_;
  std::vector<Affine> affine_;
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace pum
