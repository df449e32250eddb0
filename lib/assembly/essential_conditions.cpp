#include "assembly/essential_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseQR>

#include "core/errors.hpp"
#include "geometry/polygon.hpp"
#include "quadrature/boundary_quadrature.hpp"

namespace pum {

std::vector<Index> multiplier_pieces(const Domain& domain, const std::vector<Index>& segments, double spacing) {
  std::vector<Index> pieces;
  for (Index s : segments) {
    const auto& seg = domain.segments()[static_cast<std::size_t>(s)];
    pieces.push_back(std::max<Index>(1, static_cast<Index>(std::lround((seg.b - seg.a).norm() / spacing))));
  }
  return pieces;
}

namespace {

/// The piece of segment `seg` (n pieces) holding the boundary point x and its two hat values.
struct HatPair {
  Index piece = 0;
  double mu[2] = {0.0, 0.0};
};
HatPair hats_at(const BoundarySegment& seg, Index n, const Vec2& x) {
  const double t = project_to_segment(x, seg.a, seg.b).t;  // ∈ [0, 1] along the segment
  HatPair h;
  h.piece = std::min<Index>(n - 1, static_cast<Index>(t * double(n)));
  const double local = t * double(n) - double(h.piece);
  h.mu[0] = 1.0 - local;
  h.mu[1] = local;
  return h;
}

}  // namespace

MultiplierSpace multiplier_space(const ApproximationSpace& space, const Domain& domain,
                                 const std::vector<Index>& segments, const std::vector<Index>& pieces_per_segment,
                                 int components, const std::vector<BoundaryQuadraturePoint>& points,
                                 const ConstrainedComponent& constrained, double redundancy_tolerance) {
  const auto& all = domain.segments();
  MultiplierSpace m;
  m.segment_count = all.size();
  m.pieces.assign(m.segment_count, 0);
  m.row.resize(static_cast<std::size_t>(components) * m.segment_count);
  for (std::size_t k = 0; k < segments.size(); ++k) m.pieces[static_cast<std::size_t>(segments[k])] = pieces_per_segment[k];
  // The space's values at the boundary points, evaluated once for all components (on first use).
  std::vector<ShapeEvaluation> at(points.size());
  std::vector<char> evaluated(points.size(), 0);
  for (int c = 0; c < components; ++c) {
    std::vector<Index> mine;  // the segments on which component c is prescribed
    for (Index s : segments)
      if (!constrained || constrained(c, s)) mine.push_back(s);
    const auto touches = [&](Index s, const Vec2& v) {
      return all[static_cast<std::size_t>(s)].a == v || all[static_cast<std::size_t>(s)].b == v;
    };
    // A hat at a vertex that an earlier segment of `mine` also touches is the vertex's second hat
    // (0: no other segment there; 1: the first of several; 2: a later one).
    const auto corner = [&](std::size_t position, const Vec2& v) {
      int kind = 0;
      for (std::size_t t = 0; t < mine.size(); ++t)
        if (t != position && touches(mine[t], v)) kind = std::max(kind, t < position ? 2 : 1);
      return kind;
    };
    // Columns of this component's B: hats in segment order, then every corner's first hat, then
    // the second ones, so that the greedy pass keeps one hat per corner and drops the repeats
    // (natural order alone may keep both hats of one corner and none of another: a nonsingular
    // but ill-conditioned block, FE P1 patch test 2.6e-10 instead of 1e-14).
    struct Hat {
      Index segment, j;
    };
    std::vector<Hat> order, firsts, repeats;
    for (std::size_t position = 0; position < mine.size(); ++position) {
      const Index s = mine[position], n = m.pieces[static_cast<std::size_t>(s)];
      for (Index j = 0; j <= n; ++j) {
        const int kind = std::max(j == 0 ? corner(position, all[static_cast<std::size_t>(s)].a) : 0,
                                  j == n ? corner(position, all[static_cast<std::size_t>(s)].b) : 0);
        (kind == 0 ? order : kind == 1 ? firsts : repeats).push_back({s, j});
      }
    }
    order.insert(order.end(), firsts.begin(), firsts.end());
    order.insert(order.end(), repeats.begin(), repeats.end());
    std::vector<std::vector<Index>> column(m.segment_count);
    for (Index s : mine) column[static_cast<std::size_t>(s)].assign(static_cast<std::size_t>(m.pieces[static_cast<std::size_t>(s)] + 1), -1);
    for (std::size_t h = 0; h < order.size(); ++h)
      column[static_cast<std::size_t>(order[h].segment)][static_cast<std::size_t>(order[h].j)] = static_cast<Index>(h);
    std::vector<char> dead(order.size(), 0);
    if (!repeats.empty()) {
      // B (dofs × hats) over the boundary rule, columns scaled to unit norm.
      std::vector<Eigen::Triplet<double>> entries;
      for (std::size_t p = 0; p < points.size(); ++p) {
        const BoundaryQuadraturePoint& q = points[p];
        const auto& cols = column[static_cast<std::size_t>(q.segment)];
        if (cols.empty()) continue;
        const HatPair h = hats_at(all[static_cast<std::size_t>(q.segment)], m.pieces[static_cast<std::size_t>(q.segment)], q.x);
        ShapeEvaluation& e = at[p];
        if (!evaluated[p]) {
          space.evaluate(q.x, Derivatives::values, e);
          evaluated[p] = 1;
        }
        for (int r = 0; r < 2; ++r)
          for (Index a = 0; a < e.size(); ++a)
            entries.emplace_back(static_cast<int>(e.dofs[static_cast<std::size_t>(a)]),
                                 static_cast<int>(cols[static_cast<std::size_t>(h.piece + r)]),
                                 q.weight * h.mu[r] * e.values[a]);
      }
      SparseMatrix b(space.dof_count(), static_cast<Index>(order.size()));
      b.setFromTriplets(entries.begin(), entries.end());
      for (Index j = 0; j < b.outerSize(); ++j) {
        const double norm = b.col(j).norm();
        if (norm > 0.0) b.col(j) /= norm;
      }
      Eigen::SparseQR<SparseMatrix, Eigen::NaturalOrdering<int>> qr;
      qr.setPivotThreshold(redundancy_tolerance);
      qr.compute(b);
      if (qr.info() != Eigen::Success)
        throw SolverError("the QR of the Lagrange multiplier block failed", "sparse_qr", b.cols(), b.nonZeros(), -1);
      // SparseQR moves the columns it finds dependent behind the rank() live ones.
      const auto& perm = qr.colsPermutation().indices();
      for (Index i = qr.rank(); i < b.cols(); ++i) dead[static_cast<std::size_t>(perm[i])] = 1;
    }
    for (Index s : mine) {
      auto& rows = m.row[static_cast<std::size_t>(c) * m.segment_count + static_cast<std::size_t>(s)];
      for (Index col : column[static_cast<std::size_t>(s)]) {
        if (dead[static_cast<std::size_t>(col)]) {
          rows.push_back(-1);
          ++m.dropped;
        } else {
          rows.push_back(m.count++);
        }
      }
    }
  }
  return m;
}

template <class Scalar>
void add_lagrange_multipliers(Assembler<Scalar>& assembler, const Domain& domain, const MultiplierSpace& multipliers,
                              const std::function<Scalar(int, const BoundaryQuadraturePoint&)>& g,
                              const std::vector<BoundaryQuadraturePoint>& points) {
  const ApproximationSpace& space = assembler.space();
  const int components = assembler.components();
  const Index first_row = components * space.dof_count();
  ShapeEvaluation s;
  for (const BoundaryQuadraturePoint& q : points) {
    const auto segment = static_cast<std::size_t>(q.segment);
    const Index n = multipliers.pieces[segment];
    if (n == 0) throw InputError("boundary", "a boundary point lies on a segment without multipliers");
    const HatPair h = hats_at(domain.segments()[segment], n, q.x);
    space.evaluate(q.x, Derivatives::values, s);
    for (int c = 0; c < components; ++c) {
      const auto& rows = multipliers.row[static_cast<std::size_t>(c) * multipliers.segment_count + segment];
      if (rows.empty()) continue;
      const Scalar gq = g(c, q);
      const Index offset = c * space.dof_count();
      for (int m = 0; m < 2; ++m) {
        const Index relative = rows[static_cast<std::size_t>(h.piece + m)];
        if (relative < 0) continue;  // a redundant corner hat
        const Index row = first_row + relative;
        assembler.add_rhs(row, q.weight * gq * h.mu[m]);
        for (Index a = 0; a < s.size(); ++a) {
          const double v = q.weight * h.mu[m] * s.values[a];
          const Index dof = offset + s.dofs[static_cast<std::size_t>(a)];
          assembler.add(row, dof, Scalar(v));
          assembler.add(dof, row, Scalar(v));
        }
      }
    }
  }
}

std::vector<Index> nodes_on_segments(const PartitionOfUnity& pu, const Domain& domain,
                                     const std::vector<Index>& segments, double tolerance) {
  const Box box = domain.bounding_box();
  const double tol = tolerance * std::hypot(box.width(), box.height());
  std::vector<Index> nodes;
  for (Index i = 0; i < pu.node_count(); ++i) {
    const Vec2& x = pu.node(i);
    for (Index s : segments) {
      const auto& seg = domain.segments()[static_cast<std::size_t>(s)];
      if (project_to_segment(x, seg.a, seg.b).distance <= tol) {
        nodes.push_back(i);
        break;
      }
    }
  }
  return nodes;
}

template <class Scalar>
void impose_nodal_values(SystemMatrix<Scalar>& k, SystemVector<Scalar>& f, const std::vector<Index>& dofs,
                         const SystemVector<Scalar>& values) {
  std::vector<char> fixed(static_cast<std::size_t>(k.rows()), 0);
  SystemVector<Scalar> g = SystemVector<Scalar>::Zero(k.rows());
  for (std::size_t a = 0; a < dofs.size(); ++a) {
    fixed[static_cast<std::size_t>(dofs[a])] = 1;
    g[dofs[a]] = values[static_cast<Index>(a)];
  }
  f -= k * g;
  for (int col = 0; col < k.outerSize(); ++col)
    for (typename SystemMatrix<Scalar>::InnerIterator it(k, col); it; ++it)
      if (fixed[static_cast<std::size_t>(it.row())] || fixed[static_cast<std::size_t>(col)])
        it.valueRef() = it.row() == col ? Scalar(1) : Scalar(0);
  for (Index d : dofs) f[d] = g[d];
  k.prune(Scalar(0));
}

#define PUM_INSTANTIATE(Scalar)                                                                                   \
  template void add_lagrange_multipliers<Scalar>(Assembler<Scalar>&, const Domain&, const MultiplierSpace&,        \
                                                 const std::function<Scalar(int, const BoundaryQuadraturePoint&)>&, \
                                                 const std::vector<BoundaryQuadraturePoint>&);                     \
  template void impose_nodal_values<Scalar>(SystemMatrix<Scalar>&, SystemVector<Scalar>&, const std::vector<Index>&, \
                                            const SystemVector<Scalar>&);
PUM_INSTANTIATE(double)
PUM_INSTANTIATE(std::complex<double>)
#undef PUM_INSTANTIATE

}  // namespace pum
