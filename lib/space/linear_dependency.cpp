#include "space/linear_dependency.hpp"

#include <Eigen/Dense>
#include <Eigen/SPQRSupport>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <numeric>
#include <string>

#include <sys/mman.h>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/harmonic_basis.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "enrichment/transformed_basis.hpp"
#include "pu/fe_hats.hpp"
#include "space/closed_form_dependencies.hpp"
#include "solvers/condition_estimate.hpp"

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

std::vector<Index> DependencyReport::dependent_dofs() const {
  std::vector<Index> d;
  d.reserve(dependent.size());
  for (const DependentFunction& f : dependent) d.push_back(f.dof);
  return d;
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
  // Compressed columns filled directly (a count, then the entries in chunk order, so that each
  // column's rows come out ascending): no triplet copy and no sort, which cost Sibson × P10's B
  // 0.3 of its 0.5 CPU-s (docs/benchmarks.md, "Dependency detection: the dense path's copies").
  // A point listing a DOF twice (not made by any space here) is summed by setFromTriplets instead.
  const Index n = space.dof_count();
  SparseMatrix b(row, n);
  Index nnz = 0;
  for (const auto& c : chunks) nnz += static_cast<Index>(c.size());
  b.resizeNonZeros(nnz);
  int* outer = b.outerIndexPtr();
  std::fill_n(outer, n + 1, 0);
  for (const auto& c : chunks)
    for (const Eigen::Triplet<double>& e : c) ++outer[e.col() + 1];
  for (Index j = 0; j < n; ++j) outer[j + 1] += outer[j];
  std::vector<int> next(outer, outer + n);
  bool repeated = false;
  for (const auto& c : chunks)
    for (const Eigen::Triplet<double>& e : c) {
      const int k = next[static_cast<std::size_t>(e.col())]++;
      repeated = repeated || (k > outer[e.col()] && b.innerIndexPtr()[k - 1] == e.row());
      b.innerIndexPtr()[k] = e.row();
      b.valuePtr()[k] = e.value();
    }
  if (repeated) {
    std::vector<Eigen::Triplet<double>> entries;
    for (const auto& c : chunks) entries.insert(entries.end(), c.begin(), c.end());
    b.setFromTriplets(entries.begin(), entries.end());
  }
  // By hand: Eigen's col(j).norm() asserts on a matrix without rows (an empty cell list).
  norms.setZero(b.cols());
  for (Index j = 0; j < b.outerSize(); ++j) {
    double sum = 0.0;
    for (SparseMatrix::InnerIterator it(b, j); it; ++it) sum += it.value() * it.value();
    norms[j] = std::sqrt(sum);
  }
  return b;
}

Eigen::MatrixXd dense_columns(const SparseMatrix& b, Index first, Index count, std::vector<Index>& row_slot) {
  std::vector<Index> rows;
  for (Index c = first; c < first + count; ++c)
    for (SparseMatrix::InnerIterator it(b, c); it; ++it)
      if (row_slot[static_cast<std::size_t>(it.index())] < 0) {
        row_slot[static_cast<std::size_t>(it.index())] = static_cast<Index>(rows.size());
        rows.push_back(it.index());
      }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Index>(rows.size()), count);
  for (Index c = 0; c < count; ++c)
    for (SparseMatrix::InnerIterator it(b, first + c); it; ++it)
      a(row_slot[static_cast<std::size_t>(it.index())], c) = it.value();
  for (Index r : rows) row_slot[static_cast<std::size_t>(r)] = -1;
  return a;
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
/// Returns the smallest residual of a kept column (∞ when none is kept): the norm of ‖Bx‖ for an x
/// with x_j = 1, an upper bound on √λ_min of any Gram matrix that holds these columns.
double local_check(const SparseMatrix& b, const ApproximationSpace& space, Index node, double tol,
                   std::vector<Index>& row_slot, std::vector<DependentFunction>& out) {
  const Index first = space.first_dof(node), k = space.node_dof_count(node);
  const Eigen::MatrixXd a = dense_columns(b, first, k, row_slot);
  const Index m = a.rows();
  Eigen::MatrixXd q(m, k);  // the kept columns, orthonormal: q.leftCols(kept)
  Index kept = 0;
  double smallest_kept = std::numeric_limits<double>::infinity();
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
      smallest_kept = std::min(smallest_kept, v.norm());
      q.col(kept++) = v / v.norm();
    }
  }
  return smallest_kept;
}


/// A dead column of the global check: its index in g and its residual.
struct DeadColumn {
  Index column = 0;
  double residual = 0.0;
};

/// g's columns `columns` of b (in that order).
SparseMatrix select_columns(const SparseMatrix& b, const std::vector<Index>& columns) {
  const Index n = static_cast<Index>(columns.size());
  SparseMatrix g(b.rows(), n);
  Index nnz = 0;
  for (Index c : columns) nnz += b.col(c).nonZeros();
  g.reserve(nnz);
  for (Index j = 0; j < n; ++j) {
    g.startVec(j);
    for (SparseMatrix::InnerIterator it(b, columns[static_cast<std::size_t>(j)]); it; ++it)
      g.insertBack(it.index(), j) = it.value();
  }
  g.finalize();
  return g;
}

/// A block of rows of an exact row compression: `r` (rows × cols.size()) over the global columns
/// `cols` (ascending), with rᵀr equal to the Gram matrix of the rows it replaces.
struct RowBlock {
  std::vector<Index> cols;
  Eigen::MatrixXd r;
};

/// Replaces the block by the R factor of its Householder QR when that has fewer rows: QᵀQ = I, so
/// RᵀR = AᵀA exactly, and to round-off ε‖A‖ (Householder QR is backward stable).
void triangularise(RowBlock& block) {
  const Index rows = block.r.rows(), cols = block.r.cols();
  if (rows <= cols) return;
  Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(block.r);
  Eigen::MatrixXd r = block.r.topRows(std::min(rows, cols)).triangularView<Eigen::Upper>();
  block.r = std::move(r);
}

/// Copies `from` into the rows row0 .. row0 + from.r.rows() − 1 of `to` (to.r sized already), whose
/// columns to.cols (ascending) hold all of from.cols (ascending).
void place(const RowBlock& from, Index row0, RowBlock& to) {
  std::size_t k = 0;
  for (std::size_t c = 0; c < from.cols.size(); ++c) {
    while (to.cols[k] != from.cols[c]) ++k;
    to.r.col(static_cast<Index>(k)).segment(row0, from.r.rows()) = from.r.col(static_cast<Index>(c));
  }
}

RowBlock merge(const RowBlock& a, const RowBlock& b) {
  RowBlock out;
  std::set_union(a.cols.begin(), a.cols.end(), b.cols.begin(), b.cols.end(), std::back_inserter(out.cols));
  out.r = Eigen::MatrixXd::Zero(a.r.rows() + b.r.rows(), static_cast<Index>(out.cols.size()));
  place(a, 0, out);
  place(b, a.r.rows(), out);
  triangularise(out);
  return out;
}

