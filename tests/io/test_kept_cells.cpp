// The plain cells' contribution kept over crack-growth configurations (assembly/kept_cells.hpp):
// on the smoke plate of problems/growth_smoke.json, three configurations (the initial crack, one
// straight step, one kinked step) built with ReusableParts as `pum grow` does; each system
// assembled with the kept part equals the full assembly of the same configuration, and the kept
// part is used (the counters). The same for the Gram matrix the assembly sums for the dependency
// check (Assembler::collect_gram): the kept blocks' part of it gives the full sum's matrix and the
// same dependent set.
#include <catch2/catch.hpp>

#include <cmath>

#include "assembly/kept_cells.hpp"
#include "io/problem_parser.hpp"
#include "physics/elasticity_form.hpp"
#include "problem/build_problem.hpp"
#include "space/linear_dependency.hpp"

using namespace pum;
using json = nlohmann::json;

namespace {

ProblemSpec configuration(const std::vector<std::vector<double>>& crack) {
  json p = load_json_file(std::string(PUM_SOURCE_DIR) + "/problems/growth_smoke.json");
  p.erase("growth");
  p["cracks"][0]["points"] = crack;
  return parse_problem(p);
}

double relative_difference(const SystemMatrix<double>& a, const SystemMatrix<double>& b) {
  return SystemMatrix<double>(a - b).norm() / b.norm();
}


}  // namespace

TEST_CASE("kept cells: each configuration's system and Gram matrix equal the full assembly's", "[assembly][growth]") {
  ReusableParts reuse;
  const std::vector<std::vector<std::vector<double>>> cracks = {
      {{0.0, 0.0}, {0.3, 0.0}}, {{0.0, 0.0}, {0.35, 0.0}}, {{0.0, 0.0}, {0.35, 0.0}, {0.39, 0.012}}};
  for (std::size_t step = 0; step < cracks.size(); ++step) {
    INFO("configuration " << step);
    const ProblemSpec spec = configuration(cracks[step]);
    const BuiltProblem built = build_problem(spec, &reuse);
    const Discretisation& d = built.discretisation;
    REQUIRE(d.kept_cells == &reuse.kept);
    const ElasticityForm form(spec.pde.material);
    // A body force, so that the kept right-hand side is tested too (the plate has none).
    const ComponentData<double> source = {[](const Vec2& x, const Vec2&) { return 1.0 + x.x() * x.y(); },
                                          [](const Vec2& x, const Vec2&) { return x.x() - 2.0 * x.y(); }};
    const Terms<double> gradient = form.gradient_terms(), value = form.value_terms(source);
    std::vector<const Integrand<double>*> terms;
    for (const auto* list : {&gradient, &value})
      for (const auto& t : *list) terms.push_back(t.get());

    Assembler<double> kept(*d.space, 2), full(*d.space, 2);
    // The growth problems' local check takes the assembly's Gram matrix.
    const DependencyOptions& options = spec.enrichment.dependencies.options;
    REQUIRE(gram_screen_applies(*d.space, d.cells, options));
    kept.collect_gram(true);
    full.collect_gram(true);
    integrate_with_kept_cells(kept, *d.kept_cells, d.cells, terms);
    full.integrate(d.cells, terms);
    const SystemMatrix<double> k_full = full.take_matrix(), k_kept = kept.take_matrix();
    CHECK(relative_difference(k_kept, k_full) < 1e-12);
    const SparseMatrix m_full = full.take_gram(), m_kept = kept.take_gram();
    REQUIRE(m_full.rows() == d.space->dof_count());
    CHECK(m_kept.nonZeros() == m_full.nonZeros());
    CHECK(relative_difference(m_kept, m_full) < 1e-13);
    // The check on either Gram matrix finds the dependent set of its evaluation-matrix path: the
    // problem's local check; local + global, whose screen passes on the Gram block of the enriched
    // functions and the plain ones they meet (those columns' norms include kept cells); the local
    // check at a tolerance that finds dependent functions.
    DependencyOptions global = options, coarse = options;
    global.global = true;
    coarse.tolerance = 1e-2;
    for (const DependencyOptions* o : std::initializer_list<const DependencyOptions*>{&options, &global, &coarse}) {
      const DependencyReport with_full = detect_linear_dependencies(*d.space, d.cells, *o, &m_full);
      const DependencyReport with_kept = detect_linear_dependencies(*d.space, d.cells, *o, &m_kept);
      CHECK(with_kept.dependent_dofs() == with_full.dependent_dofs());
      CHECK(with_kept.screen == with_full.screen);
      CHECK(detect_linear_dependencies(*d.space, d.cells, *o, nullptr).dependent_dofs() == with_full.dependent_dofs());
      if (o == &global) CHECK(with_kept.screen == ScreenOutcome::passed);
      if (o == &coarse) CHECK(with_kept.dependent.size() > 10);
    }
    CHECK((kept.rhs() - full.rhs()).norm() < 1e-12 * full.rhs().norm());
    CHECK(kept.points() == full.points());

    const KeptCells& c = reuse.kept;
    CHECK(c.kept + c.integrated == static_cast<Index>(d.cells.size()));
    // Most of the plate is far from the crack: more than half the cells are plain.
    CHECK(c.kept > static_cast<Index>(d.cells.size()) / 2);
    const Index blocks = static_cast<Index>(c.blocks.size());
    if (step == 0) CHECK(c.rebuilt_blocks == blocks);  // the first configuration fills every block
    else CHECK((c.rebuilt_blocks > 0 && c.rebuilt_blocks < blocks / 2));
    if (step + 1 == cracks.size()) {
      // The blocks' sums depend on this configuration only: assembled from fresh parts (a run
      // restarted here), the system is the same to the bit.
      ReusableParts fresh;
      const BuiltProblem again = build_problem(spec, &fresh);
      Assembler<double> restarted(*again.discretisation.space, 2);
      restarted.collect_gram(true);
      integrate_with_kept_cells(restarted, fresh.kept, again.discretisation.cells, terms);
      CHECK(SystemMatrix<double>(restarted.take_matrix() - k_kept).norm() == 0.0);
      CHECK(SparseMatrix(restarted.take_gram() - m_kept).norm() == 0.0);
      CHECK((restarted.rhs() - kept.rhs()).norm() == 0.0);
    }
  }
}
