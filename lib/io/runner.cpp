#include "io/runner.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "enrichment/node_selection.hpp"
#include "io/problem_parser.hpp"
#include "io/vtu_writer.hpp"
#include "pu/fe_hats.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/natural_neighbour.hpp"
#include "pu/shepard.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "quadrature/gauss_legendre.hpp"
#include "space/fe_quadrature.hpp"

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

std::shared_ptr<const PartitionOfUnity> make_pu(const ProblemSpec& spec, const Domain& domain, NodeCloud nodes,
                                                const std::array<Index, 2>& intervals) {
  const PuSpec& pu = spec.pu;
  const Box box = domain.bounding_box();
  if (pu.kind == PuKind::fe_hats) {
    if (!domain.is_rectangle() || spec.nodes.kind != NodesKind::grid)
      throw InputError("pu.kind", "fe_hats needs a rectangle domain and grid nodes (the mesh vertices)");
    return std::make_shared<FiniteElementHats>(box, spec.nodes.n[0] - 1, spec.nodes.n[1] - 1, pu.element);
  }
  if (pu.kind == PuKind::sibson || pu.kind == PuKind::laplace) {
    require_convex_domain_for_natural_neighbours(domain.outer());
    if (domain.hole_count() > 0)
      throw InputError("pu.kind", "natural-neighbour PUs need a convex domain without holes");
    return std::make_shared<NaturalNeighbour>(std::move(nodes), pu.kind == PuKind::sibson
                                                                    ? NaturalNeighbourKind::sibson
                                                                    : NaturalNeighbourKind::laplace);
  }
  Supports supports{std::move(nodes), {}, pu.support};
  if (pu.dilatation.kind == DilatationKind::spacing) {
    const double h = std::max(box.width() / double(intervals[0]), box.height() / double(intervals[1]));
    supports.radius = dilatation_from_spacing(supports.nodes, pu.dilatation.factor, h);
  } else {
    supports.radius = dilatation_from_neighbour(supports.nodes, pu.dilatation.factor, pu.dilatation.m);
  }
  if (pu.kind == PuKind::shepard) return std::make_shared<Shepard>(std::move(supports), pu.weight);
  return std::make_shared<MovingLeastSquares>(std::move(supports), pu.weight, pu.order);
}

std::vector<Index> select_nodes(const PartitionOfUnity& pu, const NodeRegionSpec& where) {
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
  }
  return {};
}

/// The space: the PU alone, or the PU times the per-node bases of the enrichment section.
std::shared_ptr<ApproximationSpace> make_space(const ProblemSpec& spec, std::shared_ptr<const PartitionOfUnity> pu,
                                               BuiltProblem& built) {
  if (spec.enrichment.functions.empty()) return std::make_shared<ApproximationSpace>(pu);
  std::vector<Enrichment> enrichments;
  for (std::size_t k = 0; k < spec.enrichment.functions.size(); ++k) {
    const EnrichmentSpec& e = spec.enrichment.functions[k];
    enrichments.push_back(e.functions);
    const std::string where = "enrichment.functions." + std::to_string(k) + ".where";
    try {
      enrichments.back().nodes = select_nodes(*pu, e.where);
    } catch (const PartitionOfUnityError& error) {
      // "near" evaluates the PU at the point: outside every support it is not a point of the problem.
      throw InputError(where + ".point", std::string("the PU cannot be evaluated there (") + error.what() + ")");
    }
    if (enrichments.back().nodes.empty())
      built.warnings.push_back(where + " selects no node: that enrichment has no effect");
  }
  auto space = std::make_shared<ApproximationSpace>(
      pu, build_node_bases(pu->node_count(), enrichments, spec.enrichment.form, pu->consistency_order()));
  for (Index i = 0; i < space->node_count(); ++i) built.enriched_nodes += space->node_dof_count(i) > 1 ? 1 : 0;
  built.enrichment_degree = max_enrichment_degree(pu->node_count(), enrichments);
  return space;
}

}  // namespace