/// The exact row compression of g (m × n): consecutive rows (points of neighbouring cells) in
/// groups of at most `group_columns` columns, each group replaced by its R factor, then neighbouring
/// blocks merged pairwise (a tree, as in TSQR) while a merged block has at most `merge_columns`
/// columns; the blocks left have RᵀR summing to gᵀg (to round-off ε‖g‖). Groups and tree do not
/// depend on the thread count: the result is bitwise the same with any number of threads.
std::vector<RowBlock> compress_rows(const SparseMatrix& g, Index group_columns, Index merge_columns) {
  using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  const RowMajorMatrix rows(g);
  const Index m = g.rows(), n = g.cols();
  struct Range {
    Index begin, end;
  };
  std::vector<Range> groups;
  {
    std::vector<Index> stamp(static_cast<std::size_t>(n), -1);
    Index begin = 0, cols = 0;
    for (Index r = 0; r < m; ++r) {
      const Index id = static_cast<Index>(groups.size());
      Index added = 0;
      for (RowMajorMatrix::InnerIterator it(rows, r); it; ++it)
        if (stamp[static_cast<std::size_t>(it.index())] != id) ++added;
      if (r > begin && cols + added > group_columns) {  // close the group before this row
        groups.push_back({begin, r});
        begin = r;
        cols = 0;
      }
      const Index now = static_cast<Index>(groups.size());
      for (RowMajorMatrix::InnerIterator it(rows, r); it; ++it)
        if (stamp[static_cast<std::size_t>(it.index())] != now) {
          stamp[static_cast<std::size_t>(it.index())] = now;
          ++cols;
        }
    }
    if (m > begin) groups.push_back({begin, m});
  }
  std::vector<RowBlock> blocks(groups.size());
  for_each_chunk(static_cast<Index>(groups.size()), 16, [&](Index, ChunkRange range) {
    std::vector<Index> slot(static_cast<std::size_t>(n), -1);
    for (Index k = range.begin; k < range.end; ++k) {
      const Range& group = groups[static_cast<std::size_t>(k)];
      RowBlock& block = blocks[static_cast<std::size_t>(k)];
      for (Index r = group.begin; r < group.end; ++r)
        for (RowMajorMatrix::InnerIterator it(rows, r); it; ++it) block.cols.push_back(it.index());
      std::sort(block.cols.begin(), block.cols.end());
      block.cols.erase(std::unique(block.cols.begin(), block.cols.end()), block.cols.end());
      for (std::size_t c = 0; c < block.cols.size(); ++c) slot[static_cast<std::size_t>(block.cols[c])] = static_cast<Index>(c);
      block.r = Eigen::MatrixXd::Zero(group.end - group.begin, static_cast<Index>(block.cols.size()));
      for (Index r = group.begin; r < group.end; ++r)
        for (RowMajorMatrix::InnerIterator it(rows, r); it; ++it)
          block.r(r - group.begin, slot[static_cast<std::size_t>(it.index())]) = it.value();
      for (Index c : block.cols) slot[static_cast<std::size_t>(c)] = -1;
      triangularise(block);
    }
  });
  // Tree levels: pairs (0, 1), (2, 3), ... merged when their union has ≤ merge_columns columns.
  for (bool merged = true; merged && blocks.size() > 1;) {
    std::vector<char> merge_pair(blocks.size() / 2, 0);
    merged = false;
    for (std::size_t k = 0; k < merge_pair.size(); ++k) {
      std::vector<Index> u;
      std::set_union(blocks[2 * k].cols.begin(), blocks[2 * k].cols.end(), blocks[2 * k + 1].cols.begin(),
                     blocks[2 * k + 1].cols.end(), std::back_inserter(u));
      merge_pair[k] = static_cast<Index>(u.size()) <= merge_columns;
      merged = merged || merge_pair[k];
    }
    if (!merged) break;
    std::vector<RowBlock> next((blocks.size() + 1) / 2);
    for_each_chunk(static_cast<Index>(next.size()), 1, [&](Index k, ChunkRange) {
      const std::size_t i = static_cast<std::size_t>(2 * k);
      if (i + 1 < blocks.size() && merge_pair[static_cast<std::size_t>(k)])
        next[static_cast<std::size_t>(k)] = merge(blocks[i], blocks[i + 1]);
    });
    std::vector<RowBlock> out;
    for (std::size_t k = 0; k < next.size(); ++k) {
      const std::size_t i = 2 * k;
      if (i + 1 < blocks.size() && merge_pair[k]) {
        out.push_back(std::move(next[k]));
      } else {
        out.push_back(std::move(blocks[i]));
        if (i + 1 < blocks.size()) out.push_back(std::move(blocks[i + 1]));
      }
    }
    blocks = std::move(out);
  }
  return blocks;
}

/// The blocks stacked as a sparse matrix (exact zeros of R not stored).
SparseMatrix stack_sparse(const std::vector<RowBlock>& blocks, Index n) {
  std::vector<Eigen::Triplet<double>> entries;
  Index row0 = 0;
  for (const RowBlock& block : blocks) {
    for (std::size_t k = 0; k < block.cols.size(); ++k)
      for (Index r = 0; r < block.r.rows(); ++r)
        if (block.r(r, static_cast<Index>(k)) != 0.0)
          entries.emplace_back(static_cast<int>(row0 + r), static_cast<int>(block.cols[k]), block.r(r, static_cast<Index>(k)));
    row0 += block.r.rows();
  }
  SparseMatrix c(row0, n);
  c.setFromTriplets(entries.begin(), entries.end());
  return c;
}

// LAPACK's blocked Householder QR (Fortran interface; the system LAPACK SuiteSparse links already,
// OpenBLAS's on Debian 12: libopenblas0-serial).
extern "C" void dgeqrf_(const int* m, const int* n, double* a, const int* lda, double* tau, double* work,
                        const int* lwork, int* info);

/// The R factor (min(rows, cols) × cols, upper triangular) of a dense `a` (overwritten): LAPACK's
/// dgeqrf, the same Householder QR as Eigen's (backward stable, RᵀR = aᵀa to round-off ε‖a‖), with
/// OpenBLAS's kernels for its block updates: 1.4–1.6 CPU-s less than Eigen's HouseholderQR (built
/// without -march) on B of Sibson × P10, 10,816 × 1,650 (docs/benchmarks.md, "The dense QR by LAPACK").
/// Eigen's QR for sizes beyond LAPACK's 32-bit integers.
Eigen::MatrixXd lapack_r_factor(Eigen::Ref<Eigen::MatrixXd> a) {
  constexpr Index int_limit = std::numeric_limits<int>::max();
  const Index k = std::min(a.rows(), a.cols());
  if (a.rows() > int_limit || a.cols() > int_limit || a.size() == 0) {
    if (a.size() > 0) Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(a);
    return a.topRows(k).triangularView<Eigen::Upper>();
  }
  const int rows = static_cast<int>(a.rows()), cols = static_cast<int>(a.cols()), lda = static_cast<int>(a.outerStride());
  Eigen::VectorXd tau(k);
  int info = 0, query = -1;
  double size = 0.0;
  dgeqrf_(&rows, &cols, a.data(), &lda, tau.data(), &size, &query, &info);
  int lwork = std::max(1, static_cast<int>(size));
  Eigen::VectorXd work(lwork);
  if (info == 0) dgeqrf_(&rows, &cols, a.data(), &lda, tau.data(), work.data(), &lwork, &info);
  if (info != 0)
    throw SolverError("LAPACK dgeqrf failed (info " + std::to_string(info) + ")", "dgeqrf", a.cols(), a.size(), -1);
  return a.topRows(k).triangularView<Eigen::Upper>();
}

/// A zeroed column-major rows × cols array for the dense QR's copy of B, its memory advised for
/// transparent huge pages (Linux madvise; Debian's default THP mode is "madvise"): Sibson × P10's
/// B takes 143 MB, whose first touch cost ~35,000 page faults in 4 KB pages (0.2–0.3 CPU-s on this
/// virtual machine, docs/benchmarks.md, "the dense path's copies"). Where the advice is refused the
/// array is the same, only slower to fill.
class DenseArray {
 public:
  DenseArray(Index rows, Index cols) : rows_(rows), cols_(cols) {
    constexpr std::size_t huge_page = std::size_t{2} << 20;
    const std::size_t bytes = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) * sizeof(double);
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    data_ = static_cast<double*>(std::aligned_alloc(huge_page, std::max(rounded, huge_page)));
    if (data_ == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(data_, rounded, MADV_HUGEPAGE);
#endif
    std::fill_n(data_, static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0.0);
  }
  ~DenseArray() { std::free(data_); }
  DenseArray(const DenseArray&) = delete;
  DenseArray& operator=(const DenseArray&) = delete;
  Eigen::Map<Eigen::MatrixXd> matrix() { return {data_, rows_, cols_}; }

