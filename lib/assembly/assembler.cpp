#include "assembly/assembler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"

namespace pum {

namespace {

constexpr std::size_t flush_threshold = 1 << 24;  // triplets (16–24 bytes each)
constexpr std::size_t boundary_group = 8;         // boundary points sharing one local matrix
// Work is cut into chunks of this many groups (cells) and run in batches of this many chunks:
// a batch's outputs are merged in chunk order before the next starts. Both are fixed numbers,
// never derived from the thread count.
constexpr Index groups_per_chunk = 32;
constexpr Index chunks_per_batch = 64;
constexpr Index column_blocks = 64;  // of the final matrix, built in parallel (flush)

struct TermFlags {
  Derivatives need = Derivatives::values;
  bool matrix = false;
  bool vector = false;
  bool gram = false;  // Assembler::collect_gram
};

template <class Scalar>
TermFlags flags_of(std::span<const Integrand<Scalar>* const> terms) {
  TermFlags f;
  for (const Integrand<Scalar>* t : terms) {
    if (static_cast<int>(t->needs()) > static_cast<int>(f.need)) f.need = t->needs();
    f.matrix = f.matrix || t->has_matrix();
    f.vector = f.vector || t->has_vector();
  }
  return f;
}

/// Sorts triplets by column, then row, and sums duplicates (the single entries of add(), before
/// they join the chunk lists in flush()). The stable sort keeps the order among duplicates, so
/// the sums are formed in the same order on every run.
template <class Scalar>
void compress(std::vector<Eigen::Triplet<Scalar, int>>& t) {
  std::stable_sort(t.begin(), t.end(), [](const auto& a, const auto& b) {
    return a.col() < b.col() || (a.col() == b.col() && a.row() < b.row());
  });
  std::size_t out = 0;
  for (std::size_t k = 0; k < t.size();) {
    const int row = t[k].row(), col = t[k].col();
    Scalar sum = t[k].value();
    std::size_t next = k + 1;
    for (; next < t.size() && t[next].row() == row && t[next].col() == col; ++next) sum += t[next].value();
    t[out++] = Eigen::Triplet<Scalar, int>(row, col, sum);
    k = next;
  }
  t.resize(out);
}

Box bounds_of(std::span<const IntegrationPoint> group) {
  Box b{group.front().x, group.front().x};
  for (const IntegrationPoint& p : group) {
    b.lo = b.lo.cwiseMin(p.x);
    b.hi = b.hi.cwiseMax(p.x);
  }
  return b;
}

/// A thread's scratch, reused across chunks and calls (one per thread and scalar type).
template <class Scalar>
struct Workspace {
  std::vector<Index> local_of;  // SCNI: space DOF -> index in the smoothed cell, −1 if absent
  std::vector<ShapeEvaluation> shapes;
  std::vector<IntegrationPoint> group;
  std::vector<Index> candidates;
  std::vector<Index> local;  // a point's shapes -> chunk indices
  LocalMatrix<Scalar> point_matrix;
  LocalVector<Scalar> point_vector;
  // The chunk's DOFs (space DOF -> chunk index in chunk_of, −1 if absent) and its dense block.
  std::vector<Index> chunk_of;
  std::vector<Index> chunk_dofs;
  std::vector<Index> order;
  LocalMatrix<Scalar> chunk_matrix;
  LocalVector<Scalar> chunk_vector;
  // Assembler::collect_gram: the group's weighted values √w ψ (one row per function of the group,
  // `gram_dofs`, one column per point; gram_slot: space DOF -> row, −1 if absent), their Gram
  // block (lower triangle) and the chunk's (over chunk indices, real).
  std::vector<Index> gram_slot;
  std::vector<Index> gram_dofs;
  Eigen::MatrixXd gram_values;
  Eigen::MatrixXd point_gram;
  Eigen::MatrixXd chunk_gram;
  // SCNI
  ShapeEvaluation point, smoothed;
  std::vector<double> values;
  std::vector<Vec2> integrals;

  void prepare(const ApproximationSpace& space) {
    if (local_of.size() != static_cast<std::size_t>(space.dof_count()))
      local_of.assign(static_cast<std::size_t>(space.dof_count()), -1);
    if (chunk_of.size() != static_cast<std::size_t>(space.dof_count()))
      chunk_of.assign(static_cast<std::size_t>(space.dof_count()), -1);
    if (gram_slot.size() != static_cast<std::size_t>(space.dof_count()))
      gram_slot.assign(static_cast<std::size_t>(space.dof_count()), -1);
  }

