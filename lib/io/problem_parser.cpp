#include "io/problem_parser.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <type_traits>
#include <variant>

#include "core/errors.hpp"
#include "enrichment/corner_singular_enrichment.hpp"
#include "enrichment/harmonic_enrichment.hpp"
#include "enrichment/polynomial_enrichment.hpp"
#include "io/json_path.hpp"

namespace pum {

using nlohmann::json;

namespace {

// ---------------------------------------------------------------------------------------------
// Names of the enum values: one table per enum, used by the parser and by to_json.

template <class E>
struct Named {
  std::string_view name;
  E value;
};

constexpr Named<DomainKind> domain_kinds[] = {{"rectangle", DomainKind::rectangle},
                                              {"polygon", DomainKind::polygon}};
constexpr Named<NodesKind> nodes_kinds[] = {{"grid", NodesKind::grid},
                                            {"perturbed", NodesKind::perturbed},
                                            {"halton", NodesKind::halton},
                                            {"csv", NodesKind::csv}};
constexpr Named<PuKind> pu_kinds[] = {{"shepard", PuKind::shepard},
                                      {"mls", PuKind::mls},
                                      {"fe_hats", PuKind::fe_hats},
                                      {"sibson", PuKind::sibson},
                                      {"laplace", PuKind::laplace}};
constexpr Named<WeightKind> weight_kinds[] = {{"cubic_spline", WeightKind::cubic_spline},
                                              {"quartic_spline", WeightKind::quartic_spline},
                                              {"spline_2k", WeightKind::spline_2k},
                                              {"singular", WeightKind::singular},
                                              {"exponential1", WeightKind::exponential1},
                                              {"exponential2", WeightKind::exponential2},
                                              {"exponential3", WeightKind::exponential3}};
constexpr Named<SupportShape> support_shapes[] = {{"circle", SupportShape::circle},
                                                  {"rectangle", SupportShape::rectangle}};
constexpr Named<DilatationKind> dilatation_kinds[] = {{"spacing", DilatationKind::spacing},
                                                      {"neighbour", DilatationKind::neighbour}};
constexpr Named<FeElement> fe_elements[] = {{"p1_triangle", FeElement::p1_triangle},
                                            {"q1_quadrilateral", FeElement::q1_quadrilateral}};
constexpr Named<ApproximationForm> approximation_forms[] = {{"pum", ApproximationForm::pum},
                                                            {"hp_cloud", ApproximationForm::hp_cloud}};
constexpr Named<NodeRegionKind> region_kinds[] = {{"all", NodeRegionKind::all},
                                                  {"circle", NodeRegionKind::circle},
                                                  {"box", NodeRegionKind::box},
                                                  {"near", NodeRegionKind::near}};
constexpr Named<DependencyTreatment> dependency_treatments[] = {{"remove", DependencyTreatment::remove},
                                                                {"perturb", DependencyTreatment::perturb}};
enum class DependencyDetection { all, local, global, none };
constexpr Named<DependencyDetection> dependency_detections[] = {{"all", DependencyDetection::all},
                                                                {"local", DependencyDetection::local},
                                                                {"global", DependencyDetection::global},
                                                                {"none", DependencyDetection::none}};
constexpr Named<PdeKind> pde_kinds[] = {{"poisson", PdeKind::poisson}};
constexpr Named<AnalyticFieldKind> field_kinds[] = {
    {"polynomial", AnalyticFieldKind::polynomial},
    {"sin_sinh", AnalyticFieldKind::sin_sinh},
    {"exponential", AnalyticFieldKind::exponential},
    {"linear", AnalyticFieldKind::linear},
    {"corner_singular", AnalyticFieldKind::corner_singular}};
constexpr Named<BoundaryKind> boundary_kinds[] = {{"dirichlet", BoundaryKind::dirichlet},
                                                  {"neumann", BoundaryKind::neumann}};
constexpr Named<EssentialMethod> essential_methods[] = {{"nitsche", EssentialMethod::nitsche},
                                                        {"penalty", EssentialMethod::penalty},
                                                        {"lagrange", EssentialMethod::lagrange},
                                                        {"direct", EssentialMethod::direct}};
constexpr Named<IntegrationScheme> integration_schemes[] = {{"cells", IntegrationScheme::background_cells},
                                                            {"nodal", IntegrationScheme::stabilized_nodal}};
constexpr Named<SolverKind> solver_kinds[] = {{"automatic", SolverKind::automatic},
                                              {"cholmod", SolverKind::cholmod},
                                              {"umfpack", SolverKind::umfpack},
                                              {"spqr", SolverKind::spqr}};
constexpr Named<ConditionMode> condition_estimates[] = {
    {"auto", ConditionMode::automatic},
    {"dense", ConditionMode::dense},
    {"lanczos", ConditionMode::lanczos},
    {"none", ConditionMode::none}};

template <class E, size_t N>
std::string_view name_in(const Named<E> (&table)[N], E value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return "?";
}

template <class E, size_t N>
std::string list_names(const Named<E> (&table)[N]) {
  std::string out;
  for (size_t i = 0; i < N; ++i) {
    out += i == 0 ? "" : (i + 1 == N ? " or " : ", ");
    out += "\"" + std::string(table[i].name) + "\"";
  }
  return out;
}

template <class E, size_t N>
E read_enum(const json& value, const std::string& path, const Named<E> (&table)[N]) {
  if (value.is_string()) {
    const auto& text = value.get_ref<const std::string&>();
    for (const auto& entry : table)
      if (entry.name == text) return entry.value;
  }
  throw InputError(path, "expected " + list_names(table) + ", got " + describe_json(value));
}

// ---------------------------------------------------------------------------------------------
// Scalar readers. Every message is "expected <what>, got <value>".

std::string got(const json& value) { return ", got " + describe_json(value); }

std::string integer_range(long long lo, long long hi) {
  if (hi == std::numeric_limits<long long>::max()) return "an integer >= " + std::to_string(lo);
  return "an integer " + std::to_string(lo) + ".." + std::to_string(hi);
}

long long read_integer(const json& value, const std::string& path, long long lo, long long hi) {
  const std::string expected = "expected " + integer_range(lo, hi);
  if (value.is_number_integer()) {
    // number_unsigned beyond long long is out of range either way.
    if (value.is_number_unsigned() &&
        value.get<unsigned long long>() >
            static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
      throw InputError(path, expected + got(value));
    const long long v = value.get<long long>();
    if (v < lo || v > hi) throw InputError(path, expected + got(value));
    return v;
  }
  if (value.is_number_float()) {
    // 2.0 is accepted as 2; 2.5 is not an integer.
    const double v = value.get<double>();
    if (std::floor(v) == v && v >= static_cast<double>(lo) && v <= static_cast<double>(hi))
      return static_cast<long long>(v);
  }
  throw InputError(path, expected + got(value));
}

int read_int(const json& value, const std::string& path, int lo, int hi) {
  return static_cast<int>(read_integer(value, path, lo, hi));
}

Index read_index(const json& value, const std::string& path, Index lo, Index hi) {
  return static_cast<Index>(read_integer(value, path, lo, hi));
}

/// A finite number; `range` describes the allowed values for the message, `ok` checks them.
template <class Ok>
double read_number(const json& value, const std::string& path, const std::string& range, Ok ok) {
  if (value.is_number()) {
    const double v = value.get<double>();
    if (std::isfinite(v) && ok(v)) return v;
  }
  throw InputError(path, "expected a number" + (range.empty() ? "" : " " + range) + got(value));
}

double read_positive(const json& value, const std::string& path) {
  return read_number(value, path, "> 0", [](double v) { return v > 0.0; });
}

double read_finite(const json& value, const std::string& path) {
  return read_number(value, path, "", [](double) { return true; });
}

bool read_bool(const json& value, const std::string& path) {
  if (!value.is_boolean()) throw InputError(path, "expected true or false" + got(value));
  return value.get<bool>();
}

std::string read_string(const json& value, const std::string& path) {
  if (!value.is_string()) throw InputError(path, "expected a string" + got(value));
  return value.get<std::string>();
}

Vec2 read_point(const json& value, const std::string& path) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
    throw InputError(path, "expected a point [x, y]" + got(value));
  const Vec2 p(value[0].get<double>(), value[1].get<double>());
  if (!p.allFinite()) throw InputError(path, "expected a point [x, y] of finite numbers" + got(value));
  return p;
}

std::vector<Vec2> read_ring(const json& value, const std::string& path) {
  if (!value.is_array() || value.size() < 3)
    throw InputError(path, "expected a list of >= 3 points [[x, y], ...]" + got(value));
  std::vector<Vec2> ring;
  for (size_t i = 0; i < value.size(); ++i)
    ring.push_back(read_point(value[i], path + "." + std::to_string(i)));
  return ring;
}

/// [a, b] with integers lo..hi; `names` is e.g. "[nx, ny]".
std::array<Index, 2> read_index_pair(const json& value, const std::string& path,
                                     const std::string& names, Index lo, Index hi) {
  const std::string expected = "expected " + names + ", each " + integer_range(lo, hi) + got(value);
  if (!value.is_array() || value.size() != 2) throw InputError(path, expected);
  std::array<Index, 2> out{};
  for (size_t i = 0; i < 2; ++i) {
    try {
      out[i] = read_index(value[i], path, lo, hi);
    } catch (const InputError&) {
      throw InputError(path, expected);
    }
  }
  return out;
}

/// A box [[x0, y0], [x1, y1]] with x0 < x1 and y0 < y1.
Box read_box(const json& value, const std::string& path) {
  const std::string expected = "expected [[x0, y0], [x1, y1]] with x0 < x1 and y0 < y1";
  if (!value.is_array() || value.size() != 2) throw InputError(path, expected + got(value));
  Box box;
  box.lo = read_point(value[0], path + ".0");
  box.hi = read_point(value[1], path + ".1");
  if (!(box.lo.x() < box.hi.x() && box.lo.y() < box.hi.y())) throw InputError(path, expected + got(value));
  return box;
}


// ---------------------------------------------------------------------------------------------
// Sections: a JSON object at a path, with per-kind key rules.

struct KeyRule {
  std::string_view key;
  std::vector<std::string_view> kinds;  ///< kinds the key applies to; empty: every kind
};

class Section {
 public:
  /// `value` null means the section is absent (all defaults).
  Section(const json& value, std::string path) : value_(value), path_(std::move(path)) {
    if (!value_.is_null() && !value_.is_object())
      throw InputError(path_, "expected an object {...}" + got(value_));
  }

