#include "space/closed_form_dependencies.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <queue>
#include <variant>

#include "core/parallel.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "pu/fe_hats.hpp"
#include "pu/triangle_mesh_hats.hpp"

namespace pum {

namespace {

/// Greedy choice: column j is dependent when ‖P_S K_j‖ > pivot_threshold · ‖K_j‖ (true zeros come
/// out at round-off; with 1e-8 the sets equal the exact check's up to degree 7 in the tests).
constexpr double pivot_threshold = 1e-8;

/// Sparse pivoted choice (pivoted_sparse): residuals within this relative distance of the largest
/// tie. Rows equal by the grid's symmetry differ by round-off, measured up to 1e-11 of the largest
/// residual on Q1 × P2, 41² nodes; there is no clean gap above it (of the 245 steps there, 6 have a
/// residual within 1e-11..1e-10 of the largest, 1 within 1e-10..1e-9, 3 within 1e-9..1e-8), so the
/// cut may tie rows that differ genuinely, by less than it: harmless for a choice by conditioning.
constexpr double tie_tolerance = 1e-10;

/// Q1 with some W_I ≠ P_p: the rank of the equilibrated constraints is the number of pivots of
/// their column-pivoted QR above this times the first.
constexpr double null_threshold = 1e-10;

/// K transposed (dof_count × m) without its exact zeros: the PUM Q1 kernel, ≤ 2 dim P_{p−1} non-zeros
/// per row (2.4 % of it at Q1 × P2 on 41² nodes, where the dense K, 20 MB, took 0.05–0.09 s only to
/// be zeroed on the measuring machine). The P1 and the hp-cloud kernels are dense: Eigen::MatrixXd.
using Kernel = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using AnyKernel = std::variant<Eigen::MatrixXd, Kernel>;

Index dimension(int degree) { return static_cast<Index>(degree + 1) * (degree + 2) / 2; }

/// The index of ξ^a η^b in PolynomialBasis's order: total degree t = a + b, then a descending.
Index monomial_index(int a, int b) {
  const int t = a + b;
  return static_cast<Index>(t) * (t + 1) / 2 + (t - a);
}

std::vector<std::array<Index, 3>> p1_triangles(const PartitionOfUnity& pu) {
  std::vector<std::array<Index, 3>> out;
  if (const auto* hats = dynamic_cast<const FiniteElementHats*>(&pu)) {
    if (hats->element() != FeElement::p1_triangle) return out;
    out.reserve(static_cast<std::size_t>(hats->element_count()));
    for (Index e = 0; e < hats->element_count(); ++e) {
      const auto v = hats->element_vertices(e);
      out.push_back({v[0], v[1], v[2]});
    }
  } else if (const auto* mesh = dynamic_cast<const TriangleMeshHats*>(&pu)) {
    out = mesh->mesh().triangles();
  }
  return out;
}

/// Every node lies in a triangle and the triangles are connected through shared edges.
bool edge_connected(const std::vector<std::array<Index, 3>>& triangles, Index nodes) {
  std::vector<char> used(static_cast<std::size_t>(nodes), 0);
  for (const auto& t : triangles)
    for (Index v : t) {
      if (v < 0 || v >= nodes) return false;
      used[static_cast<std::size_t>(v)] = 1;
    }
  if (std::find(used.begin(), used.end(), 0) != used.end()) return false;
  std::vector<Index> parent(triangles.size());
  std::iota(parent.begin(), parent.end(), Index{0});
  const auto root = [&](Index t) {
    while (parent[static_cast<std::size_t>(t)] != t)
      t = parent[static_cast<std::size_t>(t)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(t)])];
    return t;
  };
  std::vector<std::array<Index, 3>> edges;  // (lower node, higher node, triangle)
  edges.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const Index a = triangles[t][static_cast<std::size_t>(e)], b = triangles[t][static_cast<std::size_t>((e + 1) % 3)];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<Index>(t)});
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t e = 1; e < edges.size(); ++e)
    if (edges[e][0] == edges[e - 1][0] && edges[e][1] == edges[e - 1][1])
      parent[static_cast<std::size_t>(root(edges[e][2]))] = root(edges[e - 1][2]);
  Index components = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) components += root(static_cast<Index>(t)) == static_cast<Index>(t);
  return components == 1;
}

/// An orthonormal basis (3·dim P_p × m, m = p(p + 2)) of the (A, B1, B2) ∈ P_p³, in monomial
/// coefficients, with A + x1 B1 + x2 B2 = 0: the Q of the header. The null space of the 0/1 map
/// onto P_{p+1} from its SVD.
Eigen::MatrixXd dependency_polynomials(int p) {
  const Index np = dimension(p);
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(dimension(p + 1), 3 * np);
  for (int t = 0; t <= p; ++t)
    for (int a = t; a >= 0; --a) {
      const int b = t - a;
      const Index k = monomial_index(a, b);
      map(k, k) = 1.0;
      map(monomial_index(a + 1, b), np + k) = 1.0;
      map(monomial_index(a, b + 1), 2 * np + k) = 1.0;
    }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(map, Eigen::ComputeFullV);
  return svd.matrixV().rightCols(closed_form_dependency_count(p));
}

/// The basis's functions (columns of `in_basis`, np × size) and the monomials ξ^a η^b of degree
/// ≤ p (columns of `in_monomials`, np × np, monomial_index order) at the points (t_i, t_j), i + j ≤ p,
/// of the Chebyshev–Lobatto nodes t_i (a lower set of a tensor grid: unisolvent for P_p), p ≥ 1.
void lattice_values(const LocalBasis& basis, int p, Eigen::MatrixXd& in_basis, Eigen::MatrixXd& in_monomials) {
  const Index np = dimension(p);
  std::vector<double> t(static_cast<std::size_t>(p + 1));
  for (int i = 0; i <= p; ++i) t[static_cast<std::size_t>(i)] = -std::cos(std::numbers::pi * i / p);
  in_basis.resize(np, basis.size());
  in_monomials.resize(np, np);
  BasisEvaluation e;
  Index row = 0;
  for (int i = 0; i <= p; ++i)
    for (int j = 0; i + j <= p; ++j, ++row) {
      const Vec2 z(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(j)]);
      basis.evaluate(z, Vec2(0.0, 0.0), 1.0, Derivatives::values, e);
      in_basis.row(row) = e.values.transpose();
      for (int d = 0; d <= p; ++d)
        for (int a = d; a >= 0; --a) in_monomials(row, monomial_index(a, d - a)) = std::pow(z.x(), a) * std::pow(z.y(), d - a);
    }
}