  /// The chunk index of space DOF d, adding it (and growing the block, zero-filled) if new.
  Index chunk_index(Index d, int C) {
    Index& k = chunk_of[static_cast<std::size_t>(d)];
    if (k < 0) {
      k = static_cast<Index>(chunk_dofs.size());
      chunk_dofs.push_back(d);
      const Index needed = C * static_cast<Index>(chunk_dofs.size());
      if (needed > chunk_matrix.rows()) {
        const Index old = chunk_matrix.rows(), grown = std::max<Index>(2 * old, std::max<Index>(needed, 64));
        chunk_matrix.conservativeResize(grown, grown);
        chunk_matrix.rightCols(grown - old).setZero();
        chunk_matrix.bottomRows(grown - old).setZero();
        chunk_vector.conservativeResize(grown);
        chunk_vector.tail(grown - old).setZero();
      }
    }
    return k;
  }

  void reset_chunk(int C) {
    const Index used = C * static_cast<Index>(chunk_dofs.size());
    chunk_matrix.topLeftCorner(used, used).setZero();
    chunk_vector.head(used).setZero();
    const Index n = std::min<Index>(static_cast<Index>(chunk_dofs.size()), chunk_gram.rows());
    chunk_gram.topLeftCorner(n, n).setZero();
    for (Index d : chunk_dofs) chunk_of[static_cast<std::size_t>(d)] = -1;
    chunk_dofs.clear();
  }
};

template <class Scalar>
Workspace<Scalar>& workspace() {
  thread_local Workspace<Scalar> w;
  return w;
}

/// One column block of a matrix being built: entries per column, then rows and values column by
/// column (rows ascending).
template <class Scalar>
struct CompressedBlock {
  std::vector<int> counts;
  std::vector<int> inner;
  std::vector<Scalar> values;
};

/// Columns [lo, hi) from `slices` (each sorted by column, then row, no repeated entry within one
/// slice): duplicates across slices are summed in slice order, left to right.
template <class Scalar, class Iterator>
void build_columns(Index rows, int lo, int hi, const std::vector<std::pair<Iterator, Iterator>>& slices,
                   CompressedBlock<Scalar>& out) {
  // A thread's scratch: the entries bucketed by column (slice order kept within a column), and a
  // dense accumulator whose `seen` holds the stamp of the column that last touched a row (stamps
  // never repeat, so it is never cleared).
  thread_local std::vector<std::pair<int, Scalar>> bucketed;
  thread_local std::vector<int> start;
  thread_local std::vector<Scalar> sum;
  thread_local std::vector<std::uint64_t> seen;
  thread_local std::uint64_t stamp = 0;
  thread_local std::vector<int> touched;
  if (sum.size() != static_cast<std::size_t>(rows)) {
    sum.assign(static_cast<std::size_t>(rows), Scalar(0));
    seen.assign(static_cast<std::size_t>(rows), 0);
  }
  const auto width = static_cast<std::size_t>(hi - lo);
  start.assign(width + 1, 0);
  for (const auto& [first, last] : slices)
    for (auto it = first; it != last; ++it) ++start[static_cast<std::size_t>(it->col() - lo) + 1];
  for (std::size_t c = 0; c < width; ++c) start[c + 1] += start[c];
  bucketed.resize(static_cast<std::size_t>(start[width]));
  for (const auto& [first, last] : slices)
    for (auto it = first; it != last; ++it)
      bucketed[static_cast<std::size_t>(start[static_cast<std::size_t>(it->col() - lo)]++)] = {it->row(), it->value()};
  // start[c] is now the end of column c's bucket (the start of column c + 1's).
  out.counts.assign(width, 0);
  out.inner.reserve(bucketed.size());
  out.values.reserve(bucketed.size());
  std::size_t k = 0;
  for (std::size_t c = 0; c < width; ++c) {
    ++stamp;
    touched.clear();
    for (; k < static_cast<std::size_t>(start[c]); ++k) {
      const auto [row, value] = bucketed[k];
      const auto r = static_cast<std::size_t>(row);
      if (seen[r] != stamp) {
        seen[r] = stamp;
        sum[r] = value;
        touched.push_back(row);
      } else {
        sum[r] += value;
      }
    }
    std::sort(touched.begin(), touched.end());
    for (const int r : touched) {
      out.inner.push_back(r);
      out.values.push_back(sum[static_cast<std::size_t>(r)]);
    }
    out.counts[c] = static_cast<int>(touched.size());
  }
}


/// The rows × rows matrix of `lists` (each sorted by column, then row, no entry repeated within
/// one list): column block b is built from the block's slice of each list, column by column,
/// each column's duplicates summed into a dense row accumulator in list (chunk) order, so every
/// sum is formed in the order one setFromTriplets over all lists would use (and the matrix is the
/// same to the bit), without its transposed copy. The blocks are independent: built in parallel,
/// then laid side by side (the matrix is column-major).
template <class Scalar>
SystemMatrix<Scalar> build_sorted(Index rows, const std::vector<std::vector<Eigen::Triplet<Scalar, int>>>& lists) {
  const Index cols = rows;
  const Index block_width = std::max<Index>(1, (cols + column_blocks - 1) / column_blocks);
  const Index blocks = chunk_count(cols, block_width);
  std::vector<CompressedBlock<Scalar>> parts(static_cast<std::size_t>(blocks));
  for_each_chunk(blocks, 1, [&](Index b, ChunkRange) {
    const int lo = static_cast<int>(b * block_width), hi = static_cast<int>(std::min(cols, (b + 1) * block_width));
    using Iterator = typename std::vector<Eigen::Triplet<Scalar, int>>::const_iterator;
    std::vector<std::pair<Iterator, Iterator>> slices;  // the lists' entries in columns [lo, hi)
    for (const auto& list : lists) {
      const auto by_col = [](const Eigen::Triplet<Scalar, int>& t, int c) { return t.col() < c; };
      const auto first = std::lower_bound(list.begin(), list.end(), lo, by_col);
      const auto last = std::lower_bound(first, list.end(), hi, by_col);
      if (first != last) slices.emplace_back(first, last);
    }
    build_columns(rows, lo, hi, slices, parts[static_cast<std::size_t>(b)]);
  });
  SystemMatrix<Scalar> built(rows, cols);
  Index nnz = 0;
  for (const auto& part : parts) nnz += static_cast<Index>(part.inner.size());
  built.resizeNonZeros(nnz);
  Index col = 0, at = 0;
  for (const auto& part : parts) {
    for (const int count : part.counts) {
      built.outerIndexPtr()[col++] = static_cast<int>(at);
      at += count;
    }
    const Index first = built.outerIndexPtr()[col - static_cast<Index>(part.counts.size())];
    std::copy(part.inner.begin(), part.inner.end(), built.innerIndexPtr() + first);
    std::copy(part.values.begin(), part.values.end(), built.valuePtr() + first);
  }
  built.outerIndexPtr()[cols] = static_cast<int>(nnz);
  return built;
}
}  // namespace

template <class Scalar>
void add_sparse(SystemMatrix<Scalar>& a, const SystemMatrix<Scalar>& b) {
  // In place when b's pattern lies in a's (the boundary terms on the domain's pattern), else one
  // merge of the two column by column. Entries in both are a + b, as Eigen's a += b forms them.
  a.makeCompressed();
  std::vector<Index> position(static_cast<std::size_t>(b.nonZeros()));
  bool inside = true;
  for (Index c = 0; c < b.outerSize() && inside; ++c) {
    const int* first = a.innerIndexPtr() + a.outerIndexPtr()[c];
    const int* last = a.innerIndexPtr() + a.outerIndexPtr()[c + 1];
    for (Index k = b.outerIndexPtr()[c]; k < b.outerIndexPtr()[c + 1]; ++k) {
      const int* at = std::lower_bound(first, last, b.innerIndexPtr()[k]);
      if (at == last || *at != b.innerIndexPtr()[k]) {
        inside = false;
        break;
      }
      position[static_cast<std::size_t>(k)] = at - a.innerIndexPtr();
    }
  }
  if (inside) {
    for (Index k = 0; k < b.nonZeros(); ++k) a.valuePtr()[position[static_cast<std::size_t>(k)]] += b.valuePtr()[k];
    return;
  }
  SystemMatrix<Scalar> sum(a.rows(), a.cols());
  sum.resizeNonZeros(a.nonZeros() + b.nonZeros());
  Index at = 0;
  for (Index c = 0; c < a.outerSize(); ++c) {
    sum.outerIndexPtr()[c] = static_cast<int>(at);
    Index i = a.outerIndexPtr()[c], j = b.outerIndexPtr()[c];
    const Index i_end = a.outerIndexPtr()[c + 1], j_end = b.outerIndexPtr()[c + 1];
    while (i < i_end || j < j_end) {
      const int ri = i < i_end ? a.innerIndexPtr()[i] : std::numeric_limits<int>::max();
      const int rj = j < j_end ? b.innerIndexPtr()[j] : std::numeric_limits<int>::max();
      sum.innerIndexPtr()[at] = std::min(ri, rj);
      if (ri == rj) sum.valuePtr()[at] = a.valuePtr()[i++] + b.valuePtr()[j++];
      else if (ri < rj) sum.valuePtr()[at] = a.valuePtr()[i++];
      else sum.valuePtr()[at] = b.valuePtr()[j++];
      ++at;
    }
  }
  sum.outerIndexPtr()[a.outerSize()] = static_cast<int>(at);
  sum.resizeNonZeros(at);
  a = std::move(sum);
}

template void add_sparse(SystemMatrix<double>&, const SystemMatrix<double>&);
template void add_sparse(SystemMatrix<std::complex<double>>&, const SystemMatrix<std::complex<double>>&);

template <class Scalar>
struct Assembler<Scalar>::ChunkOutput {
  std::vector<Eigen::Triplet<Scalar, int>> triplets;
  std::vector<std::pair<Index, Scalar>> rhs;
  std::vector<Eigen::Triplet<double, int>> gram;  // Assembler::collect_gram
  Index points = 0;
  double evaluation_seconds = 0.0;
  double seconds = 0.0;
};

template <class Scalar>
Assembler<Scalar>::Assembler(const ApproximationSpace& space, int components, Index extra_rows)
    : space_(space),
      components_(components),
      rows_(components * space.dof_count() + extra_rows),
      accumulated_(rows_, rows_),
      rhs_(SystemVector<Scalar>::Zero(rows_)) {
  if (components < 1 || components > 2)
    throw InputError("pde.components", "expected 1 or 2 components, got " + std::to_string(components));
}

namespace {

/// Scatters the accumulated point block (over the DOFs in w.local) into the chunk's dense block.
template <class Scalar>
void scatter_points(int C, Index m, const TermFlags& flags, Workspace<Scalar>& w) {
  // Chunk layout: (chunk DOF k, component c) at k·C + c. Column by column: both blocks are
  // column-major, so the inner loop runs down a column of each.
  if (flags.matrix)
    for (int d = 0; d < C; ++d)
      for (Index b = 0; b < m; ++b) {
        const Index col = w.local[static_cast<std::size_t>(b)] * C + d;
        for (int c = 0; c < C; ++c)
          for (Index a = 0; a < m; ++a)
            w.chunk_matrix(w.local[static_cast<std::size_t>(a)] * C + c, col) += w.point_matrix(c * m + a, d * m + b);
      }
  if (flags.vector)
    for (int c = 0; c < C; ++c)
      for (Index a = 0; a < m; ++a) w.chunk_vector[w.local[static_cast<std::size_t>(a)] * C + c] += w.point_vector[c * m + a];
}

/// Assembler::collect_gram: adds the group's Gram block Σ_q w_q ψ_i ψ_j (points of weight > 0;
/// the fallback fans' are left out, as in the dependency check's own B) into the chunk's. One
/// symmetric product over the union of the group's functions (zero where a function is absent
/// from a point) instead of one per run of points with the same DOFs: the runs of a meshfree cell
/// are short (MLS 2 with crack functions: 2.4 points, ~67 functions), and the product and scatter
/// of a run cost m² whatever its length (docs/benchmarks.md, "The Gram sum per cell"). Only the
/// lower triangle (row DOF ≥ column DOF) is summed.
template <class Scalar>
void add_group_gram(std::span<const IntegrationPoint> group, std::span<const ShapeEvaluation> shapes, Workspace<Scalar>& w) {
  w.gram_dofs.clear();
  Index points = 0;
  for (std::size_t p = 0; p < group.size(); ++p) {
    if (!(group[p].weight > 0.0)) continue;
    ++points;
    for (const Index d : shapes[p].dofs) {
      Index& slot = w.gram_slot[static_cast<std::size_t>(d)];
      if (slot < 0) {
        slot = static_cast<Index>(w.gram_dofs.size());
        w.gram_dofs.push_back(d);
      }
    }
  }
  // Rows in DOF order: the block's lower triangle is then the chunk's (emit_chunk emits M's).
  std::sort(w.gram_dofs.begin(), w.gram_dofs.end());
  const Index u = static_cast<Index>(w.gram_dofs.size());
  for (Index a = 0; a < u; ++a) w.gram_slot[static_cast<std::size_t>(w.gram_dofs[static_cast<std::size_t>(a)])] = a;
  if (points > 0) {
    if (w.gram_values.rows() < u || w.gram_values.cols() < points)
      w.gram_values.resize(std::max(u, w.gram_values.rows()), std::max(points, w.gram_values.cols()));
    auto values = w.gram_values.topLeftCorner(u, points);
    values.setZero();
    Index column = 0;
    for (std::size_t p = 0; p < group.size(); ++p) {
      if (!(group[p].weight > 0.0)) continue;
      const ShapeEvaluation& s = shapes[p];
      const double root = std::sqrt(group[p].weight);
      for (Index a = 0; a < s.size(); ++a)
        values(w.gram_slot[static_cast<std::size_t>(s.dofs[static_cast<std::size_t>(a)])], column) = root * s.values[a];
      ++column;
    }
    w.point_gram.setZero(u, u);
    w.point_gram.template selfadjointView<Eigen::Lower>().rankUpdate(values);
    const Index n = static_cast<Index>(w.chunk_dofs.size());
    if (n > w.chunk_gram.rows()) {
      const Index old = w.chunk_gram.rows(), grown = std::max<Index>(2 * old, std::max<Index>(n, 64));
      w.chunk_gram.conservativeResize(grown, grown);
      w.chunk_gram.rightCols(grown - old).setZero();
      w.chunk_gram.bottomRows(grown - old).setZero();
    }
    for (Index b = 0; b < u; ++b) {
      const Index col = w.chunk_of[static_cast<std::size_t>(w.gram_dofs[static_cast<std::size_t>(b)])];
      for (Index a = b; a < u; ++a)
        w.chunk_gram(w.chunk_of[static_cast<std::size_t>(w.gram_dofs[static_cast<std::size_t>(a)])], col) += w.point_gram(a, b);
    }
  }
  for (const Index d : w.gram_dofs) w.gram_slot[static_cast<std::size_t>(d)] = -1;
}

/// Adds one group's terms (the cell's points, or a smoothed cell's one point) into the chunk's
/// dense block. `shapes` are already evaluated, one per point of `group`. Consecutive points with
/// the same DOFs (every point of an FE element; most points of a meshfree cell) are summed in the
/// point block and scattered once: the scatter's indirect adds, (C·m)² per scatter, cost more than
/// the terms themselves when m is large (high-degree enrichment: m ~ 10³).
template <class Scalar>
void add_group(int C, std::span<const IntegrationPoint> group, std::span<const ShapeEvaluation> shapes,
               std::span<const Integrand<Scalar>* const> terms, const TermFlags& flags, Workspace<Scalar>& w) {
  Index m = 0;
  const std::vector<Index>* run_dofs = nullptr;
  for (std::size_t p = 0; p < group.size(); ++p) {
    const ShapeEvaluation& s = shapes[p];
    if (run_dofs == nullptr || s.dofs != *run_dofs) {
      if (run_dofs != nullptr) scatter_points(C, m, flags, w);
      m = s.size();
      run_dofs = &s.dofs;
      if (flags.matrix) w.point_matrix.setZero(C * m, C * m);
      if (flags.vector) w.point_vector.setZero(C * m);
      w.local.resize(static_cast<std::size_t>(m));
      for (Index a = 0; a < m; ++a) w.local[static_cast<std::size_t>(a)] = w.chunk_index(s.dofs[static_cast<std::size_t>(a)], C);
    }
    for (const Integrand<Scalar>* t : terms) {
      if (t->has_matrix()) t->add_matrix(s, group[p], w.point_matrix);
      if (t->has_vector()) t->add_vector(s, group[p], w.point_vector);
    }
  }
  if (run_dofs != nullptr) scatter_points(C, m, flags, w);
  if (flags.gram) add_group_gram(group, shapes, w);
}

/// Emits the chunk's block as triplets sorted by column, then row (global unknown c·n + d), and
/// its right-hand-side entries; resets the block.
template <class Scalar, class Output>
void emit_chunk(Index n_space, int C, bool gram, Workspace<Scalar>& w, Output& out) {
  const Index n = static_cast<Index>(w.chunk_dofs.size());
  std::vector<Index>& order = w.order;
  order.resize(static_cast<std::size_t>(n));
  for (Index k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    return w.chunk_dofs[static_cast<std::size_t>(a)] < w.chunk_dofs[static_cast<std::size_t>(b)];
  });
  for (int d = 0; d < C; ++d)
    for (Index kb : order) {
      const Index col_local = kb * C + d;
      const int col = static_cast<int>(d * n_space + w.chunk_dofs[static_cast<std::size_t>(kb)]);
      for (int c = 0; c < C; ++c)
        for (Index ka : order) {
          const Scalar v = w.chunk_matrix(ka * C + c, col_local);
          if (v != Scalar(0))
            out.triplets.emplace_back(static_cast<int>(c * n_space + w.chunk_dofs[static_cast<std::size_t>(ka)]), col, v);
        }
    }
  for (int c = 0; c < C; ++c)
    for (Index ka : order)
      if (w.chunk_vector[ka * C + c] != Scalar(0))
        out.rhs.emplace_back(c * n_space + w.chunk_dofs[static_cast<std::size_t>(ka)], w.chunk_vector[ka * C + c]);
  // The Gram matrix's lower triangle (add_group_gram sums only that).
  if (gram && n <= w.chunk_gram.rows())
    for (std::size_t jb = 0; jb < order.size(); ++jb)
      for (std::size_t ja = jb; ja < order.size(); ++ja) {
        const Index ka = order[ja], kb = order[jb];
        const double v = w.chunk_gram(ka, kb);
        if (v != 0.0)
          out.gram.emplace_back(static_cast<int>(w.chunk_dofs[static_cast<std::size_t>(ka)]),
                                static_cast<int>(w.chunk_dofs[static_cast<std::size_t>(kb)]), v);
      }
  w.reset_chunk(C);
}

/// Evaluates the space at the group's points, with one candidate query for the group's bounds
/// where the PU offers cell-wise search.
template <class Scalar>
void evaluate_group(const ApproximationSpace& space, std::span<const IntegrationPoint> group, Derivatives need,
                    Workspace<Scalar>& w) {
  if (w.shapes.size() < group.size()) w.shapes.resize(group.size());
  space.pu().candidates(bounds_of(group), w.candidates);
  for (std::size_t p = 0; p < group.size(); ++p) {
    if (w.candidates.empty()) space.evaluate(group[p].x, need, w.shapes[p]);
    else space.evaluate(group[p].x, need, w.shapes[p], w.candidates);
  }
}

}  // namespace