 private:
  double* data_ = nullptr;
  Index rows_ = 0, cols_ = 0;
};

/// An upper-triangular R (min(m, n) × n) with RᵀR = gᵀg, g = b's columns `columns` (in that order,
/// `nnz` non-zeros): the row compression above, its blocks stacked densely and triangularised by
/// LAPACK's blocked Householder QR. A g with more than 10 % non-zeros goes to the dense QR at once
/// (its rows do not compress: grouped by identical column sets, Sibson × P10's 10,816 rows would
/// become 9,328, docs/benchmarks.md), copied from b into the array straight away (no sparse g).
Eigen::MatrixXd triangular_factor(const SparseMatrix& b, const std::vector<Index>& columns, Index nnz) {
  const Index n = static_cast<Index>(columns.size()), m = b.rows();
  if (static_cast<double>(nnz) > 0.1 * static_cast<double>(m) * static_cast<double>(n)) {
    DenseArray array(m, n);
    Eigen::Map<Eigen::MatrixXd> a = array.matrix();
    for (Index j = 0; j < n; ++j)
      for (SparseMatrix::InnerIterator it(b, columns[static_cast<std::size_t>(j)]); it; ++it) a(it.index(), j) = it.value();
    return lapack_r_factor(a);
  }
  const std::vector<RowBlock> blocks = compress_rows(select_columns(b, columns), 96, 2 * n);
  Index total = 0;
  for (const RowBlock& block : blocks) total += block.r.rows();
  RowBlock all;
  all.cols.resize(static_cast<std::size_t>(n));
  std::iota(all.cols.begin(), all.cols.end(), Index{0});
  all.r = Eigen::MatrixXd::Zero(total, n);
  Index row0 = 0;
  for (const RowBlock& block : blocks) {
    place(block, row0, all);
    row0 += block.r.rows();
  }
  return lapack_r_factor(all.r);
}

/// The greedy left-to-right pass on a dense a (rows × n, unit columns, in the greedy order): column
/// j is dead when the norm of its part orthogonal to the live columns before it is < tol, and a dead
/// column is never a Householder pivot (Heath's test, as in SPQR, here without fill-reducing order).
/// Right-looking, in panels of 64 columns: within a panel each live column's reflector is applied to
/// the panel's later columns; the panel's reflectors then update the trailing columns as one block
/// (Eigen's blocked Householder product). The residual of a dead column is the norm of its tail
/// below the live rows, exactly what the test compared.
/// With `a` upper triangular (or trapezoidal), column j has no entries below row j and keeps none:
/// a reflector spans the rows from the live count to its column only, so the pass costs about
/// (dead columns) × n² instead of n³. `height` (non-decreasing; empty: j + 1, the triangle) says
/// how many leading rows of column j may be non-zero, for a staircase. Columns from `forced` on
/// are dead whatever their residual: the tail they report is their distance from the span of
/// all live columns before `forced`.
void dense_greedy(Eigen::MatrixXd& a, double tol, std::vector<DeadColumn>& dead, const std::vector<Index>& height = {},
                  Index forced = std::numeric_limits<Index>::max()) {
  constexpr Index panel = 64;
  const Index n = a.cols();
  Index kept = 0;
  Eigen::VectorXd workspace(n);
  for (Index j0 = 0; j0 < n; j0 += panel) {
    const Index j1 = std::min(n, j0 + panel), kept0 = kept;
    // rows below hold nothing in these columns
    const Index m = std::min<Index>(a.rows(), height.empty() ? j1 : height[static_cast<std::size_t>(j1 - 1)]);
    Eigen::MatrixXd v = Eigen::MatrixXd::Zero(m - kept0, j1 - j0);
    Eigen::VectorXd tau(j1 - j0);
    Index reflectors = 0;
    for (Index j = j0; j < j1; ++j) {
      const double residual = kept < m ? a.col(j).segment(kept, m - kept).norm() : 0.0;
      if (residual < tol || j >= forced) {
        dead.push_back({j, residual});
        continue;
      }
      Eigen::VectorXd essential(m - kept - 1);
      double t = 0.0, beta = 0.0;
      a.col(j).segment(kept, m - kept).makeHouseholder(essential, t, beta);
      a(kept, j) = beta;
      a.col(j).segment(kept + 1, m - kept - 1).setZero();
      if (j + 1 < j1)
        a.block(kept, j + 1, m - kept, j1 - j - 1).applyHouseholderOnTheLeft(essential, t, workspace.data());
      v(kept - kept0, reflectors) = 1.0;
      v.col(reflectors).tail(m - kept - 1) = essential;
      tau[reflectors++] = t;
      ++kept;
    }
    if (reflectors > 0 && j1 < n) {
      v.conservativeResize(Eigen::NoChange, reflectors);
      tau.conservativeResize(reflectors);
      const Eigen::HouseholderSequence<Eigen::MatrixXd, Eigen::VectorXd> h(v, tau);
      Eigen::MatrixXd trailing = a.block(kept0, j1, m - kept0, n - j1);
      trailing.applyOnTheLeft(h.adjoint());
      a.block(kept0, j1, m - kept0, n - j1) = trailing;
    }
  }
}

/// Whether the Gram matrix `gram` (unit diagonal) is certainly far from singular: λ_min(G) > `floor`.
/// Every greedy residual r_j of column j against any set S of columns before it satisfies
/// r_j² = 1/(G_SS⁻¹)_jj ≥ λ_min(G_SS) ≥ λ_min(G), so with floor ≥ tol² no column can be dependent,
/// in any order. The certificate is the Cholesky factorisation of G − floor·I (solvers'
/// smallest_eigenvalue_exceeds: it exists iff λ_min(G) > floor): one factorisation, as before, but
/// no Lanczos run on G⁻¹ (7–10 solves) to estimate a λ_min that is only compared with floor. Its
/// round-off, a backward error of a few eps·‖G‖ ≤ eps·(non-zeros per column), is the same the
/// Lanczos run inherited from the factor of G, and far below the margin floor − tol² = 99·tol².
/// `dense`: the Gram matrix as a dense matrix and Eigen's LLT (a few thousand columns at most).
bool regular_gram(const SparseMatrix& gram, double floor, bool dense) {
  return smallest_eigenvalue_exceeds(gram, floor, dense);
}

/// regular_gram of gᵀg.
bool gram_certainly_regular(const SparseMatrix& g, double floor, bool dense) {
  return regular_gram((g.transpose() * g).pruned(), floor, dense);
}

/// Residuals of g's columns `dead` against the span of its columns `kept` (ascending, g's indices):
/// SPQR (COLAMD, SPQR's default rank threshold, far below any dependency tolerance) on the kept
/// columns; the residual of b_j is the tail of Qᵀ b_j below the rank. Empty when the kept columns
/// are numerically rank deficient even at that threshold.
std::vector<double> residuals_against(const SparseMatrix& g, const std::vector<Index>& kept, const std::vector<Index>& dead) {
  const SparseMatrix gk = select_columns(g, kept);
  Eigen::SPQR<SparseMatrix> qr;
  qr.setSPQROrdering(SPQR_ORDERING_COLAMD);
  qr.compute(gk);
  if (qr.info() != Eigen::Success || qr.rank() < gk.cols()) return {};
  Eigen::MatrixXd dense(g.rows(), static_cast<Index>(dead.size()));
  for (std::size_t d = 0; d < dead.size(); ++d) dense.col(static_cast<Index>(d)) = Eigen::VectorXd(g.col(dead[d]));
  const Eigen::MatrixXd c = qr.matrixQ().transpose() * dense;
  std::vector<double> out;
  for (std::size_t d = 0; d < dead.size(); ++d) out.push_back(c.col(static_cast<Index>(d)).tail(c.rows() - gk.cols()).norm());
  return out;
}

