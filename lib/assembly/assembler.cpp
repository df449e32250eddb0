#include "assembly/assembler.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"

namespace pum {

namespace {

constexpr std::size_t flush_threshold = 1 << 24;  // triplets (16–24 bytes each)
constexpr std::size_t boundary_group = 8;         // boundary points sharing one local matrix
// Work is cut into chunks of this many groups (cells) and run in batches of this many chunks:
// a batch's outputs are merged in chunk order before the next starts, which bounds the memory of
// the per-chunk triplet lists. Both are fixed numbers, never derived from the thread count.
constexpr Index groups_per_chunk = 16;
constexpr Index chunks_per_batch = 128;

struct TermFlags {
  Derivatives need = Derivatives::values;
  bool matrix = false;
  bool vector = false;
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
  std::vector<Index> local_of;  // space DOF -> local index in the current group, −1 if absent
  std::vector<ShapeEvaluation> shapes;
  std::vector<IntegrationPoint> group;
  std::vector<Index> candidates;
  std::vector<Index> dofs;
  std::vector<Index> local;
  LocalMatrix<Scalar> cell_matrix, point_matrix;
  LocalVector<Scalar> cell_vector, point_vector;
  // SCNI
  ShapeEvaluation point, smoothed;
  std::vector<double> values;
  std::vector<Vec2> integrals;