template <class Scalar>
template <class Work>
void Assembler<Scalar>::run_chunks(Index items, Index chunk_size, Work&& work) {
  Stopwatch wall;
  const Index chunks = chunk_count(items, chunk_size);
  double evaluation = 0.0, busy = 0.0;
  std::vector<ChunkOutput> outputs;
  for (Index first = 0; first < chunks; first += chunks_per_batch) {
    const Index batch = std::min(chunks_per_batch, chunks - first);
    outputs.assign(static_cast<std::size_t>(batch), ChunkOutput{});
    for_each_chunk(batch, 1, [&](Index c, ChunkRange) {
      ChunkOutput& out = outputs[static_cast<std::size_t>(c)];
      Stopwatch watch;
      const Index begin = (first + c) * chunk_size;
      Workspace<Scalar>& w = workspace<Scalar>();
      w.prepare(space_);
      work(begin, std::min(items, begin + chunk_size), out);
      emit_chunk(space_.dof_count(), components_, collect_gram_, w, out);
      out.seconds = watch.seconds();
    });
    for (ChunkOutput& out : outputs) {
      evaluation += out.evaluation_seconds;
      busy += out.seconds;
      merge(out);
    }
  }
  const double seconds = wall.seconds();
  loop_seconds_ += seconds;
  if (busy > 0.0) evaluation_seconds_ += seconds * std::min(1.0, evaluation / busy);
}