/// R (dim P_p square) with c = R d: the coefficients c in `basis` (a basis of P_p) of the polynomial
/// whose monomial coefficients (ξ^a η^b, monomial_index order) are d, by interpolation on the lattice.
Eigen::MatrixXd monomial_to_basis(const LocalBasis& basis, int p) {
  Eigen::MatrixXd in_basis, in_monomials;
  lattice_values(basis, p, in_basis, in_monomials);
  return in_basis.fullPivLu().solve(in_monomials);
}

/// Binomial coefficients C(a, i) at a·(p+1) + i, 0 ≤ i ≤ a ≤ p.
std::vector<double> binomials(int p) {
  std::vector<double> binomial(static_cast<std::size_t>((p + 1) * (p + 1)), 0.0);
  for (int a = 0; a <= p; ++a)
    for (int i = 0; i <= a; ++i)
      binomial[static_cast<std::size_t>(a * (p + 1) + i)] = i == 0 || i == a ? 1.0
          : binomial[static_cast<std::size_t>((a - 1) * (p + 1) + i - 1)] + binomial[static_cast<std::size_t>((a - 1) * (p + 1) + i)];
  return binomial;
}

/// `shift` (dim P_p square): column monomial_index(a, b) holds x̂^a ŷ^b in the node's ξ monomials for
/// x̂ = x̂_I + s ξ (`xi` = x̂_I, `s` = ρ_I/length):
/// x̂^a ŷ^b = Σ_{c ≤ a, d ≤ b} C(a, c) C(b, d) x̂_I^(a−c) ŷ_I^(b−d) s^(c+d) ξ^c η^d.
void shift_matrix(const Vec2& xi, double s, int p, const std::vector<double>& binomial, Eigen::MatrixXd& shift) {
  const Index np = dimension(p);
  std::vector<double> px(static_cast<std::size_t>(p + 1)), py(static_cast<std::size_t>(p + 1)), ps(static_cast<std::size_t>(p + 1));
  px[0] = py[0] = ps[0] = 1.0;
  for (int d = 1; d <= p; ++d) {
    px[static_cast<std::size_t>(d)] = px[static_cast<std::size_t>(d - 1)] * xi.x();
    py[static_cast<std::size_t>(d)] = py[static_cast<std::size_t>(d - 1)] * xi.y();
    ps[static_cast<std::size_t>(d)] = ps[static_cast<std::size_t>(d - 1)] * s;
  }
  shift.setZero(np, np);
  for (int t = 0; t <= p; ++t)
    for (int a = t; a >= 0; --a) {
      const int b = t - a;
      const Index col = monomial_index(a, b);
      for (int c = 0; c <= a; ++c)
        for (int d = 0; d <= b; ++d)
          shift(monomial_index(c, d), col) = binomial[static_cast<std::size_t>(a * (p + 1) + c)] *
                                             binomial[static_cast<std::size_t>(b * (p + 1) + d)] *
                                             px[static_cast<std::size_t>(a - c)] * py[static_cast<std::size_t>(b - d)] *
                                             ps[static_cast<std::size_t>(c + d)];
    }
}

/// The centre and half the larger side of the nodes' bounding box: x̂ = (x − centre)/length keeps
/// the closed forms' coefficients O(1).
std::pair<Vec2, double> normalisation(const ApproximationSpace& space) {
  Box box{space.pu().node(0), space.pu().node(0)};
  for (Index i = 0; i < space.node_count(); ++i) {
    box.lo = box.lo.cwiseMin(space.pu().node(i));
    box.hi = box.hi.cwiseMax(space.pu().node(i));
  }
  return {0.5 * (box.lo + box.hi), std::max(0.5 * (box.hi - box.lo).maxCoeff(), std::numeric_limits<double>::min())};
}

/// K transposed (dof_count × m): row first_dof(I) + k holds basis function k's coefficient in
/// Q_r(·, x_I) for r = 0..m−1. Coordinates x̂ = (x − centre)/length keep Q's coefficients O(1);
/// node I's basis sees ξ = (x − x_I)/ρ_I, i.e. x̂ = x̂_I + (ρ_I/length) ξ: the binomial expansion.
Eigen::MatrixXd dependency_coefficients(const ApproximationSpace& space, int p) {
  const Index np = dimension(p), m = closed_form_dependency_count(p), n_nodes = space.node_count();
  const Eigen::MatrixXd z = dependency_polynomials(p);
  const auto [centre, length] = normalisation(space);
  std::map<const LocalBasis*, Eigen::MatrixXd> conversions;
  std::vector<const Eigen::MatrixXd*> conversion(static_cast<std::size_t>(n_nodes));
  for (Index i = 0; i < n_nodes; ++i) {
    const LocalBasis* basis = space.node_basis(i).get();
    auto it = conversions.find(basis);
    if (it == conversions.end()) it = conversions.emplace(basis, monomial_to_basis(*basis, p)).first;
    conversion[static_cast<std::size_t>(i)] = &it->second;
  }
  const std::vector<double> binomial = binomials(p);
  Eigen::MatrixXd kt(space.dof_count(), m);
  for_each_chunk(n_nodes, 64, [&](Index, ChunkRange range) {
    Eigen::MatrixXd shift(np, np);
    for (Index i = range.begin; i < range.end; ++i) {
      const Vec2 xi = (space.pu().node(i) - centre) / length;
      shift_matrix(xi, space.node_scale(i) / length, p, binomial, shift);
      // q_I = Q(·, x_I) = A + x̂_I B1 + ŷ_I B2, in x̂ monomials, then in ξ monomials, then in the basis.
      const Eigen::MatrixXd in_x = z.topRows(np) + xi.x() * z.middleRows(np, np) + xi.y() * z.bottomRows(np);
      kt.middleRows(space.first_dof(i), np).noalias() = *conversion[static_cast<std::size_t>(i)] * (shift * in_x);
    }
  });
  return kt;
}

