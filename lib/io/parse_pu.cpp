#include "io/parse_sections.hpp"

#include <cmath>
#include <fstream>

#include "io/parse_helpers.hpp"

namespace pum::parse {

namespace {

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
  // Bounded: past ~1000 spacings every support covers the domain, every Shepard/MLS function is
  // nearly the same and the weights' derivatives underflow (the fuzzer's factor 1e308 crashed
  // the solver).
  if (const json* v = s.get("factor"))
    d.factor = read_number(*v, s.path("factor"), "in (0, 1000]", [](double f) { return f > 0.0 && f <= 1000.0; });
  if (const json* v = s.get("m")) d.m = read_index(*v, s.path("m"), 1, 100);
  return d;
}

constexpr Named<SupportCriterionKind> support_criterion_kinds[] = {{"visibility", SupportCriterionKind::visibility},
                                                                   {"diffraction", SupportCriterionKind::diffraction},
                                                                   {"transparency", SupportCriterionKind::transparency}};

// pu.support_criterion (Fries & Matthies 2004, §6.4.1–6.4.3): only what differs from the defaults.
SupportCriterionParams parse_support_criterion(const json& value, const std::string& path, double& max_enlargement,
                                               bool& cut_shadows, bool& domain_boundary) {
  if (!value.is_object())
    throw InputError(path, "expected {\"kind\": \"visibility\" | \"diffraction\" | \"transparency\", ...}" + got(value));
  const Section s(value, path);
  SupportCriterionParams c;
  c.kind = s.kind("kind", support_criterion_kinds, c.kind);
  s.check_keys({{"kind", {}},
                {"gamma", {"diffraction", "transparency"}},
                {"opaque_distance", {"transparency"}},
                {"near_lift", {"transparency"}},
                {"max_enlargement", {}},
                {"cut_shadows", {"visibility"}},
                {"domain_boundary", {}}},
               name_in(support_criterion_kinds, c.kind));
  if (const json* v = s.get("gamma"))
    c.gamma = read_number(*v, s.path("gamma"), c.kind == SupportCriterionKind::diffraction ? ">= 1 for diffraction" : ">= 2 for transparency",
                          [&](double g) { return std::isfinite(g) && g >= (c.kind == SupportCriterionKind::diffraction ? 1.0 : 2.0); });
  if (const json* v = s.get("opaque_distance")) c.opaque_distance = read_positive(*v, s.path("opaque_distance"));
  if (const json* v = s.get("near_lift"))
    c.near_lift = read_number(*v, s.path("near_lift"), "in [0, 1) (a fraction of the support radius)",
                              [](double f) { return f >= 0.0 && f < 1.0; });
  if (const json* v = s.get("max_enlargement"))
    max_enlargement = read_number(*v, s.path("max_enlargement"), "in [1, 4]",
                                  [](double f) { return f >= 1.0 && f <= 4.0; });
  for (const auto& [key, flag] : {std::pair<const char*, bool*>{"cut_shadows", &cut_shadows}, {"domain_boundary", &domain_boundary}})
    if (const json* v = s.get(key)) {
      if (!v->is_boolean()) throw InputError(s.path(key), "expected true or false" + got(*v));
      *flag = v->get<bool>();
    }
  validate(c);
  return c;
}

LocalRefinement parse_refinement(const json& value, const std::string& path) {
  if (!value.is_object())
    throw InputError(path, "expected {\"point\": [x, y] or \"polyline\": [[x, y], ...], \"size\": s, \"radius\": r[, \"inner_radius\": r0]}" + got(value));
  const Section s(value, path);
  s.check_keys({{"point", {}}, {"polyline", {}}, {"size", {}}, {"radius", {}}, {"inner_radius", {}}});
  LocalRefinement r;
  const json* point = s.get("point");
  const json* polyline = s.get("polyline");
  if (point && polyline) throw InputError(s.path("polyline"), "give \"point\" or \"polyline\", not both");
  if (!point && !polyline) throw InputError(s.path("point"), "required for a refinement (or \"polyline\")");
  for (const char* key : {"size", "radius"})
    if (!s.get(key)) throw InputError(s.path(key), "required for a refinement");
  if (point) r.point = read_point(*point, s.path("point"));
  if (polyline) {
    if (!polyline->is_array() || polyline->size() < 2)
      throw InputError(s.path("polyline"), "expected a list of >= 2 points [[x, y], ...]" + got(*polyline));
    for (std::size_t j = 0; j < polyline->size(); ++j)
      r.polyline.push_back(read_point((*polyline)[j], s.path("polyline") + "." + std::to_string(j)));
  }
  r.size = read_positive(*s.get("size"), s.path("size"));
  r.radius = read_positive(*s.get("radius"), s.path("radius"));
  if (const json* v = s.get("inner_radius"))
    r.inner_radius = read_number(*v, s.path("inner_radius"), "in [0, radius) = [0, " + std::to_string(r.radius) + ")",
                                 [&](double r0) { return r0 >= 0.0 && r0 < r.radius; });
  return r;
}

FeMeshSpec parse_mesh(const json& value, const std::string& path) {
  const Section s(value, path);
  FeMeshSpec m;
  m.kind = s.kind("kind", fe_mesh_kinds, m.kind);
  s.check_keys({{"kind", {}},
                {"size", {"generated"}},
                {"min_angle", {"generated"}},
                {"refine_near", {"generated"}},
                {"file", {"gmsh"}}},
               name_in(fe_mesh_kinds, m.kind));
  if (m.kind == FeMeshKind::generated) {
    const json* size = s.get("size");
    if (!size) throw InputError(s.path("size"), "required for kind \"generated\": the longest edge of the triangles");
    m.generated.size = read_positive(*size, s.path("size"));
    if (const json* v = s.get("min_angle"))
      m.generated.min_angle_degrees =
          read_number(*v, s.path("min_angle"), "in (0, 33.8] (degrees; CGAL's mesher may not terminate above)",
                      [](double a) { return a > 0.0 && a <= max_mesh_angle_degrees; });
    if (const json* v = s.get("refine_near")) {
      if (!v->is_array()) throw InputError(s.path("refine_near"), "expected a list of {point or polyline, size, radius}" + got(*v));
      for (std::size_t k = 0; k < v->size(); ++k)
        m.generated.refine_near.push_back(parse_refinement((*v)[k], s.path("refine_near") + "." + std::to_string(k)));
    }
  } else if (m.kind == FeMeshKind::gmsh) {
    const json* file = s.get("file");
    if (!file) throw InputError(s.path("file"), "required for kind \"gmsh\": a Gmsh 4.1 ASCII .msh file");
    m.file = read_string(*file, s.path("file"));
    if (m.file.empty() || !std::ifstream(m.file))
      throw InputError(s.path("file"), "cannot open \"" + m.file + "\" (paths are relative to the working directory)");
  }
  return m;
}

json mesh_json(const FeMeshSpec& m) {
  json j;
  j["kind"] = name_in(fe_mesh_kinds, m.kind);
  if (m.kind == FeMeshKind::generated) {
    j["size"] = m.generated.size;
    j["min_angle"] = m.generated.min_angle_degrees;
    json refine = json::array();
    for (const LocalRefinement& r : m.generated.refine_near) {
      json entry = {{"size", r.size}, {"radius", r.radius}, {"inner_radius", r.inner_radius}};
      if (r.polyline.empty()) {
        entry["point"] = point_json(r.point);
      } else {
        json& vertices = entry["polyline"] = json::array();
        for (const Vec2& p : r.polyline) vertices.push_back(point_json(p));
      }
      refine.push_back(std::move(entry));
    }
    j["refine_near"] = refine;
  } else if (m.kind == FeMeshKind::gmsh) {
    j["file"] = m.file;
  }
  return j;
}

}  // namespace