/// residuals_against on a triangle t (RᵀR = gᵀg, so the same distances): its columns `kept`
/// (ascending) then `dead`, the greedy pass with the dead ones forced (never pivots), and
/// Heath's test on the kept ones at SPQR's default threshold 20 (rows + kept) ε max‖t_j‖, as
/// residuals_against's QR applies it. t's kept columns form a staircase (column kept[k] has
/// kept[k] + 1 leading rows), so only the rows between k and kept[k] need reflecting: Sibson × P10
/// 0.23 → 0.14 CPU-s, Shepard × P10 0.31 → 0.11 against SPQR on the triangle (docs/benchmarks.md).
std::vector<double> triangle_residuals(const Eigen::MatrixXd& t, const std::vector<Index>& kept,
                                       const std::vector<Index>& dead) {
  const Index nk = static_cast<Index>(kept.size()), rows = t.rows();
  Eigen::MatrixXd a(rows, nk + static_cast<Index>(dead.size()));
  std::vector<Index> height;
  double largest = 0.0;
  for (Index k = 0; k < nk; ++k) {
    const Index j = kept[static_cast<std::size_t>(k)];
    a.col(k) = t.col(j);
    largest = std::max(largest, t.col(j).norm());
    height.push_back(std::min(rows, j + 1));
  }
  for (std::size_t d = 0; d < dead.size(); ++d) {
    a.col(nk + static_cast<Index>(d)) = t.col(dead[d]);
    height.push_back(rows);
  }
  const double threshold = 20.0 * static_cast<double>(rows + nk) * std::numeric_limits<double>::epsilon() * largest;
  std::vector<DeadColumn> tails;
  dense_greedy(a, threshold, tails, height, nk);
  std::vector<double> out;
  for (const DeadColumn& d : tails) {
    if (d.column < nk) return {};  // the kept columns are numerically rank deficient
    out.push_back(d.residual);
  }
  return out;
}

/// The columns 0 .. n − 1 that are not in `removed`, ascending.
std::vector<Index> complement(Index n, const std::vector<Index>& removed) {
  std::vector<char> is_removed(static_cast<std::size_t>(n), 0);
  for (Index c : removed) is_removed[static_cast<std::size_t>(c)] = 1;
  std::vector<Index> out;
  for (Index j = 0; j < n; ++j)
    if (!is_removed[static_cast<std::size_t>(j)]) out.push_back(j);
  return out;
}

/// Which `count` columns to remove so that the rest is a well-conditioned basis of the span
/// (issue 15, the speed_k60 regression): `null` (n × count) spans the null space of g. With N
/// orthonormal and S the removed rows, N_S (count × count) invertible, every kept combination
/// B_K y = B [y; 0] is at distance √(‖y‖² − ‖N_Kᵀ y‖²) ≥ σ_min(N_S) ‖y‖ from null(B), so
/// σ_min(B_K) ≥ σ_min(N_S) · σ_r(B) (σ_r the smallest non-zero singular value of B). The columns
/// are chosen by QR with column pivoting on Nᵀ (Businger–Golub subset selection, Golub & Van Loan
/// §5.5.6), which keeps σ_min(N_S) away from 0; an order-based greedy choice need not (Q1 ×
/// Legendre 5 on 10 × 10 cells: σ_min(B_K)/σ_max 1e-12 in COLAMD order against 2e-6 for σ_r).
std::vector<Index> subset_selection(Eigen::MatrixXd null, Index count) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> orthonormal(null);
  const Eigen::MatrixXd q = orthonormal.householderQ() * Eigen::MatrixXd::Identity(null.rows(), null.cols());
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted(q.transpose());
  std::vector<Index> chosen;
  for (Index k = 0; k < count; ++k) chosen.push_back(pivoted.colsPermutation().indices()[k]);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

/// The null-space basis E [−z; I] of a QR with live columns `live` and dead columns `dead` (g's
/// indices; z = R_LL⁻¹ R_LD, one column per dead column): n × dead.size().
Eigen::MatrixXd null_basis(Index n, const std::vector<Index>& live, const std::vector<Index>& dead, const Eigen::MatrixXd& z) {
  Eigen::MatrixXd null = Eigen::MatrixXd::Zero(n, static_cast<Index>(dead.size()));
  for (std::size_t t = 0; t < live.size(); ++t) null.row(live[t]) = -z.row(static_cast<Index>(t));
  for (std::size_t k = 0; k < dead.size(); ++k) null(dead[k], static_cast<Index>(k)) = 1.0;
  return null;
}

void sparse_greedy(const SparseMatrix& g, double tol, Index greedy_limit, std::vector<DeadColumn>& dead_out,
                   bool choose = true);

/// Above greedy_limit (where the dead set may be any basis complement of the span): replaces the
/// order's dead set by the subset selection on `null` (g's null space, n × dead count, from the QR
/// that found the dead set). Where the null space came out inaccurate (R_LL ill-conditioned: Q1 ×
/// Legendre 6 on 15 × 15 cells, 3 of 373 directions) the kept columns are still numerically
/// rank deficient; then Heath's test at `tol` on them (COLAMD) removes what is dependent among
/// them too, once. The residuals reported are those against the span of all kept functions; the
/// choice is taken only when every one is below `tol` (else the order's dead set stands and false
/// is returned).
/// `residuals(kept, dead)`: residuals_against on g (or on a triangle of it, triangle_residuals);
/// `columns(kept)`: g's columns `kept` as a sparse matrix (for Heath's test on them).
template <class Residuals, class Columns>
bool choose_by_conditioning(Index n, Eigen::MatrixXd null, double tol, const Residuals& residuals_of,
                            const Columns& columns_of, std::vector<DeadColumn>& dead_out) {
  if (null.cols() == 0 || !null.allFinite()) return false;
  const Index count = null.cols();
  std::vector<Index> chosen = subset_selection(std::move(null), count);
  for (int round = 0; round < 2; ++round) {
    const std::vector<Index> kept = complement(n, chosen);
    const std::vector<double> residuals = residuals_of(kept, chosen);
    if (!residuals.empty()) {
      if (!(*std::max_element(residuals.begin(), residuals.end()) < tol)) return false;
      for (std::size_t k = 0; k < chosen.size(); ++k) dead_out.push_back({chosen[k], residuals[k]});
      return true;
    }
    if (round > 0) break;
    std::vector<DeadColumn> extra;
    sparse_greedy(columns_of(kept), tol, 0, extra, false);
    if (extra.empty()) break;
    for (const DeadColumn& d : extra) chosen.push_back(kept[static_cast<std::size_t>(d.column)]);
    std::sort(chosen.begin(), chosen.end());
  }
  return false;
}