template <class Scalar>
void Assembler<Scalar>::merge(ChunkOutput& out) {
  for (const auto& [row, value] : out.rhs) rhs_[row] += value;
  points_ += out.points;
  queue(std::move(out.triplets));
  queue_gram(std::move(out.gram));
  out = ChunkOutput{};
}

template <class Scalar>
void Assembler<Scalar>::queue(std::vector<Eigen::Triplet<Scalar, int>> list) {
  if (list.empty()) return;
  pending_count_ += list.size();
  pending_.push_back(std::move(list));
  if (pending_count_ > flush_threshold) flush();
}

template <class Scalar>
void Assembler<Scalar>::queue_gram(std::vector<Eigen::Triplet<double, int>> list) {
  if (list.empty()) return;
  gram_pending_count_ += list.size();
  gram_pending_.push_back(std::move(list));
  if (gram_pending_count_ > flush_threshold) flush_gram();
}

template <class Scalar>
template <class FillGroup>
void Assembler<Scalar>::integrate_groups(Index groups, FillGroup&& fill, std::span<const Integrand<Scalar>* const> terms,
                                         bool gram) {
  TermFlags flags = flags_of(terms);
  flags.gram = gram;
  run_chunks(groups, groups_per_chunk, [&](Index begin, Index end, ChunkOutput& out) {
    Workspace<Scalar>& w = workspace<Scalar>();
    w.prepare(space_);
    for (Index g = begin; g < end; ++g) {
      w.group.clear();
      fill(g, w.group);
      if (w.group.empty()) continue;
      Stopwatch watch;
      evaluate_group(space_, w.group, flags.need, w);
      out.evaluation_seconds += watch.seconds();
      add_group<Scalar>(components_, w.group, std::span<const ShapeEvaluation>(w.shapes.data(), w.group.size()), terms,
                        flags, w);
      out.points += static_cast<Index>(w.group.size());
    }
  });
}

