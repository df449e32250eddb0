#pragma once
// Model matrices with known structure for the solver tests.
#include <cmath>
#include <complex>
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

/// 1D Helmholtz −u'' − k²u on (0, 1), Dirichlet, finite differences on n interior points:
/// tridiag(−1, 2 − k²h², −1)/h², h = 1/(n + 1). Symmetric; indefinite once k > π.
/// Eigenvalues (2 − k²h² − 2cos(jπh))/h², j = 1..n.
inline SparseMatrix helmholtz_1d(Index n, double wave) {
  const double h = 1.0 / static_cast<double>(n + 1);
  Triplets t;
  for (Index i = 0; i < n; ++i) {
    t.emplace_back(i, i, (2.0 - wave * wave * h * h) / (h * h));
    if (i > 0) {
      t.emplace_back(i, i - 1, -1.0 / (h * h));
      t.emplace_back(i - 1, i, -1.0 / (h * h));
    }
  }
  return from_triplets(n, n, t);
}

/// 2D Helmholtz with an impedance boundary, K − k²h²I + i k h R on an m × m grid (n = m²), K the
/// 5-point Dirichlet Laplacian and R the boundary nodes: complex symmetric (A = Aᵀ ≠ Aᴴ) with an
/// indefinite real part.
inline ComplexSparseMatrix helmholtz_2d_impedance(Index m, double wave) {
  const double h = 1.0 / static_cast<double>(m + 1);
  ComplexSparseMatrix A = laplacian_2d(m).cast<std::complex<double>>();
  for (Index j = 0; j < m; ++j)
    for (Index i = 0; i < m; ++i) {
      std::complex<double> shift(-wave * wave * h * h, 0.0);
      if (i == 0 || j == 0 || i == m - 1 || j == m - 1) shift += std::complex<double>(0.0, wave * h);
      A.coeffRef(i + m * j, i + m * j) += shift;
    }
  return A;
}

/// Saddle point [K Bᵀ; B 0]: K the m × m-grid Dirichlet Laplacian, B `constraints` rows of
/// Lagrange-like averaging constraints over 5 nodes each. Symmetric indefinite, with
/// `constraints` exactly zero diagonal entries.
inline SparseMatrix saddle_point_2d(Index m, Index constraints) {
  const Index n = m * m;
  Triplets t;
  laplacian_2d(m, false, 0.0, 0, &t);
  for (Index c = 0; c < constraints; ++c)
    for (Index k = 0; k < 5; ++k) {
      const Index node = (37 * c + 11 * k) % n;
      const double weight = 0.2 * (1.0 + 0.1 * static_cast<double>(k));
      t.emplace_back(n + c, node, weight);
      t.emplace_back(node, n + c, weight);
    }
  return from_triplets(n + constraints, n + constraints, t);
}

/// Smooth, non-trivial complex manufactured vector.
inline Eigen::VectorXcd manufactured_complex(Index n) {
  Eigen::VectorXcd x(n);
  for (Index k = 0; k < n; ++k)
    x[k] = std::polar(1.0 + 0.01 * static_cast<double>(k % 13), 0.1 * static_cast<double>(k));
  return x;
}

/// Smooth, non-trivial manufactured vector.
inline Eigen::VectorXd manufactured(Index n) {
  Eigen::VectorXd x(n);
  for (Index i = 0; i < n; ++i) x[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1 * static_cast<double>(i % 7);
  return x;
}

}  // namespace pum::test
