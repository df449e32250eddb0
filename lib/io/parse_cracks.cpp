#include <memory>

#include "io/parse_helpers.hpp"
#include "io/parse_sections.hpp"

namespace pum::parse {

// The cracks section (docs/problem-format.md, "cracks"): polylines in the domain, validated by
// place_cracks (geometry/crack.hpp), whose CrackError gets its JSON path here.

namespace {
constexpr Named<CrackEnrichment> crack_enrichments[] = {{"auto", CrackEnrichment::automatic},
                                                        {"none", CrackEnrichment::none}};
}

ParsedCracks parse_cracks(const json& value, const Domain& domain, bool intrinsic) {
  ParsedCracks out;
  if (value.is_null()) return out;
  if (!value.is_array()) throw InputError("cracks", "expected a list of {\"points\": [[x, y], ...]}" + got(value));
  std::vector<std::vector<Vec2>> polylines;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const std::string path = "cracks." + std::to_string(k);
    if (!value[k].is_object()) throw InputError(path, "expected an object {\"points\": [[x, y], ...]}" + got(value[k]));
    const Section s(value[k], path);
    CrackSpec c;
    c.enrichment = s.kind("enrichment", crack_enrichments, intrinsic ? CrackEnrichment::none : c.enrichment);
    s.check_keys({{"points", {}}, {"enrichment", {}}, {"tip_radius", {"auto"}}}, name_in(crack_enrichments, c.enrichment),
                 "enrichment");
    const json* points = s.get("points");
    if (!points) throw InputError(s.path("points"), "required: the polyline [[x0, y0], [x1, y1], ...]");
    if (!points->is_array() || points->size() < 2)
      throw InputError(s.path("points"), "expected a list of >= 2 points [[x, y], ...]" + got(*points));
    for (std::size_t j = 0; j < points->size(); ++j)
      c.points.push_back(read_point((*points)[j], s.path("points") + "." + std::to_string(j)));
    double radius = 0.0;
    if (const json* v = s.get("tip_radius")) radius = read_positive(*v, s.path("tip_radius"));
    out.specs.push_back(std::move(c));
    out.tip_radius.push_back(radius);
    polylines.push_back(out.specs.back().points);
  }
  try {
    for (Crack& crack : place_cracks(polylines, domain)) out.geometry.push_back(std::make_shared<const Crack>(std::move(crack)));
  } catch (const CrackError& e) {
    throw InputError("cracks." + std::to_string(e.crack) + "." + e.path(), e.detail());
  }
  return out;
}

json cracks_json(const std::vector<CrackSpec>& cracks) {
  json out = json::array();
  for (const CrackSpec& c : cracks) {
    json points = json::array();
    for (const Vec2& p : c.points) points.push_back(point_json(p));
    out.push_back({{"points", points}, {"enrichment", name_in(crack_enrichments, c.enrichment)}});
  }
  return out;
}

}  // namespace pum::parse
