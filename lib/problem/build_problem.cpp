#include "problem/build_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "core/timer.hpp"
#include "enrichment/crack_selection.hpp"
#include "enrichment/node_selection.hpp"
#include "physics/diffusion_forms.hpp"
#include "physics/elasticity_form.hpp"
#include "physics/helmholtz_form.hpp"
#include "geometry/gmsh_reader.hpp"
#include "geometry/mesh_generation.hpp"
#include "geometry/polygon.hpp"
#include "pu/fe_hats.hpp"
#include "pu/triangle_mesh_hats.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/natural_neighbour.hpp"
#include "pu/shepard.hpp"
#include "pu/support_criteria.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "quadrature/circle_quadrature.hpp"
#include "quadrature/crack_quadrature.hpp"
#include "quadrature/gauss_legendre.hpp"

namespace pum {

namespace {

NodeCloud make_nodes(const NodesSpec& n, const Box& box) {
  switch (n.kind) {
    case NodesKind::grid: return regular_grid(box, n.n[0], n.n[1]);
    case NodesKind::perturbed: return perturbed_grid(box, n.n[0], n.n[1], n.fraction, n.seed);
    case NodesKind::halton: return halton_points(box, n.count, n.boundary_per_edge);
    case NodesKind::csv: return read_nodes_csv(n.file);
  }
  throw InputError("nodes.kind", "unknown node kind");
}

/// Nodes outside a polygonal domain carry no information about it: drop them.
NodeCloud nodes_in_domain(NodeCloud nodes, const Domain& domain) {
  if (domain.is_rectangle()) return nodes;
  NodeCloud kept;
  for (const Vec2& x : nodes.points)
    if (domain.contains(x)) kept.points.push_back(x);
  return kept;
}

/// The constrained natural-neighbour PU (a non-convex domain or one with holes) needs every vertex
/// of the domain's rings as a node: a node within 1e-12 · (domain diameter) of a vertex is moved
/// onto it, the other vertices are appended (in ring order).
NodeCloud with_ring_vertices(NodeCloud nodes, const Domain& domain) {
  const Box box = domain.bounding_box();
  const double tolerance = 1e-12 * std::hypot(box.width(), box.height());
  for (const std::vector<Vec2>& ring : domain.rings())
    for (const Vec2& v : ring) {
      auto near = std::find_if(nodes.points.begin(), nodes.points.end(),
                               [&](const Vec2& x) { return (x - v).norm() <= tolerance; });
      if (near != nodes.points.end()) *near = v;
      else nodes.points.push_back(v);
    }
  return nodes;
}

/// pu.crack_constraints: every crack vertex must be a node of the constrained natural-neighbour
/// PU, and its triangles along a crack should be as regular as elsewhere, so the nodes within h/4
/// of a crack (h = √(|Ω|/N), the mean spacing) are replaced by points along it at spacing ≤ h
/// (its vertices included; each segment cut into ⌈length/h⌉ equal pieces).
NodeCloud with_crack_nodes(const NodeCloud& nodes, const std::vector<Crack>& cracks, const Domain& domain) {
  const double h = std::sqrt(domain.area() / double(std::max<Index>(nodes.size(), 1)));
  NodeCloud out;
  for (const Vec2& x : nodes.points)
    if (std::all_of(cracks.begin(), cracks.end(), [&](const Crack& c) { return c.distance(x) > 0.25 * h; }))
      out.points.push_back(x);
  for (const Crack& c : cracks) {
    const std::vector<Vec2>& p = c.points();
    out.points.push_back(p.front());
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const int m = std::max(1, static_cast<int>(std::ceil((p[k + 1] - p[k]).norm() / h - 1e-9)));
      for (int j = 1; j < m; ++j) out.points.push_back(p[k] + (p[k + 1] - p[k]) * (double(j) / double(m)));
      out.points.push_back(p[k + 1]);
    }
  }
  return out;
}

/// The mesh of an unstructured fe_hats PU, checked against the domain: a Gmsh file may mesh
/// another shape than the domain the boundary conditions refer to.
std::shared_ptr<const TriangleMeshHats> make_mesh_pu(const FeMeshSpec& spec, const Domain& domain) {
  if (spec.kind == FeMeshKind::generated) {
    std::ostringstream description;
    description << "generated, size=" << spec.generated.size;
    return std::make_shared<TriangleMeshHats>(generate_mesh(domain, spec.generated), description.str());
  }
  TriangleMesh mesh = read_gmsh_mesh(spec.file, "pu.mesh.file");
  const double area = mesh.total_area();
  if (!(std::abs(area - domain.area()) <= 1e-8 * domain.area()))
    throw InputError("pu.mesh.file", "the mesh in \"" + spec.file + "\" covers an area of " + std::to_string(area) +
                                         ", the domain has " + std::to_string(domain.area()) +
                                         ": mesh the domain of the problem file");
  const Box box = domain.bounding_box();
  const double tol = 1e-10 * std::hypot(box.width(), box.height());
  for (Index i = 0; i < mesh.node_count(); ++i) {
    const Vec2& x = mesh.node(i);
    bool near = domain.contains(x);
    for (const BoundarySegment& s : domain.segments())
      near = near || project_to_segment(x, s.a, s.b).distance <= tol;
    if (!near)
      throw InputError("pu.mesh.file", "node " + std::to_string(i) + " of \"" + spec.file + "\" at (" +
                                           std::to_string(x.x()) + ", " + std::to_string(x.y()) +
                                           ") lies outside the domain");
  }
  return std::make_shared<TriangleMeshHats>(std::move(mesh), spec.file);
}

/// The nodes with their support radii (pu.dilatation) for Shepard and MLS.
Supports make_supports(const PuSpec& pu, const Box& box, NodeCloud nodes, const std::array<Index, 2>& intervals) {
  Supports supports{std::move(nodes), {}, pu.support};
  if (pu.dilatation.kind == DilatationKind::spacing) {
    const double h = std::max(box.width() / double(intervals[0]), box.height() / double(intervals[1]));
    supports.radius = dilatation_from_spacing(supports.nodes, pu.dilatation.factor, h);
  } else {
    supports.radius = dilatation_from_neighbour(supports.nodes, pu.dilatation.factor, pu.dilatation.m);
  }
  return supports;
}

/// Shepard or MLS on `supports`, with the support criterion of `pu` against `cracks` when it has one
/// (the criterion is returned in `criterion`, else left alone).
std::shared_ptr<const WeightedPartitionOfUnity> make_weighted_pu(const PuSpec& pu, Supports supports,
                                                                 const std::vector<Crack>& cracks,
                                                                 std::shared_ptr<const CrackRayCriterion>* criterion) {
  std::shared_ptr<const CrackRayCriterion> c;
  if (pu.support_criterion && criterion) {
    c = make_support_criterion(*pu.support_criterion, cracks, supports);
    *criterion = c;
  }
  if (pu.kind == PuKind::shepard) return std::make_shared<Shepard>(std::move(supports), pu.weight, c);
  return std::make_shared<MovingLeastSquares>(std::move(supports), pu.weight, pu.order, MlsTolerances{}, c);
}

/// Sibson and Laplace on a non-convex domain, with holes, or with cracks as constraints
/// (pu.crack_constraints): the constrained variant (CNEM), whose triangulation needs the rings'
/// vertices (and the crack points) among the nodes.
bool constrained_natural_neighbours(const PuSpec& pu, const Domain& domain) {
  return (pu.kind == PuKind::sibson || pu.kind == PuKind::laplace) && (!domain.is_convex() || pu.crack_constraints);
}

/// `constraint_cracks`: the cracks that are constraints of a natural-neighbour PU (empty unless
/// pu.crack_constraints).
std::shared_ptr<const PartitionOfUnity> make_pu(const ProblemSpec& spec, const Domain& domain, NodeCloud nodes,
                                                const std::array<Index, 2>& intervals,
                                                const std::vector<Crack>& constraint_cracks) {
  const PuSpec& pu = spec.pu;
  const Box box = domain.bounding_box();
  if (pu.kind == PuKind::fe_hats) {
    if (!domain.is_rectangle() || spec.nodes.kind != NodesKind::grid)
      throw InputError("pu.kind", "fe_hats needs a rectangle domain and grid nodes (the mesh vertices)");
    return std::make_shared<FiniteElementHats>(box, spec.nodes.n[0] - 1, spec.nodes.n[1] - 1, pu.element);
  }
  if (pu.kind == PuKind::sibson || pu.kind == PuKind::laplace) {
    const NaturalNeighbourKind kind = pu.kind == PuKind::sibson ? NaturalNeighbourKind::sibson : NaturalNeighbourKind::laplace;
    if (!constrained_natural_neighbours(pu, domain)) return std::make_shared<NaturalNeighbour>(std::move(nodes), kind);
    if (domain.has_circles())
      throw InputError("pu.kind",
                       "natural-neighbour PUs on a domain with a circle hole: the slivers between the arc and its "
                       "polygon lie outside the constrained triangulation of the nodes; give the hole as a polygon "
                       "(domain.holes) or use Shepard, MLS or FE hats");
    std::vector<std::vector<Vec2>> polylines;
    for (const Crack& c : constraint_cracks) polylines.push_back(c.points());
    return std::make_shared<ConstrainedNaturalNeighbour>(std::move(nodes), kind, domain.rings(), polylines);
  }
  return make_weighted_pu(spec.pu, make_supports(spec.pu, box, std::move(nodes), intervals), {}, nullptr);
}

std::vector<Index> select_nodes(const PartitionOfUnity& pu, const NodeRegionSpec& where,
                                const std::vector<Crack>& cracks) {
  switch (where.kind) {
    case NodeRegionKind::all: {
      std::vector<Index> all(static_cast<std::size_t>(pu.node_count()));
      std::iota(all.begin(), all.end(), Index{0});
      return all;
    }
    case NodeRegionKind::circle: return nodes_inside_circle(pu, where.centre, where.radius);
    case NodeRegionKind::box: return nodes_inside_box(pu, where.box);
    case NodeRegionKind::near: {
      std::vector<Index> nodes = nodes_whose_support_contains(pu, where.point);
      const std::vector<Index> inside = nodes_inside_circle(pu, where.point, where.radius);
      nodes.insert(nodes.end(), inside.begin(), inside.end());
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      return nodes;
    }
    case NodeRegionKind::crack_cut: return nodes_cut_by_crack(pu, cracks.at(static_cast<std::size_t>(where.crack)));
    case NodeRegionKind::crack_tip: {
      const Vec2 tip = cracks.at(static_cast<std::size_t>(where.crack)).frame(where.tip).point;
      return nodes_near_tip(pu, tip, where.cutoff_outer > 0.0 ? where.cutoff_outer : where.radius);
    }
  }
  return {};
}

/// The cracks of a spec in its domain (validated by the parser already; a spec filled in from C++
/// gets the same CrackError, an InputError naming the crack).
std::vector<Crack> make_cracks(const ProblemSpec& spec, const Domain& domain) {
  std::vector<std::vector<Vec2>> polylines;
  for (const CrackSpec& c : spec.cracks) polylines.push_back(c.points);
  try {
    return place_cracks(polylines, domain);
  } catch (const CrackError& e) {
    throw InputError("cracks." + std::to_string(e.crack) + "." + e.path(), e.detail());
  }
}

/// The space: the PU alone, or the PU times the per-node bases of the enrichment section.
std::shared_ptr<ApproximationSpace> make_space(const ProblemSpec& spec, std::shared_ptr<const PartitionOfUnity> pu,
                                               const std::vector<Crack>& cracks, BuiltProblem& built) {
  if (spec.enrichment.functions.empty()) return std::make_shared<ApproximationSpace>(pu);
  std::vector<Enrichment> enrichments;
  for (std::size_t k = 0; k < spec.enrichment.functions.size(); ++k) {
    const EnrichmentSpec& e = spec.enrichment.functions[k];
    enrichments.push_back(e.functions);
    const std::string where = "enrichment.functions." + std::to_string(k) + ".where";
    const bool crack_region = e.where.kind == NodeRegionKind::crack_cut || e.where.kind == NodeRegionKind::crack_tip;
    if (crack_region && (e.where.crack < 0 || static_cast<std::size_t>(e.where.crack) >= cracks.size()))
      throw InputError("enrichment.functions." + std::to_string(k) + ".crack",
                       "expected a crack index 0.." + std::to_string(static_cast<int>(cracks.size()) - 1) + ", got " +
                           std::to_string(e.where.crack));
    try {
      enrichments.back().nodes = select_nodes(*pu, e.where, cracks);
    } catch (const PartitionOfUnityError& error) {
      // "near" evaluates the PU at the point: outside every support it is not a point of the problem.
      throw InputError(where + ".point", std::string("the PU cannot be evaluated there (") + error.what() + ")");
    }
  }
  // A node enriched at a tip of a crack does not get that crack's jump: the branch functions hold
  // the jump already (Fries & Matthies 2004, §6.4.4). With a cut-off only where χ = 1 on the whole
  // support: elsewhere χF holds only part of it.
  for (std::size_t k = 0; k < enrichments.size(); ++k) {
    const NodeRegionSpec& where = spec.enrichment.functions[k].where;
    if (where.kind != NodeRegionKind::crack_cut) continue;
    for (std::size_t t = 0; t < enrichments.size(); ++t) {
      const NodeRegionSpec& tip = spec.enrichment.functions[t].where;
      if (tip.kind != NodeRegionKind::crack_tip || tip.crack != where.crack) continue;
      const std::vector<Index> jump_free =
          tip.cutoff_outer > 0.0
              ? nodes_inside_disc(*pu, cracks.at(static_cast<std::size_t>(tip.crack)).frame(tip.tip).point, tip.cutoff_inner)
              : enrichments[t].nodes;
      std::erase_if(enrichments[k].nodes,
                    [&](Index i) { return std::binary_search(jump_free.begin(), jump_free.end(), i); });
    }
  }
  for (std::size_t k = 0; k < enrichments.size(); ++k)
    if (enrichments[k].nodes.empty())
      built.warnings.push_back("enrichment.functions." + std::to_string(k) +
                               (spec.enrichment.functions[k].where.kind == NodeRegionKind::crack_cut ||
                                        spec.enrichment.functions[k].where.kind == NodeRegionKind::crack_tip
                                    ? " (" + std::string(spec.enrichment.functions[k].functions.functions->kind()) +
                                          ") selects no node"
                                    : ".where selects no node") +
                               ": that enrichment has no effect");
  auto space = std::make_shared<ApproximationSpace>(
      pu, build_node_bases(pu->node_count(), enrichments, spec.enrichment.form, pu->consistency_order()));
  for (Index i = 0; i < space->node_count(); ++i) built.enriched_nodes += space->node_dof_count(i) > 1 ? 1 : 0;
  built.enrichment_degree = max_enrichment_degree(pu->node_count(), enrichments);
  return space;
}


std::string scientific(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

/// Cracks: the cells they cut are replaced by the pieces on each side, tip cells get the
/// almost-polar rule (quadrature/crack_quadrature.hpp), in the domain rule and in the error rule.
/// `shadows`: further lines to cut along that are not cracks (no tips, no faces): the visibility
/// criterion's shadow lines. `split_cells`: the smoothing cells of SCNI are split by the cracks
/// already (pu.crack_constraints: one cell per node copy), so only the error rule is cut.
void cut_rules_by_cracks(const IntegrationOptions& integration, BuiltProblem& built,
                         const std::vector<DiscontinuityLine>& shadows = {}, bool split_cells = false) {
  if (built.cracks.empty() && shadows.empty()) return;
  Discretisation& d = built.discretisation;
  if (!d.smoothing_cells.empty() && !split_cells)
    throw InputError("integration.scheme",
                     "cracks need integration cells they can cut: \"background_cells\" (stabilized_nodal "
                     "integrates on the nodes' Voronoi cells, which a crack does not split)");
  // The tips are those the enrichment was built for (place_cracks), not found a second time.
  std::vector<std::vector<Vec2>> cracks;
  std::vector<Vec2> tips;
  for (const Crack& c : built.cracks) {
    cracks.push_back(c.points());
    for (const CrackEnd end : c.tip_ends()) tips.push_back(c.frame(end).point);
  }
  for (const DiscontinuityLine& l : shadows) cracks.push_back({l[0], l[1]});
  CrackQuadratureOptions options;
  options.degree = integration.degree;
  options.tip_rule = integration.crack_tip_rule;
  options.min_piece_fraction = integration.crack_min_fraction;
  options.tip_radial_points = integration.crack_tip_radial_points;
  options.tip_angular_points = integration.crack_tip_angular_points;
  options.near_tip_distance = integration.crack_near_tip_distance;
  d.cells = cut_cells_by_cracks(std::move(d.cells), d.domain, cracks, tips, options, &built.crack_quadrature);
  options.degree = std::min(integration.degree + 2, 30);
  d.error_cells = cut_cells_by_cracks(std::move(d.error_cells), d.domain, cracks, tips, options);
  const CrackQuadratureReport& r = built.crack_quadrature;
  if (r.dropped_pieces + r.dropped_triangles > 0) {
    // Name only what was dropped: typically one sliver where a crack meets a cell edge or node.
    const auto count = [](Index n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
    std::string what;
    if (r.dropped_pieces > 0) what = count(r.dropped_pieces, "crack-cut piece");
    if (r.dropped_triangles > 0) what += (what.empty() ? "" : " and ") + count(r.dropped_triangles, "sub-triangle");
    built.warnings.push_back("integration: the crack cut dropped " + what + " smaller than " +
                             scientific(options.min_piece_fraction) + " of its cell (area " + scientific(r.dropped_area) +
                             " in all): a crack passes within rounding of a cell edge or node; integration.crack_min_fraction sets the threshold");
  }
}

/// The integration rules: the PU's own elements where it has a mesh, SCNI on its Voronoi cells
/// where asked, background cells otherwise; error norms on a rule two degrees higher. Returns
/// whether the rules are the PU's elements.
bool make_rules(const IntegrationOptions& integration, const PartitionOfUnity& pu, Discretisation& d,
                const std::vector<Crack>& pu_cracks) {
  d.cells = pu.element_quadrature(integration.degree);
  const bool elements = !d.cells.empty();
  if (elements) {
    // Element rules stop at degree 30 (pu/fe_quadrature.hpp); the oscillating enrichments'
    // default reaches it at large k·h.
    d.error_cells = pu.element_quadrature(std::min(integration.degree + 2, 30));
  } else {
    if (integration.scheme == IntegrationScheme::stabilized_nodal) {
      // Sub-cell smoothing: plain SCNI (one cell per node) leaves the H1 rate erratic on
      // perturbed nodes (≈ 0.5 fitted over 5..65 nodes per side), the sub-cells give ≈ 1.1.
      d.smoothing_cells = voronoi_smoothing_cells(pu, d.domain, gauss_points_for_degree(integration.boundary_degree),
                                                  integration.degree, /*subcells=*/true, pu_cracks);
    } else {
      d.cells = background_cell_quadrature(d.domain, integration);
      // Circle holes: the slivers between their circumscribed polygons and the arcs, so that the
      // rule integrates over Ω and not over the polygon's domain (the radial width is below 1e-2 of
      // the radius for N ≥ 23: 4 points across).
      append_circle_slivers(d.domain, gauss_points_for_degree(integration.degree), 4, d.cells);
    }
    IntegrationOptions finer = integration;
    finer.degree = std::min(finer.degree + 2, 30);  // the cell rules stop at 30 (a wave default reaches it)
    d.error_cells = background_cell_quadrature(d.domain, finer);
    if (integration.scheme != IntegrationScheme::stabilized_nodal)
      append_circle_slivers(d.domain, gauss_points_for_degree(finer.degree), 4, d.error_cells);
  }
  d.boundary_integration = integration;
  return elements;
}

/// pu.support_criterion (Fries & Matthies 2004, §6.4): the PU with the criterion against the cracks,
/// the rules (cut along the cracks and, for visibility, the shadow lines), and the support
/// enlargement of §6.4.1's last paragraph: wherever a point of the domain or error rule within reach
/// of a crack cannot be given the PU (too few visible nodes, a singular MLS moment matrix), the
/// radius of every node that the criterion would let see the point at the largest radius grows by
/// 1.25 (capped at max_enlargement × its own); then the rules are cut again and the points checked
/// again. Where no such node can grow any more, the PartitionOfUnityError of the point is thrown
/// with the enlargement in its message. built.support_criterion reports what was done.
std::shared_ptr<const PartitionOfUnity> build_intrinsic_pu(const PuSpec& spec, Supports supports,
                                                           const IntegrationOptions& integration, BuiltProblem& built) {
  constexpr double step = 1.25;
  Discretisation& d = built.discretisation;
  const std::vector<double> original = supports.radius;
  // What the criterion acts against: the cracks, and the edges at re-entrant corners.
  std::vector<Crack> obstacles = built.cracks;
  if (spec.domain_boundary)
    for (Crack& c : reentrant_corner_edges(d.domain)) obstacles.push_back(std::move(c));
  Supports widest = supports;
  double reach = 0.0;
  for (double& r : widest.radius) reach = std::max(reach, r *= spec.max_enlargement);
  const auto widest_criterion = make_support_criterion(*spec.support_criterion, obstacles, widest);

  std::shared_ptr<const CrackRayCriterion> criterion;
  std::shared_ptr<const WeightedPartitionOfUnity> pu = make_weighted_pu(spec, supports, obstacles, &criterion);
  make_rules(integration, *pu, d, {});
  const std::vector<QuadratureCell> cells = d.cells, error_cells = d.error_cells;
  const std::size_t warnings = built.warnings.size();
  SupportCriterionReport report;
  report.criterion = criterion->name();
  for (;; ++report.rounds) {
    d.cells = cells;
    d.error_cells = error_cells;
    built.warnings.resize(warnings);
    built.crack_quadrature = {};
    const std::vector<DiscontinuityLine> shadows = spec.cut_shadows ? criterion->shadow_segments() : std::vector<DiscontinuityLine>{};
    report.shadow_lines = static_cast<Index>(shadows.size());
    cut_rules_by_cracks(integration, built, shadows);

    std::vector<Vec2> failing;
    std::optional<PartitionOfUnityError> first;
    PuEvaluation e;
    for (const std::vector<QuadratureCell>* rule : {&d.cells, &d.error_cells})
      for (const QuadratureCell& cell : *rule)
        for (const QuadraturePoint& q : cell.points) {
          bool near = false;
          for (const Crack& c : obstacles) near = near || c.distance(q.x) < reach;
          if (!near) continue;
          try {
            pu->evaluate(q.x, Derivatives::values, e);
          } catch (const PartitionOfUnityError& error) {
            failing.push_back(q.x);
            if (!first) first = error;
          }
        }
    if (report.rounds == 0) report.failing_points = static_cast<Index>(failing.size());
    if (failing.empty()) break;

    std::vector<bool> grown(static_cast<std::size_t>(supports.size()), false);
    bool grew = false;
    for (const Vec2& x : failing)
      for (Index i = 0; i < supports.size(); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        if (grown[k] || !(supports.radius[k] < widest.radius[k])) continue;
        const Vec2& node = supports.nodes.points[k];
        if (!((x - node).norm() < widest.radius[k])) continue;
        NodeDistance nd;
        if (widest_criterion->distance(i, node, x, Derivatives::values, nd) == DistanceStatus::invisible) continue;
        supports.radius[k] = std::min(supports.radius[k] * step, widest.radius[k]);
        grown[k] = grew = true;
      }
    if (!grew)
      throw PartitionOfUnityError(
          "support enlargement (pu.support_criterion.max_enlargement " + scientific(spec.max_enlargement) +
              ") cannot help: every node the " + criterion->name() + " criterion lets see the point has reached " +
              scientific(spec.max_enlargement) + " × its radius (" + std::to_string(failing.size()) +
              " points fail; raise pu.dilatation.factor or max_enlargement). First failure: " + first->what(),
          first->point, first->neighbours, first->order, first->rcond, first->consistency_residual);
    pu = make_weighted_pu(spec, supports, obstacles, &criterion);
  }
  for (Index i = 0; i < supports.size(); ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (!(supports.radius[k] > original[k])) continue;
    const double factor = supports.radius[k] / original[k];
    report.enlarged.push_back({i, factor});
    report.max_factor = std::max(report.max_factor, factor);
  }
  built.support_criterion = report;
  return pu;
}

}  // namespace

BuiltProblem build_problem(const ProblemSpec& spec, ReusableParts* reuse) {
  Stopwatch watch;
  BuiltProblem built;
  Discretisation& d = built.discretisation;
  d.domain = make_domain(spec.domain);
  const Box box = d.domain.bounding_box();
  if (spec.pu.support_criterion || spec.pu.crack_constraints) reuse = nullptr;  // that PU depends on the cracks
  built.cracks = make_cracks(spec, d.domain);
  // The cracks that are constraints of the natural-neighbour PU (its smoothing cells need them).
  const std::vector<Crack> pu_cracks = spec.pu.crack_constraints ? built.cracks : std::vector<Crack>{};
  const bool reusing = reuse && reuse->pu;
  // An unstructured mesh brings its nodes: the PU first, then the sizes from its node count.
  std::shared_ptr<const PartitionOfUnity> pu;
  NodeCloud nodes;
  std::vector<Vec2> boundary_nodes;
  if (reusing) {
    pu = reuse->pu;
    built.nodes = reuse->nodes;
  } else if (has_unstructured_mesh(spec.pu)) {
    const auto mesh_pu = make_mesh_pu(spec.pu.mesh, d.domain);
    for (const auto& e : mesh_pu->mesh().boundary_edges()) boundary_nodes.push_back(mesh_pu->node(e[0]));
    pu = mesh_pu;
    built.nodes = pu->node_count();
  } else {
    nodes = nodes_in_domain(make_nodes(spec.nodes, box), d.domain);
    if (!pu_cracks.empty()) nodes = with_crack_nodes(nodes, pu_cracks, d.domain);
    if (constrained_natural_neighbours(spec.pu, d.domain)) nodes = with_ring_vertices(std::move(nodes), d.domain);
    built.nodes = nodes.size();
  }
  const std::array<Index, 2> intervals = node_intervals(sizing_nodes(spec.nodes, spec.pu, box), box, built.nodes);
  IntegrationOptions integration = reusing ? reuse->integration : spec.integration;
  if (reusing && integration.singular_points != spec.integration.singular_points) {
    // The tips moved: the boundary rules grade towards the new ones, and so do background cells.
    integration.singular_points = spec.integration.singular_points;
    reuse->integration.singular_points = integration.singular_points;
    if (!reuse->element_rules) {
      make_rules(integration, *pu, d, {});
      reuse->cells = d.cells;
      reuse->error_cells = d.error_cells;
      reuse->kept = KeptCells{};
    }
  }
  if (!reusing) {
    // Left 0: csv nodes or a Gmsh mesh (the count is known only now) or a spec filled in from C++.
    if (integration.cells_x == 0 || integration.degree == 0) {
      const IntegrationOptions d =
          default_integration(spec.pu, intervals, enrichment_needs(spec.enrichment).integration, built.discretisation.domain.bounding_box());
      // With the default split of meshfree cells near cracks (default_cell_subdivision; csv nodes
      // size the cells from their count: √count per direction, far inside the limits of the key).
      const Index k = default_cell_subdivision(spec.pu, enrichment_needs(spec.enrichment));
      if (integration.cells_x == 0) integration.cells_x = k * d.cells_x, integration.cells_y = k * d.cells_y;
      if (integration.degree == 0) integration.degree = d.degree;
      if (integration.boundary_degree == 0) integration.boundary_degree = d.boundary_degree;
    }
    // The hats' traces kink at the boundary nodes: the boundary rules cut there.
    integration.boundary_breakpoints = std::move(boundary_nodes);
  }
  if (reuse && !reusing) {
    if (!pu) pu = make_pu(spec, d.domain, std::move(nodes), intervals, pu_cracks);
    const bool elements = make_rules(integration, *pu, d, pu_cracks);
    *reuse = ReusableParts{pu, built.nodes, integration, d.cells, d.error_cells, elements, watch.seconds()};
  }
  // An edge crack's mouth: the jump functions (and the intrinsic ones of a support criterion) are
  // discontinuous there, so the boundary rules cut there too (data and Nitsche terms on the sides
  // the crack meets).
  for (const Crack& c : built.cracks)
    for (const CrackEnd end : {CrackEnd::start, CrackEnd::end})
      if (!c.is_tip(end)) integration.boundary_breakpoints.push_back(c.frame(end).point);
  if (!pu && spec.pu.support_criterion) {
    // The cracks in the PU itself: its rules, cut along the cracks (and shadow lines), and its
    // supports enlarged where needed, before the space is built on it.
    pu = build_intrinsic_pu(spec.pu, make_supports(spec.pu, box, std::move(nodes), intervals), integration, built);
    d.space = make_space(spec, pu, built.cracks, built);
  } else {
    if (!pu) pu = make_pu(spec, d.domain, std::move(nodes), intervals, pu_cracks);
    d.space = make_space(spec, pu, built.cracks, built);
    if (reuse) {
      d.cells = reuse->cells;
      d.error_cells = reuse->error_cells;
      d.boundary_integration = integration;
    } else {
      make_rules(integration, *pu, d, pu_cracks);
    }
    cut_rules_by_cracks(integration, built, {}, !pu_cracks.empty());
    if (reuse && d.smoothing_cells.empty()) {
      reuse->kept.uncut = &reuse->cells;
      reuse->kept.origin = uncut_origin(d.cells, reuse->cells);
      d.kept_cells = &reuse->kept;
    }
  }
  if (const auto& o = spec.enrichment.dependencies.orthonormalise; o && !d.space->is_plain_pu()) {
    OrthonormalisationReport report;
    d.space = orthonormalise_node_bases(*d.space, d.domain_rule(), *o, &report);
    built.orthonormalisation = report;
  }
  if (const double k = enrichment_needs(spec.enrichment).integration.wave_number; k > 0.0) {
    // Where the degree cap (or a degree given in the file) leaves the waves under-resolved, the
    // quadrature error of the wave products can dominate: say so with the number.
    const Box box = d.domain.bounding_box();
    const double h = std::max(box.width() / double(integration.cells_x), box.height() / double(integration.cells_y));
    const int pu_points = (default_integration(spec.pu, intervals).degree + 1) / 2;
    const double per_wavelength = (double((integration.degree + 1) / 2) - pu_points) * 2.0 * std::numbers::pi / (k * h);
    if (per_wavelength < integration_points_per_wavelength)
      built.warnings.push_back("integration: " + std::to_string(per_wavelength).substr(0, 4) +
                               " Gauss points per wavelength of the plane waves (k·h_cell = " +
                               std::to_string(k * h).substr(0, 5) + ", degree " + std::to_string(integration.degree) +
                               "), below " + std::to_string(int(integration_points_per_wavelength)) +
                               ": the quadrature error may show; refine the PU (fe_hats integrate on their elements) or raise integration.cells");
  }
  if (spec.pu.kind == PuKind::mls && spec.pu.order >= 2 && integration.scheme == IntegrationScheme::background_cells &&
      std::min(intervals[0], intervals[1]) >= mls_unsplit_cells_warning && integration.cells_x <= intervals[0] &&
      integration.cells_y <= intervals[1]) {
    // One cell per node interval: the support circles' kinks inside the cells cap the MLS n ≥ 2
    // rate from about 65² nodes on (L2 2.5e-6 against 1.1e-6 with 3 × 3 sub-cells at 65², rate
    // 1.5 at 257²; docs/results.md, "MLS n = 2: subdivided cells"). Not the default, because it
    // costs k² in every quadrature stage and is the slower choice for errors above ~3e-7.
    built.warnings.push_back("integration: MLS order " + std::to_string(spec.pu.order) + " on " +
                             std::to_string(integration.cells_x) + " × " + std::to_string(integration.cells_y) +
                             " cells (one per node interval): the quadrature error of the support kinks caps the L2 "
                             "rate near 1.5 on grids this fine; integration.subdivision 3 restores it at about 8× "
                             "the quadrature cost (docs/results.md)");
  }
  built.setup_seconds = watch.seconds();
  return built;
}

namespace {

/// The boundary conditions' segments: later entries override earlier ones on shared segments.
std::vector<std::vector<Index>> condition_segments(const ProblemSpec& spec, const Domain& domain) {
  std::vector<std::vector<Index>> segments;
  for (std::size_t k = 0; k < spec.boundary.size(); ++k) {
    // Crack faces ("crack:K") are not segments of ∂Ω: Neumann data on them are integrated on points
    // of both faces (crack_face_points), traction-free needs nothing.
    if (is_crack_part(spec.boundary[k].part)) {
      segments.emplace_back();
      continue;
    }
    const auto own = domain.boundary_part(spec.boundary[k].part, "boundary." + std::to_string(k) + ".part");
    for (auto& earlier : segments)
      std::erase_if(earlier, [&](Index s) { return std::find(own.begin(), own.end(), s) != own.end(); });
    segments.push_back(own);
  }
  return segments;
}

/// The exact field of scalar part p (a zero field where the spec gives fewer parts).
AnalyticFieldParams exact_part(const ProblemSpec& spec, std::size_t p) {
  return p < spec.exact.size() ? spec.exact[p] : zero_field();
}

/// A real datum as a function of (x, n); `from_exact` gives the datum of kind exact.
PointData<double> real_datum(const ScalarData& datum, PointData<double> from_exact) {
  switch (datum.kind) {
    case DataKind::constant: {
      const double v = datum.value;
      return [v](const Vec2&, const Vec2&) { return v; };
    }
    case DataKind::expression: {
      const auto e = datum.expression;
      return [e](const Vec2& x, const Vec2&) { return (*e)(x); };
    }
    case DataKind::exact: break;
  }
  return from_exact;
}

/// What a datum of kind exact is for field u (one scalar part): the source −Δu (+ c·u, added by
/// the complex case), the Dirichlet value u, the Neumann flux ∇u·n.
enum class Role { source, dirichlet, neumann, impedance };
PointData<double> exact_datum(const AnalyticFieldParams& u, Role role) {
  switch (role) {
    case Role::source: return [u](const Vec2& x, const Vec2&) { return -evaluate(u, x).laplacian(); };
    case Role::dirichlet: return [u](const Vec2& x, const Vec2&) { return evaluate(u, x).value; };
    case Role::neumann:
    case Role::impedance: break;  // the real part of g = ∇u·n − i·k·u; complex_datum adds −i·k·u
  }
  return [u](const Vec2& x, const Vec2& n) { return evaluate(u, x).gradient.dot(n); };
}

Role role_of(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::dirichlet: return Role::dirichlet;
    case BoundaryKind::neumann: return Role::neumann;
    case BoundaryKind::impedance: break;
  }
  return Role::impedance;
}

PipelineOptions pipeline_options(const ProblemSpec& spec) {
  PipelineOptions o;
  o.essential = spec.essential;
  o.solver = spec.solver;
  o.condition = spec.output.condition;
  o.dependencies = spec.enrichment.dependencies;
  // One exact field per scalar part (components, or re and im of a complex field), zero where the
  // spec gives fewer.
  if (!spec.exact.empty()) {
    const std::size_t parts = is_complex(spec.pde.kind)                ? 2
                              : spec.pde.kind == PdeKind::elasticity ? 2
                                                                     : static_cast<std::size_t>(spec.pde.components);
    for (std::size_t p = 0; p < parts; ++p) o.exact.push_back(exact_part(spec, p));
  }
  return o;
}

/// The points of a Neumann integral on both faces of `crack`: each segment cut where it crosses
/// the lines of the background grid (the PU's kinks for FE hats on their grid, and where cells
/// change), each part with the boundary Gauss rule in boundary_subdivisions pieces; every point
/// twice, 1e-9 of a cell off the crack on either side, with that side's outward normal (towards
/// the crack), so that the jump and the branch functions take that face's values. On an unstructured
/// mesh the background grid is unrelated to the elements: a part then spans many elements whose
/// kinks its rule does not see (docs/results-fracture.md, "Loaded crack faces": set
/// integration.cells so that the grid is as fine as the elements along the crack).
std::vector<BoundaryQuadraturePoint> crack_face_points(const Crack& crack, const Domain& domain,
                                                       const IntegrationOptions& o) {
  const Box box = domain.bounding_box();
  const double wx = box.width() / double(std::max<Index>(o.cells_x, 1)), wy = box.height() / double(std::max<Index>(o.cells_y, 1));
  const int degree = o.boundary_degree > 0 ? o.boundary_degree : o.degree;
  const GaussRule1D rule = gauss_legendre((degree + 2) / 2);
  const double offset = 1e-9 * std::min(wx, wy);
  std::vector<BoundaryQuadraturePoint> out;
  for (std::size_t k = 0; k + 1 < crack.points().size(); ++k) {
    const Vec2 a = crack.points()[k], b = crack.points()[k + 1], d = b - a;
    std::vector<double> cuts{0.0, 1.0};
    for (int axis = 0; axis < 2; ++axis) {
      if (d[axis] == 0.0) continue;
      const double w = axis == 0 ? wx : wy, lo = box.lo[axis];
      const double t0 = std::min(a[axis], b[axis]), t1 = std::max(a[axis], b[axis]);
      for (double line = lo + std::ceil((t0 - lo) / w) * w; line < t1; line += w) {
        const double t = (line - a[axis]) / d[axis];
        if (t > 0.0 && t < 1.0) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    const Vec2 n = Vec2(-d.y(), d.x()).normalized();
    const Index pieces = std::max<Index>(o.boundary_subdivisions, 1);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
      for (Index p = 0; p < pieces; ++p) {
        const double s0 = cuts[c] + (cuts[c + 1] - cuts[c]) * double(p) / double(pieces);
        const double s1 = cuts[c] + (cuts[c + 1] - cuts[c]) * double(p + 1) / double(pieces);
        const double length = (s1 - s0) * d.norm();
        if (!(length > 0.0)) continue;
        // The piece at a tip: s − s_tip = (s1 − s0)·u², so that the branch functions' traces
        // r^{k−1/2} become polynomials in u (a plain Gauss rule would integrate √r to O(h^{3/2})).
        const bool tip_first = c == 0 && p == 0 && k == 0 && crack.is_tip(CrackEnd::start);
        const bool tip_last = c + 2 == cuts.size() && p + 1 == pieces && k + 2 == crack.points().size() &&
                              crack.is_tip(CrackEnd::end);
        for (Index g = 0; g < rule.size(); ++g) {
          const double u = 0.5 * (rule.nodes[std::size_t(g)] + 1.0);
          double at = s0 + (s1 - s0) * u, jacobian = 1.0;
          if (tip_first || tip_last) {
            at = tip_first ? s0 + (s1 - s0) * u * u : s1 - (s1 - s0) * u * u;
            jacobian = 2.0 * u;
          }
          const Vec2 x = a + at * d;
          const double weight = 0.5 * length * rule.weights[std::size_t(g)] * jacobian;
          out.push_back({x + offset * n, weight, -n, static_cast<Index>(k)});
          out.push_back({x - offset * n, weight, n, static_cast<Index>(k)});
        }
      }
  }
  return out;
}

SystemData<double> real_data(const ProblemSpec& spec, const Discretisation& d, const std::vector<Crack>& cracks,
                             int components) {
  const Domain& domain = d.domain;
  SystemData<double> data;
  for (int c = 0; c < components; ++c) {
    const AnalyticFieldParams u = exact_part(spec, static_cast<std::size_t>(c));
    data.source.push_back(real_datum(spec.source.at(static_cast<std::size_t>(c)), exact_datum(u, Role::source)));
  }
  const auto segments = condition_segments(spec, domain);
  for (std::size_t k = 0; k < spec.boundary.size(); ++k) {
    BoundaryData<double> b{spec.boundary[k].kind, segments[k], {}, {}};
    for (int c = 0; c < components; ++c)
      b.value.push_back(real_datum(spec.boundary[k].value.at(static_cast<std::size_t>(c)),
                                   exact_datum(exact_part(spec, static_cast<std::size_t>(c)), role_of(b.kind))));
    // Traction-free faces need no integral; data on them points on both faces.
    const ScalarData& datum = spec.boundary[k].value.at(0);
    if (is_crack_part(spec.boundary[k].part) && !(datum.kind == DataKind::constant && datum.value == 0.0))
      b.faces = crack_face_points(cracks.at(std::stoul(spec.boundary[k].part.substr(6))), domain, d.boundary_integration);
    data.conditions.push_back(std::move(b));
  }
  return data;
}

/// Data of plane elasticity, where a datum of kind exact couples both displacement parts: the body
/// force f = −div σ(u) and the traction σ(u)·n (σ = D ε(u)); Dirichlet data are per component,
/// none for the free component of a roller.
SystemData<double> elastic_data(const ProblemSpec& spec, const Discretisation& d, const std::vector<Crack>& cracks) {
  const Domain& domain = d.domain;
  const ElasticMaterial m = spec.pde.material;
  const AnalyticFieldParams ux = exact_part(spec, 0), uy = exact_part(spec, 1);
  const auto body_force = [m, ux, uy](int c) -> PointData<double> {
    return [m, ux, uy, c](const Vec2& x, const Vec2&) {
      const FieldValue fx = evaluate(ux, x), fy = evaluate(uy, x);
      // ∂ε/∂x and ∂ε/∂y (Voigt) from the Hessians (xx, xy, yy).
      const Voigt ex(fx.hessian[0], fy.hessian[1], fx.hessian[1] + fy.hessian[0]);
      const Voigt ey(fx.hessian[1], fy.hessian[2], fx.hessian[2] + fy.hessian[1]);
      const Voigt sx = m.stress(ex), sy = m.stress(ey);
      return c == 0 ? -(sx[0] + sy[2]) : -(sx[2] + sy[1]);
    };
  };
  const auto traction = [m, ux, uy](int c) -> PointData<double> {
    return [m, ux, uy, c](const Vec2& x, const Vec2& n) {
      const Voigt sigma = m.stress(strain(evaluate(ux, x).gradient, evaluate(uy, x).gradient));
      return c == 0 ? sigma[0] * n.x() + sigma[2] * n.y() : sigma[2] * n.x() + sigma[1] * n.y();
    };
  };
  SystemData<double> data;
  for (int c = 0; c < 2; ++c) data.source.push_back(real_datum(spec.source.at(static_cast<std::size_t>(c)), body_force(c)));
  const auto segments = condition_segments(spec, domain);
  for (std::size_t k = 0; k < spec.boundary.size(); ++k) {
    const BoundarySpec& b = spec.boundary[k];
    BoundaryData<double> out{b.kind, segments[k], {}, {}};
    for (int c = 0; c < 2; ++c) {
      const ScalarData& datum = b.value.at(static_cast<std::size_t>(c));
      if (b.kind == BoundaryKind::dirichlet && b.component && *b.component != c) {
        out.value.emplace_back();  // free: no datum
      } else if (b.kind == BoundaryKind::dirichlet) {
        out.value.push_back(real_datum(datum, exact_datum(c == 0 ? ux : uy, Role::dirichlet)));
      } else if (b.pressure) {
        const PointData<double> p = real_datum(*b.pressure, nullptr);
        out.value.push_back([p, c](const Vec2& x, const Vec2& n) { return -p(x, n) * n[c]; });
      } else {
        out.value.push_back(real_datum(datum, traction(c)));
      }
    }
    // A loaded crack: the traction on points of both faces (crack_face_points).
    if (is_crack_part(b.part) && b.pressure)
      out.faces = crack_face_points(cracks.at(std::stoul(b.part.substr(6))), domain, d.boundary_integration);
    data.conditions.push_back(std::move(out));
  }
  return data;
}

using Complex = std::complex<double>;

/// The lower-order coefficients of a complex PDE: the reaction c of −Δu + c·u = f and the α of
/// an impedance part ∂u/∂n − α·u = g (Helmholtz: c = −k², α = i·k).
struct ComplexCoefficients {
  Complex reaction{0.0, 0.0};
  Complex impedance{0.0, 0.0};
};

/// A complex datum: the real datum as the real part, except for data from the exact solution
/// u = u_re + i·u_im, which use both parts (and add c·u to the source, −α·u to impedance data).
PointData<Complex> complex_datum(const ScalarData& datum, const ProblemSpec& spec, Role role,
                                 const ComplexCoefficients& coefficients) {
  if (datum.kind != DataKind::exact) {
    const PointData<double> re = real_datum(datum, nullptr);
    return [re](const Vec2& x, const Vec2& n) { return Complex(re(x, n), 0.0); };
  }
  const PointData<double> re = exact_datum(exact_part(spec, 0), role), im = exact_datum(exact_part(spec, 1), role);
  if (role != Role::source && role != Role::impedance)
    return [re, im](const Vec2& x, const Vec2& n) { return Complex(re(x, n), im(x, n)); };
  const Complex c = role == Role::source ? coefficients.reaction : -coefficients.impedance;
  const AnalyticFieldParams ure = exact_part(spec, 0), uim = exact_part(spec, 1);
  return [re, im, ure, uim, c](const Vec2& x, const Vec2& n) {
    const Complex u(evaluate(ure, x).value, evaluate(uim, x).value);
    return Complex(re(x, n), im(x, n)) + c * u;
  };
}

SystemData<Complex> complex_data(const ProblemSpec& spec, const Domain& domain, const ComplexCoefficients& c) {
  SystemData<Complex> data;
  data.source.push_back(complex_datum(spec.source.at(0), spec, Role::source, c));
  const auto segments = condition_segments(spec, domain);
  for (std::size_t k = 0; k < spec.boundary.size(); ++k)
    data.conditions.push_back({spec.boundary[k].kind, segments[k],
                               {complex_datum(spec.boundary[k].value.at(0), spec, role_of(spec.boundary[k].kind), c)},
                               {}});
  return data;
}

}  // namespace

namespace {

/// The rings of every tip of built.cracks (crack order, start before end): the clearance, the
/// default or requested radii (checked against it), then `intensity(tip, options, rule)` fills in
/// the entry's factors. Times the whole into result.timings ("stress_intensity").
std::vector<CrackTipIntensity> for_each_tip(
    const StressIntensitySpec& o, const BuiltProblem& built, PipelineResult& result, InteractionIntegralOptions options,
    const std::function<void(const CrackTipFrame&, const InteractionIntegralOptions&, const std::vector<QuadratureCell>&,
                             CrackTipIntensity&)>& intensity) {
  Stopwatch watch;
  const Domain& domain = built.discretisation.domain;
  options.inner_fraction = o.inner_fraction;
  const std::vector<QuadratureCell> rule = built.discretisation.domain_rule();
  std::vector<CrackTipIntensity> out;
  for (std::size_t k = 0; k < built.cracks.size(); ++k) {
    const Crack& crack = built.cracks[k];
    std::vector<std::vector<Vec2>> others;
    for (std::size_t j = 0; j < built.cracks.size(); ++j)
      if (j != k) others.push_back(built.cracks[j].points());
    for (const CrackEnd end : crack.tip_ends()) {
      const CrackTip frame = crack.frame(end);
      const CrackTipFrame tip{frame.point, frame.direction};
      // The rings must see the straight end segment only: stop at its other end.
      const Index n = crack.segment_count();
      const double straight = end == CrackEnd::end ? crack.length() - crack.arc_length(n - 1) : crack.arc_length(1);
      const double clearance = ring_clearance(tip, domain, straight, others);
      options.radii = o.radii.empty() ? default_ring_radii(clearance) : o.radii;
      try {
        check_ring_radii(options.radii, clearance, tip);
      } catch (const InputError& e) {
        throw InputError("output.stress_intensity.radii",
                         "crack " + std::to_string(k) + ": " + std::string(e.what()).substr(e.path().size() + 2));
      }
      CrackTipIntensity t;
      t.crack = static_cast<Index>(k);
      t.end = end;
      intensity(tip, options, rule, t);
      out.push_back(std::move(t));
    }
  }
  result.timings.add("stress_intensity", watch.seconds());
  return out;
}

/// The flux ∂u/∂n = h(x, n) on crack k's faces: the sum of the data of its "crack:K" Neumann
/// entries (real_data integrates each on both faces), or empty when there are none but zeros.
std::function<double(const Vec2&, const Vec2&)> face_flux(const ProblemSpec& spec, std::size_t crack) {
  std::vector<PointData<double>> parts;
  for (const BoundarySpec& b : spec.boundary) {
    if (!is_crack_part(b.part) || std::stoul(b.part.substr(6)) != crack || b.kind != BoundaryKind::neumann) continue;
    const ScalarData& datum = b.value.at(0);
    if (datum.kind == DataKind::constant && datum.value == 0.0) continue;
    parts.push_back(real_datum(datum, exact_datum(exact_part(spec, 0), Role::neumann)));
  }
  if (parts.empty()) return {};
  return [parts](const Vec2& x, const Vec2& n) {
    double h = 0.0;
    for (const PointData<double>& p : parts) h += p(x, n);
    return h;
  };
}

}  // namespace

std::vector<CrackTipIntensity> crack_tip_intensities(const ProblemSpec& spec, const BuiltProblem& built,
                                                     PipelineResult& result) {
  const StressIntensitySpec& o = spec.output.stress_intensity;
  if (!o.enabled || built.cracks.empty() || spec.pde.kind != PdeKind::poisson || spec.pde.components != 1) return {};
  const Box box = built.discretisation.domain.bounding_box();
  const double size = std::max(box.width(), box.height());
  const AnalyticFieldParams* exact =
      !spec.exact.empty() && (spec.exact[0].kind == AnalyticFieldKind::crack_antiplane ||
                              spec.exact[0].kind == AnalyticFieldKind::crack_antiplane_interior)
          ? &spec.exact[0]
          : nullptr;
  // The exact field's K_III at a tip, if it has one there.
  const auto reference_at = [&](const Vec2& tip) -> std::optional<double> {
    if (!exact) return std::nullopt;
    if (exact->kind == AnalyticFieldKind::crack_antiplane)
      return (exact->tip - tip).norm() <= 1e-12 * size ? std::optional<double>(exact->k_iii) : std::nullopt;
    const Vec2 e(std::cos(exact->direction), std::sin(exact->direction));
    // In each tip's right-handed frame: +τ√(πa) ahead along the direction, −τ√(πa) behind.
    for (const double side : {-1.0, 1.0})
      if ((exact->centre + side * exact->half_length * e - tip).norm() <= 1e-12 * size)
        return side * exact->tau * std::sqrt(std::numbers::pi * exact->half_length);
    return std::nullopt;
  };
  InteractionIntegralOptions options;
  options.shear_modulus = o.shear_modulus ? *o.shear_modulus : exact ? exact->mu : 1.0;
  const Eigen::VectorXd c = result.coefficients.col(0);
  return for_each_tip(o, built, result, options,
                      [&](const CrackTipFrame& tip, const InteractionIntegralOptions& rings,
                          const std::vector<QuadratureCell>& rule, CrackTipIntensity& t) {
                        t.mode = IntensityMode::antiplane;
                        InteractionIntegralOptions loaded = rings;
                        loaded.face_flux = face_flux(spec, static_cast<std::size_t>(t.crack));
                        t.intensity = mode_iii_intensity(*built.discretisation.space, c, tip, loaded, &rule);
                        t.reference = reference_at(tip.point);
                      });
}

namespace {

/// The pressure on crack k's faces ("crack:K" with "pressure"; the last such entry), or empty.
std::function<double(const Vec2&)> face_pressure(const ProblemSpec& spec, std::size_t crack) {
  std::function<double(const Vec2&)> out;
  for (const BoundarySpec& b : spec.boundary)
    if (b.pressure && is_crack_part(b.part) && std::stoul(b.part.substr(6)) == crack) {
      const PointData<double> p = real_datum(*b.pressure, nullptr);
      out = [p](const Vec2& x) { return p(x, Vec2::Zero()); };
    }
  return out;
}

}  // namespace

std::vector<CrackTipIntensity> plane_crack_tip_intensities(const ProblemSpec& spec, const BuiltProblem& built,
                                                           PipelineResult& result,
                                                           const ElasticMaterial& material) {
  const StressIntensitySpec& o = spec.output.stress_intensity;
  if (!o.enabled || built.cracks.empty()) return {};
  const Box box = built.discretisation.domain.bounding_box();
  const double size = std::max(box.width(), box.height());
  // A williams exact field names its tip and direction: the reference at the tip it is about.
  const auto reference_at = [&](const CrackTipFrame& tip) -> std::optional<PlaneFactors> {
    if (spec.exact.empty() || spec.exact[0].kind != AnalyticFieldKind::williams) return std::nullopt;
    const AnalyticFieldParams& w = spec.exact[0];
    const Vec2 direction(std::cos(w.direction), std::sin(w.direction));
    if ((w.tip - tip.point).norm() > 1e-12 * size || (direction - tip.direction).norm() > 1e-9) return std::nullopt;
    return PlaneFactors{w.k_i, w.k_ii};
  };
  return for_each_tip(o, built, result, InteractionIntegralOptions{},
                      [&](const CrackTipFrame& tip, const InteractionIntegralOptions& rings,
                          const std::vector<QuadratureCell>& rule, CrackTipIntensity& t) {
                        t.mode = IntensityMode::plane;
                        InteractionIntegralOptions loaded = rings;
                        loaded.face_pressure = face_pressure(spec, static_cast<std::size_t>(t.crack));
                        t.plane = plane_intensity(*built.discretisation.space, result.coefficients, tip, material,
                                                  loaded, &rule);
                        t.plane_reference = reference_at(tip);
                      });
}

namespace {

void solve_by_kind(const ProblemSpec& spec, ProblemSolution& s, const PipelineOptions& options);

/// A failed solve of an orthonormalised space names what the per-node SVD dropped: the reader
/// of "singular, rank r of n" needs to know whether the space was already truncated.
SolverError with_orthonormalisation(const SolverError& e, const OrthonormalisationReport& o) {
  SolverError out(e.reason + "; the per-node SVD (enrichment.dependencies.orthonormalise, svd_threshold " +
                      scientific(o.threshold) + ") had dropped " + std::to_string(o.dropped) + " of " +
                      std::to_string(o.functions_before) + " functions, the smallest kept relative singular value " +
                      scientific(o.smallest_kept) + "; dependency detection \"all\" removes global near-dependencies",
                  e.solver, e.unknowns, e.nonzeros, e.rank, e.rcond);
  return out;
}

}  // namespace

ProblemSolution solve_problem(const ProblemSpec& spec, ReusableParts* reuse) {
  ProblemSolution s{build_problem(spec, reuse), {}, {}};
  const PipelineOptions options = pipeline_options(spec);
  try {
    solve_by_kind(spec, s, options);
  } catch (const SolverError& e) {
    if (!s.built.orthonormalisation) throw;
    throw with_orthonormalisation(e, *s.built.orthonormalisation);
  }
  return s;
}

namespace {

void solve_by_kind(const ProblemSpec& spec, ProblemSolution& s, const PipelineOptions& options) {
  const Discretisation& d = s.built.discretisation;
  switch (spec.pde.kind) {
    case PdeKind::poisson: {
      const PoissonForm form(spec.pde.components);
      s.result = run_pipeline(d, form, real_data(spec, d, s.built.cracks, spec.pde.components), options);
      s.stress_intensity = crack_tip_intensities(spec, s.built, s.result);
      break;
    }
    case PdeKind::reaction_diffusion: {
      const ReactionDiffusionForm form(spec.pde.reaction);
      s.result = run_pipeline(d, form, complex_data(spec, d.domain, {spec.pde.reaction, {}}), options);
      break;
    }
    case PdeKind::elasticity: {
      const ElasticityForm form(spec.pde.material);
      s.result = run_pipeline(d, form, elastic_data(spec, d, s.built.cracks), options);
      s.stress_intensity = plane_crack_tip_intensities(spec, s.built, s.result, spec.pde.material);
      break;
    }
    case PdeKind::helmholtz: {
      const HelmholtzForm form(spec.pde.k);
      const double k = spec.pde.k;
      s.result = run_pipeline(d, form, complex_data(spec, d.domain, {Complex(-k * k, 0.0), Complex(0.0, k)}), options);
      break;
    }
  }
}

}  // namespace

}  // namespace pum
