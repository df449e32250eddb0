#include "pu/fe_quadrature.hpp"

#include <array>

#include "quadrature/cell_quadrature.hpp"

namespace pum {

std::vector<QuadratureCell> element_quadrature(const FiniteElementHats& fe, int degree) {
  std::vector<std::array<Vec2, 3>> triangles;
  std::vector<std::array<Vec2, 4>> quads;
  for (Index e = 0; e < fe.element_count(); ++e) {
    const auto v = fe.element_vertices(e);
    if (v.size() == 3) triangles.push_back({fe.node(v[0]), fe.node(v[1]), fe.node(v[2])});
    else quads.push_back({fe.node(v[0]), fe.node(v[1]), fe.node(v[2]), fe.node(v[3])});
  }
  return triangles.empty() ? quadrilateral_quadrature(quads, degree) : triangle_quadrature(triangles, degree);
}

std::vector<QuadratureCell> FiniteElementHats::element_quadrature(int degree) const {
  return pum::element_quadrature(*this, degree);
}

}  // namespace pum