  const json* get(std::string_view key) const {
    if (!value_.is_object()) return nullptr;
    const auto it = value_.find(key);
    return it == value_.end() ? nullptr : &*it;
  }
  std::string path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  const std::string& path() const { return path_; }

  /// Reads the enum at `key` (default if absent).
  template <class E, size_t N>
  E kind(std::string_view key, const Named<E> (&table)[N], E fallback) const {
    const json* v = get(key);
    return v ? read_enum(*v, path(key), table) : fallback;
  }

  /// Rejects keys that are unknown, or known but not meaningful for `kind` (with its key name).
  void check_keys(const std::vector<KeyRule>& rules, std::string_view kind = {},
                  std::string_view kind_key = "kind") const {
    if (!value_.is_object()) return;
    for (const auto& [key, unused] : value_.items()) {
      (void)unused;
      const KeyRule* rule = nullptr;
      for (const auto& r : rules)
        if (r.key == key) rule = &r;
      if (!rule) {
        std::string allowed;
        for (const auto& r : rules)
          if (applies(r, kind)) allowed += (allowed.empty() ? "" : ", ") + std::string(r.key);
        throw InputError(path(key), "unknown key; allowed keys" +
                                        (kind.empty() ? std::string()
                                                      : " for " + std::string(kind_key) + " \"" +
                                                            std::string(kind) + "\"") +
                                        ": " + allowed);
      }
      if (!applies(*rule, kind)) {
        std::string kinds;
        for (size_t i = 0; i < rule->kinds.size(); ++i)
          kinds += (i ? (i + 1 == rule->kinds.size() ? " or " : ", ") : "") +
                   std::string(rule->kinds[i]);
        throw InputError(path(key), "only meaningful for " + std::string(kind_key) + " " + kinds +
                                        " (" + std::string(kind_key) + " is \"" +
                                        std::string(kind) + "\")");
      }
    }
  }

