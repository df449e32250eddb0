#include "io/parse_sections.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "io/parse_helpers.hpp"

namespace pum::parse {

NodesSpec parse_nodes(const json& value) {
  const Section s(value, "nodes");
  NodesSpec n;
  n.kind = s.kind("kind", nodes_kinds, NodesKind::grid);
  s.check_keys({{"kind", {}},
                {"n", {"grid", "perturbed"}},
                {"fraction", {"perturbed"}},
                {"seed", {"perturbed"}},
                {"count", {"halton"}},
                {"boundary_per_edge", {"halton"}},
                {"file", {"csv"}}},
               name_in(nodes_kinds, n.kind));
  switch (n.kind) {
    case NodesKind::grid:
    case NodesKind::perturbed:
      if (const json* v = s.get("n")) {
        n.n = read_index_pair(*v, s.path("n"), "[nx, ny]", 2, 100'000);
        if (n.n[0] * n.n[1] > max_nodes)
          throw InputError(s.path("n"), "expected at most " + std::to_string(max_nodes) +
                                            " nodes in all" + got(*v));
      }
      if (const json* v = s.get("fraction"))
        n.fraction = read_number(*v, s.path("fraction"), "in [0, 0.5)",
                                 [](double f) { return f >= 0.0 && f < 0.5; });
      if (const json* v = s.get("seed"))
        n.seed = static_cast<unsigned>(read_integer(*v, s.path("seed"), 0, 4294967295LL));
      break;
    case NodesKind::halton: {
      const json* count = s.get("count");
      if (!count) throw InputError(s.path("count"), "required for kind \"halton\": the number of points");
      n.count = read_index(*count, s.path("count"), 1, max_nodes);
      // Boundary spacing close to the interior spacing of a square box by default.
      n.boundary_per_edge =
          std::max<Index>(1, static_cast<Index>(std::lround(std::sqrt(static_cast<double>(n.count)))));
      if (const json* v = s.get("boundary_per_edge"))
        n.boundary_per_edge = read_index(*v, s.path("boundary_per_edge"), 0, 100'000);
      break;
    }
    case NodesKind::csv: {
      const json* file = s.get("file");
      if (!file) throw InputError(s.path("file"), "required for kind \"csv\": a file of \"x,y\" lines");
      n.file = read_string(*file, s.path("file"));
      if (n.file.empty() || !std::ifstream(n.file))
        throw InputError(s.path("file"), "cannot open \"" + n.file + "\" (paths are relative to the "
                                         "working directory)");
      break;
    }
  }
  return n;
}

json nodes_json(const NodesSpec& spec) {
  json nodes;
  nodes["kind"] = name_in(nodes_kinds, spec.kind);
  switch (spec.kind) {
    case NodesKind::perturbed:
      nodes["fraction"] = spec.fraction;
      nodes["seed"] = spec.seed;
      [[fallthrough]];
    case NodesKind::grid:
      nodes["n"] = json::array({spec.n[0], spec.n[1]});
      break;
    case NodesKind::halton:
      nodes["count"] = spec.count;
      nodes["boundary_per_edge"] = spec.boundary_per_edge;
      break;
    case NodesKind::csv:
      nodes["file"] = spec.file;
      break;
  }
  return nodes;
}

}  // namespace pum::parse
