#include "space/linear_dependency.hpp"

#include <Eigen/Dense>
#include <Eigen/SPQRSupport>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"

namespace pum {

Index DependencyReport::local_count() const {
  return std::count_if(dependent.begin(), dependent.end(),
                       [](const DependentFunction& d) { return d.found_by == DependencyCheck::local; });
}

Index DependencyReport::global_count() const {
  return static_cast<Index>(dependent.size()) - local_count();
}

std::vector<Index> DependencyReport::kept_dofs() const {
  std::vector<Index> kept;
  kept.reserve(static_cast<std::size_t>(std::max<Index>(functions - static_cast<Index>(dependent.size()), 0)));
  auto d = dependent.begin();
  for (Index j = 0; j < functions; ++j) {
    if (d != dependent.end() && d->dof == j) {
      ++d;
      continue;
    }
    kept.push_back(j);
  }
  return kept;
}

SparseMatrix weighted_evaluation_matrix(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                        Eigen::VectorXd& norms) {
  // Rows are numbered cell by cell; the cells are evaluated in chunks on thread_count() threads
  // and their entries concatenated in chunk order (core/parallel.hpp).
  constexpr Index cells_per_chunk = 32;
  std::vector<Index> first_row(cells.size() + 1, 0);
  for (std::size_t c = 0; c < cells.size(); ++c) first_row[c + 1] = first_row[c] + static_cast<Index>(cells[c].points.size());
  const Index row = first_row.back();
  std::vector<std::vector<Eigen::Triplet<double>>> chunks(
      static_cast<std::size_t>(chunk_count(static_cast<Index>(cells.size()), cells_per_chunk)));
  for_each_chunk(static_cast<Index>(cells.size()), cells_per_chunk, [&](Index chunk, ChunkRange range) {
    std::vector<Eigen::Triplet<double>>& entries = chunks[static_cast<std::size_t>(chunk)];
    thread_local ShapeEvaluation s;
    for (Index c = range.begin; c < range.end; ++c) {
      Index r = first_row[static_cast<std::size_t>(c)];
      for (const QuadraturePoint& q : cells[static_cast<std::size_t>(c)].points) {
        if (q.weight > 0.0) {
          space.evaluate(q.x, Derivatives::values, s);
          const double root = std::sqrt(q.weight);
          for (Index a = 0; a < s.size(); ++a)
            if (s.values[a] != 0.0)
              entries.emplace_back(static_cast<int>(r), static_cast<int>(s.dofs[static_cast<std::size_t>(a)]),
                                   root * s.values[a]);
        }
        ++r;
      }
    }
  });
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& c : chunks) entries.insert(entries.end(), c.begin(), c.end());
  SparseMatrix b(row, space.dof_count());
  b.setFromTriplets(entries.begin(), entries.end());
  // By hand: Eigen's col(j).norm() asserts on a matrix without rows (an empty cell list).
  norms.setZero(b.cols());
  for (Index j = 0; j < b.outerSize(); ++j) {
    double sum = 0.0;
    for (SparseMatrix::InnerIterator it(b, j); it; ++it) sum += it.value() * it.value();
    norms[j] = std::sqrt(sum);
  }
  return b;
}

