// solution.vtu with cracks (issue 11): the grid quads a crack cuts are split along it into
// polygons with points of their own on each face, so the jump shows. On the antiplane edge crack
// (along a grid line, and rotated by 30° through the quads) the two faces' copies of a point on the
// crack carry the exact field's jump 2√(2r/π) and u_h's jump, which approximates it.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "io/problem_parser.hpp"
#include "io/vtu_writer.hpp"
#include "problem/build_problem.hpp"

using namespace pum;
using nlohmann::json;

namespace {

std::vector<double> data_array(const std::string& vtu, const std::string& name) {
  const std::size_t at = vtu.find("Name=\"" + name + "\"");
  REQUIRE(at != std::string::npos);
  const std::size_t from = vtu.find('>', at) + 1, to = vtu.find("</DataArray>", from);
  std::istringstream in(vtu.substr(from, to - from));
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

}  // namespace

TEST_CASE("solution.vtu: points on both crack faces carry the jump", "[io][crack][vtu]") {
  const double angle = GENERATE(0.0, std::numbers::pi / 6);
  const double t = std::tan(angle);
  const json problem = {
      {"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
      {"nodes", {{"n", {40, 40}}}},
      {"pu", {{"kind", "fe_hats"}}},
      {"cracks", {{{"points", {{-1.0, -t}, {0.0, 0.0}}}, {"tip_radius", 0.3}}}},
      {"exact", {{"kind", "crack_antiplane"}, {"tip", {0, 0}}, {"direction", angle}, {"k_iii", 1}, {"mu", 1}}},
      {"output", {{"vtu", false}, {"condition", "none"}, {"stress_intensity", false}}}};
  const ProblemSolution s = solve_problem(parse_problem(problem));
  const AnalyticFieldParams exact = s.result.exact.at(0);
  const std::vector<std::string> suffixes{""};
  const Index resolution = 41;
  const std::string vtu = solution_vtu(*s.built.discretisation.space, s.result.coefficients, suffixes,
                                       s.built.discretisation.domain, std::span(&exact, 1), resolution, resolution,
                                       nullptr, s.built.cracks);
  const std::vector<double> xyz = data_array(vtu, "coordinates"), uh = data_array(vtu, "u_h"),
                            ue = data_array(vtu, "u_exact"), types = data_array(vtu, "types");
  const std::size_t points = uh.size();
  REQUIRE(xyz.size() == 3 * points);
  const auto polygons = std::count(types.begin(), types.end(), 7.0);
  CHECK(polygons >= 2 * 20);  // the crack meets at least a row of 20 of the 40² quads
  // The cells tile the square: the quads and the halves of the cut ones add up to its area.
  const std::vector<double> connectivity = data_array(vtu, "connectivity"), offsets = data_array(vtu, "offsets");
  double area = 0.0;
  for (std::size_t c = 0, from = 0; c < offsets.size(); from = std::size_t(offsets[c]), ++c)
    for (std::size_t k = from; k < std::size_t(offsets[c]); ++k) {
      const auto a = std::size_t(connectivity[k]);
      const auto b = std::size_t(connectivity[k + 1 < std::size_t(offsets[c]) ? k + 1 : from]);
      area += 0.5 * (xyz[3 * a] * xyz[3 * b + 1] - xyz[3 * a + 1] * xyz[3 * b]);
    }
  CHECK(area == Approx(4.0).epsilon(1e-12));
  // The copies of each point on the crack, by position.
  const Crack& crack = s.built.cracks.at(0);
  std::map<std::pair<double, double>, std::vector<std::size_t>> on_crack;
  for (std::size_t k = 0; k < points; ++k) {
    const Vec2 x(xyz[3 * k], xyz[3 * k + 1]);
    if (crack.distance(x) < 1e-12 && x.norm() > 0.1) on_crack[{x.x(), x.y()}].push_back(k);
  }
  REQUIRE(on_crack.size() >= 15);
  double worst_exact = 0.0, worst_uh = 0.0;
  for (const auto& [x, copies] : on_crack) {
    REQUIRE(copies.size() >= 2);
    const double jump = 2.0 * std::sqrt(2.0 * std::hypot(x.first, x.second) / std::numbers::pi);
    double lo = 1e300, hi = -1e300, lo_h = 1e300, hi_h = -1e300;
    for (const std::size_t k : copies) {
      lo = std::min(lo, ue[k]), hi = std::max(hi, ue[k]);
      lo_h = std::min(lo_h, uh[k]), hi_h = std::max(hi_h, uh[k]);
    }
    worst_exact = std::max(worst_exact, std::abs(hi - lo - jump) / jump);
    // At the crack's mouth on ∂Ω u_h's jump is the Nitsche fit of the data's (half of it on the
    // rotated crack, whose mouth lies inside a boundary element edge): not the writer's business.
    const bool on_boundary = std::max(std::abs(x.first), std::abs(x.second)) > 1.0 - 1e-12;
    if (!on_boundary) worst_uh = std::max(worst_uh, std::abs(hi_h - lo_h - jump) / jump);
  }
  INFO("angle " << angle << ": exact jump error " << worst_exact << ", u_h jump error " << worst_uh);
  // The copies are evaluated 1e-9 of a quad off the crack: the exact jump to ~1e-9 relative.
  CHECK(worst_exact < 1e-6);
  // u_h's jump on 40² P1 with geometric enrichment: measured within 1.2 % (0°) and 2.0 % (30°).
  CHECK(worst_uh < 0.05);
}