/// The polynomial degree of `basis` when its functions are polynomials in ξ = (x − x_I)/ρ_I
/// (ConstantBasis, PolynomialBasis, a CompositeBasis of these), else nullopt.
std::optional<int> degree_if_polynomial(const LocalBasis& basis) {
  if (dynamic_cast<const ConstantBasis*>(&basis)) return 0;
  if (const auto* polynomial = dynamic_cast<const PolynomialBasis*>(&basis)) return polynomial->degree();
  if (const auto* composite = dynamic_cast<const CompositeBasis*>(&basis)) {
    int degree = 0;
    for (const auto& part : composite->parts()) {
      const std::optional<int> d = degree_if_polynomial(*part);
      if (!d) return std::nullopt;
      degree = std::max(degree, *d);
    }
    return degree;
  }
  return std::nullopt;
}

/// A node basis as a subspace W of P_p (ξ monomials): c = to_basis · d gives the basis coefficients
/// of the polynomial with monomial coefficients d ∈ W, and annihilator · d = 0 exactly when d ∈ W
/// (orthonormal rows, dim P_p − size of them; none for a basis of all of P_p).
struct NodeSubspace {
  Eigen::MatrixXd to_basis;     ///< size × dim P_p
  Eigen::MatrixXd annihilator;  ///< (dim P_p − size) × dim P_p
};

/// nullopt when the basis functions are not independent (a duplicated function: the local check's case).
std::optional<NodeSubspace> node_subspace(const LocalBasis& basis, int p) {
  Eigen::MatrixXd in_basis, in_monomials;
  lattice_values(basis, p, in_basis, in_monomials);
  const Eigen::MatrixXd m = in_monomials.fullPivLu().solve(in_basis);  // dim P_p × size: the functions in monomials
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  if (qr.rank() < m.cols()) return std::nullopt;
  NodeSubspace out;
  out.to_basis = m.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd q = qr.householderQ();
  out.annihilator = q.rightCols(m.rows() - m.cols()).transpose();
  return out;
}

const FiniteElementHats* q1_hats(const PartitionOfUnity& pu) {
  const auto* hats = dynamic_cast<const FiniteElementHats*>(&pu);
  return hats && hats->element() == FeElement::q1_quadrilateral ? hats : nullptr;
}

/// Dense work above which the Q1 closed form leaves the space to the exact check: the constraint
/// matrix's QR (rows × parameters²), the dense K (dof_count × m doubles, with constraints) and the
/// sparse K's m³ (pivoted_sparse and the removed block's LU: G⁻¹ and the directions are m × m).
constexpr double q1_flop_limit = 4e9;
constexpr double q1_kernel_limit = 3e7;
constexpr double q1_sparse_flop_limit = 1e10;