template <class Scalar>
void Assembler<Scalar>::integrate(const std::vector<QuadratureCell>& cells,
                                  std::span<const Integrand<Scalar>* const> terms) {
  integrate_groups(
      static_cast<Index>(cells.size()),
      [&](Index k, std::vector<IntegrationPoint>& group) {
        const QuadratureCell& cell = cells[static_cast<std::size_t>(k)];
        for (const QuadraturePoint& q : cell.points) group.push_back({q.x, q.weight, Vec2::Zero(), -1, cell.region});
      },
      terms, collect_gram_);
}

template <class Scalar>
void Assembler<Scalar>::integrate(const std::vector<QuadratureCell>& cells, std::span<const Index> which,
                                  std::span<const Integrand<Scalar>* const> terms) {
  integrate_groups(
      static_cast<Index>(which.size()),
      [&](Index k, std::vector<IntegrationPoint>& group) {
        const QuadratureCell& cell = cells[static_cast<std::size_t>(which[static_cast<std::size_t>(k)])];
        for (const QuadraturePoint& q : cell.points) group.push_back({q.x, q.weight, Vec2::Zero(), -1, cell.region});
      },
      terms, collect_gram_);
}

template <class Scalar>
void Assembler<Scalar>::integrate(const std::vector<BoundaryQuadraturePoint>& points,
                                  std::span<const Integrand<Scalar>* const> terms) {
  integrate_groups(
      chunk_count(static_cast<Index>(points.size()), boundary_group),
      [&](Index g, std::vector<IntegrationPoint>& group) {
        const std::size_t first = static_cast<std::size_t>(g) * boundary_group;
        for (std::size_t k = first; k < std::min(points.size(), first + boundary_group); ++k)
          group.push_back({points[k].x, points[k].weight, points[k].normal, points[k].segment, 0});
      },
      terms);
}

