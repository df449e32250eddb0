#include "assembly/essential_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/errors.hpp"
#include "geometry/polygon.hpp"
#include "quadrature/boundary_quadrature.hpp"

namespace pum {

Index multiplier_count(const std::vector<Index>& pieces_per_segment) {
  Index n = 0;
  for (Index p : pieces_per_segment) n += p + 1;
  return n;
}

Index multiplier_count(const std::vector<Index>& segments, const std::vector<Index>& pieces_per_segment, int components,
                       const ConstrainedComponent& constrained) {
  Index n = 0;
  for (int c = 0; c < components; ++c)
    for (std::size_t k = 0; k < segments.size(); ++k)
      if (!constrained || constrained(c, segments[k])) n += pieces_per_segment[k] + 1;
  return n;
}

std::vector<Index> multiplier_pieces(const Domain& domain, const std::vector<Index>& segments, double spacing) {
  std::vector<Index> pieces;
  for (Index s : segments) {
    const auto& seg = domain.segments()[static_cast<std::size_t>(s)];
    pieces.push_back(std::max<Index>(1, static_cast<Index>(std::lround((seg.b - seg.a).norm() / spacing))));
  }
  return pieces;
}

template <class Scalar>
void add_lagrange_multipliers(Assembler<Scalar>& assembler, const Domain& domain, const std::vector<Index>& segments,
                              const std::vector<Index>& pieces_per_segment,
                              const std::function<Scalar(int, const BoundaryQuadraturePoint&)>& g,
                              const std::vector<BoundaryQuadraturePoint>& points,
                              const ConstrainedComponent& constrained) {
  const ApproximationSpace& space = assembler.space();
  const int components = assembler.components();
  // First multiplier of each (component, constrained segment), component by component: each
  // segment has pieces + 1 hat functions.
  const std::size_t segment_count = domain.segments().size();
  std::vector<Index> first(static_cast<std::size_t>(components) * segment_count, -1), pieces(segment_count, 0);
  Index next = components * space.dof_count();
  for (int c = 0; c < components; ++c)
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const auto segment = static_cast<std::size_t>(segments[k]);
      pieces[segment] = pieces_per_segment[k];
      if (constrained && !constrained(c, segments[k])) continue;
      first[static_cast<std::size_t>(c) * segment_count + segment] = next;
      next += pieces_per_segment[k] + 1;
    }
  ShapeEvaluation s;
  for (const BoundaryQuadraturePoint& q : points) {
    const auto segment = static_cast<std::size_t>(q.segment);
    if (pieces[segment] == 0) throw InputError("boundary", "a boundary point lies on a segment without multipliers");
    const auto& seg = domain.segments()[segment];
    // Parameter t ∈ [0, 1] along the segment, the piece holding it and its two hat values.
    const double t = project_to_segment(q.x, seg.a, seg.b).t;
    const Index n = pieces[segment];
    const Index piece = std::min<Index>(n - 1, static_cast<Index>(t * double(n)));
    const double local = t * double(n) - double(piece);
    const double mu[2] = {1.0 - local, local};
    space.evaluate(q.x, Derivatives::values, s);
    for (int c = 0; c < components; ++c) {
      const Index first_row = first[static_cast<std::size_t>(c) * segment_count + segment];
      if (first_row < 0) continue;
      const Scalar gq = g(c, q);
      const Index offset = c * space.dof_count();
      for (int m = 0; m < 2; ++m) {
        const Index row = first_row + piece + m;
        assembler.add_rhs(row, q.weight * gq * mu[m]);
        for (Index a = 0; a < s.size(); ++a) {
          const double v = q.weight * mu[m] * s.values[a];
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
  template void add_lagrange_multipliers<Scalar>(Assembler<Scalar>&, const Domain&, const std::vector<Index>&,     \
                                                 const std::vector<Index>&,                                        \
                                                 const std::function<Scalar(int, const BoundaryQuadraturePoint&)>&, \
                                                 const std::vector<BoundaryQuadraturePoint>&,                      \
                                                 const ConstrainedComponent&);                                     \
  template void impose_nodal_values<Scalar>(SystemMatrix<Scalar>&, SystemVector<Scalar>&, const std::vector<Index>&, \
                                            const SystemVector<Scalar>&);
PUM_INSTANTIATE(double)
PUM_INSTANTIATE(std::complex<double>)
#undef PUM_INSTANTIATE

}  // namespace pum
