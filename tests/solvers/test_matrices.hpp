#pragma once
// Model matrices with known structure for the solver tests.
#include <vector>

#include <Eigen/SparseCore>

#include "solvers/linear_solver.hpp"

namespace pum::test {

using Triplets = std::vector<Eigen::Triplet<double>>;

inline SparseMatrix from_triplets(Index rows, Index cols, const Triplets& t) {
  SparseMatrix A(rows, cols);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

/// 1D tridiag(−1, 2, −1), n × n.
inline SparseMatrix laplacian_1d(Index n) {
  Triplets t;
  for (Index i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0);
    if (i > 0) {
      t.emplace_back(i, i - 1, -1.0);
      t.emplace_back(i - 1, i, -1.0);
    }
  }
  return from_triplets(n, n, t);
}

/// 5-point Laplacian on an m × m grid, n = m²: Dirichlet (SPD) or pure Neumann (graph
/// Laplacian, row sums zero, null space = constants). Convection adds c·(upwind difference in x),
/// which makes the matrix non-symmetric.
inline SparseMatrix laplacian_2d(Index m, bool neumann = false, double convection = 0.0,
                                 Index offset = 0, Triplets* into = nullptr) {
  Triplets local;
  Triplets& t = into ? *into : local;
  auto id = [&](Index i, Index j) { return offset + i + m * j; };
  for (Index j = 0; j < m; ++j)
    for (Index i = 0; i < m; ++i) {
      double diagonal = 0.0;
      const Index neighbours[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& nb : neighbours) {
        const bool inside = nb[0] >= 0 && nb[0] < m && nb[1] >= 0 && nb[1] < m;
        if (inside) t.emplace_back(id(i, j), id(nb[0], nb[1]), -1.0);
        if (inside || !neumann) diagonal += 1.0;
      }
      if (convection != 0.0) {
        diagonal += convection;
        if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -convection);
      }
      t.emplace_back(id(i, j), id(i, j), diagonal);
    }
  return from_triplets(offset + m * m, offset + m * m, t);
}

/// Smooth, non-trivial manufactured vector.
inline Eigen::VectorXd manufactured(Index n) {
  Eigen::VectorXd x(n);
  for (Index i = 0; i < n; ++i) x[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1 * static_cast<double>(i % 7);
  return x;
}

}  // namespace pum::test