namespace {

void scale_columns(SparseMatrix& b, const Eigen::VectorXd& norms) {
  for (Index j = 0; j < b.outerSize(); ++j) {
    if (norms[j] == 0.0) continue;
    const double inv = 1.0 / norms[j];
    for (SparseMatrix::InnerIterator it(b, j); it; ++it) it.valueRef() *= inv;
  }
}

/// Greedy pass over node `node`'s own columns of the unit-column matrix b: column k is dependent
/// when its residual after orthogonalisation against the kept columns before it is below tol.
/// Classical Gram–Schmidt applied twice (CGS2) against the kept columns only: orthogonal to
/// working precision, and, unlike Householder QR without pivoting, the dependent columns never
/// become pivots, so their round-off residuals cannot contaminate the later columns.
void local_check(const SparseMatrix& b, const ApproximationSpace& space, Index node, double tol,
                 std::vector<Index>& row_slot, std::vector<DependentFunction>& out) {
  const Index first = space.first_dof(node), k = space.node_dof_count(node);
  std::vector<Index> rows;
  for (Index c = first; c < first + k; ++c)
    for (SparseMatrix::InnerIterator it(b, c); it; ++it)
      if (row_slot[static_cast<std::size_t>(it.index())] < 0) {
        row_slot[static_cast<std::size_t>(it.index())] = static_cast<Index>(rows.size());
        rows.push_back(it.index());
      }
  const Index m = static_cast<Index>(rows.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, k);
  for (Index c = 0; c < k; ++c)
    for (SparseMatrix::InnerIterator it(b, first + c); it; ++it)
      a(row_slot[static_cast<std::size_t>(it.index())], c) = it.value();
  for (Index r : rows) row_slot[static_cast<std::size_t>(r)] = -1;

  Eigen::MatrixXd q(m, k);  // the kept columns, orthonormal: q.leftCols(kept)
  Index kept = 0;
  for (Index c = 0; c < k; ++c) {
    Eigen::VectorXd v = a.col(c);
    const double norm = v.norm();  // 1, or 0 for a function that vanishes at every point
    double residual = 0.0;
    if (norm > 0.0) {
      for (int pass = 0; pass < 2; ++pass) v -= q.leftCols(kept) * (q.leftCols(kept).transpose() * v);
      residual = v.norm() / norm;
    }
    if (residual < tol) {
      out.push_back({node, static_cast<int>(c), first + c, DependencyCheck::local, residual});
    } else {
      q.col(kept++) = v / v.norm();
    }
  }
}

/// Greedy pass over `columns` (indices into b, in this order) by SPQR's rank-revealing QR with
/// the fixed ordering. Heath's method (SuiteSparseQR, Davis 2011, §2.3): when column j becomes
/// pivotal, every row it touches has been assembled into its front, so the norm SPQR tests is the
/// norm of b_j minus its projection on the live columns before it; a column at or below the
/// threshold is dead and is not used as a Householder pivot. That is the greedy left-to-right
/// choice. What the Eigen wrapper exposes (SuiteSparseQR 2.1, verified against a dense greedy
/// Gram–Schmidt in the tests): rank() = number of live columns; with the fixed ordering
/// colsPermutation() wraps a NULL E (identity) even for a rank-deficient matrix, and matrixR() is
/// the "squeezed" R: the t-th live column has its pivot |R(t, j)| > threshold in row t, a dead column
/// has nothing there. So the dead columns are read off R's pivot rows; E is honoured should SPQR
/// ever return one (the trapezoidal form puts the live columns first, which the same scan handles).
void global_check(const SparseMatrix& b, const ApproximationSpace& space, const std::vector<Index>& owner,
                  const std::vector<Index>& columns, double tol, Index greedy_limit,
                  std::vector<DependentFunction>& out) {
  const Index n = static_cast<Index>(columns.size());
  if (n == 0 || b.rows() == 0) return;
  SparseMatrix g(b.rows(), n);
  {
    Index nnz = 0;
    for (Index c : columns) nnz += b.col(c).nonZeros();
    g.reserve(nnz);
    for (Index j = 0; j < n; ++j) {
      g.startVec(j);
      for (SparseMatrix::InnerIterator it(b, columns[static_cast<std::size_t>(j)]); it; ++it)
        g.insertBack(it.index(), j) = it.value();
    }
    g.finalize();
  }
  Eigen::SPQR<SparseMatrix> qr;
  // Heath's test is "norm ≤ threshold"; the contract is "residual < tolerance".
  qr.setPivotThreshold(std::nextafter(tol, 0.0));
  const auto factorise = [&](int ordering) {
    qr.setSPQROrdering(ordering);
    qr.compute(g);
    if (qr.info() != Eigen::Success)
      throw SolverError("rank-revealing QR of the evaluation matrix failed", "spqr", n, g.nonZeros(), -1);
  };
  // The fixed order makes the greedy (k, node) choice but couples every enrichment column to all
  // PU columns through R (a dense block of about 2N: 26 s for P1 33×33 × {1, ξ, η}); COLAMD does
  // that case in 0.26 s and still keeps a basis of the span, only not the greedy one. Most enriched
  // spaces have no dependency at all (cracks, plane waves): COLAMD first, and the greedy order
  // only to choose which functions go once one is found.
  factorise(SPQR_ORDERING_COLAMD);
  if (qr.rank() >= n) return;
  if (n <= greedy_limit) factorise(SPQR_ORDERING_FIXED);
  const Index rank = qr.rank();
  if (rank >= n) return;
  // Column i of R belongs to column E[i] of g (E = identity when SPQR returns none, which it does
  // with the fixed ordering even for a rank-deficient matrix: R is then "squeezed", each live column
  // has its pivot in the next row of R, and a dead column has no entry there).
  const SparseMatrix r_factor = qr.matrixR();
  const auto perm = qr.colsPermutation();
  const bool identity = perm.indices().data() == nullptr;
  struct Dead {
    Index column;       ///< in g
    Index live_before;  ///< live columns of R before it: Qᵀ g_j's rows below these are its residual
  };
  std::vector<Dead> dead;
  Index pivots = 0;
  for (Index i = 0; i < n; ++i) {
    double diagonal = 0.0;
    for (SparseMatrix::InnerIterator it(r_factor, i); it; ++it)
      if (it.index() == pivots) diagonal = it.value();
    if (std::abs(diagonal) > tol) ++pivots;
    else dead.push_back({identity ? i : perm.indices()[i], pivots});
  }
  if (pivots != rank)
    throw SolverError("the pivots of SPQR's R (" + std::to_string(pivots) + ") disagree with its rank", "spqr", n,
                      g.nonZeros(), rank);
  // Residuals: Qᵀ g_j has its projection on the live columns before j in rows < live_before;
  // the later reflections act on the rows below only, so that part's norm is what SPQR tested.
  Eigen::MatrixXd dense(g.rows(), static_cast<Index>(dead.size()));
  for (std::size_t d = 0; d < dead.size(); ++d) dense.col(static_cast<Index>(d)) = Eigen::VectorXd(g.col(dead[d].column));
  const Eigen::MatrixXd c = qr.matrixQ().transpose() * dense;
  for (std::size_t d = 0; d < dead.size(); ++d) {
    const Index dof = columns[static_cast<std::size_t>(dead[d].column)];
    const Index node = owner[static_cast<std::size_t>(dof)];
    const double residual = c.col(static_cast<Index>(d)).tail(c.rows() - dead[d].live_before).norm();
    out.push_back({node, static_cast<int>(dof - space.first_dof(node)), dof, DependencyCheck::global, residual});
  }
}

}  // namespace