/// K transposed (dof_count × m) for Q1 hats on the (Nx × Ny)-node grid × polynomial subspaces W_I of
/// P_p (the header's theorem): the PUM kernel's parameters z = (δ_i, ε_j) in x̂ monomials, restricted
/// to q_I ∈ W_I by the null space of the constraints when some W_I ≠ P_p, then each q_I in node I's
/// basis. nullopt when a basis is not a polynomial subspace or the dense work exceeds the limits.
std::optional<AnyKernel> q1_dependency_coefficients(const ApproximationSpace& space, const FiniteElementHats& fe,
                                                          int p) {
  const Index nx = fe.cells_x() + 1, ny = fe.cells_y() + 1, np = dimension(p), d = dimension(p - 1);
  const auto [centre, length] = normalisation(space);
  std::vector<double> xs(static_cast<std::size_t>(nx)), ys(static_cast<std::size_t>(ny));
  for (Index i = 0; i < nx; ++i) xs[static_cast<std::size_t>(i)] = (space.pu().node(i).x() - centre.x()) / length;
  for (Index j = 0; j < ny; ++j) ys[static_cast<std::size_t>(j)] = (space.pu().node(j * nx).y() - centre.y()) / length;
  // Parameters: δ_i (d each), then ε_0 ∈ P_{p−1}(x̂) (p: the complement of the redundancy (ŷ − ŷ_0)P_{p−2}),
  // then ε_j, j ≥ 1 (d each).
  const Index parameters = nx * d + p + (ny - 1) * d;
  const auto delta_first = [&](Index i) { return i * d; };
  const auto eps_first = [&](Index j) { return j == 0 ? nx * d : nx * d + p + (j - 1) * d; };
  const auto eps_count = [&](Index j) { return j == 0 ? Index{p} : d; };
  // (ŷ − ŷ_j)·x̂^a ŷ^b and (x̂ − x̂_i)·x̂^a ŷ^b for the monomials of P_{p−1} (ε_0: b = 0 only).
  const auto times_y = [&](Index j) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(np, d);
    for (int t = 0; t < p; ++t)
      for (int a = t; a >= 0; --a) {
        const Index k = monomial_index(a, t - a);
        out(monomial_index(a, t - a + 1), k) += 1.0;
        out(k, k) -= ys[static_cast<std::size_t>(j)];
      }
    return out;
  };
  const auto times_x = [&](Index i, Index j) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(np, eps_count(j));
    Index column = 0;
    for (int t = 0; t < p; ++t)
      for (int a = t; a >= 0; --a) {
        if (j == 0 && a != t) continue;
        const Index k = monomial_index(a, t - a);
        out(monomial_index(a + 1, t - a), column) += 1.0;
        out(k, column) -= xs[static_cast<std::size_t>(i)];
        ++column;
      }
    return out;
  };
  std::map<const LocalBasis*, std::optional<NodeSubspace>> subspaces;
  std::vector<const NodeSubspace*> subspace(static_cast<std::size_t>(space.node_count()));
  Index constraints = 0;
  for (Index n = 0; n < space.node_count(); ++n) {
    const LocalBasis* basis = space.node_basis(n).get();
    auto it = subspaces.find(basis);
    if (it == subspaces.end()) it = subspaces.emplace(basis, node_subspace(*basis, p)).first;
    if (!it->second) return std::nullopt;
    subspace[static_cast<std::size_t>(n)] = &*it->second;
    constraints += it->second->annihilator.rows();
  }
  if (static_cast<double>(constraints) * static_cast<double>(parameters) * static_cast<double>(parameters) > q1_flop_limit)
    return std::nullopt;
  // local[n] (np × (d + eps_count)): q_n in node n's ξ monomials as a function of (δ_i, ε_j).
  const std::vector<double> binomial = binomials(p);
  std::vector<Eigen::MatrixXd> local(static_cast<std::size_t>(space.node_count()));
  for_each_chunk(space.node_count(), 64, [&](Index, ChunkRange range) {
    Eigen::MatrixXd shift(np, np);
    for (Index n = range.begin; n < range.end; ++n) {
      const Index i = n % nx, j = n / nx;
      shift_matrix(Vec2(xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)]), space.node_scale(n) / length, p,
                   binomial, shift);
      Eigen::MatrixXd g(np, d + eps_count(j));
      g << times_y(j), times_x(i, j);
      local[static_cast<std::size_t>(n)] = shift * g;
    }
  });
  // z ∈ null(F): the rows of F are node n's annihilator applied to local[n] (columns δ_i, ε_j).
  Eigen::MatrixXd z;  // parameters × m, when constrained (else the identity: every W_I = P_p)
  const bool constrained = constraints > 0;
  if (constrained) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(constraints, parameters);
    Index row = 0;
    for (Index n = 0; n < space.node_count(); ++n) {
      const Eigen::MatrixXd& u = subspace[static_cast<std::size_t>(n)]->annihilator;
      if (u.rows() == 0) continue;
      const Index i = n % nx, j = n / nx;
      const Eigen::MatrixXd c = u * local[static_cast<std::size_t>(n)];
      f.block(row, delta_first(i), u.rows(), d) = c.leftCols(d);
      f.block(row, eps_first(j), u.rows(), eps_count(j)) = c.rightCols(eps_count(j));
      row += u.rows();
    }
    // Equilibrated columns, then the right singular vectors of F's triangle below 1e-10 σ_max.
    // A column at round-off (a parameter that no constraint sees, e.g. one that W_I's basis
    // change leaves at 1e-17) is a zero column, not one to scale up.
    Eigen::VectorXd scale = f.colwise().norm().transpose();
    const double largest = scale.maxCoeff();
    for (Index c = 0; c < parameters; ++c) {
      if (scale[c] > 1e-12 * largest) {
        scale[c] = 1.0 / scale[c];
      } else {
        scale[c] = 1.0;
        f.col(c).setZero();
      }
    }
    f = f * scale.asDiagonal();
    // null(F) = the orthogonal complement of F's row space: the trailing columns of Q in a
    // column-pivoted QR of Fᵀ, the rank where the pivots fall below null_threshold of the first.
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(f.transpose());
    qr.setThreshold(null_threshold);
    const Index rank = qr.rank();
    const Eigen::MatrixXd q = qr.householderQ();
    z = scale.asDiagonal() * q.rightCols(parameters - rank);
    for (Index c = 0; c < z.cols(); ++c) z.col(c).normalize();
  }
  const Index m = constrained ? z.cols() : parameters;
  if (constrained ? static_cast<double>(space.dof_count()) * static_cast<double>(m) > q1_kernel_limit
                  : std::pow(static_cast<double>(m), 3) > q1_sparse_flop_limit)
    return std::nullopt;
  if (constrained) {
    Eigen::MatrixXd kt = Eigen::MatrixXd::Zero(space.dof_count(), m);
    for_each_chunk(space.node_count(), 64, [&](Index, ChunkRange range) {
      for (Index n = range.begin; n < range.end; ++n) {
        const Index i = n % nx, j = n / nx;
        const Eigen::MatrixXd in_basis = subspace[static_cast<std::size_t>(n)]->to_basis * local[static_cast<std::size_t>(n)];
        kt.middleRows(space.first_dof(n), space.node_dof_count(n)).noalias() =
            in_basis.leftCols(d) * z.middleRows(delta_first(i), d) +
            in_basis.rightCols(eps_count(j)) * z.middleRows(eps_first(j), eps_count(j));
      }
    });
    return kt;
  }
  // Node (i, j)'s rows touch δ_i's and ε_j's columns only.
  std::vector<Eigen::Triplet<double>> entries;
  for (Index n = 0; n < space.node_count(); ++n) {
    const Index i = n % nx, j = n / nx;
    const Eigen::MatrixXd in_basis = subspace[static_cast<std::size_t>(n)]->to_basis * local[static_cast<std::size_t>(n)];
    const auto add = [&](Index first_column, Index from, Index count) {
      for (Index r = 0; r < in_basis.rows(); ++r)
        for (Index c = 0; c < count; ++c)
          if (const double v = in_basis(r, from + c); v != 0.0) entries.emplace_back(space.first_dof(n) + r, first_column + c, v);
    };
    add(delta_first(i), 0, d);
    add(eps_first(j), d, eps_count(j));
  }
  Kernel kt(space.dof_count(), m);
  kt.setFromTriplets(entries.begin(), entries.end());
  return kt;
}

struct Removed {
  Index node = 0;
  int basis_index = 0;
  Eigen::VectorXd alpha;  ///< the combination of K's rows whose dependency removes it (unit norm)
};

/// The greedy (k, node) dependent set from the kernel (the header): columns scanned from the last.
/// Returns fewer than m entries only when the scan ends with S ≠ {0} (then the closed form is not
/// trusted).
template <class K>
std::vector<Removed> greedy_from_kernel(const ApproximationSpace& space, const K& kt) {
  const Index m = kt.cols();
  Index np = 0;
  for (Index i = 0; i < space.node_count(); ++i) np = std::max(np, space.node_dof_count(i));
  Eigen::MatrixXd u = Eigen::MatrixXd::Identity(m, m);  // u.leftCols(s): orthonormal basis of S
  Eigen::VectorXd workspace(m);
  Index s = m;
  std::vector<Removed> out;
  for (Index k = np - 1; k >= 0 && s > 0; --k)
    for (Index i = space.node_count() - 1; i >= 0 && s > 0; --i) {
      if (k >= space.node_dof_count(i)) continue;
      const Eigen::VectorXd column = kt.row(space.first_dof(i) + k).transpose();
      const double norm = column.norm();
      if (norm == 0.0) continue;
      Eigen::VectorXd f = u.leftCols(s).transpose() * column;
      const double fn = f.norm();
      if (fn <= pivot_threshold * norm) continue;
      out.push_back({i, static_cast<int>(k), u.leftCols(s) * (f / fn)});
      // S ∩ {α : αᵀK_j = 0}: reflect f onto e_0; the other columns of U H are orthogonal to K_j.
      Eigen::VectorXd essential(s - 1);
      double tau = 0.0, beta = 0.0;
      f.makeHouseholder(essential, tau, beta);
      u.leftCols(s).applyHouseholderOnTheRight(essential, tau, workspace.data());
      const Eigen::MatrixXd rest = u.middleCols(1, s - 1);
      u.leftCols(s - 1) = rest;
      --s;
    }
  return out;
}