template <class Scalar>
void Assembler<Scalar>::integrate_smoothed(const std::vector<SmoothingCell>& cells,
                                           std::span<const Integrand<Scalar>* const> terms) {
  const TermFlags flags = flags_of(terms);
  if (wants(flags.need, Derivatives::hessians))
    throw InputError("integration.scheme", "smoothed nodal integration has no second derivatives");
  run_chunks(static_cast<Index>(cells.size()), groups_per_chunk, [&](Index begin, Index end, ChunkOutput& out) {
    Workspace<Scalar>& w = workspace<Scalar>();
    w.prepare(space_);
    ShapeEvaluation& point = w.point;
    ShapeEvaluation& smoothed = w.smoothed;
    for (Index k = begin; k < end; ++k) {
      const SmoothingCell& cell = cells[static_cast<std::size_t>(k)];
      std::vector<Index>& dofs = smoothed.dofs;
      dofs.clear();
      w.values.clear();
      w.integrals.clear();
      const auto local = [&](Index d) {
        Index& l = w.local_of[static_cast<std::size_t>(d)];
        if (l < 0) {
          l = static_cast<Index>(dofs.size());
          dofs.push_back(d);
          w.integrals.push_back(Vec2::Zero());
          w.values.push_back(0.0);
        }
        return static_cast<std::size_t>(l);
      };
      Stopwatch watch;
      // Chen et al. 2001, eq. 20: ∇̃ψ_I(x_L) = (1/A_L) ∮_{∂Ω_L} ψ_I n ds, by the edges' Gauss points.
      for (const BoundaryQuadraturePoint& q : cell.edge_points) {
        space_.evaluate(q.x, Derivatives::values, point);
        for (Index a = 0; a < point.size(); ++a)
          w.integrals[local(point.dofs[static_cast<std::size_t>(a)])] += (q.weight * point.values[a]) * q.normal;
      }
      space_.evaluate(cell.value_point, Derivatives::values, point);
      for (Index a = 0; a < point.size(); ++a) w.values[local(point.dofs[static_cast<std::size_t>(a)])] = point.values[a];
      out.evaluation_seconds += watch.seconds();
      const Index n = smoothed.size();
      smoothed.values.resize(n);
      smoothed.gradients.resize(n, 2);
      for (Index a = 0; a < n; ++a) {
        smoothed.values[a] = w.values[static_cast<std::size_t>(a)];
        smoothed.gradients.row(a) = w.integrals[static_cast<std::size_t>(a)].transpose() / cell.area;
      }
      // add_group adds the smoothed shapes into the chunk block like a one-point group.
      for (Index d : dofs) w.local_of[static_cast<std::size_t>(d)] = -1;
      const IntegrationPoint p{cell.x, cell.area, Vec2::Zero(), -1, 0};
      add_group<Scalar>(components_, std::span<const IntegrationPoint>(&p, 1), std::span<const ShapeEvaluation>(&smoothed, 1),
                        terms, flags, w);
      out.points += static_cast<Index>(cell.edge_points.size()) + 1;
    }
  });
}