SparseMatrix scaled_evaluation_matrix(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  Eigen::VectorXd norms;
  SparseMatrix b = weighted_evaluation_matrix(space, cells, norms);
  scale_columns(b, norms);
  return b;
}

DependencyReport detect_linear_dependencies(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                            const DependencyOptions& options) {
  Stopwatch watch;
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw InputError("tolerance", "the relative dependency tolerance must lie in (0, 1)");
  DependencyReport report;
  report.functions = space.dof_count();
  report.tolerance = options.tolerance;
  if (space.is_plain_pu() || (!options.local && !options.global)) {
    report.seconds = watch.seconds();
    return report;
  }
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  std::vector<Index> owner(static_cast<std::size_t>(space.dof_count()));
  for (Index i = 0; i < space.node_count(); ++i)
    std::fill_n(owner.begin() + space.first_dof(i), space.node_dof_count(i), i);

  std::vector<DependentFunction> found;
  std::vector<char> removed(static_cast<std::size_t>(space.dof_count()), 0);
  if (options.local) {
    std::vector<Index> row_slot(static_cast<std::size_t>(b.rows()), -1);
    for (Index i = 0; i < space.node_count(); ++i) {
      if (space.node_dof_count(i) > 1) {
        local_check(b, space, i, options.tolerance, row_slot, found);
      } else if (space.node_dof_count(i) == 1 && b.col(space.first_dof(i)).nonZeros() == 0) {
        found.push_back({i, 0, space.first_dof(i), DependencyCheck::local, 0.0});
      }
    }
    for (const DependentFunction& d : found) removed[static_cast<std::size_t>(d.dof)] = 1;
  }
  if (options.global) {
    // (k, node) order: every node's first function before any enrichment function. Zero columns
    // are dead without a factorisation (and are kept out of SPQR, where they change nothing).
    Index max_k = 0;
    for (Index i = 0; i < space.node_count(); ++i) max_k = std::max(max_k, space.node_dof_count(i));
    // Only the enriched region can hold a dependency: a relation Σ c_j ψ_j = 0 with an enrichment
    // function in it restricted to the points where no enrichment function lives is a relation of
    // PU functions alone, whose coefficients vanish there when the PU is locally linearly
    // independent (FE hats, natural neighbours; MLS/Shepard generically — a PU that is not has a
    // singular plain system already, the PU's business). So the columns are the enriched nodes'
    // functions and the PU functions that share a point with one of them: every relation among
    // these holds on all of Ω (each column vanishes outside the rows it has), and every relation
    // of the space is among these. With a crack's few enriched nodes this is a small QR instead
    // of one over the whole space (issue 15: 3.7 s against a 0.03 s solve at 7,000 DOFs).
    std::vector<char> enriched_row(static_cast<std::size_t>(b.rows()), 0);
    for (Index i = 0; i < space.node_count(); ++i)
      if (space.node_dof_count(i) > 1)
        for (Index dof = space.first_dof(i); dof < space.first_dof(i) + space.node_dof_count(i); ++dof)
          for (SparseMatrix::InnerIterator it(b, dof); it; ++it) enriched_row[static_cast<std::size_t>(it.index())] = 1;
    const auto meets_enrichment = [&](Index dof) {
      for (SparseMatrix::InnerIterator it(b, dof); it; ++it)
        if (enriched_row[static_cast<std::size_t>(it.index())]) return true;
      return false;
    };
    std::vector<Index> columns;
    columns.reserve(static_cast<std::size_t>(space.dof_count()));
    for (Index k = 0; k < max_k; ++k)
      for (Index i = 0; i < space.node_count(); ++i) {
        if (k >= space.node_dof_count(i)) continue;
        if (space.node_dof_count(i) == 1 && !meets_enrichment(space.first_dof(i))) continue;
        const Index dof = space.first_dof(i) + k;
        if (removed[static_cast<std::size_t>(dof)]) continue;
        if (b.col(dof).nonZeros() == 0) {
          found.push_back({i, static_cast<int>(k), dof, DependencyCheck::global, 0.0});
          continue;
        }
        columns.push_back(dof);
      }
    global_check(b, space, owner, columns, options.tolerance, options.greedy_limit, found);
  }
  std::sort(found.begin(), found.end(),
            [](const DependentFunction& l, const DependentFunction& r) { return l.dof < r.dof; });
  report.dependent = std::move(found);
  report.seconds = watch.seconds();
  return report;
}

}  // namespace pum
