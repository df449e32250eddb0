#include "io/parse_sections.hpp"

#include "io/parse_helpers.hpp"

namespace pum::parse {

PdeSpec parse_pde(const json& value) {
  const Section s(value, "pde");
  PdeSpec p;
  p.kind = s.kind("kind", pde_kinds, p.kind);
  s.check_keys({{"kind", {}}}, name_in(pde_kinds, p.kind));
  return p;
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

json pde_json(const PdeSpec& spec) { return {{"kind", name_in(pde_kinds, spec.kind)}}; }

json exact_json(const AnalyticFieldParams& field) {
  json exact;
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
  return exact;
}

}  // namespace pum::parse
