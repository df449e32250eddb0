#pragma once
// An unstructured mesh of P1 triangles: the vertices and elements of a finite-element hat PU on
// any polygonal domain (pu/triangle_mesh_hats.hpp). Made by geometry/mesh_generation.hpp (CGAL's
// Delaunay mesher) or read from a Gmsh file (geometry/gmsh_reader.hpp). Immutable after
// construction, which validates it: a mesh that exists is a valid one.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/types.hpp"

namespace pum {

/// A mesh that cannot carry P1 hats: `element` is the offending triangle (or −1), `node` the
/// offending node (or −1). User input (a mesh file), so an InputError (exit 2); `path` is what
/// the caller passed (the file or the JSON path of the mesh).
class MeshError : public InputError {
 public:
  MeshError(const std::string& path, const std::string& message, Index element, Index node = -1)
      : InputError(path, message), element(element), node(node) {}
  Index element;
  Index node;
};

class TriangleMesh {
 public:
  /// `nodes`: N vertices (x, y); `triangles`: M index triples into `nodes`, counter-clockwise.
  /// Throws MeshError (with `path` in the message) for an index out of range, a repeated vertex
  /// in a triangle, an inverted (clockwise) or degenerate triangle (2·area ≤ 1e-12 · longest
  /// edge², i.e. an angle below ~1e-12 rad), an edge shared by more than two triangles or twice in
  /// the same direction (overlapping elements), a node no triangle uses, or no triangle at all.
  TriangleMesh(std::vector<Vec2> nodes, std::vector<std::array<Index, 3>> triangles,
               const std::string& path = "mesh");

  Index node_count() const { return static_cast<Index>(nodes_.size()); }
  Index triangle_count() const { return static_cast<Index>(triangles_.size()); }
  const std::vector<Vec2>& nodes() const { return nodes_; }
  const Vec2& node(Index i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const std::vector<std::array<Index, 3>>& triangles() const { return triangles_; }
  /// Vertex indices of triangle e, counter-clockwise.
  const std::array<Index, 3>& triangle(Index e) const { return triangles_[static_cast<std::size_t>(e)]; }
  std::array<Vec2, 3> vertices(Index e) const;
  /// Area of triangle e (> 0).
  double area(Index e) const;
  /// Σ of the triangle areas (compensated summation).
  double total_area() const;
  Box bounding_box(Index e) const;
  Box bounding_box() const { return box_; }
  /// Longest edge of triangle e (the size CGAL's size bound refers to).
  double longest_edge(Index e) const;
  /// Smallest interior angle of triangle e, in degrees.
  double min_angle_degrees(Index e) const;

  /// The triangles that have node i as a vertex, ascending.
  std::span<const Index> node_triangles(Index i) const;
  /// The edges that belong to one triangle only, directed as in it (the mesh lies on their left),
  /// sorted by (from, to).
  const std::vector<std::array<Index, 2>>& boundary_edges() const { return boundary_edges_; }

 private:
  std::vector<Vec2> nodes_;
  std::vector<std::array<Index, 3>> triangles_;
  std::vector<Index> node_triangle_offsets_;  // N + 1 offsets into node_triangles_
  std::vector<Index> node_triangles_;
  std::vector<std::array<Index, 2>> boundary_edges_;
  Box box_;
};

}  // namespace pum