/// ‖ψ_j‖_L2 over the points of `cells` (the exact check's column scaling), dof_count entries.
Eigen::VectorXd function_norms(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  const Index count = static_cast<Index>(cells.size());
  const Index per_chunk = std::max<Index>(64, count / 8 + 1);
  std::vector<Eigen::VectorXd> sums(static_cast<std::size_t>(chunk_count(count, per_chunk)));
  for_each_chunk(count, per_chunk, [&](Index chunk, ChunkRange range) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(space.dof_count());
    ShapeEvaluation ev;
    for (Index c = range.begin; c < range.end; ++c)
      for (const QuadraturePoint& q : cells[static_cast<std::size_t>(c)].points) {
        if (!(q.weight > 0.0)) continue;
        space.evaluate(q.x, Derivatives::values, ev);
        for (Index a = 0; a < ev.size(); ++a) sum[ev.dofs[static_cast<std::size_t>(a)]] += q.weight * ev.values[a] * ev.values[a];
      }
    sums[static_cast<std::size_t>(chunk)] = std::move(sum);
  });
  Eigen::VectorXd total = Eigen::VectorXd::Zero(space.dof_count());
  for (const Eigen::VectorXd& sum : sums) total += sum;
  return total.cwiseSqrt();
}

/// The removed functions `removed` (m DOFs), with `alphas` also the dependency that removes each:
/// K_Jᵀ β = e_c (coefficient 1 at J_c, 0 at the other removed functions). Only P1's residual check
/// needs β (Q1's checks K's columns): without, the m × m LU (1 s at m = 1,634) is skipped.
template <class K>
std::vector<Removed> removal_dependencies(const ApproximationSpace& space, const K& kt,
                                          const std::vector<Index>& removed, bool alphas) {
  const Index m = kt.cols();
  Eigen::MatrixXd beta;
  if (alphas) {
    Eigen::MatrixXd block(m, m);  // kt's rows of the removed functions: K_Jᵀ (unscaled)
    for (Index c = 0; c < m; ++c) block.row(c) = kt.row(removed[static_cast<std::size_t>(c)]);
    beta = block.partialPivLu().solve(Eigen::MatrixXd::Identity(m, m));
  }
  std::vector<Index> owner(static_cast<std::size_t>(space.dof_count()));
  for (Index i = 0; i < space.node_count(); ++i)
    std::fill_n(owner.begin() + space.first_dof(i), space.node_dof_count(i), i);
  std::vector<Removed> out;
  for (Index c = 0; c < m; ++c) {
    const Index dof = removed[static_cast<std::size_t>(c)], node = owner[static_cast<std::size_t>(dof)];
    out.push_back({node, static_cast<int>(dof - space.first_dof(node)),
                   alphas ? Eigen::VectorXd(beta.col(c).normalized()) : Eigen::VectorXd()});
  }
  return out;
}

/// The dense choice (P1's global Q and the hp-cloud null space: K dense, m ≤ 130 measured): the
/// kernel's rows orthonormalised over every function (the PU ones too: K̃ = Q R), then Eigen's
/// column-pivoted QR of Q's candidate rows transposed (`scaled`: K̃'s candidate rows). Positions in
/// `scaled`, fewer than m when its rank is.
std::vector<Index> pivoted_dense(const Eigen::MatrixXd& all, const Eigen::MatrixXd& scaled) {
  const Index m = all.cols();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr_all(all);
  const Eigen::MatrixXd r = qr_all.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  // Q's rows on the candidates: scaled · R⁻¹.
  const Eigen::MatrixXd q = r.transpose().triangularView<Eigen::Lower>().solve(scaled.transpose());  // m × candidates
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted(q);
  if (pivoted.rank() < m) return {};
  std::vector<Index> out(static_cast<std::size_t>(m));
  for (Index c = 0; c < m; ++c) out[static_cast<std::size_t>(c)] = pivoted.colsPermutation().indices()[c];
  return out;
}

