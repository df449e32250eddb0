#include "io/parse_sections.hpp"

#include "io/parse_helpers.hpp"

namespace pum::parse {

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

json domain_json(const DomainSpec& spec) {
  json domain;
  domain["kind"] = name_in(domain_kinds, spec.kind);
  if (spec.kind == DomainKind::rectangle) {
    domain["box"] = json::array({point_json(spec.box.lo), point_json(spec.box.hi)});
  } else {
    domain["outer"] = ring_json(spec.outer);
    domain["holes"] = json::array();
    for (const auto& hole : spec.holes) domain["holes"].push_back(ring_json(hole));
  }
  return domain;
}

}  // namespace pum::parse