/// Greedy pass over the columns of g (in this order) by SPQR's rank-revealing QR with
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
/// `choose`: above greedy_limit, the subset selection's dead set (choose_by_conditioning) instead of
/// COLAMD's.
void sparse_greedy(const SparseMatrix& g, double tol, Index greedy_limit, std::vector<DeadColumn>& dead_out,
                   bool choose) {
  const Index n = g.cols();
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
  if (n > greedy_limit && choose) {
    // COLAMD's order: Heath's dead set is a basis complement chosen by the order; the subset
    // selection chooses instead. The null space from the squeezed R: R_LL z = R_LD on the pivot
    // rows, x_L = −z, x_D = I.
    std::vector<char> is_dead(static_cast<std::size_t>(n), 0);
    for (const Dead& d : dead) is_dead[static_cast<std::size_t>(d.column)] = 1;
    std::vector<Index> r_live, r_dead;  // columns of R
    for (Index i = 0; i < n; ++i) (is_dead[static_cast<std::size_t>(identity ? i : perm.indices()[i])] ? r_dead : r_live).push_back(i);
    const SparseMatrix r_top = r_factor.topRows(rank);
    const SparseMatrix r_ll = select_columns(r_top, r_live);
    const Eigen::MatrixXd r_ld = Eigen::MatrixXd(select_columns(r_top, r_dead));
    const Eigen::MatrixXd z = r_ll.triangularView<Eigen::Upper>().solve(r_ld);
    const auto columns = [&](std::vector<Index> r_columns) {
      for (Index& i : r_columns) i = identity ? i : static_cast<Index>(perm.indices()[i]);
      return r_columns;
    };
    if (choose_by_conditioning(
            n, null_basis(n, columns(r_live), columns(r_dead), z), tol,
            [&](const std::vector<Index>& kept, const std::vector<Index>& d) { return residuals_against(g, kept, d); },
            [&](const std::vector<Index>& kept) { return select_columns(g, kept); }, dead_out))
      return;
  }
  // Residuals: Qᵀ g_j has its projection on the live columns before j in rows < live_before;
  // the later reflections act on the rows below only, so that part's norm is what SPQR tested.
  Eigen::MatrixXd dense(g.rows(), static_cast<Index>(dead.size()));
  for (std::size_t d = 0; d < dead.size(); ++d) dense.col(static_cast<Index>(d)) = Eigen::VectorXd(g.col(dead[d].column));
  const Eigen::MatrixXd c = qr.matrixQ().transpose() * dense;
  for (std::size_t d = 0; d < dead.size(); ++d)
    dead_out.push_back({dead[d].column, c.col(static_cast<Index>(d)).tail(c.rows() - dead[d].live_before).norm()});
}

/// The global check on b's columns `columns` (in the greedy order); see DependencyOptions for the
/// three stages (screen, dense, sparse).
/// `screen`: run the Gram screen first. Returns what the screen did.
ScreenOutcome global_check(const SparseMatrix& b, const ApproximationSpace& space, const std::vector<Index>& owner,
                           const std::vector<Index>& columns, const DependencyOptions& options, bool screen,
                           std::vector<DependentFunction>& out) {
  const Index n = static_cast<Index>(columns.size());
  if (n == 0 || b.rows() == 0) return ScreenOutcome::none;
  const double tol = options.tolerance;
  Index nnz = 0;
  for (Index c : columns) nnz += b.col(c).nonZeros();
  // Dense where SPQR's fronts would be nearly dense anyway: rows touching ≥ 5 % of the columns
  // (high degree on few nodes, MLS with large supports). Sparse rows (FE × low degree) stay with
  // SPQR at any n: FE P1 × P2 at 1,734 functions takes 0.11 s there and 3.8 s dense.
  const bool dense = n <= options.dense_limit &&
                     static_cast<double>(nnz) >= 0.05 * static_cast<double>(n) * static_cast<double>(b.rows());
  // g = the checked columns as a sparse matrix, for the screen and the sparse path (the dense path
  // copies them from b itself).
  const SparseMatrix g = screen || !dense ? select_columns(b, columns) : SparseMatrix();
  if (screen && gram_certainly_regular(g, options.screen_margin * tol * tol, dense)) return ScreenOutcome::passed;
  std::vector<DeadColumn> dead;
  if (dense) {
    Eigen::MatrixXd r = triangular_factor(b, columns, nnz);
    // RᵀR = gᵀg, so the subset selection's residuals against the kept columns are those on g, from
    // a QR of n rows instead of g's (every quadrature point): Sibson × P10 on 5×5 nodes, 3.5 → 0.24 s.
    const Eigen::MatrixXd triangle = n > options.greedy_limit ? r : Eigen::MatrixXd();
    dense_greedy(r, tol, dead);
    if (n > options.greedy_limit && !dead.empty()) {
      // Any basis complement may go (as in COLAMD's order): the subset selection's. The null space
      // from the greedy pass: a dead column holds its coefficients on the live columns before it
      // in the rows above their count (R_LD), its tail below (< tol, dropped).
      std::vector<Index> dead_columns;
      for (const DeadColumn& d : dead) dead_columns.push_back(d.column);
      const std::vector<Index> live = complement(n, dead_columns);
      const Index rank = static_cast<Index>(live.size());
      Eigen::MatrixXd r_ll(rank, rank), r_ld = Eigen::MatrixXd::Zero(rank, static_cast<Index>(dead.size()));
      for (Index t = 0; t < rank; ++t) r_ll.col(t) = r.col(live[static_cast<std::size_t>(t)]).head(rank);
      for (std::size_t k = 0; k < dead.size(); ++k) {
        const Index before = static_cast<Index>(std::lower_bound(live.begin(), live.end(), dead[k].column) - live.begin());
        r_ld.col(static_cast<Index>(k)).head(before) = r.col(dead[k].column).head(before);
      }
      const Eigen::MatrixXd z = r_ll.triangularView<Eigen::Upper>().solve(r_ld);
      std::vector<DeadColumn> chosen;
      if (choose_by_conditioning(
              n, null_basis(n, live, dead_columns, z), tol,
              [&](const std::vector<Index>& kept, const std::vector<Index>& d) { return triangle_residuals(triangle, kept, d); },
              [&](const std::vector<Index>& kept) { return select_columns(SparseMatrix(triangle.sparseView()), kept); },
              chosen))
        dead = std::move(chosen);
    }
  } else {
    // The compression pays where it removes non-zeros (rows of many entries, many points per
    // function: 2.5× faster for Q1 × degree 4 at 3,328 columns); with short rows (P1 × degree ≤ 2)
    // its triangles hold more entries than the rows they replace and SPQR is faster on g itself.
    SparseMatrix c;
    if (options.compress_rows && g.nonZeros() >= 32 * g.rows()) c = stack_sparse(compress_rows(g, 96, 192), n);
    sparse_greedy(c.rows() > 0 && c.nonZeros() < g.nonZeros() ? c : g, tol, options.greedy_limit, dead);
  }
  for (const DeadColumn& d : dead) {
    const Index dof = columns[static_cast<std::size_t>(d.column)];
    const Index node = owner[static_cast<std::size_t>(dof)];
    out.push_back({node, static_cast<int>(dof - space.first_dof(node)), dof, DependencyCheck::global, d.residual});
  }
  return screen ? ScreenOutcome::failed : ScreenOutcome::skipped;
}

/// A polynomial or harmonic part of a local basis: it holds the monomials of total degree
/// lowest .. highest in the node coordinates ξ (polynomial), or Re w^k, Im w^k for k in that range
/// (harmonic, w = ξ_1 + iξ_2: Re w = ξ_1, Im w = ξ_2, Im w² = 2ξ_1ξ_2). `spanned`: the basis keeps the
/// part's whole span (no transformation on the way that drops directions).
struct DegreePart {
  int lowest = 0, highest = 0;
  bool spanned = true;
  bool harmonic = false;
};

