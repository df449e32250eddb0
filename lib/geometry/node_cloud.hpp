#pragma once
// 2D node sets: regular grids, seeded perturbed grids, Halton points, CSV files.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace pum {

/// Nodes x_i (N points) of a meshfree discretisation or the vertices of a mesh.
struct NodeCloud {
  std::vector<Vec2> points;
  Index size() const { return static_cast<Index>(points.size()); }
};

/// nx × ny nodes (nx, ny ≥ 2) on the closed box, row-major: node (i, j) is j*nx + i.
NodeCloud regular_grid(const Box& box, Index nx, Index ny);

/// regular_grid with every interior node moved by a uniform random offset of at most
/// `fraction` times the grid spacing in each direction (boundary nodes slide along their edge,
/// corners stay). Deterministic for a given seed.
NodeCloud perturbed_grid(const Box& box, Index nx, Index ny, double fraction, unsigned seed);

/// `count` points of the 2D Halton sequence (bases 2 and 3, skipping the first `skip`) mapped to
/// the box interior, plus the nodes of a boundary grid with `boundary_per_edge` intervals per edge
/// (0: none), so that MLS supports reach the boundary.
NodeCloud halton_points(const Box& box, Index count, Index boundary_per_edge = 0, Index skip = 20);

/// Reads "x,y" lines (an optional header line with non-numeric text is skipped; '#' starts a
/// comment). Throws InputError naming the file and line on malformed input.
NodeCloud read_nodes_csv(const std::string& path);

/// Distance from each node to its m-th nearest other node (m ≥ 1), via the rtree.
std::vector<double> nth_neighbour_distance(const NodeCloud& nodes, Index m);

}  // namespace pum
