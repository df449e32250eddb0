#include "io/parse_sections.hpp"

#include "io/parse_helpers.hpp"

namespace pum::parse {

SolverOptions parse_solver(const json& value) {
  const Section s(value, "solver");
  SolverOptions o;
  o.kind = s.kind("kind", solver_kinds, o.kind);
  s.check_keys({{"kind", {}}, {"spqr_tolerance", {"automatic", "spqr"}}}, name_in(solver_kinds, o.kind));
  if (const json* v = s.get("spqr_tolerance"))
    o.spqr_tolerance = read_finite(*v, s.path("spqr_tolerance"));
  return o;
}

namespace {

/// false (off), true (the defaults) or {"radii": [...], "inner_fraction": f, "shear_modulus": μ}.
StressIntensitySpec parse_stress_intensity(const json& value, const std::string& path) {
  StressIntensitySpec o;
  if (value.is_boolean()) {
    o.enabled = value.get<bool>();
    return o;
  }
  if (!value.is_object())
    throw InputError(path, "expected true, false or an object {\"radii\": [...], \"inner_fraction\": ..., "
                           "\"shear_modulus\": ...}" + got(value));
  const Section s(value, path);
  s.check_keys({{"radii", {}}, {"inner_fraction", {}}, {"shear_modulus", {}}});
  if (const json* v = s.get("radii")) {
    if (!v->is_array() || v->empty() || v->size() > 32)
      throw InputError(s.path("radii"), "expected a list of 1..32 ring radii > 0 (length units)" + got(*v));
    for (size_t k = 0; k < v->size(); ++k)
      o.radii.push_back(read_positive((*v)[k], s.path("radii") + "." + std::to_string(k)));
  }
  if (const json* v = s.get("inner_fraction"))
    o.inner_fraction = read_number(*v, s.path("inner_fraction"), "in (0, 1)", [](double f) { return f > 0.0 && f < 1.0; });
  if (const json* v = s.get("shear_modulus")) o.shear_modulus = read_positive(*v, s.path("shear_modulus"));
  return o;
}

}  // namespace

OutputSpec parse_output(const json& value) {
  const Section s(value, "output");
  s.check_keys({{"vtu", {}}, {"resolution", {}}, {"condition", {}}, {"stress_intensity", {}}});
  OutputSpec o;
  if (const json* v = s.get("stress_intensity")) o.stress_intensity = parse_stress_intensity(*v, s.path("stress_intensity"));
  if (const json* v = s.get("vtu")) o.vtu = read_bool(*v, s.path("vtu"));
  if (const json* v = s.get("resolution"))
    o.resolution = read_index_pair(*v, s.path("resolution"), "[nx, ny]", 2, 10'000);
  // Every sample holds ~14 numbers per part, written as ~20 characters each: 4·10⁶ samples are
  // ~1 GB of VTU text, built in memory before it is written.
  constexpr Index max_samples = 4'000'000;
  if (o.resolution[0] * o.resolution[1] > max_samples)
    throw InputError(s.path("resolution"), "[" + std::to_string(o.resolution[0]) + ", " +
                                               std::to_string(o.resolution[1]) + "] is " +
                                               std::to_string(o.resolution[0] * o.resolution[1]) +
                                               " samples, more than " + std::to_string(max_samples) +
                                               " (about 1 GB of VTU text, held in memory): e.g. [2000, 2000]");
  o.condition = s.kind("condition", condition_estimates, o.condition);
  return o;
}

json solver_json(const SolverOptions& spec) {
  json solver;
  solver["kind"] = name_in(solver_kinds, spec.kind);
  if (spec.kind == SolverKind::automatic || spec.kind == SolverKind::spqr) solver["spqr_tolerance"] = spec.spqr_tolerance;
  return solver;
}

json output_json(const OutputSpec& spec) {
  json out = {{"vtu", spec.vtu},
              {"resolution", json::array({spec.resolution[0], spec.resolution[1]})},
              {"condition", name_in(condition_estimates, spec.condition)}};
  const StressIntensitySpec& k = spec.stress_intensity;
  if (!k.enabled) {
    out["stress_intensity"] = false;
  } else {
    json o = {{"inner_fraction", k.inner_fraction}};
    if (!k.radii.empty()) o["radii"] = k.radii;
    if (k.shear_modulus) o["shear_modulus"] = *k.shear_modulus;
    out["stress_intensity"] = o;
  }
  return out;
}

}  // namespace pum::parse