/// Calls visit(part) for each polynomial or harmonic part of `basis`, through composite and
/// transformed bases; the other kinds hold none.
template <class Visit>
void for_each_degree_part(const LocalBasis& basis, const Visit& visit, bool spanned = true) {
  if (const auto* p = dynamic_cast<const PolynomialBasis*>(&basis)) {
    visit(DegreePart{p->lowest_degree(), p->degree(), spanned});
  } else if (const auto* h = dynamic_cast<const HarmonicBasis*>(&basis)) {
    visit(DegreePart{h->lowest_degree(), h->degree(), spanned, true});
  } else if (const auto* c = dynamic_cast<const CompositeBasis*>(&basis)) {
    for (const auto& part : c->parts()) for_each_degree_part(*part, visit, spanned);
  } else if (const auto* t = dynamic_cast<const TransformedBasis*>(&basis)) {
    for_each_degree_part(t->inner(), visit, spanned && t->transform().cols() == t->inner().size());
  }
}

/// Whether `basis` has ξ^a η^b (a, b ∈ {0, 1}, a + b ≥ 1, node coordinates) in its span: a
/// polynomial part holding total degree a + b (P_1(ξ) = ξ in the Legendre family too), a harmonic
/// part holding Re w = ξ, Im w = η (a + b = 1) or Im w² = 2ξη (a + b = 2), or an orthonormalised
/// basis that kept its inner basis' span.
bool spans_monomial(const LocalBasis& basis, int a, int b) {
  const int d = a + b;
  bool spans = false;
  for_each_degree_part(basis, [&](const DegreePart& part) {
    spans = spans || (part.spanned && part.lowest <= d && d <= part.highest);
  });
  return spans;
}

/// The highest polynomial (or harmonic) degree in `basis`; 0 for bases without one.
int polynomial_degree(const LocalBasis& basis) {
  int d = 0;
  for_each_degree_part(basis, [&](const DegreePart& part) { d = std::max(d, part.highest); });
  return d;
}

/// The highest degree of a polynomial part of `basis` that keeps its whole span; 0 for none.
int spanned_polynomial_degree(const LocalBasis& basis) {
  int d = 0;
  for_each_degree_part(basis, [&](const DegreePart& part) {
    if (part.spanned && !part.harmonic) d = std::max(d, part.highest);
  });
  return d;
}

/// Case (c)'s premise: an order-0 PU (Shepard) times the full polynomials of degree ≥
/// `shepard_screen_degree` on every node (where the screen failed on the spaces of
/// docs/benchmarks.md, though not on all: Shepard 6 × 6, circles of 2.5 spacings, × P6 passes).
bool shepard_high_degree(const ApproximationSpace& space) {
  constexpr int shepard_screen_degree = 6;
  if (space.pu().consistency_order() != 0 || space.node_count() == 0) return false;
  for (Index i = 0; i < space.node_count(); ++i)
    if (spanned_polynomial_degree(*space.node_basis(i)) < shepard_screen_degree) return false;
  return true;
}

bool every_node_spans(const ApproximationSpace& space, int a, int b) {
  for (Index i = 0; i < space.node_count(); ++i)
    if (!spans_monomial(*space.node_basis(i), a, b)) return false;
  return space.node_count() > 0;
}

/// Case (a) of the header: a PU reproducing a monomial m = x^a y^b (and the ones it is built
/// from) times m's node-centred copy on every node, so that Σ_i φ_i m(x − x_i) = m(x − x) = 0 and
/// G is singular: linears for consistency ≥ 1, and xy for Q1 hats (bilinear on rectangles).
bool pu_reproduced_twice(const ApproximationSpace& space) {
  if (space.pu().consistency_order() >= 1 && every_node_spans(space, 1, 0) && every_node_spans(space, 0, 1)) return true;
  const auto* hats = dynamic_cast<const FiniteElementHats*>(&space.pu());
  return hats && hats->element() == FeElement::q1_quadrilateral && every_node_spans(space, 1, 1);
}

/// Case (c)'s patch: the node with the smallest x + y (a corner of the cloud, where the supports
/// are cut and neighbouring nodes' functions nearly coincide) and the node nearest to it.
std::array<Index, 2> corner_patch(const ApproximationSpace& space) {
  const PartitionOfUnity& pu = space.pu();
  Index corner = 0, next = -1;
  for (Index i = 1; i < pu.node_count(); ++i)
    if (pu.node(i).sum() < pu.node(corner).sum()) corner = i;
  for (Index i = 0; i < pu.node_count(); ++i)
    if (i != corner && (next < 0 || (pu.node(i) - pu.node(corner)).squaredNorm() < (pu.node(next) - pu.node(corner)).squaredNorm()))
      next = i;
  return {corner, next};
}

/// Whether the Gram matrix m (symmetric, positive diagonal) scaled to unit diagonal has an
/// eigenvalue below floor / 2 (far above the round-off of m and of the eigensolver, ~1e-14):
/// then, m being a principal submatrix of G, λ_min(G) ≤ λ_min(m) < floor (interlacing).
bool certainly_below(Eigen::MatrixXd m, double floor) {
  const Eigen::VectorXd d = m.diagonal();
  if (m.rows() == 0 || !(d.minCoeff() > 0.0)) return false;
  const Eigen::VectorXd inv = d.cwiseSqrt().cwiseInverse();
  m = inv.asDiagonal() * m * inv.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m, Eigen::EigenvaluesOnly);
  return eigen.info() == Eigen::Success && eigen.eigenvalues()[0] < 0.5 * floor;
}

/// Case (c) before B exists: the Gram matrix of the corner patch's functions, summed over the
/// quadrature points in their support boxes (outside them both functions vanish), is below the
/// screen's floor.
bool patch_fails_on_points(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells, double floor) {
  if (space.node_count() < 2) return false;
  const std::array<Index, 2> patch = corner_patch(space);
  const Box boxes[2] = {space.pu().support_box(patch[0]), space.pu().support_box(patch[1])};
  std::vector<Index> slot(static_cast<std::size_t>(space.dof_count()), -1);
  Index size = 0;
  for (Index i : patch)
    for (Index k = 0; k < space.node_dof_count(i); ++k) slot[static_cast<std::size_t>(space.first_dof(i) + k)] = size++;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd v(size);
  ShapeEvaluation s;
  for (const QuadratureCell& cell : cells)
    for (const QuadraturePoint& q : cell.points) {
      if (!(q.weight > 0.0) || !(boxes[0].contains(q.x) || boxes[1].contains(q.x))) continue;
      space.evaluate(q.x, Derivatives::values, s);
      v.setZero();
      for (Index a = 0; a < s.size(); ++a)
        if (const Index k = slot[static_cast<std::size_t>(s.dofs[static_cast<std::size_t>(a)])]; k >= 0) v[k] = s.values[a];
      m.selfadjointView<Eigen::Lower>().rankUpdate(v, q.weight);
    }
  m.triangularView<Eigen::StrictlyUpper>() = m.transpose();
  return certainly_below(std::move(m), floor);
}

/// Case (c) on B (unit columns): the Gram matrix of the corner patch's functions that the global
/// check takes (not `removed` by the local check, not zero) is below the screen's floor.
bool patch_fails_on_b(const ApproximationSpace& space, const SparseMatrix& b, const std::vector<DependentFunction>& removed,
                      double floor) {
  if (space.node_count() < 2) return false;
  std::vector<Index> cols;
  for (Index i : corner_patch(space))
    for (Index dof = space.first_dof(i); dof < space.first_dof(i) + space.node_dof_count(i); ++dof)
      if (b.col(dof).nonZeros() > 0 &&
          std::none_of(removed.begin(), removed.end(), [&](const DependentFunction& d) { return d.dof == dof; }))
        cols.push_back(dof);
  const SparseMatrix g = select_columns(b, cols);
  return certainly_below(Eigen::MatrixXd(g.transpose() * g), floor);
}