/// The same choice for a sparse K (PUM Q1), without forming Q: `rows` the candidate rows of K̃
/// (count × m), `g` = K̃ᵀK̃ summed over every function (m × m). The pivoted QR of Q's candidate rows
/// takes the row with the largest residual ‖Q_j − P_S Q_j‖ next (S the span of those taken), and
/// Q_a · Q_b = k_a G⁻¹ k_bᵀ: so the greedy keeps G-orthonormal directions w_s (m-vectors; u_s =
/// R w_s in Q's coordinates), u_s · Q_j = k_j w_s, and row j's residual² is k_j M k_jᵀ with
/// M = G⁻¹ − Σ_s w_s w_sᵀ (its leverage k_j G⁻¹ k_jᵀ minus Σ_s (k_j w_s)²). The direction from row j
/// is M k_jᵀ (k_j has ≤ 2 dim P_{p−1} non-zeros: a combination of as many columns of M), its pivot
/// |R_ss| = (k_j M k_jᵀ)^½; M is kept as G⁻¹ minus the directions before this panel of 64 (one
/// rank-64 product per panel) minus those of the panel. The residuals of all rows are not updated
/// at every step (a sparse product K̃ w_s): a heap holds each row's residual as of its last update,
/// an upper bound (residuals only fall), and only the rows that reach its top are brought up to date.
/// K's columns are first scaled to unit norm (a change of the kernel's basis: the same choice in
/// exact arithmetic, a better-conditioned G).
/// Ties: residuals within tie_tolerance of the largest count as equal, and the first row wins.
/// The uniform grids have whole classes of rows equal by symmetry, which the dense QR breaks by
/// round-off; the sets then differ, the pivots |R_ss| do not: log |det Q_J| of the removed rows
/// agrees to 3e-14 on the tests' grids, 9e-13 on Q1 × P2 at 41² nodes
/// (tests/space/test_closed_form_dependencies.cpp). The residuals themselves carry the error of G⁻¹,
/// ~ε κ(G) (measured 5e-10 relative on Q1 × P4 at 26² nodes, where the two-pass Gram–Schmidt this
/// replaced and M differ by that much from the first step on), so ties near tie_tolerance are
/// round-off's either way. Cost O(m³) for G⁻¹ and the panels' products, O(m·s) per step for the
/// panel and the rows near the top, against O(n·m²) for the QR of K̃ and O(count·m²) for the dense
/// pivoted QR (Q1 × P4 on 82² nodes, m = 1,634: ~1.4 s against ~10 s for the two-pass Gram–Schmidt
/// updating every row, docs/benchmarks.md). Positions in `rows`, fewer than m when a pivot is at
/// round-off (≤ ε·m times the largest, Eigen's rank test) or G is not positive definite.
std::vector<Index> pivoted_sparse(Kernel rows, Eigen::MatrixXd g) {
  const Index m = g.rows(), count = rows.rows();
  if (count < m || !(g.diagonal().minCoeff() > 0.0)) return {};
  const Eigen::VectorXd e = g.diagonal().cwiseSqrt().cwiseInverse();
  g = e.asDiagonal() * g * e.asDiagonal();
  rows = rows * e.asDiagonal();
  const Eigen::LLT<Eigen::MatrixXd> llt(g);
  if (llt.info() != Eigen::Success) return {};
  Eigen::MatrixXd inverse = llt.solve(Eigen::MatrixXd::Identity(m, m));
  Eigen::VectorXd residual = Eigen::VectorXd::Zero(count);  // the leverages k_j G⁻¹ k_jᵀ
  for (Index j = 0; j < count; ++j)
    for (Kernel::InnerIterator a(rows, j); a; ++a)
      for (Kernel::InnerIterator b(rows, j); b; ++b) residual[j] += a.value() * b.value() * inverse(a.col(), b.col());
  if (!residual.allFinite()) return {};
  // residual[j] is row j's residual as of step fresh[j], an upper bound of the current one. Bringing
  // it up to date subtracts (k_j w_r)² in the same order as updating every row at every step did
  // (the same numbers, measured bitwise); that update was 3/4 of the greedy at m = 1,634.
  std::vector<Index> fresh(static_cast<std::size_t>(count), 0);
  std::priority_queue<std::pair<double, Index>> bounds;
  for (Index j = 0; j < count; ++j) bounds.emplace(residual[j], j);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> directions(m, m);  // column s: w_s
  Eigen::VectorXd products(m);
  const auto bring_up_to_date = [&](Index j, Index s) {
    const Index from = fresh[static_cast<std::size_t>(j)];
    if (from == s) return;
    products.head(s - from).setZero();
    for (Kernel::InnerIterator a(rows, j); a; ++a)
      products.head(s - from) += a.value() * directions.row(a.col()).segment(from, s - from).transpose();
    for (Index r = 0; r < s - from; ++r) residual[j] -= products[r] * products[r];
    fresh[static_cast<std::size_t>(j)] = s;
  };
  std::vector<Index> out, near_top;
  constexpr Index panel = 64;  // M is updated by a rank-64 product every 64 steps
  Eigen::MatrixXd w(m, panel);  // this panel's directions; `inverse` holds M without them
  Eigen::VectorXd y(m), coefficients(panel);
  double largest_pivot = 0.0;
  for (Index s = 0; s < m; ++s) {
    const Index b = s % panel;
    if (b == 0 && s > 0) inverse.noalias() -= w * w.transpose();
    // The largest current residual, then every row within tie_tolerance of it; the first such row wins.
    double top = -1.0;
    near_top.clear();
    while (!bounds.empty() && bounds.top().first >= (1.0 - tie_tolerance) * top) {
      const Index j = bounds.top().second;
      bounds.pop();
      bring_up_to_date(j, s);
      if (residual[j] < (1.0 - tie_tolerance) * top) {
        bounds.emplace(residual[j], j);
        continue;
      }
      top = std::max(top, residual[j]);
      near_top.push_back(j);
    }
    Index j = count;
    for (Index c : near_top)
      if (residual[c] >= (1.0 - tie_tolerance) * top) j = std::min(j, c);
    for (Index c : near_top)
      if (c != j) bounds.emplace(residual[c], c);
    if (j == count) return {};
    out.push_back(j);
    y.setZero();
    coefficients.head(b).setZero();
    for (Kernel::InnerIterator a(rows, j); a; ++a) {
      y += a.value() * inverse.col(a.col());
      coefficients.head(b) += a.value() * w.row(a.col()).head(b).transpose();
    }
    y.noalias() -= w.leftCols(b) * coefficients.head(b);
    double square = 0.0;
    for (Kernel::InnerIterator a(rows, j); a; ++a) square += a.value() * y[a.col()];
    const double pivot = std::sqrt(std::max(0.0, square));
    largest_pivot = std::max(largest_pivot, pivot);
    if (!(pivot > std::numeric_limits<double>::epsilon() * static_cast<double>(m) * largest_pivot)) return {};
    w.col(b) = y / pivot;
    directions.col(s) = w.col(b);
  }
  return out;
}

/// KᵀK (m × m) of a sparse K, summed row by row (≤ 2 dim P_{p−1} non-zeros each for PUM Q1: one
/// small outer product per row, instead of Eigen's sparse product and its conversion).
Eigen::MatrixXd gram(const Kernel& rows) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(rows.cols(), rows.cols());
  for (Index j = 0; j < rows.rows(); ++j)
    for (Kernel::InnerIterator a(rows, j); a; ++a)
      for (Kernel::InnerIterator b(rows, j); b; ++b) g(b.col(), a.col()) += a.value() * b.value();
  return g;
}

/// The enrichment functions' DOFs (k ≥ 1, the candidates for removal), or with `pu_functions` each
/// node's first function (k = 0), ascending.
std::vector<Index> candidate_dofs(const ApproximationSpace& space, bool pu_functions) {
  std::vector<Index> out;
  for (Index i = 0; i < space.node_count(); ++i) {
    if (pu_functions) {
      if (space.node_dof_count(i) > 0) out.push_back(space.first_dof(i));
    } else {
      for (Index k = 1; k < space.node_dof_count(i); ++k) out.push_back(space.first_dof(i) + k);
    }
  }
  return out;
}