BuiltProblem build_problem(const ProblemSpec& spec) {
  Stopwatch watch;
  BuiltProblem built;
  PoissonProblem& p = built.problem;
  p.domain = make_domain(spec.domain);
  NodeCloud nodes = nodes_in_domain(make_nodes(spec.nodes, p.domain.bounding_box()), p.domain);
  built.nodes = nodes.size();
  const std::array<Index, 2> intervals = node_intervals(spec.nodes, p.domain.bounding_box(), nodes.size());
  IntegrationOptions integration = spec.integration;
  if (integration.cells_x == 0 || integration.degree == 0) {
    const IntegrationOptions d = default_integration(spec.pu, intervals, enrichment_needs(spec.enrichment).integration);
    if (integration.cells_x == 0) integration.cells_x = d.cells_x, integration.cells_y = d.cells_y;
    if (integration.degree == 0) integration.degree = d.degree;
    if (integration.boundary_degree == 0) integration.boundary_degree = d.boundary_degree;
  }
  const auto pu = make_pu(spec, p.domain, std::move(nodes), intervals);
  p.space = make_space(spec, pu, built);
  p.dependencies = spec.enrichment.dependencies;
  p.exact = spec.exact.front();
  for (std::size_t k = 0; k < spec.boundary.size(); ++k) {
    const auto segments = p.domain.boundary_part(spec.boundary[k].part, "boundary." + std::to_string(k) + ".part");
    // Later entries override earlier ones on shared segments.
    for (auto& c : p.conditions)
      std::erase_if(c.segments, [&](Index s) { return std::find(segments.begin(), segments.end(), s) != segments.end(); });
    p.conditions.push_back({spec.boundary[k].kind, segments});
  }
  p.essential = spec.essential;
  // Error norms on a rule two degrees higher than the assembly rule.
  if (const auto* fe = dynamic_cast<const FiniteElementHats*>(pu.get())) {
    p.cells = element_quadrature(*fe, integration.degree);
    p.error_cells = element_quadrature(*fe, integration.degree + 2);
  } else {
    if (integration.scheme == IntegrationScheme::stabilized_nodal) {
      const auto* nn = dynamic_cast<const NaturalNeighbour*>(pu.get());
      if (!nn) throw InputError("integration.scheme", "\"nodal\" needs a natural-neighbour PU (sibson, laplace)");
      // Sub-cell smoothing: plain SCNI (one cell per node) leaves the H1 rate erratic on
      // perturbed nodes (≈ 0.5 fitted over 5..65 nodes per side), the sub-cells give ≈ 1.1.
      p.smoothing_cells = voronoi_smoothing_cells(*nn, p.domain, gauss_points_for_degree(integration.boundary_degree),
                                                  integration.degree, /*subcells=*/true);
    } else {
      p.cells = background_cell_quadrature(p.domain, integration);
    }
    IntegrationOptions finer = integration;
    finer.degree += 2;
    p.error_cells = background_cell_quadrature(p.domain, finer);
  }
  p.boundary_integration = integration;
  p.solver = spec.solver;
  p.condition = spec.output.condition;
  built.setup_seconds = watch.seconds();
  return built;
}