/// Whether the global check runs the Gram screen: DependencyOptions::screen, or where that is unset,
/// unless the header's case (a), (b) or (c) shows that the screen fails (`smallest_local`: the local
/// check's smallest kept residual, ∞ without one; `patch_fails`: case (c) found). Only the time
/// depends on it.
bool screen_planned(const ApproximationSpace& space, const DependencyOptions& options, double smallest_local,
                    bool patch_fails) {
  return options.screen.value_or(!(pu_reproduced_twice(space) || patch_fails ||
                                   smallest_local < std::sqrt(options.screen_margin) * options.tolerance));
}

/// `found` in DependencyReport::dependent's order, ascending DOF.
std::vector<DependentFunction> by_dof(std::vector<DependentFunction> found) {
  std::sort(found.begin(), found.end(),
            [](const DependentFunction& l, const DependentFunction& r) { return l.dof < r.dof; });
  return found;
}

/// The local check on every node: `check(node)` on a node with several functions (appends its
/// dependent ones to `found`, returns its smallest kept residual); a node's only function is
/// dependent when it vanishes at every point (`zero_norm(dof)`). Returns the smallest kept
/// residual of all nodes (∞ when none).
template <class Check, class ZeroNorm>
double local_checks(const ApproximationSpace& space, const Check& check, const ZeroNorm& zero_norm,
                    std::vector<DependentFunction>& found) {
  double smallest_local = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < space.node_count(); ++i) {
    if (space.node_dof_count(i) > 1) {
      smallest_local = std::min(smallest_local, check(i));
    } else if (space.node_dof_count(i) == 1 && zero_norm(space.first_dof(i))) {
      found.push_back({i, 0, space.first_dof(i), DependencyCheck::local, 0.0});
    }
  }
  return smallest_local;
}

/// 1 on the rows of x (columns: the space's functions) where an enriched node's function has an
/// entry: the points it is non-zero at, for B.
std::vector<char> enriched_rows(const ApproximationSpace& space, const SparseMatrix& x) {
  std::vector<char> enriched(static_cast<std::size_t>(x.rows()), 0);
  for (Index i = 0; i < space.node_count(); ++i)
    if (space.node_dof_count(i) > 1)
      for (Index dof = space.first_dof(i); dof < space.first_dof(i) + space.node_dof_count(i); ++dof)
        for (SparseMatrix::InnerIterator it(x, dof); it; ++it) enriched[static_cast<std::size_t>(it.index())] = 1;
  return enriched;
}

/// The columns of the global check, in the (k, node) order: every node's first function before any
/// enrichment function. Only the enriched region can hold a dependency: a relation Σ c_j ψ_j = 0
/// with an enrichment function in it restricted to the points where no enrichment function lives
/// is a relation of PU functions alone, whose coefficients vanish there when the PU is locally
/// linearly independent (FE hats, natural neighbours; MLS/Shepard generically — a PU that is not
/// has a singular plain system already, the PU's business). So the columns are the enriched nodes'
/// functions and the PU functions that share a point with one of them (`meets(dof)`): every
/// relation among these holds on all of Ω (each column vanishes outside the rows it has), and every
/// relation of the space is among these. With a crack's few enriched nodes this is a small QR
/// instead of one over the whole space (issue 15: 3.7 s against a 0.03 s solve at 7,000 DOFs).
/// The functions in `found` (the local check's) are left out; a function that vanishes at every
/// point (`zero_norm(dof)`) is dead without a factorisation and goes to `found` instead (in a QR
/// it would change nothing).
template <class Meets, class ZeroNorm>
std::vector<Index> global_columns(const ApproximationSpace& space, const Meets& meets, const ZeroNorm& zero_norm,
                                  std::vector<DependentFunction>& found) {
  std::vector<char> removed(static_cast<std::size_t>(space.dof_count()), 0);
  for (const DependentFunction& d : found) removed[static_cast<std::size_t>(d.dof)] = 1;
  Index max_k = 0;
  for (Index i = 0; i < space.node_count(); ++i) max_k = std::max(max_k, space.node_dof_count(i));
  std::vector<Index> columns;
  columns.reserve(static_cast<std::size_t>(space.dof_count()));
  for (Index k = 0; k < max_k; ++k)
    for (Index i = 0; i < space.node_count(); ++i) {
      if (k >= space.node_dof_count(i)) continue;
      const Index dof = space.first_dof(i) + k;
      if ((space.node_dof_count(i) == 1 && !meets(dof)) || removed[static_cast<std::size_t>(dof)]) continue;
      if (zero_norm(dof)) {
        found.push_back({i, static_cast<int>(k), dof, DependencyCheck::global, 0.0});
        continue;
      }
      columns.push_back(dof);
    }
  return columns;
}

/// local_check on the Gram matrix m (unscaled, M_ij = Σ_q w_q ψ_i ψ_j, its lower triangle read;
/// `norm` = √diag m): node's
/// block of G = D⁻¹MD⁻¹ = BᵀB, and the greedy residual of column c against the kept columns K
/// before it, r² = G_cc − g_cᵀ G_KK⁻¹ g_c, from a Cholesky factor of G_KK grown column by column.
/// In exact arithmetic the same r as local_check's Gram–Schmidt on B; in floating point r² carries
/// an error of order ε, so residuals below ~1e-8 read as ~1e-8 (still far below any tolerance the
/// options accept in practice, 1e-6 by default: the same functions are dependent).
double gram_local_check(const SparseMatrix& m, const Eigen::VectorXd& norm, const ApproximationSpace& space, Index node,
                        double tol, std::vector<DependentFunction>& out) {
  const Index first = space.first_dof(node), k = space.node_dof_count(node);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(k, k);
  for (Index c = 0; c < k; ++c)
    for (SparseMatrix::InnerIterator it(m, first + c); it; ++it) {
      const Index r = it.index() - first;
      if (r >= c && r < k && norm[first + r] > 0.0 && norm[first + c] > 0.0)
        g(c, r) = g(r, c) = it.value() / (norm[first + r] * norm[first + c]);
    }
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(k, k);  // Cholesky factor of the kept block
  std::vector<Index> kept;
  double smallest_kept = std::numeric_limits<double>::infinity();
  for (Index c = 0; c < k; ++c) {
    const Index nk = static_cast<Index>(kept.size());
    double residual = 0.0;
    Eigen::VectorXd w;
    if (norm[first + c] > 0.0) {
      Eigen::VectorXd gc(nk);
      for (Index t = 0; t < nk; ++t) gc[t] = g(kept[static_cast<std::size_t>(t)], c);
      w = l.topLeftCorner(nk, nk).triangularView<Eigen::Lower>().solve(gc);
      residual = std::sqrt(std::max(g(c, c) - w.squaredNorm(), 0.0));
    }
    if (residual < tol) {
      out.push_back({node, static_cast<int>(c), first + c, DependencyCheck::local, residual});
    } else {
      l.row(nk).head(nk) = w.transpose();
      l(nk, nk) = residual;
      kept.push_back(c);
      smallest_kept = std::min(smallest_kept, residual);
    }
  }
  return smallest_kept;
}

