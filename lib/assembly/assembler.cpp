#include "assembly/assembler.hpp"

#include "core/errors.hpp"
#include "core/timer.hpp"

namespace pum {

namespace {
constexpr std::size_t flush_threshold = 1 << 24;  // triplets (16 bytes each): 256 MiB
constexpr std::size_t boundary_group = 8;
}  // namespace

Assembler::Assembler(const ApproximationSpace& space, Index rows)
    : space_(space), rows_(rows), accumulated_(rows, rows), rhs_(Eigen::VectorXd::Zero(rows)),
      local_of_(static_cast<std::size_t>(space.dof_count()), -1) {}

void Assembler::integrate(const std::vector<QuadratureCell>& cells,
                          std::span<const Integrand* const> terms) {
  std::vector<IntegrationPoint> group;
  for (const QuadratureCell& cell : cells) {
    group.clear();
    for (const QuadraturePoint& q : cell.points) group.push_back({q.x, q.weight, Vec2::Zero()});
    integrate_group(group, terms);
  }
}

void Assembler::integrate(const std::vector<BoundaryQuadraturePoint>& points,
                          std::span<const Integrand* const> terms) {
  std::vector<IntegrationPoint> group;
  for (std::size_t start = 0; start < points.size(); start += boundary_group) {
    group.clear();
    for (std::size_t k = start; k < std::min(points.size(), start + boundary_group); ++k)
      group.push_back({points[k].x, points[k].weight, points[k].normal});
    integrate_group(group, terms);
  }
}

void Assembler::integrate_group(std::span<const IntegrationPoint> group,
                                std::span<const Integrand* const> terms) {
  if (group.empty()) return;
  Derivatives need = Derivatives::values;
  bool matrix = false, vector = false;
  for (const Integrand* t : terms) {
    if (static_cast<int>(t->needs()) > static_cast<int>(need)) need = t->needs();
    matrix = matrix || t->has_matrix();
    vector = vector || t->has_vector();
  }
  // Evaluate the space at every point of the group, then number the union of their DOFs.
  if (shapes_.size() < group.size()) shapes_.resize(group.size());
  std::vector<Index> dofs;
  {
    Stopwatch watch;
    for (std::size_t p = 0; p < group.size(); ++p) space_.evaluate(group[p].x, need, shapes_[p]);
    evaluation_seconds_ += watch.seconds();
  }
  for (std::size_t p = 0; p < group.size(); ++p)
    for (Index d : shapes_[p].dofs)
      if (local_of_[static_cast<std::size_t>(d)] < 0) {
        local_of_[static_cast<std::size_t>(d)] = static_cast<Index>(dofs.size());
        dofs.push_back(d);
      }
  const Index n = static_cast<Index>(dofs.size());
  Eigen::MatrixXd cell_matrix = Eigen::MatrixXd::Zero(matrix ? n : 0, matrix ? n : 0);
  Eigen::VectorXd cell_vector = Eigen::VectorXd::Zero(vector ? n : 0);
  Eigen::MatrixXd point_matrix;
  Eigen::VectorXd point_vector;
  for (std::size_t p = 0; p < group.size(); ++p) {
    const ShapeEvaluation& s = shapes_[p];
    const Index m = s.size();
    if (matrix) point_matrix.setZero(m, m);
    if (vector) point_vector.setZero(m);
    for (const Integrand* t : terms) {
      if (t->has_matrix()) t->add_matrix(s, group[p], point_matrix);
      if (t->has_vector()) t->add_vector(s, group[p], point_vector);
    }
    std::vector<Index> local(static_cast<std::size_t>(m));
    for (Index a = 0; a < m; ++a) local[a] = local_of_[static_cast<std::size_t>(s.dofs[a])];
    for (Index a = 0; a < m; ++a) {
      if (vector) cell_vector[local[a]] += point_vector[a];
      if (matrix)
        for (Index b = 0; b < m; ++b) cell_matrix(local[a], local[b]) += point_matrix(a, b);
    }
  }
  points_ += static_cast<Index>(group.size());
  for (Index a = 0; a < n; ++a) {
    if (vector) rhs_[dofs[a]] += cell_vector[a];
    if (matrix)
      for (Index b = 0; b < n; ++b)
        if (cell_matrix(a, b) != 0.0)
          triplets_.emplace_back(static_cast<int>(dofs[a]), static_cast<int>(dofs[b]), cell_matrix(a, b));
  }
  for (Index d : dofs) local_of_[static_cast<std::size_t>(d)] = -1;
  if (triplets_.size() > flush_threshold) flush();
}

void Assembler::integrate_smoothed(const std::vector<SmoothingCell>& cells,
                                   std::span<const Integrand* const> terms) {
  bool matrix = false, vector = false;
  for (const Integrand* t : terms) {
    if (wants(t->needs(), Derivatives::hessians))
      throw InputError("integration.scheme", "smoothed nodal integration has no second derivatives");
    matrix = matrix || t->has_matrix();
    vector = vector || t->has_vector();
  }
  ShapeEvaluation point, smoothed;
  std::vector<Index>& dofs = smoothed.dofs;
  auto local = [&](Index d) {
    Index& l = local_of_[static_cast<std::size_t>(d)];
    if (l < 0) {
      l = static_cast<Index>(dofs.size());
      dofs.push_back(d);
    }
    return l;
  };
  std::vector<double> values;
  std::vector<Vec2> integrals;  // ∮ ψ n ds per local DOF
  Eigen::MatrixXd cell_matrix;
  Eigen::VectorXd cell_vector;
  for (const SmoothingCell& cell : cells) {
    dofs.clear();
    values.clear();
    integrals.clear();
    Stopwatch watch;
    // Chen et al. 2001, eq. 20: ∇̃ψ_I(x_L) = (1/A_L) ∮_{∂Ω_L} ψ_I n ds, by the edges' Gauss points.
    for (const BoundaryQuadraturePoint& q : cell.edge_points) {
      space_.evaluate(q.x, Derivatives::values, point);
      for (Index a = 0; a < point.size(); ++a) {
        const Index l = local(point.dofs[static_cast<std::size_t>(a)]);
        if (static_cast<std::size_t>(l) >= integrals.size()) integrals.resize(l + 1, Vec2::Zero()), values.resize(l + 1, 0.0);
        integrals[static_cast<std::size_t>(l)] += (q.weight * point.values[a]) * q.normal;
      }
    }
    space_.evaluate(cell.x, Derivatives::values, point);
    for (Index a = 0; a < point.size(); ++a) {
      const Index l = local(point.dofs[static_cast<std::size_t>(a)]);
      if (static_cast<std::size_t>(l) >= integrals.size()) integrals.resize(l + 1, Vec2::Zero()), values.resize(l + 1, 0.0);
      values[static_cast<std::size_t>(l)] = point.values[a];
    }
    evaluation_seconds_ += watch.seconds();
    const Index n = smoothed.size();
    smoothed.values.resize(n);
    smoothed.gradients.resize(n, 2);
    for (Index a = 0; a < n; ++a) {
      smoothed.values[a] = values[static_cast<std::size_t>(a)];
      smoothed.gradients.row(a) = integrals[static_cast<std::size_t>(a)].transpose() / cell.area;
    }
    const IntegrationPoint p{cell.x, cell.area, Vec2::Zero()};
    if (matrix) cell_matrix.setZero(n, n);
    if (vector) cell_vector.setZero(n);
    for (const Integrand* t : terms) {
      if (t->has_matrix()) t->add_matrix(smoothed, p, cell_matrix);
      if (t->has_vector()) t->add_vector(smoothed, p, cell_vector);
    }
    for (Index a = 0; a < n; ++a) {
      if (vector) rhs_[dofs[static_cast<std::size_t>(a)]] += cell_vector[a];
      if (matrix)
        for (Index b = 0; b < n; ++b)
          if (cell_matrix(a, b) != 0.0)
            triplets_.emplace_back(static_cast<int>(dofs[static_cast<std::size_t>(a)]),
                                   static_cast<int>(dofs[static_cast<std::size_t>(b)]), cell_matrix(a, b));
    }
    for (Index d : dofs) local_of_[static_cast<std::size_t>(d)] = -1;
    points_ += static_cast<Index>(cell.edge_points.size()) + 1;
    if (triplets_.size() > flush_threshold) flush();
  }
}

void Assembler::add(Index row, Index col, double value) {
  triplets_.emplace_back(static_cast<int>(row), static_cast<int>(col), value);
  if (triplets_.size() > flush_threshold) flush();
}

void Assembler::flush() {
  SparseMatrix chunk(rows_, rows_);
  chunk.setFromTriplets(triplets_.begin(), triplets_.end());
  accumulated_ += chunk;
  triplets_.clear();
}

SparseMatrix Assembler::matrix() {
  flush();
  accumulated_.makeCompressed();
  return accumulated_;
}

}  // namespace pum