/// The removed functions and their dependencies from the positions `chosen` in `candidates` (none
/// when fewer than m were chosen).
template <class K>
std::vector<Removed> removed_from(const ApproximationSpace& space, const K& kt, const std::vector<Index>& candidates,
                                  const std::vector<Index>& chosen, bool alphas) {
  const Index m = kt.cols();
  if (static_cast<Index>(chosen.size()) < m) return {};
  std::vector<Index> removed(static_cast<std::size_t>(m));
  for (Index c = 0; c < m; ++c) removed[static_cast<std::size_t>(c)] = candidates[static_cast<std::size_t>(chosen[static_cast<std::size_t>(c)])];
  return removal_dependencies(space, kt, removed, alphas);
}

/// The m functions to remove chosen by a column-pivoted QR of the kernel in the exact check's
/// scaled coordinates (column j times ‖ψ_j‖, rows orthonormalised), over the enrichment functions
/// only (k ≥ 1: the PU functions stay): the removed columns' block of the orthonormal kernel is as
/// well conditioned as the greedy volume choice makes it, and σ_min of what is kept is bounded
/// below by σ_{n−m}(B) times that block's σ_min. pivoted_dense for a dense K, pivoted_sparse for
/// the sparse one (PUM Q1, whose residual check needs no `alphas`). Returns fewer than m entries
/// when the kernel does not have full rank on the candidates.
std::vector<Removed> pivoted_from_kernel(const ApproximationSpace& space, const Eigen::MatrixXd& kt,
                                         const Eigen::VectorXd& norms, bool alphas) {
  const Index m = kt.cols();
  const std::vector<Index> candidates = candidate_dofs(space, false);
  Eigen::MatrixXd scaled(static_cast<Index>(candidates.size()), m);  // K̃ᵀ on the candidates
  for (std::size_t a = 0; a < candidates.size(); ++a)
    scaled.row(static_cast<Index>(a)) = norms[candidates[a]] * kt.row(candidates[a]);
  Eigen::MatrixXd all(kt.rows(), m);
  for (Index j = 0; j < kt.rows(); ++j) all.row(j) = norms[j] * kt.row(j);
  return removed_from(space, kt, candidates, pivoted_dense(all, scaled), alphas);
}

std::vector<Removed> pivoted_from_kernel(const ApproximationSpace& space, const Kernel& kt, const Eigen::VectorXd& norms,
                                         bool /*alphas: only Q1 has a sparse K*/) {
  const std::vector<Index> candidates = candidate_dofs(space, false);
  const auto scaled_rows = [&](const std::vector<Index>& dofs) {
    Kernel out(static_cast<Index>(dofs.size()), kt.cols());
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t a = 0; a < dofs.size(); ++a)
      for (Kernel::InnerIterator it(kt, dofs[a]); it; ++it)
        entries.emplace_back(static_cast<Index>(a), it.col(), norms[dofs[a]] * it.value());
    out.setFromTriplets(entries.begin(), entries.end());
    return out;
  };
  const Kernel rows = scaled_rows(candidates), rest = scaled_rows(candidate_dofs(space, true));
  Eigen::MatrixXd g = gram(rows) + gram(rest);
  return removed_from(space, kt, candidates, pivoted_sparse(rows, std::move(g)), false);
}

/// For each dependency, max |Σ_I N_I q_I| / max Σ_I N_I |q_I| over `points` (the triangles'
/// centroids; two points inside each Q1 element): the combinations `alpha` (m × d) of K's columns,
/// the removed functions' dependencies, or, with alpha empty, K's columns themselves (the Q1 check:
/// every column is a dependency, so is every combination; and m² per point is avoided).
template <class K>
std::vector<double> sample_residuals(const ApproximationSpace& space, const K& kt,
                                     const Eigen::MatrixXd& alpha, const std::vector<Vec2>& points) {
  const Index m = kt.cols(), d = alpha.size() == 0 ? m : alpha.cols();
  constexpr Index per_chunk = 256;
  const Index count = static_cast<Index>(points.size());
  std::vector<Eigen::ArrayXd> sums(static_cast<std::size_t>(chunk_count(count, per_chunk))), terms(sums.size());
  for_each_chunk(count, per_chunk, [&](Index chunk, ChunkRange range) {
    Eigen::ArrayXd sum = Eigen::ArrayXd::Zero(d), term = Eigen::ArrayXd::Zero(d);
    ShapeEvaluation ev;
    Eigen::MatrixXd h;
    for (Index t = range.begin; t < range.end; ++t) {
      space.evaluate(points[static_cast<std::size_t>(t)], Derivatives::values, ev);
      const Index nodes = static_cast<Index>(ev.pu.nodes.size());
      h.setZero(nodes, m);  // row a: N_a(x) q_a(x) for each of K's rows
      Index row = 0;
      for (Index a = 0; a < nodes; ++a) {
        const Index node = ev.pu.nodes[static_cast<std::size_t>(a)];
        for (Index k = 0; k < space.node_dof_count(node); ++k, ++row)
          h.row(a) += ev.values[row] * kt.row(space.first_dof(node) + k);
      }
      const Eigen::MatrixXd per_node = alpha.size() == 0 ? h : h * alpha;  // nodes × d
      sum = sum.max(per_node.colwise().sum().transpose().array().abs());
      term = term.max(per_node.cwiseAbs().colwise().sum().transpose().array());
    }
    sums[static_cast<std::size_t>(chunk)] = sum;
    terms[static_cast<std::size_t>(chunk)] = term;
  });
  Eigen::ArrayXd sum = Eigen::ArrayXd::Zero(d), term = Eigen::ArrayXd::Zero(d);
  for (std::size_t c = 0; c < sums.size(); ++c) {
    sum = sum.max(sums[c]);
    term = term.max(terms[c]);
  }
  std::vector<double> out(static_cast<std::size_t>(d));
  for (Index c = 0; c < d; ++c) out[static_cast<std::size_t>(c)] = term[c] > 0.0 ? sum[c] / term[c] : 1.0;
  return out;
}

}  // namespace

Index closed_form_dependency_count(int degree) { return static_cast<Index>(degree) * (degree + 2); }