/// The checks on the Gram matrix m the assembly summed over the same points as B (so that
/// D⁻¹MD⁻¹ = BᵀB, D = √diag m; only its lower triangle is read), where they decide alone: the local check, and the global check
/// when its screen runs and passes. nullopt where the QR must run: the screen is skipped (the
/// header's cases (a), (b), (c), or options.screen false) or fails (`screen_failed` true); the caller
/// then builds B and checks as without m, so that the dependent set and the residuals are those
/// of the QR path.
std::optional<DependencyReport> gram_check(const ApproximationSpace& space, const SparseMatrix& m,
                                           const DependencyOptions& options, bool& screen_failed) {
  screen_failed = false;
  const double tol = options.tolerance;
  const Eigen::VectorXd norm = m.diagonal().cwiseMax(0.0).cwiseSqrt();
  const auto zero_norm = [&](Index dof) { return norm[dof] == 0.0; };
  std::vector<DependentFunction> found;
  double smallest_local = std::numeric_limits<double>::infinity();
  if (options.local)
    smallest_local = local_checks(
        space, [&](Index i) { return gram_local_check(m, norm, space, i, tol, found); }, zero_norm, found);
  DependencyReport report;
  if (options.global) {
    if (!screen_planned(space, options, smallest_local, false)) return std::nullopt;  // (c): not summed
    // The columns of the B path (detect_linear_dependencies). A PU function shares a point with an
    // enriched one where M_ij ≠ 0 (a sum of products that are non-zero at a shared point).
    std::vector<char> enriched(static_cast<std::size_t>(space.dof_count()), 0), meets(enriched.size(), 0);
    for (Index i = 0; i < space.node_count(); ++i)
      if (space.node_dof_count(i) > 1)
        std::fill_n(enriched.begin() + space.first_dof(i), space.node_dof_count(i), 1);
    for (Index j = 0; j < m.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(m, j); it; ++it)
        if (it.index() >= j) {
          meets[static_cast<std::size_t>(j)] |= enriched[static_cast<std::size_t>(it.index())];
          meets[static_cast<std::size_t>(it.index())] |= enriched[static_cast<std::size_t>(j)];
        }
    const std::vector<Index> columns = global_columns(
        space, [&](Index dof) { return meets[static_cast<std::size_t>(dof)] != 0; }, zero_norm, found);
    // The screen's certificate is invariant under a symmetric permutation of G and reads its
    // lower triangle only (smallest_eigenvalue_exceeds), so the block is taken in ascending DOF
    // order, where m's lower triangle is the block's: copied column by column, rows ascending.
    std::vector<Index> sorted = columns;
    std::sort(sorted.begin(), sorted.end());
    std::vector<Index> rank(static_cast<std::size_t>(space.dof_count()), -1);
    for (std::size_t j = 0; j < sorted.size(); ++j) rank[static_cast<std::size_t>(sorted[j])] = static_cast<Index>(j);
    const Index n = static_cast<Index>(sorted.size());
    if (n > 0) {
      SparseMatrix g(n, n);
      Index off_diagonal = 0;
      for (Index j = 0; j < n; ++j) {
        const Index dof = sorted[static_cast<std::size_t>(j)];
        g.startVec(j);
        for (SparseMatrix::InnerIterator it(m, dof); it; ++it)
          if (const Index i = rank[static_cast<std::size_t>(it.index())]; i >= 0 && it.index() >= dof) {
            g.insertBack(i, j) = it.value() / (norm[it.index()] * norm[dof]);
            off_diagonal += i != j;
          }
      }
      g.finalize();
      // Both triangles' non-zeros, as the dense/sparse choice has always counted them.
      const double block_nonzeros = static_cast<double>(g.nonZeros() + off_diagonal);
      const bool dense = n <= options.dense_limit && block_nonzeros >= 0.1 * double(n) * double(n);
      if (!regular_gram(g, options.screen_margin * tol * tol, dense)) {
        screen_failed = true;
        return std::nullopt;
      }
      report.screen = ScreenOutcome::passed;
    }
  }
  report.dependent = by_dof(std::move(found));
  return report;
}

}  // namespace

bool closed_form_applies(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                         const DependencyOptions& options) {
  return !space.is_plain_pu() && options.global && options.method == DependencyMethod::automatic &&
         (closed_form_degree(space, cells) || q1_closed_form_degree(space, cells));
}

bool screen_may_pass(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                     const DependencyOptions& options) {
  if (space.is_plain_pu() || !options.global || closed_form_applies(space, cells, options)) return false;
  if (options.screen) return *options.screen;
  return !(pu_reproduced_twice(space) ||
           (shepard_high_degree(space) &&
            patch_fails_on_points(space, cells, options.screen_margin * options.tolerance * options.tolerance)));
}

bool gram_screen_applies(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                         const DependencyOptions& options) {
  if (space.is_plain_pu() || !(options.local || options.global)) return false;
  if (!options.global) return true;
  // High polynomial degrees on a PU that is not (a): near-dependencies, the screen fails (Shepard
  // × P_p from p = 6 on, docs/benchmarks.md). Where case (c) shows it (degree ≥ 6 on every node of
  // an order-0 PU, and the corner patch's Gram matrix below the floor) the screen is skipped and
  // M is not summed; elsewhere, up to
  // dense_limit functions a failing screen still fails cheaper on the summed M than on B, whose
  // screen is then not repeated (Shepard × P8, 1,125 functions: B's screen 1.2 CPU-s against ~0.35 s
  // for the sum and the screen on M, docs/benchmarks.md); above, the sum would cost ~15 % of the
  // assembly for nothing. Only the time depends on this.
  if (!options.screen && space.dof_count() > options.dense_limit)
    for (Index i = 0; i < space.node_count(); ++i)
      if (polynomial_degree(*space.node_basis(i)) >= 6) return false;
  return screen_may_pass(space, cells, options);
}

SparseMatrix scaled_evaluation_matrix(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  Eigen::VectorXd norms;
  SparseMatrix b = weighted_evaluation_matrix(space, cells, norms);
  scale_columns(b, norms);
  return b;
}

DependencyReport detect_linear_dependencies(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                            const DependencyOptions& options, const SparseMatrix* gram) {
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
  if (options.method == DependencyMethod::automatic && options.global)
    if (std::optional<DependencyReport> closed = closed_form_dependencies(space, cells, options.tolerance)) {
      closed->seconds = watch.seconds();
      return std::move(*closed);
    }
  bool screen_failed = false;
  if (gram != nullptr && gram->rows() == space.dof_count())
    if (std::optional<DependencyReport> decided = gram_check(space, *gram, options, screen_failed)) {
      decided->functions = report.functions;
      decided->tolerance = report.tolerance;
      decided->seconds = watch.seconds();
      return std::move(*decided);
    }
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  std::vector<Index> owner(static_cast<std::size_t>(space.dof_count()));
  for (Index i = 0; i < space.node_count(); ++i)
    std::fill_n(owner.begin() + space.first_dof(i), space.node_dof_count(i), i);

  const auto zero_norm = [&](Index dof) { return b.col(dof).nonZeros() == 0; };
  std::vector<DependentFunction> found;
  double smallest_local = std::numeric_limits<double>::infinity();
  if (options.local) {
    std::vector<Index> row_slot(static_cast<std::size_t>(b.rows()), -1);
    smallest_local = local_checks(
        space, [&](Index i) { return local_check(b, space, i, options.tolerance, row_slot, found); }, zero_norm, found);
  }
  if (options.global) {
    const std::vector<char> enriched_row = enriched_rows(space, b);
    const auto meets_enrichment = [&](Index dof) {
      for (SparseMatrix::InnerIterator it(b, dof); it; ++it)
        if (enriched_row[static_cast<std::size_t>(it.index())]) return true;
      return false;
    };
    const std::vector<Index> columns = global_columns(space, meets_enrichment, zero_norm, found);
    // A screen that failed on the assembly's Gram matrix is not repeated on B.
    const double floor = options.screen_margin * options.tolerance * options.tolerance;
    const bool patch_fails = !options.screen && !screen_failed && !pu_reproduced_twice(space) &&
                             shepard_high_degree(space) && patch_fails_on_b(space, b, found, floor);
    const bool screen = !screen_failed && screen_planned(space, options, smallest_local, patch_fails);
    report.screen = global_check(b, space, owner, columns, options, screen, found);
    if (screen_failed && report.screen == ScreenOutcome::skipped) report.screen = ScreenOutcome::failed;
  }
  report.dependent = by_dof(std::move(found));
  report.seconds = watch.seconds();
  return report;
}

}  // namespace pum
