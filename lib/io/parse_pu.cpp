#include "io/parse_sections.hpp"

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
  if (const json* v = s.get("factor")) d.factor = read_positive(*v, s.path("factor"));
  if (const json* v = s.get("m")) d.m = read_index(*v, s.path("m"), 1, 100);
  return d;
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
  }
  if (spec.kind == PuKind::fe_hats) pu["element"] = name_in(fe_elements, spec.element);
  return pu;
}

}  // namespace pum::parse
