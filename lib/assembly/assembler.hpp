#pragma once
// The one integration loop (MFEM's BilinearForm idea): it owns the loop over integration points,
// evaluates the approximation space there once, and lets integrands add their terms. Every PDE
// term, every PU and every enrichment goes through this loop, for real and complex systems of
// one or two components (DOF layout: assembly/integrand.hpp).
//
// Threading: the cells (boundary groups, smoothing cells) are cut into chunks of a fixed number
// of cells; each chunk sums its points' local matrices into one dense block over the chunk's
// DOFs on a thread's workspace and emits it as triplets sorted by column, and the chunks' lists
// are merged in chunk order (core/parallel.hpp); the sparse matrix is then built column block by
// column block in parallel. Every sum is formed in the same order for any thread count, so the
// assembled matrix and vector are bitwise identical with 1 or 2 threads (docs/pipeline.md).
#include <complex>
#include <span>
#include <vector>

#include "assembly/integrand.hpp"
#include "assembly/smoothed_integration.hpp"
#include "quadrature/quadrature_point.hpp"
#include "solvers/linear_solver.hpp"

namespace pum {

template <class Scalar>
using SystemMatrix = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
template <class Scalar>
using SystemVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// a += b for compressed matrices of one size: in place when b's pattern lies in a's, else by one
/// merge; entries in both become a + b (the order Eigen's a += b sums them in).
template <class Scalar>
void add_sparse(SystemMatrix<Scalar>& a, const SystemMatrix<Scalar>& b);

/// Accumulates a sparse system of components·dofs + extra_rows unknowns (extra rows hold
/// multipliers). Triplets are flushed into the matrix when more than 2^24 are pending.
template <class Scalar>
class Assembler {
 public:
  Assembler(const ApproximationSpace& space, int components, Index extra_rows = 0);

  /// Domain integrals over cells (points of one cell share one local matrix and one candidate
  /// query of the PU, PartitionOfUnity::candidates).
  void integrate(const std::vector<QuadratureCell>& cells, std::span<const Integrand<Scalar>* const> terms);
  /// The same over the cells cells[which[k]] only (in that order).
  void integrate(const std::vector<QuadratureCell>& cells, std::span<const Index> which,
                 std::span<const Integrand<Scalar>* const> terms);
  /// Boundary integrals; consecutive points are grouped like cells.
  void integrate(const std::vector<BoundaryQuadraturePoint>& points, std::span<const Integrand<Scalar>* const> terms);
  /// Smoothed (SCNI) domain integrals, one point per smoothing cell (assembly/smoothed_integration.hpp):
  /// the terms see IntegrationPoint{cell.x, cell.area} and one ShapeEvaluation over the union of
  /// the DOFs non-zero on the cell's edge points or at its node, with `gradients` the smoothed
  /// gradients (1/A_L) Σ_q w_q ψ(x_q) n_q and `values` the values at the node (Kronecker delta
  /// for interpolating PUs; zero for DOFs that vanish there). `pu`, `basis` and `hessians` are
  /// left empty: terms that need them (hessians, the local length scale) do not belong here.
  /// Terms needing Hessians throw InputError("integration.scheme").
  void integrate_smoothed(const std::vector<SmoothingCell>& cells, std::span<const Integrand<Scalar>* const> terms);
  /// A single entry (blocks that are not products of shapes, e.g. multipliers); not thread-safe.
  void add(Index row, Index col, Scalar value);
  void add_rhs(Index row, Scalar value) { rhs_[row] += value; }
  /// Adds a part assembled elsewhere (assembly/kept_cells.hpp): triplets sorted by column, then
  /// row, none repeated, summed with the chunks' lists in the order given; `points` counted in
  /// points(). `gram`: the part's Gram entries (lower triangle, dof_count numbering, sorted
  /// likewise), summed with the chunks' Gram lists while collect_gram is on, dropped otherwise.
  /// Not thread-safe.
  void add_sorted(std::vector<Eigen::Triplet<Scalar, int>> triplets, Index points,
                  std::vector<Eigen::Triplet<double, int>> gram = {});

  /// While on, integrate(cells, …) also sums the Gram matrix M_ij = Σ_q w_q ψ_i(x_q) ψ_j(x_q) of
  /// the space's functions (dof_count², real, its lower triangle i ≥ j only: M is symmetric, and
  /// the entries cost as much as the stiffness matrix's) over the points of positive weight,
  /// from the evaluations the terms use: what the dependency check's screen needs
  /// (space/linear_dependency.hpp, the `gram` argument), without evaluating the space again.
  void collect_gram(bool on) { collect_gram_ = on; }
  bool collecting_gram() const { return collect_gram_; }
  /// The Gram matrix's lower triangle summed so far, moved out (empty, 0 × 0, if collect_gram was
  /// never on).
  SparseMatrix take_gram();

  /// The matrix assembled so far (duplicates summed), valid until the next call that adds to it.
  const SystemMatrix<Scalar>& matrix();
  /// The assembled matrix, moved out (the assembler's matrix is empty afterwards).
  SystemMatrix<Scalar> take_matrix();
  const SystemVector<Scalar>& rhs() const { return rhs_; }
  Index rows() const { return rows_; }
  int components() const { return components_; }
  const ApproximationSpace& space() const { return space_; }
  Index points() const { return points_; }
  /// Seconds of the assembly wall time spent evaluating the space (PU + bases): the evaluation's
  /// share of the summed thread time, times the wall time of the loops.
  double evaluation_seconds() const { return evaluation_seconds_; }
  /// Wall seconds spent in integrate() and integrate_smoothed().
  double loop_seconds() const { return loop_seconds_; }

 private:
  struct ChunkOutput;
  struct Group;
  template <class Work>
  void run_chunks(Index items, Index chunk_size, Work&& work);
  /// The loop over groups of points sharing one local matrix: fill(g, points) lists group g's.
  /// `gram`: also sum the Gram block (collect_gram; domain cells only).
  template <class FillGroup>
  void integrate_groups(Index groups, FillGroup&& fill, std::span<const Integrand<Scalar>* const> terms,
                        bool gram = false);
  void merge(ChunkOutput& out);
  void flush();

  const ApproximationSpace& space_;
  int components_;
  Index rows_;
  std::vector<std::vector<Eigen::Triplet<Scalar, int>>> pending_;  // chunk outputs, each sorted by column
  std::size_t pending_count_ = 0;
  std::vector<Eigen::Triplet<Scalar, int>> single_;  // add()
  SystemMatrix<Scalar> accumulated_;
  SystemVector<Scalar> rhs_;
  Index points_ = 0;
  double evaluation_seconds_ = 0.0;
  double loop_seconds_ = 0.0;
  bool collect_gram_ = false;
  std::vector<std::vector<Eigen::Triplet<double, int>>> gram_pending_;  // chunk outputs, as pending_
  std::size_t gram_pending_count_ = 0;
  SparseMatrix gram_;
  void flush_gram();  // gram_pending_ into gram_
  // A chunk's (or a kept part's) sorted list into pending_ / gram_pending_, flushed past the threshold.
  void queue(std::vector<Eigen::Triplet<Scalar, int>> list);
  void queue_gram(std::vector<Eigen::Triplet<double, int>> list);
};

extern template class Assembler<double>;
extern template class Assembler<std::complex<double>>;

}  // namespace pum
