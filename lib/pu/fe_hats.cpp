#include "pu/fe_hats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace pum {

FiniteElementHats::FiniteElementHats(const Box& box, Index nx, Index ny, FeElement element)
    : box_(box), nx_(nx), ny_(ny), element_(element) {
  if (nx < 1 || ny < 1) throw InputError("pu.cells", "expected at least one cell per direction");
  if (!(box.width() > 0.0 && box.height() > 0.0) || !std::isfinite(box.width()) || !std::isfinite(box.height()))
    throw InputError("domain.box", "expected a box of positive finite width and height");
  hx_ = box.width() / double(nx);
  hy_ = box.height() / double(ny);
  nodes_ = regular_grid(box, nx + 1, ny + 1);
  const bool tri = element == FeElement::p1_triangle;
  vertices_per_element_ = tri ? 3 : 4;
  element_count_ = (tri ? 2 : 1) * nx * ny;
  connectivity_.reserve(static_cast<std::size_t>(element_count_ * vertices_per_element_));
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) {
      const Index v0 = j * (nx + 1) + i, v1 = v0 + 1, v2 = v1 + nx + 1, v3 = v0 + nx + 1;
      if (tri)
        connectivity_.insert(connectivity_.end(), {v0, v1, v2, v0, v2, v3});
      else
        connectivity_.insert(connectivity_.end(), {v0, v1, v2, v3});
    }
}

std::string FiniteElementHats::name() const {
  return std::string("fe_hats(element=") + (element_ == FeElement::p1_triangle ? "p1_triangle" : "q1_quadrilateral") +
         ", cells=" + std::to_string(nx_) + "x" + std::to_string(ny_) + ")";
}

Box FiniteElementHats::support_box(Index node) const {
  const Index i = node % (nx_ + 1), j = node / (nx_ + 1);
  const Index i0 = std::max<Index>(i - 1, 0), i1 = std::min(i + 1, nx_);
  const Index j0 = std::max<Index>(j - 1, 0), j1 = std::min(j + 1, ny_);
  return Box{nodes_.points[static_cast<std::size_t>(j0 * (nx_ + 1) + i0)],
             nodes_.points[static_cast<std::size_t>(j1 * (nx_ + 1) + i1)]};
}

SupportGeometry FiniteElementHats::support_geometry(Index node) const {
  SupportGeometry g;
  g.box = support_box(node);
  if (element_ == FeElement::q1_quadrilateral) return g;
  // The six neighbours counter-clockwise (E, NE, N, W, SW, S, with the diagonals from lower left
  // to upper right); the triangle between two consecutive ones exists iff both do. On the
  // boundary the missing ones form one run: start after it and close the ring at the node.
  const Index i = node % (nx_ + 1), j = node / (nx_ + 1);
  constexpr int di[6] = {1, 1, 0, -1, -1, 0}, dj[6] = {0, 1, 1, 0, -1, -1};
  bool exists[6];
  int missing = -1;
  for (int k = 0; k < 6; ++k) {
    const Index a = i + di[k], b = j + dj[k];
    exists[k] = a >= 0 && a <= nx_ && b >= 0 && b <= ny_;
    if (!exists[k]) missing = k;
  }
  g.shape = SupportGeometry::Shape::polygon;
  const auto vertex = [&](int k) { return nodes_.points[static_cast<std::size_t>((j + dj[k]) * (nx_ + 1) + i + di[k])]; };
  if (missing < 0) {
    for (int k = 0; k < 6; ++k) g.polygon.push_back(vertex(k));
    return g;
  }
  g.polygon.push_back(nodes_.points[static_cast<std::size_t>(node)]);
  for (int step = 1; step <= 6; ++step) {
    const int k = (missing + step) % 6;
    if (exists[k]) g.polygon.push_back(vertex(k));
  }
  return g;
}

std::span<const Index> FiniteElementHats::element_vertices(Index e) const {
  return {connectivity_.data() + e * vertices_per_element_, static_cast<std::size_t>(vertices_per_element_)};
}

Box FiniteElementHats::element_box(Index e) const {
  const Index cell = element_ == FeElement::p1_triangle ? e / 2 : e;
  const Index v0 = (cell / nx_) * (nx_ + 1) + cell % nx_;
  return Box{nodes_.points[static_cast<std::size_t>(v0)], nodes_.points[static_cast<std::size_t>(v0 + nx_ + 2)]};
}

Index FiniteElementHats::locate(const Vec2& x) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!box_.contains(x))
    throw PartitionOfUnityError("FE hats: the point lies outside the meshed box", x, 0, 1, nan, nan);
  const Index i = std::clamp<Index>(static_cast<Index>(std::floor((x.x() - box_.lo.x()) / hx_)), 0, nx_ - 1);
  const Index j = std::clamp<Index>(static_cast<Index>(std::floor((x.y() - box_.lo.y()) / hy_)), 0, ny_ - 1);
  const Index cell = j * nx_ + i;
  if (element_ == FeElement::q1_quadrilateral) return cell;
  const Vec2& lo = nodes_.points[static_cast<std::size_t>(j * (nx_ + 1) + i)];
  const double xi = (x.x() - lo.x()) / hx_, eta = (x.y() - lo.y()) / hy_;
  return 2 * cell + (xi >= eta ? 0 : 1);
}

void FiniteElementHats::evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  const Index e = locate(x);
  const auto v = element_vertices(e);
  const Index n = static_cast<Index>(v.size());
  out.nodes.assign(v.begin(), v.end());
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(n);
  out.gradients.resize(grad ? n : 0, 2);
  out.hessians.resize(hess ? n : 0, 3);
  if (hess) out.hessians.setZero();
  // Local coordinates in the cell, (ξ, η) ∈ [0, 1]² (Fries & Matthies 2004, §4.1: Φᵀ = pᵀ P⁻¹,
  // written out for the reference elements).
  const Vec2& lo = nodes_.points[static_cast<std::size_t>(v[0])];
  const double xi = (x.x() - lo.x()) / hx_, eta = (x.y() - lo.y()) / hy_;
  const double ax = 1.0 / hx_, ay = 1.0 / hy_;
  if (element_ == FeElement::q1_quadrilateral) {
    out.values << (1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta;
    if (grad) {
      out.gradients << -(1 - eta) * ax, -(1 - xi) * ay,  //
          (1 - eta) * ax, -xi * ay,                      //
          eta * ax, xi * ay,                             //
          -eta * ax, (1 - xi) * ay;
    }
    if (hess) {
      const double c = ax * ay;
      out.hessians.col(1) << c, -c, c, -c;
    }
    return;
  }
  if (e % 2 == 0) {  // vertices (0,0), (1,0), (1,1)
    out.values << 1 - xi, xi - eta, eta;
    if (grad) out.gradients << -ax, 0.0, ax, -ay, 0.0, ay;
  } else {  // vertices (0,0), (1,1), (0,1)
    out.values << 1 - eta, xi, eta - xi;
    if (grad) out.gradients << 0.0, -ay, ax, 0.0, -ax, ay;
  }
}

}  // namespace pum