PuSpec parse_pu(const json& value) {
  const Section s(value, "pu");
  PuSpec p;
  p.kind = s.kind("kind", pu_kinds, PuKind::mls);
  s.check_keys({{"kind", {}},
                {"order", {"mls"}},
                {"weight", {"shepard", "mls"}},
                {"support", {"shepard", "mls"}},
                {"dilatation", {"shepard", "mls"}},
                {"support_criterion", {"shepard", "mls"}},
                {"crack_constraints", {"sibson", "laplace"}},
                {"element", {"fe_hats"}},
                {"mesh", {"fe_hats"}}},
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
  if (const json* v = s.get("support_criterion")) {
    p.support_criterion = parse_support_criterion(*v, s.path("support_criterion"), p.max_enlargement, p.cut_shadows,
                                                  p.domain_boundary);
    if (p.support == SupportShape::rectangle)
      throw InputError(s.path("support_criterion"), "needs circular supports (pu.support \"circle\"): the criterion "
                                                    "replaces the one distance |x - x_i| of a circular weight");
  }
  if (const json* v = s.get("crack_constraints")) {
    if (!v->is_boolean()) throw InputError(s.path("crack_constraints"), "expected true or false" + got(*v));
    p.crack_constraints = v->get<bool>();
  }
  if (const json* v = s.get("element")) p.element = read_enum(*v, s.path("element"), fe_elements);
  if (const json* v = s.get("mesh")) {
    p.mesh = parse_mesh(*v, s.path("mesh"));
    if (p.mesh.kind != FeMeshKind::structured && p.element != FeElement::p1_triangle)
      throw InputError(s.path("element"), "an unstructured mesh (pu.mesh.kind \"" +
                                              std::string(name_in(fe_mesh_kinds, p.mesh.kind)) +
                                              "\") has P1 triangles only: use \"p1_triangle\"");
  }
  return p;
}

json pu_json(const PuSpec& spec) {
  json pu;
  pu["kind"] = name_in(pu_kinds, spec.kind);
  if (spec.kind == PuKind::mls) pu["order"] = spec.order;
  if (spec.kind == PuKind::mls || spec.kind == PuKind::shepard) {
    json& weight = pu["weight"];
    const WeightKind wk = spec.weight.kind;
    weight["kind"] = name_in(weight_kinds, wk);
    if (wk == WeightKind::spline_2k || wk == WeightKind::singular || wk == WeightKind::exponential1 ||
        wk == WeightKind::exponential2)
      weight["k"] = spec.weight.k;
    if (wk == WeightKind::exponential1 || wk == WeightKind::exponential2) weight["c"] = spec.weight.c;
    pu["support"] = name_in(support_shapes, spec.support);
    json& dilatation = pu["dilatation"];
    dilatation["kind"] = name_in(dilatation_kinds, spec.dilatation.kind);
    dilatation["factor"] = spec.dilatation.factor;
    if (spec.dilatation.kind == DilatationKind::neighbour) dilatation["m"] = spec.dilatation.m;
    if (const auto& c = spec.support_criterion) {
      json& criterion = pu["support_criterion"];
      criterion["kind"] = name_in(support_criterion_kinds, c->kind);
      if (c->kind != SupportCriterionKind::visibility) criterion["gamma"] = c->gamma;
      if (c->kind == SupportCriterionKind::transparency && c->opaque_distance > 0.0)
        criterion["opaque_distance"] = c->opaque_distance;
      if (c->kind == SupportCriterionKind::transparency) criterion["near_lift"] = c->near_lift;
      criterion["max_enlargement"] = spec.max_enlargement;
      if (c->kind == SupportCriterionKind::visibility) criterion["cut_shadows"] = spec.cut_shadows;
      criterion["domain_boundary"] = spec.domain_boundary;
    }
  }
  if ((spec.kind == PuKind::sibson || spec.kind == PuKind::laplace) && spec.crack_constraints)
    pu["crack_constraints"] = true;
  if (spec.kind == PuKind::fe_hats) pu["element"] = name_in(fe_elements, spec.element);
  if (has_unstructured_mesh(spec)) pu["mesh"] = mesh_json(spec.mesh);
  return pu;
}

}  // namespace pum::parse