 private:
  static bool applies(const KeyRule& rule, std::string_view kind) {
    if (rule.kinds.empty()) return true;
    for (const auto& k : rule.kinds)
      if (k == kind) return true;
    return false;
  }

  const json& value_;
  std::string path_;
};

const json& member(const json& object, std::string_view key) {
  static const json null_value;
  const auto it = object.find(key);
  return it == object.end() ? null_value : *it;
}

// Node sets beyond this many points are refused: they would exhaust memory rather than run.
constexpr Index max_nodes = 10'000'000;
constexpr Index max_cells = 10'000'000;

// ---------------------------------------------------------------------------------------------
// The sections of a problem.

DomainSpec parse_domain(const json& value) {
  const Section s(value, "domain");
  DomainSpec d;
  d.kind = s.kind("kind", domain_kinds, DomainKind::rectangle);
  s.check_keys({{"kind", {}}, {"box", {"rectangle"}}, {"outer", {"polygon"}}, {"holes", {"polygon"}}},
               name_in(domain_kinds, d.kind));
  if (d.kind == DomainKind::rectangle) {
    if (const json* box = s.get("box")) d.box = read_box(*box, s.path("box"));
  } else {
    const json* outer = s.get("outer");
    if (!outer) throw InputError(s.path("outer"), "required for kind \"polygon\": a list of >= 3 points");
    d.outer = read_ring(*outer, s.path("outer"));
    if (const json* holes = s.get("holes")) {
      if (!holes->is_array())
        throw InputError(s.path("holes"), "expected a list of rings [[[x, y], ...], ...]" + got(*holes));
      for (size_t k = 0; k < holes->size(); ++k)
        d.holes.push_back(read_ring((*holes)[k], s.path("holes") + "." + std::to_string(k)));
    }
  }
  return d;
}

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

WeightParams parse_weight(const json& value, const std::string& path) {
  const Section s(value, path);
  WeightParams w;
  w.kind = s.kind("kind", weight_kinds, w.kind);
  s.check_keys({{"kind", {}},
                {"k", {"spline_2k", "singular", "exponential1", "exponential2"}},
                {"c", {"exponential1", "exponential2"}}},
               name_in(weight_kinds, w.kind));
  if (const json* v = s.get("k")) w.k = read_int(*v, s.path("k"), 1, 20);
  if (const json* v = s.get("c")) w.c = read_positive(*v, s.path("c"));
  return w;
}

DilatationSpec parse_dilatation(const json& value, const std::string& path, PuKind pu, int order) {
  const Section s(value, path);
  DilatationSpec d;
  d.kind = s.kind("kind", dilatation_kinds, d.kind);
  s.check_keys({{"kind", {}}, {"factor", {}}, {"m", {"neighbour"}}}, name_in(dilatation_kinds, d.kind));
  d.factor = default_dilatation_factor(pu, order);
  if (const json* v = s.get("factor")) d.factor = read_positive(*v, s.path("factor"));
  if (const json* v = s.get("m")) d.m = read_index(*v, s.path("m"), 1, 100);
  return d;
}

PuSpec parse_pu(const json& value) {
  const Section s(value, "pu");
  PuSpec p;
  p.kind = s.kind("kind", pu_kinds, PuKind::mls);
  s.check_keys({{"kind", {}},
                {"order", {"mls"}},
                {"weight", {"shepard", "mls"}},
                {"support", {"shepard", "mls"}},
                {"dilatation", {"shepard", "mls"}},
                {"element", {"fe_hats"}}},
               name_in(pu_kinds, p.kind));
  switch (p.kind) {
    case PuKind::shepard: p.order = 0; break;
    case PuKind::mls: p.order = 1; break;
    default: p.order = 1; break;  // FE hats and natural-neighbour PUs reproduce linears
  }
  if (const json* v = s.get("order")) p.order = read_int(*v, s.path("order"), 0, 3);
  if (const json* v = s.get("weight")) p.weight = parse_weight(*v, s.path("weight"));
  if (const json* v = s.get("support")) p.support = read_enum(*v, s.path("support"), support_shapes);
  if (p.kind == PuKind::shepard || p.kind == PuKind::mls) {
    const json* v = s.get("dilatation");
    p.dilatation = parse_dilatation(v ? *v : json(), s.path("dilatation"), p.kind, p.order);
  } else {
    p.dilatation.factor = 0.0;
  }
  if (const json* v = s.get("element")) p.element = read_enum(*v, s.path("element"), fe_elements);
  return p;
}

PdeSpec parse_pde(const json& value) {
  const Section s(value, "pde");
  PdeSpec p;
  p.kind = s.kind("kind", pde_kinds, p.kind);
  s.check_keys({{"kind", {}}}, name_in(pde_kinds, p.kind));
  return p;
}

/// A point of the domain: [x, y], "reentrant" (the first re-entrant corner) or "vertex:K" (outer-ring
/// vertex K). Named points also give their corner (edge direction and interior angle).
std::optional<DomainCorner> read_domain_point(const json& value, const std::string& path, const Domain& domain,
                                              Vec2& point) {
  if (!value.is_string()) {
    point = read_point(value, path);
    return std::nullopt;
  }
  const std::string& name = value.get_ref<const std::string&>();
  if (name == "reentrant") {
    const auto corners = domain.reentrant_corners();
    if (corners.empty())
      throw InputError(path, "\"reentrant\": the domain has no re-entrant corner; give a point [x, y] or \"vertex:K\"");
    point = corners.front().point;
    return corners.front();
  }
  if (name.rfind("vertex:", 0) == 0) {
    const std::string index = name.substr(7);
    const Index n = static_cast<Index>(domain.outer().size());
    Index k = -1;
    if (!index.empty() && index.find_first_not_of("0123456789") == std::string::npos && index.size() < 10)
      k = std::stoll(index);
    if (k < 0 || k >= n)
      throw InputError(path, "expected \"vertex:K\" with K in 0.." + std::to_string(n - 1) + got(value));
    const DomainCorner c = domain.corner(0, k, path);
    point = c.point;
    return c;
  }
  throw InputError(path, "expected a point [x, y], \"reentrant\" or \"vertex:K\"" + got(value));
}

/// "corner" (a domain point, default "reentrant"), "theta0" and "interior_angle" of a corner
/// function: a named corner gives the edge direction and angle, the keys override them.
void read_corner(const Section& s, const Domain& domain, Vec2& corner, double& theta0, double& interior_angle) {
  const json* point = s.get("corner");
  if (const auto c = read_domain_point(point ? *point : json("reentrant"), s.path("corner"), domain, corner)) {
    theta0 = c->theta0;
    interior_angle = c->interior_angle;
  }
  if (const json* v = s.get("theta0")) theta0 = read_finite(*v, s.path("theta0"));
  if (const json* v = s.get("interior_angle"))
    interior_angle = read_number(*v, s.path("interior_angle"), "in (0, 2π]",
                                 [](double w) { return w > 0.0 && w <= 2.0 * std::numbers::pi + 1e-12; });
}

AnalyticFieldParams parse_exact(const json& value, const Domain& domain) {
  const Section s(value, "exact");
  AnalyticFieldParams e;
  e.kind = s.kind("kind", field_kinds, e.kind);
  s.check_keys({{"kind", {}},
                {"degree", {"polynomial"}},
                {"a", {"exponential"}},
                {"centre", {"exponential"}},
                {"c0", {"linear"}},
                {"c1", {"linear"}},
                {"c2", {"linear"}},
                {"corner", {"corner_singular"}},
                {"theta0", {"corner_singular"}},
                {"interior_angle", {"corner_singular"}}},
               name_in(field_kinds, e.kind));
  if (e.kind == AnalyticFieldKind::corner_singular) read_corner(s, domain, e.corner, e.theta0, e.interior_angle);
  if (const json* v = s.get("degree")) e.degree = read_int(*v, s.path("degree"), 0, 10);
  if (const json* v = s.get("a")) e.a = read_positive(*v, s.path("a"));
  if (const json* v = s.get("centre")) e.centre = read_point(*v, s.path("centre"));
  if (const json* v = s.get("c0")) e.c0 = read_finite(*v, s.path("c0"));
  if (const json* v = s.get("c1")) e.c1 = read_finite(*v, s.path("c1"));
  if (const json* v = s.get("c2")) e.c2 = read_finite(*v, s.path("c2"));
  return e;
}

std::vector<BoundarySpec> parse_boundary(const json& value, const Domain& domain) {
  if (value.is_null()) return {BoundarySpec{}};
  if (!value.is_array() || value.empty())
    throw InputError("boundary", "expected a non-empty list of {\"part\": ..., \"kind\": ...}" +
                                     got(value));
  std::vector<BoundarySpec> out;
  bool any_dirichlet = false;
  for (size_t i = 0; i < value.size(); ++i) {
    const Section s(value[i], "boundary." + std::to_string(i));
    if (value[i].is_null()) throw InputError(s.path(), "expected an object {\"part\": ..., \"kind\": ...}, got null");
    s.check_keys({{"part", {}}, {"kind", {}}});
    BoundarySpec b;
    const json* part = s.get("part");
    if (!part) throw InputError(s.path("part"), "required: a boundary part name such as \"all\", \"left\", \"edge:0\"");
    b.part = read_string(*part, s.path("part"));
    domain.boundary_part(b.part, s.path("part"));  // throws InputError listing the names
    b.kind = s.kind("kind", boundary_kinds, BoundaryKind::dirichlet);
    any_dirichlet = any_dirichlet || b.kind == BoundaryKind::dirichlet;
    out.push_back(b);
  }
  if (!any_dirichlet)
    throw InputError("boundary", "every part is neumann: the Poisson problem then has no unique "
                                 "solution; make at least one part dirichlet");
  return out;
}

/// x in the closed domain: inside, or within 1e-12 of its size from a boundary segment.
bool inside_or_on_boundary(const Domain& domain, const Vec2& x) {
  if (domain.contains(x)) return true;
  const Box box = domain.bounding_box();
  const double tolerance = 1e-12 * std::max(box.width(), box.height());
  for (const BoundarySegment& segment : domain.segments()) {
    const Vec2 d = segment.b - segment.a;
    const double t = std::clamp((x - segment.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    if ((segment.a + t * d - x).norm() <= tolerance) return true;
  }
  return false;
}

NodeRegionSpec parse_region(const json& value, const std::string& path, const Domain& domain) {
  const Section s(value, path);
  NodeRegionSpec r;
  r.kind = s.kind("kind", region_kinds, r.kind);
  s.check_keys({{"kind", {}}, {"centre", {"circle"}}, {"radius", {"circle", "near"}}, {"box", {"box"}}, {"point", {"near"}}},
               name_in(region_kinds, r.kind));
  switch (r.kind) {
    case NodeRegionKind::all: break;
    case NodeRegionKind::circle: {
      const json* centre = s.get("centre");
      const json* radius = s.get("radius");
      if (!centre || !radius) throw InputError(s.path(centre ? "radius" : "centre"), "required for kind \"circle\"");
      r.centre = read_point(*centre, s.path("centre"));
      r.radius = read_positive(*radius, s.path("radius"));
      break;
    }
    case NodeRegionKind::box: {
      const json* box = s.get("box");
      if (!box) throw InputError(s.path("box"), "required for kind \"box\": [[x0, y0], [x1, y1]]");
      r.box = read_box(*box, s.path("box"));
      break;
    }
    case NodeRegionKind::near: {
      const json* point = s.get("point");
      read_domain_point(point ? *point : json("reentrant"), s.path("point"), domain, r.point);
      if (!inside_or_on_boundary(domain, r.point))
        throw InputError(s.path("point"), "expected a point of the domain (inside or on its boundary), got [" +
                                              std::to_string(r.point.x()) + ", " + std::to_string(r.point.y()) + "]");
      if (const json* v = s.get("radius"))
        r.radius = read_number(*v, s.path("radius"), ">= 0", [](double x) { return x >= 0.0; });
      break;
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Enrichment kinds: one entry per kind in `enrichment_kinds`, its JSON name, its keys and a
// function reading them into the kind's object (lib/enrichment/enrichment_functions.hpp). The
// kind's constructor checks the ranges (EnrichmentError naming the parameter); the entry's path
// is added here. to_json writes any kind from EnrichmentFunctions::describe().

constexpr Named<PolynomialFamily> polynomial_families[] = {
    {family_name(PolynomialFamily::legendre), PolynomialFamily::legendre},
    {family_name(PolynomialFamily::monomial), PolynomialFamily::monomial}};

/// An integer parameter whose range the kind checks.
int read_kind_integer(const json& value, const std::string& path) {
  try {
    return read_int(value, path, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  } catch (const InputError&) {
    throw InputError(path, "expected an integer" + got(value));
  }
}

std::shared_ptr<const EnrichmentFunctions> parse_polynomial_enrichment(const Section& s, const Domain&) {
  int degree = PolynomialEnrichment::default_degree;
  PolynomialFamily family = PolynomialEnrichment::default_family;
  if (const json* v = s.get("degree")) degree = read_kind_integer(*v, s.path("degree"));
  if (const json* v = s.get("family")) family = read_enum(*v, s.path("family"), polynomial_families);
  return std::make_shared<PolynomialEnrichment>(degree, family);
}

std::shared_ptr<const EnrichmentFunctions> parse_harmonic_enrichment(const Section& s, const Domain&) {
  int degree = HarmonicEnrichment::default_degree;
  if (const json* v = s.get("degree")) degree = read_kind_integer(*v, s.path("degree"));
  return std::make_shared<HarmonicEnrichment>(degree);
}

std::shared_ptr<const EnrichmentFunctions> parse_corner_singular_enrichment(const Section& s, const Domain& domain) {
  Vec2 corner(0.0, 0.0);
  double theta0 = 0.0, interior_angle = 1.5 * std::numbers::pi;
  read_corner(s, domain, corner, theta0, interior_angle);
  // read_corner accepts 2π typed to 12 digits; the function is defined up to 2π exactly.
  return std::make_shared<CornerSingularEnrichment>(corner, theta0, std::min(interior_angle, 2.0 * std::numbers::pi));
}

struct EnrichmentKindEntry {
  std::string_view name;
  std::vector<std::string_view> keys;  ///< the keys it reads, besides "kind" and "where"
  std::shared_ptr<const EnrichmentFunctions> (*parse)(const Section&, const Domain&);
};

const EnrichmentKindEntry enrichment_kinds[] = {
    {"polynomial", {"degree", "family"}, parse_polynomial_enrichment},
    {"harmonic", {"degree"}, parse_harmonic_enrichment},
    {"corner_singular", {"corner", "theta0", "interior_angle"}, parse_corner_singular_enrichment},
};

const EnrichmentKindEntry& read_enrichment_kind(const json* value, const std::string& path) {
  if (!value) return enrichment_kinds[0];
  if (value->is_string())
    for (const EnrichmentKindEntry& entry : enrichment_kinds)
      if (entry.name == value->get_ref<const std::string&>()) return entry;
  std::string names;
  for (std::size_t i = 0; i < std::size(enrichment_kinds); ++i) {
    names += i == 0 ? "" : (i + 1 == std::size(enrichment_kinds) ? " or " : ", ");
    names.append(1, '"').append(enrichment_kinds[i].name).append(1, '"');
  }
  throw InputError(path, "expected " + names + got(*value));
}

/// "kind", every kind's keys (each allowed for the kinds that read it) and "where".
std::vector<KeyRule> enrichment_key_rules() {
  std::vector<KeyRule> rules{{"kind", {}}};
  for (const EnrichmentKindEntry& entry : enrichment_kinds)
    for (std::string_view key : entry.keys) {
      auto rule = std::find_if(rules.begin(), rules.end(), [&](const KeyRule& r) { return r.key == key; });
      if (rule == rules.end()) rule = rules.insert(rules.end(), KeyRule{key, {}});
      rule->kinds.push_back(entry.name);
    }
  rules.push_back({"where", {}});
  return rules;
}

EnrichmentSpec parse_enrichment_function(const json& value, const std::string& path, const Domain& domain) {
  if (!value.is_object()) throw InputError(path, "expected an object {\"kind\": ..., \"where\": ...}" + got(value));
  const Section s(value, path);
  const EnrichmentKindEntry& kind = read_enrichment_kind(s.get("kind"), s.path("kind"));
  s.check_keys(enrichment_key_rules(), kind.name);
  EnrichmentSpec e;
  try {
    e.functions.functions = kind.parse(s, domain);
  } catch (const EnrichmentError& error) {
    throw InputError(s.path(error.parameter()), error.detail());
  }
  const json* where = s.get("where");
  e.where = parse_region(where ? *where : json(), s.path("where"), domain);
  return e;
}

json enrichment_functions_json(const EnrichmentFunctions& functions) {
  json entry = {{"kind", functions.kind()}};
  for (const EnrichmentParameter& p : functions.describe())
    std::visit(
        [&](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Vec2>) entry[p.name] = json::array({v.x(), v.y()});
          else entry[p.name] = v;
        },
        p.value);
  return entry;
}

DependencyHandling parse_dependencies(const json& value, const std::string& path) {
  const Section s(value, path);
  DependencyHandling d;
  d.treatment = s.kind("treatment", dependency_treatments, d.treatment);
  s.check_keys({{"detect", {}}, {"tolerance", {}}, {"greedy_limit", {}}, {"treatment", {}}, {"epsilon", {"perturb"}},
                {"max_iterations", {"perturb"}}},
               name_in(dependency_treatments, d.treatment), "treatment");
  const DependencyDetection detect = s.kind("detect", dependency_detections, DependencyDetection::all);
  d.options.local = detect == DependencyDetection::all || detect == DependencyDetection::local;
  d.options.global = detect == DependencyDetection::all || detect == DependencyDetection::global;
  if (const json* v = s.get("tolerance"))
    d.options.tolerance = read_number(*v, s.path("tolerance"), "in (0, 1)", [](double t) { return t > 0.0 && t < 1.0; });
  if (const json* v = s.get("greedy_limit")) d.options.greedy_limit = read_index(*v, s.path("greedy_limit"), 0, max_nodes);
  if (const json* v = s.get("epsilon"))
    d.perturbation.epsilon = read_number(*v, s.path("epsilon"), "in (0, 1)", [](double t) { return t > 0.0 && t < 1.0; });
  if (const json* v = s.get("max_iterations")) d.perturbation.max_iterations = read_int(*v, s.path("max_iterations"), 1, 10'000);
  return d;
}

EnrichmentSectionSpec parse_enrichment(const json& value, const Domain& domain) {
  const Section s(value, "enrichment");
  s.check_keys({{"form", {}}, {"functions", {}}, {"dependencies", {}}});
  EnrichmentSectionSpec e;
  e.form = s.kind("form", approximation_forms, e.form);
  if (const json* v = s.get("functions")) {
    if (!v->is_array())
      throw InputError(s.path("functions"), "expected a list of {\"kind\": ..., \"where\": ...}" + got(*v));
    for (size_t k = 0; k < v->size(); ++k)
      e.functions.push_back(parse_enrichment_function((*v)[k], s.path("functions") + "." + std::to_string(k), domain));
  }
  const json* dependencies = s.get("dependencies");
  e.dependencies = parse_dependencies(dependencies ? *dependencies : json(), s.path("dependencies"));
  return e;
}

EssentialOptions parse_essential(const json& value, PuKind pu, int order, const EnrichmentSectionSpec& enrichment) {
  const Section s(value, "essential");
  EssentialOptions e;
  const int degree = enrichment_needs(enrichment).polynomial_degree;
  // Resolved here, so the echo shows the value used. An enriched space has traces of degree
  // order + p: the inverse trace inequality constant, and with it the coercivity bound, grows
  // like the square of the degree (Warburton & Hesthaven 2003).
  e.nitsche_beta = default_nitsche_beta(order) * std::max(1.0, 0.25 * (degree + 1) * (degree + 1));
  const bool enriched = !enrichment.functions.empty();
  const EssentialMethod fallback = is_interpolating(pu) && !enriched ? EssentialMethod::direct : EssentialMethod::nitsche;
  e.method = s.kind("method", essential_methods, fallback);
  s.check_keys({{"method", {}}, {"beta", {"nitsche"}}, {"penalty", {"penalty"}}},
               name_in(essential_methods, e.method), "method");
  if (e.method == EssentialMethod::direct && !is_interpolating(pu))
    throw InputError(s.path("method"),
                     "\"direct\" imposition needs an interpolating PU (fe_hats, sibson, laplace); pu.kind is \"" +
                         std::string(name_in(pu_kinds, pu)) + "\": use nitsche, penalty or lagrange");
  if (e.method == EssentialMethod::direct && enriched)
    throw InputError(s.path("method"), "\"direct\" imposition sets nodal values, which an enriched space does not "
                                       "have (its enrichment functions do not vanish on the boundary): use nitsche, "
                                       "penalty or lagrange");
  if (const json* v = s.get("beta")) e.nitsche_beta = read_positive(*v, s.path("beta"));
  if (const json* v = s.get("penalty")) e.penalty = read_positive(*v, s.path("penalty"));
  return e;
}


IntegrationOptions parse_integration(const json& value, const PuSpec& pu, const NodesSpec& nodes, const Domain& domain,
                                     const EnrichmentSectionSpec& enrichment, const AnalyticFieldParams& exact) {
  const Box box = domain.bounding_box();
  const Section s(value, "integration");
  s.check_keys({{"scheme", {}}, {"cells", {}}, {"degree", {}}, {"boundary_degree", {}}, {"singular_points", {}},
                {"singular_levels", {}}});
  Index node_count = 0;
  if (nodes.kind == NodesKind::halton) node_count = nodes.count + 4 * nodes.boundary_per_edge;
  const EnrichmentNeeds needs = enrichment_needs(enrichment);
  IntegrationOptions o = default_integration(pu, node_intervals(nodes, box, node_count), needs.integration);
  if (nodes.kind == NodesKind::csv) o.cells_x = o.cells_y = 0;  // the runner sizes these
  o.scheme = s.kind("scheme", integration_schemes, o.scheme);
  if (o.scheme == IntegrationScheme::stabilized_nodal && pu.kind != PuKind::sibson && pu.kind != PuKind::laplace)
    throw InputError(s.path("scheme"),
                     "\"nodal\" (stabilized conforming nodal integration on Voronoi cells) needs a natural-neighbour "
                     "PU (sibson, laplace); pu.kind is \"" + std::string(name_in(pu_kinds, pu.kind)) + "\": use \"cells\"");
  if (const json* v = s.get("cells")) {
    const auto cells = read_index_pair(*v, s.path("cells"), "[cx, cy]", 1, 100'000);
    if (cells[0] * cells[1] > max_cells)
      throw InputError(s.path("cells"), "expected at most " + std::to_string(max_cells) +
                                            " cells in all" + got(*v));
    o.cells_x = cells[0];
    o.cells_y = cells[1];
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
    if (exact.kind == AnalyticFieldKind::corner_singular) o.singular_points.push_back(exact.corner);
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
  return o;
}

SolverOptions parse_solver(const json& value) {
  const Section s(value, "solver");
  SolverOptions o;
  o.kind = s.kind("kind", solver_kinds, o.kind);
  s.check_keys({{"kind", {}}, {"spqr_tolerance", {"automatic", "spqr"}}}, name_in(solver_kinds, o.kind));
  if (const json* v = s.get("spqr_tolerance"))
    o.spqr_tolerance = read_finite(*v, s.path("spqr_tolerance"));
  return o;
}

OutputSpec parse_output(const json& value) {
  const Section s(value, "output");
  s.check_keys({{"vtu", {}}, {"resolution", {}}, {"condition", {}}});
  OutputSpec o;
  if (const json* v = s.get("vtu")) o.vtu = read_bool(*v, s.path("vtu"));
  if (const json* v = s.get("resolution"))
    o.resolution = read_index_pair(*v, s.path("resolution"), "[nx, ny]", 2, 10'000);
  o.condition = s.kind("condition", condition_estimates, o.condition);
  return o;
}

json point_json(const Vec2& p) { return json::array({p.x(), p.y()}); }

json ring_json(const std::vector<Vec2>& ring) {
  json out = json::array();
  for (const Vec2& p : ring) out.push_back(point_json(p));
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Domain make_domain(const DomainSpec& spec) {
  if (spec.kind == DomainKind::rectangle) return Domain::rectangle(spec.box);
  return Domain::polygon(spec.outer, spec.holes);
}

ProblemSpec parse_problem(const json& problem) {
  if (!problem.is_object())
    throw InputError("", "a problem must be a JSON object {...}" + got(problem));
  const Section top(problem, "");
  top.check_keys({{"description", {}},
                  {"domain", {}},
                  {"nodes", {}},
                  {"pu", {}},
                  {"enrichment", {}},
                  {"pde", {}},
                  {"exact", {}},
                  {"boundary", {}},
                  {"essential", {}},
                  {"integration", {}},
                  {"solver", {}},
                  {"output", {}}});
  ProblemSpec spec;
  if (const json* v = top.get("description")) spec.description = read_string(*v, "description");
  spec.domain = parse_domain(member(problem, "domain"));
  const Domain domain = make_domain(spec.domain);  // validates the polygon (InputError "domain")
  spec.nodes = parse_nodes(member(problem, "nodes"));
  spec.pu = parse_pu(member(problem, "pu"));
  if (spec.pu.kind == PuKind::fe_hats &&
      (spec.domain.kind != DomainKind::rectangle || spec.nodes.kind != NodesKind::grid))
    throw InputError("pu.kind", "\"fe_hats\" needs a structured mesh: a rectangle domain and grid "
                                "nodes; got domain.kind \"" +
                                    std::string(name_in(domain_kinds, spec.domain.kind)) +
                                    "\" and nodes.kind \"" +
                                    std::string(name_in(nodes_kinds, spec.nodes.kind)) + "\"");
  spec.enrichment = parse_enrichment(member(problem, "enrichment"), domain);
  spec.pde = parse_pde(member(problem, "pde"));
  spec.exact = {parse_exact(member(problem, "exact"), domain)};
  spec.boundary = parse_boundary(member(problem, "boundary"), domain);
  spec.essential = parse_essential(member(problem, "essential"), spec.pu.kind, spec.pu.order, spec.enrichment);
  if (spec.enrichment.dependencies.treatment == DependencyTreatment::perturb &&
      spec.essential.method == EssentialMethod::lagrange)
    throw InputError("enrichment.dependencies.treatment",
                     "\"perturb\" needs a positive semi-definite system, and Lagrange multipliers make it "
                     "indefinite: use essential.method nitsche or penalty, or treatment \"remove\"");
  spec.integration =
      parse_integration(member(problem, "integration"), spec.pu, spec.nodes, domain, spec.enrichment, spec.exact.front());
  spec.solver = parse_solver(member(problem, "solver"));
  spec.output = parse_output(member(problem, "output"));
  return spec;
}

json to_json(const ProblemSpec& spec) {
  json j = json::object();
  j["description"] = spec.description;

  json& domain = j["domain"];
  domain["kind"] = name_in(domain_kinds, spec.domain.kind);
  if (spec.domain.kind == DomainKind::rectangle) {
    domain["box"] = json::array({point_json(spec.domain.box.lo), point_json(spec.domain.box.hi)});
  } else {
    domain["outer"] = ring_json(spec.domain.outer);
    domain["holes"] = json::array();
    for (const auto& hole : spec.domain.holes) domain["holes"].push_back(ring_json(hole));
  }

  json& nodes = j["nodes"];
  nodes["kind"] = name_in(nodes_kinds, spec.nodes.kind);
  switch (spec.nodes.kind) {
    case NodesKind::perturbed:
      nodes["fraction"] = spec.nodes.fraction;
      nodes["seed"] = spec.nodes.seed;
      [[fallthrough]];
    case NodesKind::grid:
      nodes["n"] = json::array({spec.nodes.n[0], spec.nodes.n[1]});
      break;
    case NodesKind::halton:
      nodes["count"] = spec.nodes.count;
      nodes["boundary_per_edge"] = spec.nodes.boundary_per_edge;
      break;
    case NodesKind::csv:
      nodes["file"] = spec.nodes.file;
      break;
  }

  json& pu = j["pu"];
  pu["kind"] = name_in(pu_kinds, spec.pu.kind);
  if (spec.pu.kind == PuKind::mls) pu["order"] = spec.pu.order;
  if (spec.pu.kind == PuKind::mls || spec.pu.kind == PuKind::shepard) {
    json& weight = pu["weight"];
    const WeightKind wk = spec.pu.weight.kind;
    weight["kind"] = name_in(weight_kinds, wk);
    if (wk == WeightKind::spline_2k || wk == WeightKind::singular || wk == WeightKind::exponential1 ||
        wk == WeightKind::exponential2)
      weight["k"] = spec.pu.weight.k;
    if (wk == WeightKind::exponential1 || wk == WeightKind::exponential2) weight["c"] = spec.pu.weight.c;
    pu["support"] = name_in(support_shapes, spec.pu.support);
    json& dilatation = pu["dilatation"];
    dilatation["kind"] = name_in(dilatation_kinds, spec.pu.dilatation.kind);
    dilatation["factor"] = spec.pu.dilatation.factor;
    if (spec.pu.dilatation.kind == DilatationKind::neighbour) dilatation["m"] = spec.pu.dilatation.m;
  }
  if (spec.pu.kind == PuKind::fe_hats) pu["element"] = name_in(fe_elements, spec.pu.element);

  json& enrichment = j["enrichment"];
  enrichment["form"] = name_in(approximation_forms, spec.enrichment.form);
  enrichment["functions"] = json::array();
  for (const EnrichmentSpec& e : spec.enrichment.functions) {
    json entry = enrichment_functions_json(*e.functions.functions);
    json& where = entry["where"];
    where["kind"] = name_in(region_kinds, e.where.kind);
    switch (e.where.kind) {
      case NodeRegionKind::all: break;
      case NodeRegionKind::circle: where.update({{"centre", point_json(e.where.centre)}, {"radius", e.where.radius}}); break;
      case NodeRegionKind::box:
        where["box"] = json::array({point_json(e.where.box.lo), point_json(e.where.box.hi)});
        break;
      case NodeRegionKind::near: where.update({{"point", point_json(e.where.point)}, {"radius", e.where.radius}}); break;
    }
    enrichment["functions"].push_back(entry);
  }
  const DependencyHandling& d = spec.enrichment.dependencies;
  json& dependencies = enrichment["dependencies"];
  dependencies["detect"] = name_in(dependency_detections, d.options.local && d.options.global ? DependencyDetection::all
                                                          : d.options.local                    ? DependencyDetection::local
                                                          : d.options.global                   ? DependencyDetection::global
                                                                                               : DependencyDetection::none);
  dependencies["tolerance"] = d.options.tolerance;
  dependencies["greedy_limit"] = d.options.greedy_limit;
  dependencies["treatment"] = name_in(dependency_treatments, d.treatment);
  if (d.treatment == DependencyTreatment::perturb) {
    dependencies["epsilon"] = d.perturbation.epsilon;
    dependencies["max_iterations"] = d.perturbation.max_iterations;
  }

  j["pde"] = {{"kind", name_in(pde_kinds, spec.pde.kind)}};

  json& exact = j["exact"];
  const AnalyticFieldParams& field = spec.exact.front();
  exact["kind"] = name_in(field_kinds, field.kind);
  switch (field.kind) {
    case AnalyticFieldKind::polynomial: exact["degree"] = field.degree; break;
    case AnalyticFieldKind::exponential:
      exact["a"] = field.a;
      exact["centre"] = point_json(field.centre);
      break;
    case AnalyticFieldKind::linear:
      exact["c0"] = field.c0;
      exact["c1"] = field.c1;
      exact["c2"] = field.c2;
      break;
    case AnalyticFieldKind::corner_singular:
      exact["corner"] = point_json(field.corner);
      exact["theta0"] = field.theta0;
      exact["interior_angle"] = field.interior_angle;
      break;
    case AnalyticFieldKind::sin_sinh: break;
  }

  j["boundary"] = json::array();
  for (const BoundarySpec& b : spec.boundary)
    j["boundary"].push_back({{"part", b.part}, {"kind", name_in(boundary_kinds, b.kind)}});

  json& essential = j["essential"];
  essential["method"] = name_in(essential_methods, spec.essential.method);
  if (spec.essential.method == EssentialMethod::nitsche) essential["beta"] = spec.essential.nitsche_beta;
  if (spec.essential.method == EssentialMethod::penalty) essential["penalty"] = spec.essential.penalty;

  json& integration = j["integration"];
  if (spec.integration.cells_x > 0 && spec.integration.cells_y > 0)
    integration["cells"] = json::array({spec.integration.cells_x, spec.integration.cells_y});
  integration["scheme"] = name_in(integration_schemes, spec.integration.scheme);
  integration["degree"] = spec.integration.degree;
  integration["boundary_degree"] = spec.integration.boundary_degree;
  if (!spec.integration.singular_points.empty()) {
    integration["singular_points"] = ring_json(spec.integration.singular_points);
    integration["singular_levels"] = spec.integration.singular_levels;
  }

  json& solver = j["solver"];
  solver["kind"] = name_in(solver_kinds, spec.solver.kind);
  if (spec.solver.kind == SolverKind::automatic || spec.solver.kind == SolverKind::spqr)
    solver["spqr_tolerance"] = spec.solver.spqr_tolerance;

  j["output"] = {{"vtu", spec.output.vtu},
                 {"resolution", json::array({spec.output.resolution[0], spec.output.resolution[1]})},
                 {"condition", name_in(condition_estimates, spec.output.condition)}};
  return j;
}

json load_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const size_t end = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    size_t line = 1, column = 1;
    for (size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string reason = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..." ->
    // keep what follows the position, which says what was expected.
    if (const size_t colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
    throw InputError(path, "JSON syntax error at line " + std::to_string(line) + ", column " +
                               std::to_string(column) + ": " + reason);
  }
}

std::string_view spec_name(DomainKind kind) { return name_in(domain_kinds, kind); }
std::string_view spec_name(NodesKind kind) { return name_in(nodes_kinds, kind); }
std::string_view spec_name(PuKind kind) { return name_in(pu_kinds, kind); }
std::string_view spec_name(WeightKind kind) { return name_in(weight_kinds, kind); }
std::string_view spec_name(SupportShape shape) { return name_in(support_shapes, shape); }
std::string_view spec_name(DilatationKind kind) { return name_in(dilatation_kinds, kind); }
std::string_view spec_name(FeElement element) { return name_in(fe_elements, element); }
std::string_view spec_name(PdeKind kind) { return name_in(pde_kinds, kind); }
std::string_view spec_name(AnalyticFieldKind kind) { return name_in(field_kinds, kind); }
std::string_view spec_name(BoundaryKind kind) { return name_in(boundary_kinds, kind); }
std::string_view spec_name(EssentialMethod method) { return name_in(essential_methods, method); }
std::string_view spec_name(SolverKind kind) { return name_in(solver_kinds, kind); }
std::string_view spec_name(ConditionMode estimate) { return name_in(condition_estimates, estimate); }

}  // namespace pum
