#include "io/problem_spec.hpp"

#include <algorithm>
#include <cmath>

namespace pum {

bool is_interpolating(PuKind kind) {
  return kind == PuKind::fe_hats || kind == PuKind::sibson || kind == PuKind::laplace;
}

double default_dilatation_factor(PuKind kind, int order) {
  if (kind == PuKind::shepard) return 1.5;
  if (kind != PuKind::mls) return 0.0;
  // A support must contain enough nodes for the (order+1)(order+2)/2-term basis with margin, so
  // that the moment matrix stays well conditioned on perturbed and boundary-adjacent points.
  switch (order) {
    case 0: return 1.5;
    case 1: return 2.0;
    case 2: return 2.8;
    default: return 3.6;
  }
}

std::array<Index, 2> node_intervals(const NodesSpec& nodes, const Box& box, Index node_count) {
  if (nodes.kind == NodesKind::grid || nodes.kind == NodesKind::perturbed)
    return {nodes.n[0] - 1, nodes.n[1] - 1};
  // Scattered nodes: the grid with the same node count and the box's aspect ratio.
  const double aspect = box.width() / box.height();
  const double count = static_cast<double>(std::max<Index>(node_count, 1));
  const auto intervals = [](double per_direction) {
    return std::max<Index>(1, static_cast<Index>(std::lround(per_direction)) - 1);
  };
  return {intervals(std::sqrt(count * aspect)), intervals(std::sqrt(count / aspect))};
}

IntegrationOptions default_integration(const PuSpec& pu, const std::array<Index, 2>& intervals) {
  IntegrationOptions options;
  options.cells_x = std::max<Index>(1, intervals[0]);
  options.cells_y = std::max<Index>(1, intervals[1]);
  switch (pu.kind) {
    case PuKind::shepard:
    case PuKind::mls:
      // Rational shape functions: no rule is exact, 2·order + 2 resolves the products ∇φ_i·∇φ_j
      // of the order-`order` polynomials they reproduce, with one extra degree per direction.
      options.degree = std::max(4, 2 * pu.order + 2);
      break;
    case PuKind::fe_hats:
      // Exact for the stiffness and for f·φ with smooth f to the scheme's order.
      options.degree = pu.element == FeElement::p1_triangle ? 2 : 3;
      break;
    case PuKind::sibson:
    case PuKind::laplace:
      options.degree = 4;
      break;
  }
  options.boundary_degree = options.degree;
  return options;
}

Box bounding_box(const DomainSpec& domain) {
  if (domain.kind == DomainKind::rectangle || domain.outer.empty()) return domain.box;
  Box box{domain.outer.front(), domain.outer.front()};
  for (const Vec2& p : domain.outer) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

namespace {
double ring_area(const std::vector<Vec2>& ring) {
  // Shoelace formula, orientation-independent.
  double twice = 0.0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}
}  // namespace

double domain_area(const DomainSpec& domain) {
  if (domain.kind == DomainKind::rectangle) return domain.box.width() * domain.box.height();
  double area = ring_area(domain.outer);
  for (const auto& hole : domain.holes) area -= ring_area(hole);
  return area;
}

}  // namespace pum
