#include "io/parse_sections.hpp"

#include <algorithm>
#include <cmath>

#include "io/parse_helpers.hpp"

namespace pum::parse {

namespace {

constexpr Named<CrackTipRule> crack_tip_rules[] = {{"polar", CrackTipRule::almost_polar},
                                                   {"graded", CrackTipRule::graded}};

}  // namespace

IntegrationOptions parse_integration(const json& value, const PuSpec& pu, const NodesSpec& nodes, const Domain& domain,
                                     const EnrichmentSectionSpec& enrichment,
                                     const std::vector<AnalyticFieldParams>& exact) {
  const Box box = domain.bounding_box();
  const Section s(value, "integration");
  s.check_keys({{"scheme", {}}, {"cells", {}}, {"degree", {}}, {"boundary_degree", {}}, {"singular_points", {}},
                {"singular_levels", {}}, {"crack_tip_rule", {}}, {"crack_min_fraction", {}}, {"crack_tip_points", {}},
                {"crack_near_tip_distance", {}}, {"subdivision", {}}});
  Index node_count = 0;
  if (nodes.kind == NodesKind::halton) node_count = nodes.count + 4 * nodes.boundary_per_edge;
  const EnrichmentNeeds needs = enrichment_needs(enrichment);
  IntegrationOptions o = default_integration(pu, node_intervals(nodes, box, node_count), needs.integration, box);
  if (nodes.kind == NodesKind::csv) o.cells_x = o.cells_y = 0;  // the runner sizes these
  // The derived default obeys the limits of the explicit key, so the echo is a valid input.
  if (!s.get("cells") && (o.cells_x > max_cells_per_direction || o.cells_y > max_cells_per_direction ||
                          o.cells_x * o.cells_y > max_cells))
    throw InputError(s.path("cells"), "the default [" + std::to_string(o.cells_x) + ", " + std::to_string(o.cells_y) +
                                          "], one cell per node interval of a box " + format_number(box.width()) +
                                          " × " + format_number(box.height()) + ", exceeds the limits of the key (" +
                                          integer_range(1, max_cells_per_direction) + " each, at most " +
                                          std::to_string(max_cells) + " in all): give integration.cells");
  o.scheme = s.kind("scheme", integration_schemes, o.scheme);
  if (o.scheme == IntegrationScheme::stabilized_nodal && pu.kind != PuKind::sibson && pu.kind != PuKind::laplace)
    throw InputError(s.path("scheme"),
                     "\"nodal\" (stabilized conforming nodal integration on Voronoi cells) needs a natural-neighbour "
                     "PU (sibson, laplace); pu.kind is \"" + std::string(name_in(pu_kinds, pu.kind)) + "\": use \"cells\"");
  if (const json* v = s.get("cells")) {
    const auto cells = read_index_pair(*v, s.path("cells"), "[cx, cy]", 1, max_cells_per_direction);
    if (cells[0] * cells[1] > max_cells)
      throw InputError(s.path("cells"), "expected at most " + std::to_string(max_cells) +
                                            " cells in all" + got(*v));
    o.cells_x = cells[0];
    o.cells_y = cells[1];
  }
  // Each cell split into k × k: the circles of meshfree supports cut every cell, and the rational
  // shape functions' kinks then cap the rate (MLS n = 2: docs/results.md). Applied here, so the
  // echo's cells are the cells used (and the echo has no subdivision). Without either key the
  // default is derived (default_cell_subdivision: order + 1 for MLS n ≥ 2 with a cut-off crack_tip entry,
  // 2 for Shepard and MLS with plane waves, 2 or 3 for Shepard, Sibson and Laplace with polynomial
  // enrichment of degree ≥ 2)
  // and obeys the same limits.
  const json* given = s.get("subdivision");
  const Index k = given ? read_index(*given, s.path("subdivision"), 1, 16)
                  : s.get("cells") || o.cells_x == 0 ? 1
                                                     : default_cell_subdivision(pu, needs);
  if (given && o.cells_x == 0)
    throw InputError(s.path("subdivision"), "needs the cells it splits: give integration.cells with csv nodes");
  if (k > 1) {
    if (o.cells_x * k > max_cells_per_direction || o.cells_y * k > max_cells_per_direction ||
        o.cells_x * o.cells_y * k * k > max_cells)
      throw InputError(s.path("subdivision"),
                       "[" + std::to_string(o.cells_x) + ", " + std::to_string(o.cells_y) + "] cells split " +
                           std::to_string(k) + " × " + std::to_string(k) +
                           (given ? ""
                            : needs.crack_cutoff && pu.kind == PuKind::mls && pu.order >= 2
                                ? " (the default for MLS order " + std::to_string(pu.order) + " with a cut-off crack tip)"
                            : polynomial_cell_subdivision(pu, needs) == k
                                ? " (the default for polynomial enrichment of degree " +
                                      std::to_string(needs.polynomial_degree) + " on this PU)"
                                : " (the default for a meshfree PU with plane waves)") +
                           " exceed the limits of integration.cells (" + integer_range(1, max_cells_per_direction) +
                           " each, at most " + std::to_string(max_cells) + " in all)" +
                           (given ? "" : ": give integration.subdivision or integration.cells"));
    o.cells_x *= k;
    o.cells_y *= k;
    // The degree stays the one sized for the unsplit cells, also for waves: with the degree of
    // the split cells (fewer points per wavelength) Shepard × 16 waves on the cylinder field stalls
    // at 2.4e-5, 4.8e-5 on 9², 17² nodes instead of 1.9e-6, 1.4e-6 (docs/results-helmholtz.md).
  }
  // A steep exact field exp(−a r²) (the source f = −Δu and the error norms are integrated on
  // the same rule): the default rule must put a Gauss point at least every σ = 1/√(2a) along each
  // direction, or the rule sees a source of nonzero mean where ∫f ≈ 0 and the result can be worse
  // than u_h = 0. Measured: MLS 1 on 11 × 11 nodes, a = 1000 (σ = 0.022, 3 points per 0.1 cell):
  // energy error 1.11, L2 4.5; with 6 points (degree 10) 0.873, L2 0.647, as with the cells split
  // 8 × 8 (0.873, 0.647): converged. Raised to ⌈H/σ⌉ points (H the larger cell side), past
  // degree 30 by splitting the cells; fields that the default rule resolves keep it.
  if (o.cells_x > 0 && !s.get("degree")) {
    for (const AnalyticFieldParams& part : exact) {
      if (part.kind != AnalyticFieldKind::exponential || !(part.a > 0.0)) continue;
      const double sigma = 1.0 / std::sqrt(2.0 * part.a);
      const auto needed = [&] {
        const double h = std::max(box.width() / double(o.cells_x), box.height() / double(o.cells_y));
        return static_cast<Index>(std::ceil(std::min(h / sigma, 1e6)));
      };
      constexpr Index max_points = 16;  // degree 30
      if (needed() > max_points && !s.get("cells") && !given) {
        const Index split = (needed() + max_points - 1) / max_points;
        // Bounded like a rule a user would write for it: 10⁷ points (a 1000² grid of MLS 1 has 9·10⁶).
        constexpr double max_points_total = 1e7;
        if (double(o.cells_x) * double(o.cells_y) * double(split * split) * double(max_points * max_points) >
            max_points_total)
          throw InputError(s.path("cells"), "the steep exact field (exponential, a = " + format_number(part.a) +
                                                ", width " + format_number(sigma) + ") needs cells of size " +
                                                format_number(max_points * sigma) + " or less with degree 30, " +
                                                "more than 10^7 points here; unresolved, the source's rule gives " +
                                                "a result worse than u_h = 0: refine nodes.n, or give integration.cells " +
                                                "and integration.degree");
        o.cells_x *= split;
        o.cells_y *= split;
      }
      const Index points = std::min(needed(), max_points);
      o.degree = std::max(o.degree, std::min(30, static_cast<int>(2 * points - 1)));  // 16 points at 30
    }
  }
  if (const json* v = s.get("degree")) o.degree = read_int(*v, s.path("degree"), 1, 30);
  o.boundary_degree = o.degree;
  if (const json* v = s.get("boundary_degree"))
    o.boundary_degree = read_int(*v, s.path("boundary_degree"), 1, 30);
  // Graded cells towards the points where the solution or an enrichment function is singular
  // (their gradients are unbounded there): the corners of corner functions and of the exact field.
  if (const json* v = s.get("singular_points")) {
    if (!v->is_array())
      throw InputError(s.path("singular_points"), "expected a list of points [x, y], \"reentrant\" or \"vertex:K\"" + got(*v));
    for (size_t k = 0; k < v->size(); ++k) {
      Vec2 x;
      read_domain_point((*v)[k], s.path("singular_points") + "." + std::to_string(k), domain, x);
      o.singular_points.push_back(x);
    }
  } else {
    o.singular_points = needs.integration.singular_points;
    for (const AnalyticFieldParams& part : exact)
      if (part.kind == AnalyticFieldKind::corner_singular) o.singular_points.push_back(part.corner);
    std::sort(o.singular_points.begin(), o.singular_points.end(),
              [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    o.singular_points.erase(std::unique(o.singular_points.begin(), o.singular_points.end()), o.singular_points.end());
  }
  // Default depth: innermost cells of size ≈ h² (h the cell size relative to the box), enough
  // for r^{2λ−2} integrands with λ ≥ 1/2 (measured on the L-shape, docs/results-enrichment.md).
  if (!o.singular_points.empty() && o.cells_x > 0) {
    const double cells = static_cast<double>(std::max(o.cells_x, o.cells_y));
    o.singular_levels = std::clamp(static_cast<int>(std::ceil(std::log2(cells))), 2, 12);
  }
  if (const json* v = s.get("singular_levels")) o.singular_levels = read_int(*v, s.path("singular_levels"), 0, 30);
  o.crack_tip_rule = s.kind("crack_tip_rule", crack_tip_rules, o.crack_tip_rule);
  if (const json* v = s.get("crack_min_fraction"))
    o.crack_min_fraction = read_number(*v, s.path("crack_min_fraction"), "in [0, 1e-3]",
                                       [](double f) { return f >= 0.0 && f <= 1e-3; });
  if (const json* v = s.get("crack_tip_points")) {
    const auto points = read_index_pair(*v, s.path("crack_tip_points"), "[radial, angular]", 1, 64);
    o.crack_tip_radial_points = static_cast<int>(points[0]);
    o.crack_tip_angular_points = static_cast<int>(points[1]);
  }
  if (const json* v = s.get("crack_near_tip_distance"))
    o.crack_near_tip_distance = read_number(*v, s.path("crack_near_tip_distance"), "in [0, 100]",
                                            [](double f) { return f >= 0.0 && f <= 100.0; });
  return o;
}

json integration_json(const IntegrationOptions& spec) {
  json integration;
  if (spec.cells_x > 0 && spec.cells_y > 0) integration["cells"] = json::array({spec.cells_x, spec.cells_y});
  integration["scheme"] = name_in(integration_schemes, spec.scheme);
  integration["degree"] = spec.degree;
  integration["boundary_degree"] = spec.boundary_degree;
  if (!spec.singular_points.empty()) {
    integration["singular_points"] = ring_json(spec.singular_points);
    integration["singular_levels"] = spec.singular_levels;
  }
  // Only when changed: they matter only with cracks, and the echo of other problems stays as it was.
  const IntegrationOptions defaults;
  if (spec.crack_tip_rule != defaults.crack_tip_rule) integration["crack_tip_rule"] = name_in(crack_tip_rules, spec.crack_tip_rule);
  if (spec.crack_min_fraction != defaults.crack_min_fraction) integration["crack_min_fraction"] = spec.crack_min_fraction;
  if (spec.crack_tip_radial_points > 0 && spec.crack_tip_angular_points > 0)
    integration["crack_tip_points"] = json::array({spec.crack_tip_radial_points, spec.crack_tip_angular_points});
  if (spec.crack_near_tip_distance != defaults.crack_near_tip_distance)
    integration["crack_near_tip_distance"] = spec.crack_near_tip_distance;
  return integration;
}

}  // namespace pum::parse
