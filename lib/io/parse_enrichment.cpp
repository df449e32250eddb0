#include "io/parse_sections.hpp"

#include <algorithm>
#include <limits>
#include <numbers>
#include <type_traits>
#include <variant>

#include "enrichment/corner_singular_enrichment.hpp"
#include "enrichment/crack_tip_enrichment.hpp"
#include "enrichment/heaviside_enrichment.hpp"
#include "enrichment/harmonic_enrichment.hpp"
#include "enrichment/plane_wave_enrichment.hpp"
#include "enrichment/polynomial_enrichment.hpp"
#include "geometry/polygon.hpp"
#include "io/parse_helpers.hpp"

namespace pum::parse {

// The enrichment section (docs/problem-format.md, "enrichment"): its names, its parser and its echo.
namespace {

constexpr Named<ApproximationForm> approximation_forms[] = {{"pum", ApproximationForm::pum},
                                                            {"hp_cloud", ApproximationForm::hp_cloud}};
constexpr Named<NodeRegionKind> region_kinds[] = {{"all", NodeRegionKind::all},
                                                  {"circle", NodeRegionKind::circle},
                                                  {"box", NodeRegionKind::box},
                                                  {"near", NodeRegionKind::near}};
constexpr Named<DependencyTreatment> dependency_treatments[] = {{"auto", DependencyTreatment::automatic},
                                                                {"remove", DependencyTreatment::remove},
                                                                {"perturb", DependencyTreatment::perturb}};
enum class DependencyDetection { all, local, global, none };
constexpr Named<DependencyDetection> dependency_detections[] = {{"all", DependencyDetection::all},
                                                                {"local", DependencyDetection::local},
                                                                {"global", DependencyDetection::global},
                                                                {"none", DependencyDetection::none}};

/// x in the closed domain: inside, or within 1e-12 of its size from a boundary segment.
bool inside_or_on_boundary(const Domain& domain, const Vec2& x) {
  if (domain.contains(x)) return true;
  const Box box = domain.bounding_box();
  const double tolerance = 1e-12 * std::max(box.width(), box.height());
  for (const BoundarySegment& segment : domain.segments())
    if (project_to_segment(x, segment.a, segment.b).distance <= tolerance) return true;
  return false;
}

NodeRegionSpec parse_region(const json& value, const std::string& path, const Domain& domain) {
  const Section s(value, path);
  NodeRegionSpec r;
  r.kind = s.kind("kind", region_kinds, r.kind);
  s.check_keys({{"kind", {}}, {"centre", {"circle"}}, {"radius", {"circle", "near"}}, {"box", {"box"}}, {"point", {"near"}}},
               name_in(region_kinds, r.kind));
  switch (r.kind) {
    case NodeRegionKind::crack_cut:
    case NodeRegionKind::crack_tip:  // not in region_kinds: never read from a file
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

// Enrichment kinds: one entry per kind in `enrichment_kinds`, its JSON name, its keys and a
// function reading them into the kind's object (lib/enrichment/enrichment_functions.hpp). The
// kind's constructor checks the ranges (EnrichmentError naming the parameter); the entry's path
// is added here. The echo writes any kind from EnrichmentFunctions::describe().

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

std::shared_ptr<const EnrichmentFunctions> parse_plane_wave_enrichment(const Section& s, const Domain&) {
  int directions = PlaneWaveEnrichment::default_directions;
  double theta0 = 0.0;
  if (const json* v = s.get("directions")) directions = read_kind_integer(*v, s.path("directions"));
  const json* k = s.get("k");
  if (!k) throw InputError(s.path("k"), "required for kind \"plane_wave\": the waves' wave number k > 0 (1/length)");
  const double wave_number = read_positive(*k, s.path("k"));
  if (const json* v = s.get("theta0")) theta0 = read_finite(*v, s.path("theta0"));
  int band_degree = 0;
  if (const json* v = s.get("band_degree")) band_degree = read_kind_integer(*v, s.path("band_degree"));
  return std::make_shared<PlaneWaveEnrichment>(directions, wave_number, theta0, band_degree);
}

// The crack kinds select their nodes from the crack (enrichment/crack_selection.hpp), not from a
// "where": their parsers make the entries with their regions, one per tip for crack_tip.

constexpr Named<BranchFunctions> branch_functions[] = {{"scalar", BranchFunctions::scalar},
                                                       {"elastic", BranchFunctions::elastic}};
enum class TipChoice { start, end, all };
enum class TipBlending { none, cutoff };
constexpr Named<TipBlending> tip_blendings[] = {{"none", TipBlending::none}, {"cutoff", TipBlending::cutoff}};
constexpr Named<TipChoice> tip_choices[] = {{"start", TipChoice::start}, {"end", TipChoice::end}, {"all", TipChoice::all}};

int read_crack_index(const Section& s, const ParsedCracks& cracks) {
  const json* v = s.get("crack");
  const int count = static_cast<int>(cracks.geometry.size());
  if (count == 0)
    throw InputError(s.path("crack"), "the problem has no cracks: add a \"cracks\" section to enrich along one");
  if (!v) return 0;
  return read_int(*v, s.path("crack"), 0, count - 1);
}

std::vector<EnrichmentSpec> heaviside_entries(int crack, const ParsedCracks& cracks) {
  EnrichmentSpec e;
  e.functions.functions = std::make_shared<HeavisideEnrichment>(crack, cracks.geometry[static_cast<std::size_t>(crack)]);
  e.where.kind = NodeRegionKind::crack_cut;
  e.where.crack = crack;
  return {e};
}

std::vector<EnrichmentSpec> crack_tip_entries(int crack, const std::vector<CrackEnd>& ends, BranchFunctions functions,
                                              int terms, double radius, const ParsedCracks& cracks,
                                              TipCutoff cutoff = {}) {
  std::vector<EnrichmentSpec> out;
  const Crack& geometry = *cracks.geometry[static_cast<std::size_t>(crack)];
  for (CrackEnd end : ends) {
    EnrichmentSpec e;
    e.functions.functions =
        std::make_shared<CrackTipEnrichment>(crack, end, geometry.frame(end), functions, terms, cutoff);
    e.where.kind = NodeRegionKind::crack_tip;
    e.where.crack = crack;
    e.where.tip = end;
    e.where.radius = radius;
    e.where.cutoff_inner = cutoff.inner;
    e.where.cutoff_outer = cutoff.outer;
    out.push_back(e);
  }
  return out;
}

std::vector<EnrichmentSpec> parse_heaviside_enrichment(const Section& s, const ParsedCracks& cracks, BranchFunctions) {
  return heaviside_entries(read_crack_index(s, cracks), cracks);
}

/// `default_functions`: the branch functions of the PDE (scalar, or elastic for elasticity).
std::vector<EnrichmentSpec> parse_crack_tip_enrichment(const Section& s, const ParsedCracks& cracks,
                                                       BranchFunctions default_functions) {
  const int crack = read_crack_index(s, cracks);
  const Crack& geometry = *cracks.geometry[static_cast<std::size_t>(crack)];
  const TipChoice choice = s.kind("tip", tip_choices, TipChoice::all);
  std::vector<CrackEnd> ends;
  if (choice == TipChoice::all) {
    ends = geometry.tip_ends();
    if (ends.empty())
      throw InputError(s.path("tip"), "crack " + std::to_string(crack) +
                                          " has no tip: both its ends lie on the domain's boundary");
  } else {
    const CrackEnd end = choice == TipChoice::start ? CrackEnd::start : CrackEnd::end;
    if (!geometry.is_tip(end))
      throw InputError(s.path("tip"), "the " + std::string(end_name(end)) + " of crack " + std::to_string(crack) +
                                          " lies on the domain's boundary (an edge crack starts there): it is not a tip");
    ends.push_back(end);
  }
  const BranchFunctions functions = s.kind("functions", branch_functions, default_functions);
  const int terms = s.get("terms") ? read_kind_integer(*s.get("terms"), s.path("terms")) : 1;
  double radius = 0.0;
  if (const json* v = s.get("radius")) radius = read_positive(*v, s.path("radius"));
  TipCutoff cutoff;
  if (s.kind("blending", tip_blendings, TipBlending::none) == TipBlending::cutoff) {
    const json* radii = s.get("cutoff_radii");
    if (!radii)
      throw InputError(s.path("cutoff_radii"), "required for blending \"cutoff\": [r0, r1], 0 <= r0 < r1, χ = 1 "
                                               "for r <= r0 and 0 for r >= r1 about the tip");
    const Vec2 r = read_point(*radii, s.path("cutoff_radii"));
    if (!(r.x() >= 0.0 && r.x() < r.y()))
      throw InputError(s.path("cutoff_radii"), "expected [r0, r1] with 0 <= r0 < r1" + got(*radii));
    if (s.get("radius"))
      throw InputError(s.path("radius"), "not with blending \"cutoff\": its nodes are those whose supports meet "
                                         "the disc of radius r1 (cutoff_radii)");
    cutoff = {r.x(), r.y()};
  } else if (s.get("cutoff_radii")) {
    throw InputError(s.path("cutoff_radii"), "only with \"blending\": \"cutoff\"");
  }
  return crack_tip_entries(crack, ends, functions, terms, radius, cracks, cutoff);
}

struct EnrichmentKindEntry {
  std::string_view name;
  std::vector<std::string_view> keys;  ///< the keys it reads, besides "kind" and "where"
  std::shared_ptr<const EnrichmentFunctions> (*parse)(const Section&, const Domain&);
  /// The crack kinds instead (no "where").
  std::vector<EnrichmentSpec> (*parse_crack)(const Section&, const ParsedCracks&, BranchFunctions) = nullptr;
};

const EnrichmentKindEntry enrichment_kinds[] = {
    {"polynomial", {"degree", "family"}, parse_polynomial_enrichment},
    {"harmonic", {"degree"}, parse_harmonic_enrichment},
    {"corner_singular", {"corner", "theta0", "interior_angle"}, parse_corner_singular_enrichment},
    {"plane_wave", {"directions", "k", "theta0", "band_degree"}, parse_plane_wave_enrichment},
    {"heaviside", {"crack"}, nullptr, parse_heaviside_enrichment},
    {"crack_tip", {"crack", "tip", "functions", "terms", "radius", "blending", "cutoff_radii"}, nullptr,
     parse_crack_tip_enrichment},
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
  KeyRule where{"where", {}};
  for (const EnrichmentKindEntry& entry : enrichment_kinds)
    if (entry.parse) where.kinds.push_back(entry.name);
  rules.push_back(where);
  return rules;
}

std::vector<EnrichmentSpec> parse_enrichment_function(const json& value, const std::string& path, const Domain& domain,
                                                      const ParsedCracks& cracks, BranchFunctions tip_functions) {
  if (!value.is_object()) throw InputError(path, "expected an object {\"kind\": ..., \"where\": ...}" + got(value));
  const Section s(value, path);
  const EnrichmentKindEntry& kind = read_enrichment_kind(s.get("kind"), s.path("kind"));
  s.check_keys(enrichment_key_rules(), kind.name);
  try {
    if (kind.parse_crack) return kind.parse_crack(s, cracks, tip_functions);
    EnrichmentSpec e;
    e.functions.functions = kind.parse(s, domain);
    const json* where = s.get("where");
    e.where = parse_region(where ? *where : json(), s.path("where"), domain);
    return {e};
  } catch (const EnrichmentError& error) {
    throw InputError(s.path(error.parameter()), error.detail());
  }
}

/// The entries a crack gets when the file gives none for it (CrackEnrichment::automatic): the jump
/// and the tip functions of the PDE (the leading scalar term, or the four elastic functions) at every
/// tip, topological or within the crack's tip_radius.
void add_default_crack_enrichment(EnrichmentSectionSpec& e, const ParsedCracks& cracks, BranchFunctions tip_functions) {
  for (std::size_t k = 0; k < cracks.specs.size(); ++k) {
    if (cracks.specs[k].enrichment != CrackEnrichment::automatic) continue;
    const int crack = static_cast<int>(k);
    const bool explicit_entry = std::any_of(e.functions.begin(), e.functions.end(), [&](const EnrichmentSpec& f) {
      return (f.where.kind == NodeRegionKind::crack_cut || f.where.kind == NodeRegionKind::crack_tip) &&
             f.where.crack == crack;
    });
    if (explicit_entry) continue;
    for (EnrichmentSpec& f : heaviside_entries(crack, cracks)) e.functions.push_back(std::move(f));
    const std::vector<CrackEnd> ends = cracks.geometry[k]->tip_ends();
    for (EnrichmentSpec& f : crack_tip_entries(crack, ends, tip_functions, 1, cracks.tip_radius[k], cracks))
      e.functions.push_back(std::move(f));
  }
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
  s.check_keys({{"detect", {}}, {"tolerance", {}}, {"greedy_limit", {}}, {"treatment", {}}, {"epsilon", {"perturb", "auto"}},
                {"max_iterations", {"perturb", "auto"}}, {"orthonormalise", {}}, {"svd_threshold", {}}, {"screen", {}},
                {"dense_limit", {}}, {"method", {}}},
               name_in(dependency_treatments, d.treatment), "treatment");
  if (const json* v = s.get("orthonormalise")) {
    if (!v->is_boolean()) throw InputError(s.path("orthonormalise"), "expected true or false" + got(*v));
    if (v->get<bool>()) d.orthonormalise = OrthonormalisationOptions{};
  }
  if (const json* v = s.get("svd_threshold")) {
    if (!d.orthonormalise)
      throw InputError(s.path("svd_threshold"), "only with \"orthonormalise\": true (the per-node SVD)");
    d.orthonormalise->threshold =
        read_number(*v, s.path("svd_threshold"), "in (0, 1)", [](double t) { return t > 0.0 && t < 1.0; });
  }
  const DependencyDetection detect = s.kind("detect", dependency_detections, DependencyDetection::all);
  d.options.local = detect == DependencyDetection::all || detect == DependencyDetection::local;
  d.options.global = detect == DependencyDetection::all || detect == DependencyDetection::global;
  if (const json* v = s.get("tolerance"))
    d.options.tolerance = read_number(*v, s.path("tolerance"), "in (0, 1)", [](double t) { return t > 0.0 && t < 1.0; });
  if (const json* v = s.get("greedy_limit")) d.options.greedy_limit = read_index(*v, s.path("greedy_limit"), 0, max_nodes);
  if (const json* v = s.get("screen")) {
    d.stiffness_screen = v->is_string() && v->get<std::string>() == "stiffness";
    if (v->is_boolean()) d.options.screen = v->get<bool>();
    else if (!(v->is_string() && (v->get<std::string>() == "auto" || d.stiffness_screen)))
      throw InputError(s.path("screen"), "expected \"stiffness\", \"auto\", true or false" + got(*v));
  }
  if (const json* v = s.get("method")) {
    if (v->is_string() && v->get<std::string>() == "auto") d.options.method = DependencyMethod::automatic;
    else if (v->is_string() && v->get<std::string>() == "exact") d.options.method = DependencyMethod::exact;
    else throw InputError(s.path("method"), "expected \"auto\" or \"exact\"" + got(*v));
  }
  if (const json* v = s.get("dense_limit")) d.options.dense_limit = read_index(*v, s.path("dense_limit"), 0, 10'000);
  if (const json* v = s.get("epsilon"))
    d.perturbation.epsilon = read_number(*v, s.path("epsilon"), "in (0, 1)", [](double t) { return t > 0.0 && t < 1.0; });
  if (const json* v = s.get("max_iterations")) d.perturbation.max_iterations = read_int(*v, s.path("max_iterations"), 1, 10'000);
  return d;
}

}  // namespace

EnrichmentSectionSpec parse_enrichment(const json& value, const Domain& domain, const ParsedCracks& cracks,
                                       BranchFunctions tip_functions) {
  const Section s(value, "enrichment");
  s.check_keys({{"form", {}}, {"functions", {}}, {"dependencies", {}}});
  EnrichmentSectionSpec e;
  e.form = s.kind("form", approximation_forms, e.form);
  if (const json* v = s.get("functions")) {
    if (!v->is_array())
      throw InputError(s.path("functions"), "expected a list of {\"kind\": ..., \"where\": ...}" + got(*v));
    for (size_t k = 0; k < v->size(); ++k)
      for (EnrichmentSpec& f :
           parse_enrichment_function((*v)[k], s.path("functions") + "." + std::to_string(k), domain, cracks,
                                     tip_functions))
        e.functions.push_back(std::move(f));
  }
  add_default_crack_enrichment(e, cracks, tip_functions);
  const json* dependencies = s.get("dependencies");
  e.dependencies = parse_dependencies(dependencies ? *dependencies : json(), s.path("dependencies"));
  return e;
}

json enrichment_json(const EnrichmentSectionSpec& spec) {
  json enrichment;
  enrichment["form"] = name_in(approximation_forms, spec.form);
  enrichment["functions"] = json::array();
  for (const EnrichmentSpec& e : spec.functions) {
    json entry = enrichment_functions_json(*e.functions.functions);
    if (e.where.kind == NodeRegionKind::crack_cut || e.where.kind == NodeRegionKind::crack_tip) {
      if (e.where.kind == NodeRegionKind::crack_tip && e.where.radius > 0.0) entry["radius"] = e.where.radius;
      enrichment["functions"].push_back(entry);
      continue;
    }
    json& where = entry["where"];
    where["kind"] = name_in(region_kinds, e.where.kind);
    switch (e.where.kind) {
      case NodeRegionKind::all: break;
      case NodeRegionKind::circle: where.update({{"centre", point_json(e.where.centre)}, {"radius", e.where.radius}}); break;
      case NodeRegionKind::box:
        where["box"] = json::array({point_json(e.where.box.lo), point_json(e.where.box.hi)});
        break;
      case NodeRegionKind::near: where.update({{"point", point_json(e.where.point)}, {"radius", e.where.radius}}); break;
      case NodeRegionKind::crack_cut:
      case NodeRegionKind::crack_tip: break;  // written above
    }
    enrichment["functions"].push_back(entry);
  }
  const DependencyHandling& d = spec.dependencies;
  json& dependencies = enrichment["dependencies"];
  dependencies["detect"] = name_in(dependency_detections, d.options.local && d.options.global ? DependencyDetection::all
                                                          : d.options.local                    ? DependencyDetection::local
                                                          : d.options.global                   ? DependencyDetection::global
                                                                                               : DependencyDetection::none);
  dependencies["tolerance"] = d.options.tolerance;
  dependencies["greedy_limit"] = d.options.greedy_limit;
  dependencies["screen"] = d.options.screen ? json(*d.options.screen) : json(d.stiffness_screen ? "stiffness" : "auto");
  dependencies["dense_limit"] = d.options.dense_limit;
  dependencies["method"] = d.options.method == DependencyMethod::exact ? "exact" : "auto";
  dependencies["treatment"] = name_in(dependency_treatments, d.treatment);
  if (d.orthonormalise) {
    dependencies["orthonormalise"] = true;
    dependencies["svd_threshold"] = d.orthonormalise->threshold;
  }
  if (d.treatment == DependencyTreatment::perturb) {
    dependencies["epsilon"] = d.perturbation.epsilon;
    dependencies["max_iterations"] = d.perturbation.max_iterations;
  }

  return enrichment;
}

}  // namespace pum::parse