std::optional<int> closed_form_degree(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  if (space.node_count() == 0) return std::nullopt;
  const auto* first = dynamic_cast<const PolynomialBasis*>(space.node_basis(0).get());
  if (!first || first->degree() < 1) return std::nullopt;
  const int p = first->degree();
  for (Index i = 0; i < space.node_count(); ++i) {
    const auto* basis = dynamic_cast<const PolynomialBasis*>(space.node_basis(i).get());
    if (!basis || !basis->includes_constant() || basis->degree() != p || basis->size() != dimension(p))
      return std::nullopt;
  }
  const std::vector<std::array<Index, 3>> triangles = p1_triangles(space.pu());
  if (triangles.empty() || cells.size() != triangles.size()) return std::nullopt;
  for (const QuadratureCell& cell : cells)
    if (std::count_if(cell.points.begin(), cell.points.end(), [](const QuadraturePoint& q) { return q.weight > 0.0; }) <
        dimension(p + 1))
      return std::nullopt;
  if (!edge_connected(triangles, space.node_count())) return std::nullopt;
  return p;
}

Index q1_pum_dependency_count(Index nx_nodes, Index ny_nodes, int degree) {
  return (nx_nodes + ny_nodes) * degree * (degree + 1) / 2 - static_cast<Index>(degree) * (degree - 1) / 2;
}

std::optional<int> q1_closed_form_degree(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  const FiniteElementHats* hats = q1_hats(space.pu());
  if (!hats || space.node_count() == 0) return std::nullopt;
  int p = 0;
  for (Index i = 0; i < space.node_count(); ++i) {
    const std::optional<int> d = degree_if_polynomial(*space.node_basis(i));
    if (!d) return std::nullopt;
    p = std::max(p, *d);
  }
  if (p < 1 || cells.size() != static_cast<std::size_t>(hats->element_count())) return std::nullopt;
  // Σ N_I q_I is on each element in P_{p+1} ⊕ span{x^a y^b : a + b = p + 2, a, b ≥ 1}.
  const Index local = dimension(p + 1) + p + 1;
  for (const QuadratureCell& cell : cells)
    if (std::count_if(cell.points.begin(), cell.points.end(), [](const QuadraturePoint& q) { return q.weight > 0.0; }) < local)
      return std::nullopt;
  return p;
}

namespace {

/// The kernel (dof_count × m) of whichever closed form applies, the points where its cancellation
/// is checked, and whether it is the Q1 one (`q1`); nullopt when none applies.
std::optional<AnyKernel> kernel_and_points(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                           std::vector<Vec2>& points, bool& q1) {
  q1 = false;
  std::optional<AnyKernel> kt;
  if (const std::optional<int> p = closed_form_degree(space, cells)) {
    kt = dependency_coefficients(space, *p);
    for (const auto& t : p1_triangles(space.pu()))
      points.push_back((space.pu().node(t[0]) + space.pu().node(t[1]) + space.pu().node(t[2])) / 3.0);
  } else if (const std::optional<int> q = q1_closed_form_degree(space, cells)) {
    const FiniteElementHats& hats = *q1_hats(space.pu());
    kt = q1_dependency_coefficients(space, hats, *q);
    q1 = true;
    // The centre of each element and a point off its symmetry lines.
    for (Index e = 0; e < hats.element_count(); ++e) {
      const Box box = hats.element_box(e);
      points.push_back(0.5 * (box.lo + box.hi));
      points.push_back(box.lo + Vec2(0.31 * box.width(), 0.73 * box.height()));
    }
  }
  return kt;
}

/// closed_form_dependencies once the kernel `kt` is known (not empty).
template <class K>
std::optional<DependencyReport> decide(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                       const K& kt, const std::vector<Vec2>& points, bool q1, ClosedFormChoice choice,
                                       DependencyReport report) {
  const std::vector<Removed> removed = choice == ClosedFormChoice::greedy
                                           ? greedy_from_kernel(space, kt)
                                           : pivoted_from_kernel(space, kt, function_norms(space, cells), !q1);
  if (static_cast<Index>(removed.size()) != kt.cols()) return std::nullopt;
  Eigen::MatrixXd alpha;  // P1: the removed functions' dependencies; Q1: K's columns (empty)
  if (!q1) {
    alpha.resize(kt.cols(), static_cast<Index>(removed.size()));
    for (std::size_t c = 0; c < removed.size(); ++c) alpha.col(static_cast<Index>(c)) = removed[c].alpha;
  }
  std::vector<double> residuals = sample_residuals(space, kt, alpha, points);
  if (q1) residuals.assign(removed.size(), *std::max_element(residuals.begin(), residuals.end()));
  for (std::size_t c = 0; c < removed.size(); ++c) {
    if (!(residuals[c] < report.tolerance)) return std::nullopt;
    const Removed& r = removed[c];
    report.dependent.push_back(
        {r.node, r.basis_index, space.first_dof(r.node) + r.basis_index, DependencyCheck::global, residuals[c]});
  }
  std::sort(report.dependent.begin(), report.dependent.end(),
            [](const DependentFunction& l, const DependentFunction& r) { return l.dof < r.dof; });
  return report;
}

}  // namespace

std::optional<Eigen::MatrixXd> closed_form_kernel(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  std::vector<Vec2> points;
  bool q1 = false;
  const std::optional<AnyKernel> kt = kernel_and_points(space, cells, points, q1);
  if (!kt) return std::nullopt;
  return std::visit([](const auto& k) { return Eigen::MatrixXd(k); }, *kt);
}

std::optional<DependencyReport> closed_form_dependencies(const ApproximationSpace& space,
                                                         const std::vector<QuadratureCell>& cells, double tolerance,
                                                         ClosedFormChoice choice) {
  std::vector<Vec2> points;  // where the cancellation is checked
  bool q1 = false;  // else the P1 closed form
  const std::optional<AnyKernel> kt = kernel_and_points(space, cells, points, q1);
  if (!kt) return std::nullopt;
  DependencyReport report;
  report.functions = space.dof_count();
  report.tolerance = tolerance;
  report.closed_form = true;
  return std::visit(
      [&](const auto& k) -> std::optional<DependencyReport> {
        if (k.cols() == 0) return report;  // the theorem: nothing is dependent
        return decide(space, cells, k, points, q1, choice, report);
      },
      *kt);
}

}  // namespace pum