  void prepare(const ApproximationSpace& space) {
    if (local_of.size() != static_cast<std::size_t>(space.dof_count()))
      local_of.assign(static_cast<std::size_t>(space.dof_count()), -1);
  }
};

template <class Scalar>
Workspace<Scalar>& workspace() {
  thread_local Workspace<Scalar> w;
  return w;
}

}  // namespace

template <class Scalar>
struct Assembler<Scalar>::ChunkOutput {
  std::vector<Eigen::Triplet<Scalar, int>> triplets;
  std::vector<std::pair<Index, Scalar>> rhs;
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

/// Adds the local block of one group (the cell's points, or a smoothed cell's one point) to `out`.
/// `shapes` are already evaluated, one per point of `group`.
template <class Scalar, class Output>
void add_group(const ApproximationSpace& space, int C, std::span<const IntegrationPoint> group,
               std::span<const ShapeEvaluation> shapes, std::span<const Integrand<Scalar>* const> terms,
               const TermFlags& flags, Workspace<Scalar>& w, Output& out) {
  const Index n_space = space.dof_count();
  std::vector<Index>& dofs = w.dofs;
  dofs.clear();
  for (const ShapeEvaluation& s : shapes)
    for (Index d : s.dofs)
      if (w.local_of[static_cast<std::size_t>(d)] < 0) {
        w.local_of[static_cast<std::size_t>(d)] = static_cast<Index>(dofs.size());
        dofs.push_back(d);
      }
  const Index n = static_cast<Index>(dofs.size());
  if (flags.matrix) w.cell_matrix.setZero(C * n, C * n);
  if (flags.vector) w.cell_vector.setZero(C * n);
  for (std::size_t p = 0; p < group.size(); ++p) {
    const ShapeEvaluation& s = shapes[p];
    const Index m = s.size();
    if (flags.matrix) w.point_matrix.setZero(C * m, C * m);
    if (flags.vector) w.point_vector.setZero(C * m);
    for (const Integrand<Scalar>* t : terms) {
      if (t->has_matrix()) t->add_matrix(s, group[p], w.point_matrix);
      if (t->has_vector()) t->add_vector(s, group[p], w.point_vector);
    }
    w.local.resize(static_cast<std::size_t>(m));
    for (Index a = 0; a < m; ++a) w.local[static_cast<std::size_t>(a)] = w.local_of[static_cast<std::size_t>(s.dofs[static_cast<std::size_t>(a)])];
    for (int c = 0; c < C; ++c)
      for (Index a = 0; a < m; ++a) {
        const Index row = c * n + w.local[static_cast<std::size_t>(a)];
        if (flags.vector) w.cell_vector[row] += w.point_vector[c * m + a];
        if (flags.matrix)
          for (int d = 0; d < C; ++d)
            for (Index b = 0; b < m; ++b)
              w.cell_matrix(row, d * n + w.local[static_cast<std::size_t>(b)]) += w.point_matrix(c * m + a, d * m + b);
      }
  }
  for (int c = 0; c < C; ++c)
    for (Index a = 0; a < n; ++a) {
      const Index row = c * n_space + dofs[static_cast<std::size_t>(a)];
      if (flags.vector) out.rhs.emplace_back(row, w.cell_vector[c * n + a]);
      if (flags.matrix)
        for (int d = 0; d < C; ++d)
          for (Index b = 0; b < n; ++b) {
            const Scalar v = w.cell_matrix(c * n + a, d * n + b);
            if (v != Scalar(0))
              out.triplets.emplace_back(static_cast<int>(row), static_cast<int>(d * n_space + dofs[static_cast<std::size_t>(b)]), v);
          }
    }
  for (Index d : dofs) w.local_of[static_cast<std::size_t>(d)] = -1;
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
      work(begin, std::min(items, begin + chunk_size), out);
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
  triplets_.insert(triplets_.end(), out.triplets.begin(), out.triplets.end());
  points_ += out.points;
  out = ChunkOutput{};
  if (triplets_.size() > flush_threshold) flush();
}

template <class Scalar>
template <class FillGroup>
void Assembler<Scalar>::integrate_groups(Index groups, FillGroup&& fill, std::span<const Integrand<Scalar>* const> terms) {
  const TermFlags flags = flags_of(terms);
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
      add_group<Scalar>(space_, components_, w.group, std::span<const ShapeEvaluation>(w.shapes.data(), w.group.size()),
                        terms, flags, w, out);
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
      terms);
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
      space_.evaluate(cell.x, Derivatives::values, point);
      for (Index a = 0; a < point.size(); ++a) w.values[local(point.dofs[static_cast<std::size_t>(a)])] = point.values[a];
      out.evaluation_seconds += watch.seconds();
      const Index n = smoothed.size();
      smoothed.values.resize(n);
      smoothed.gradients.resize(n, 2);
      for (Index a = 0; a < n; ++a) {
        smoothed.values[a] = w.values[static_cast<std::size_t>(a)];
        smoothed.gradients.row(a) = w.integrals[static_cast<std::size_t>(a)].transpose() / cell.area;
      }
      // add_group renumbers the (already unique) DOFs in the same order.
      for (Index d : dofs) w.local_of[static_cast<std::size_t>(d)] = -1;
      const IntegrationPoint p{cell.x, cell.area, Vec2::Zero(), -1, 0};
      add_group<Scalar>(space_, components_, std::span<const IntegrationPoint>(&p, 1),
                        std::span<const ShapeEvaluation>(&smoothed, 1), terms, flags, w, out);
      out.points += static_cast<Index>(cell.edge_points.size()) + 1;
    }
  });
}

template <class Scalar>
void Assembler<Scalar>::add(Index row, Index col, Scalar value) {
  triplets_.emplace_back(static_cast<int>(row), static_cast<int>(col), value);
  if (triplets_.size() > flush_threshold) flush();
}

template <class Scalar>
void Assembler<Scalar>::flush() {
  SystemMatrix<Scalar> chunk(rows_, rows_);
  chunk.setFromTriplets(triplets_.begin(), triplets_.end());
  accumulated_ += chunk;
  triplets_.clear();
}

template <class Scalar>
SystemMatrix<Scalar> Assembler<Scalar>::matrix() {
  flush();
  accumulated_.makeCompressed();
  return accumulated_;
}

template class Assembler<double>;
template class Assembler<std::complex<double>>;

}  // namespace pum