template <class Scalar>
void Assembler<Scalar>::add(Index row, Index col, Scalar value) {
  single_.emplace_back(static_cast<int>(row), static_cast<int>(col), value);
  if (single_.size() > flush_threshold) flush();
}

template <class Scalar>
void Assembler<Scalar>::add_sorted(std::vector<Eigen::Triplet<Scalar, int>> triplets, Index points,
                                   std::vector<Eigen::Triplet<double, int>> gram) {
  points_ += points;
  if (collect_gram_) queue_gram(std::move(gram));
  queue(std::move(triplets));
}

template <class Scalar>
void Assembler<Scalar>::flush() {
  // The single entries (multipliers) go last, as one more sorted list.
  if (!single_.empty()) {
    compress(single_);
    pending_count_ += single_.size();
    pending_.push_back(std::move(single_));
    single_.clear();
  }
  if (pending_.empty()) return;
  SystemMatrix<Scalar> built = build_sorted(rows_, pending_);
  pending_.clear();
  pending_count_ = 0;
  if (accumulated_.nonZeros() == 0) accumulated_ = std::move(built);
  else add_sparse(accumulated_, built);
}

template <class Scalar>
void Assembler<Scalar>::flush_gram() {
  // The chunks' Gram lists are sorted like the matrix's: the same build, the same order of sums.
  if (gram_pending_.empty()) return;
  SparseMatrix part = build_sorted(space_.dof_count(), gram_pending_);
  gram_pending_.clear();
  gram_pending_count_ = 0;
  if (gram_.nonZeros() == 0) gram_ = std::move(part);
  else add_sparse(gram_, part);
}

template <class Scalar>
SparseMatrix Assembler<Scalar>::take_gram() {
  flush_gram();
  return std::move(gram_);
}

template <class Scalar>
const SystemMatrix<Scalar>& Assembler<Scalar>::matrix() {
  flush();
  accumulated_.makeCompressed();
  return accumulated_;
}

template <class Scalar>
SystemMatrix<Scalar> Assembler<Scalar>::take_matrix() {
  flush();
  accumulated_.makeCompressed();
  SystemMatrix<Scalar> m = std::move(accumulated_);
  accumulated_ = SystemMatrix<Scalar>(rows_, rows_);
  return m;
}

template class Assembler<double>;
template class Assembler<std::complex<double>>;

}  // namespace pum