nlohmann::json run_problem(const ProblemSpec& spec, const std::string& out_dir) {
  Stopwatch total;
  const BuiltProblem built = build_problem(spec);
  const PoissonSolution s = solve_poisson(built.problem);
  nlohmann::json r;
  r["pu"] = built.problem.space->pu().name();
  r["nodes"] = built.nodes;
  r["dofs"] = s.dofs;
  r["unknowns"] = s.unknowns;
  r["nonzeros"] = s.nonzeros;
  r["quadrature_points"] = s.quadrature_points;
  r["constrained_dofs"] = s.constrained_dofs;
  r["errors"] = {{"l2", s.errors.l2}, {"h1", s.errors.h1}, {"energy", s.errors.energy}};
  r["absolute_errors"] = {{"l2", s.errors.l2_absolute}, {"h1", s.errors.h1_absolute}, {"energy", s.errors.energy_absolute}};
  r["condition"] = s.condition ? nlohmann::json(*s.condition) : nlohmann::json(nullptr);
  r["condition_method"] = s.condition_method;
  if (s.nitsche_beta > 0) r["nitsche_beta"] = s.nitsche_beta;
  std::vector<std::string> warnings = built.warnings;
  warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
  r["warnings"] = warnings;
  r["enriched_nodes"] = built.enriched_nodes;
  r["enrichment_degree"] = built.enrichment_degree;
  r["coefficient_ratio"] = s.coefficient_ratio;
  if (s.dependencies.functions > 0) {
    nlohmann::json functions = nlohmann::json::array();
    for (const DependentFunction& d : s.dependencies.dependent)
      functions.push_back({{"node", d.node},
                           {"basis_index", d.basis_index},
                           {"dof", d.dof},
                           {"found_by", d.found_by == DependencyCheck::local ? "local" : "global"},
                           {"residual", d.residual}});
    r["dependencies"] = {{"dependent", s.dependencies.dependent.size()},
                         {"local", s.dependencies.local_count()},
                         {"global", s.dependencies.global_count()},
                         {"removed", s.removed_dofs},
                         {"tolerance", s.dependencies.tolerance},
                         {"functions", functions}};
  }
  if (s.perturbed)
    r["perturbation"] = {{"iterations", s.perturbed->iterations},
                         {"epsilon", s.perturbed->epsilon},
                         {"energy_ratio", s.perturbed->energy_ratio}};
  r["solver"] = {{"name", s.solve.solver},           {"unknowns", s.solve.unknowns},
                 {"matrix_nonzeros", s.solve.matrix_nonzeros}, {"factor_nonzeros", s.solve.factor_nonzeros},
                 {"fill_ratio", s.solve.fill_ratio}, {"rank", s.solve.rank},
                 {"factor_seconds", s.solve.factor_seconds}, {"solve_seconds", s.solve.solve_seconds},
                 {"relative_residual", s.solve.relative_residual}};
  std::string vtu;
  if (!out_dir.empty() && spec.output.vtu) {
    Stopwatch watch;
    vtu = solution_vtu(*built.problem.space, s.coefficients, built.problem.domain, &spec.exact.front(),
                       spec.output.resolution[0], spec.output.resolution[1]);
    r["vtu_seconds"] = watch.seconds();
  }
  nlohmann::json t = {{"setup", built.setup_seconds}};
  for (const auto& [stage, seconds] : s.timings.all()) t[stage] = seconds;
  for (const char* stage : {"pu_eval", "assembly", "dependencies", "solve", "condition", "post"})
    if (!t.contains(stage)) t[stage] = 0.0;
  t["total"] = total.seconds();
  r["timings"] = t;
  r["problem"] = to_json(spec);
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    if (!vtu.empty()) write_file_atomically(out_dir + "/solution.vtu", vtu);
    write_file_atomically(out_dir + "/result.json", r.dump(2) + "\n");
  }
  return r;
}

std::string summary_line(const nlohmann::json& r) {
  std::ostringstream s;
  s.precision(3);
  s << r.value("pu", std::string("?")) << "  dofs=" << r["dofs"].get<Index>() << "  nnz=" << r["nonzeros"].get<Index>()
    << std::scientific << "  l2=" << r["errors"]["l2"].get<double>() << "  h1=" << r["errors"]["h1"].get<double>();
  if (!r["condition"].is_null()) s << "  cond=" << r["condition"].get<double>();
  s << std::defaultfloat << "  solver=" << r["solver"]["name"].get<std::string>()
    << "  total=" << r["timings"]["total"].get<double>() << " s";
  return s.str();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    if (!out) throw InputError(path, "cannot write the output file");
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw InputError(path, "cannot rename the output file: " + ec.message());
}

}  // namespace pum
