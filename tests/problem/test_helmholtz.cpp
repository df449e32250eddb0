// The Helmholtz problem −Δu − k²u = 0 with impedance data ∂u/∂n − i·k·u = g from a plane wave
// u = e^{i k d·x}, through the one pipeline: a plane-wave enriched space that holds the wave
// reproduces it to rounding; the sign of the impedance term is the one that makes the exact wave
// the solution; FE P1 converges at rate 2 in L2; Dirichlet parts work by every method; and the
// integration default resolves the waves.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "enrichment/plane_wave_enrichment.hpp"
#include "physics/diffusion_forms.hpp"
#include "physics/helmholtz_form.hpp"
#include "post/convergence_rate.hpp"
#include "problem/build_problem.hpp"

using namespace pum;

namespace {

using Complex = std::complex<double>;

/// Unit square, n × n FE hats, helmholtz k, exact wave at `angle`, impedance on the whole boundary.
ProblemSpec wave_problem(Index n, double k, double angle, FeElement element = FeElement::p1_triangle) {
  ProblemSpec spec;
  spec.nodes.n = {n, n};
  spec.pu.kind = PuKind::fe_hats;
  spec.pu.order = 1;
  spec.pu.element = element;
  spec.pde.kind = PdeKind::helmholtz;
  spec.pde.k = k;
  spec.exact = plane_wave_parts(k, angle);
  spec.boundary = {BoundarySpec{"all", BoundaryKind::impedance, {ScalarData{}}}};
  spec.essential.method = EssentialMethod::nitsche;
  spec.essential.nitsche_beta = 40.0;
  spec.output.condition = ConditionMode::none;
  return spec;
}

/// A Shepard PU of quartic-spline rectangles (ρ = 1.5 h) times 8 plane waves from theta0, the
/// global dependency check off (the reproduction tests below).
void use_shepard_plane_waves(ProblemSpec& spec, double k, double theta0) {
  spec.pu.kind = PuKind::shepard;
  spec.pu.order = 0;
  spec.pu.support = SupportShape::rectangle;
  spec.pu.weight.kind = WeightKind::quartic_spline;
  spec.pu.dilatation.factor = 1.5;
  spec.enrichment.functions.push_back({Enrichment{std::make_shared<PlaneWaveEnrichment>(8, k, theta0), {}}, {}});
  spec.enrichment.dependencies.options.global = false;
}

/// The Helmholtz form with the impedance term's sign flipped (+i·k∫u v ds: the condition
/// ∂u/∂n + i·k·u = g, which for e^{−iωt} absorbs incoming instead of outgoing waves).
class FlippedImpedance final : public WeakForm<Complex> {
 public:
  explicit FlippedImpedance(double k) : form_(k), k_(k) {}
  std::string name() const override { return "helmholtz(flipped impedance)"; }
  int components() const override { return 1; }
  MatrixClass matrix_class(EssentialMethod m) const override { return form_.matrix_class(m); }
  Terms<Complex> gradient_terms() const override { return form_.gradient_terms(); }
  Terms<Complex> value_terms(const ComponentData<Complex>& f) const override { return form_.value_terms(f); }
  Terms<Complex> neumann_terms(const ComponentData<Complex>& h) const override { return form_.neumann_terms(h); }
  Terms<Complex> impedance_terms(const ComponentData<Complex>& g) const override {
    Terms<Complex> t;
    t.push_back(std::make_unique<ReactionIntegrand<Complex>>(1, Complex(0.0, +k_)));
    t.push_back(std::make_unique<LoadIntegrand<Complex>>(g));
    return t;
  }
  BoundaryFlux nitsche_flux(const ComponentData<Complex>& g) const override { return form_.nitsche_flux(g); }
  Terms<Complex> penalty_terms(const ApproximationSpace& s, const ComponentData<Complex>& g, double a) const override {
    return form_.penalty_terms(s, g, a);
  }
  EnergyWeights energy_weights() const override { return form_.energy_weights(); }

 private:
  HelmholtzForm form_;
  double k_;
};

}  // namespace

TEST_CASE("helmholtz: a wave whose direction is in the plane-wave basis is reproduced", "[problem][helmholtz]") {
  // FE Q1 hats (4 × 4 cells) × 8 plane waves at θ₀ = 0.3; the exact wave travels at 0.3, so
  // u = Σ φ_i · e^{i k d·x_i} · (cos + i sin)(k d·(x − x_i)) lies in the space and Galerkin returns
  // it, up to the quadrature of the identity a(u, v) = l(v): degree 20 Gauss rules on 4 × 4 cells
  // (k h = 2.5) bring that below 1e-13 (the default, 10 points per wavelength, gives 6e-8).
  const double k = 10.0, theta0 = 0.3;
  ProblemSpec spec = wave_problem(5, k, theta0, FeElement::q1_quadrilateral);
  spec.enrichment.functions.push_back({Enrichment{std::make_shared<PlaneWaveEnrichment>(8, k, theta0), {}}, {}});
  spec.integration.degree = 20;
  spec.integration.boundary_degree = 20;
  const ProblemSolution s = solve_problem(spec);
  REQUIRE(s.result.errors);
  INFO("L2 " << s.result.errors->l2 << ", H1 " << s.result.errors->h1);
  CHECK(s.result.matrix_class == MatrixClass::complex_symmetric);
  CHECK(s.result.solve.solver == "umfpack");
  CHECK(s.result.dofs == 25 * 9);
  CHECK(s.result.errors->l2 < 1e-10);
  CHECK(s.result.errors->h1 < 1e-9);
}

TEST_CASE("helmholtz: the impedance sign makes the exact wave the solution", "[problem][helmholtz]") {
  // Same data g = ∇u·n − i·k·u both times. With −i·k∫u v ds the exact wave satisfies the weak
  // form and the FE P1 error is the discretisation error; with +i·k the discrete problem solves
  // ∂u/∂n + i·k·u = g instead, whose solution differs from u by a field of the size of u itself
  // (the difference w solves ∂w/∂n + i·k·w = −2i·k·u on Γ): an O(1) error that no refinement removes.
  const double k = 4.0;
  const ProblemSpec spec = wave_problem(17, k, 0.3);
  const BuiltProblem built = build_problem(spec);
  const Discretisation& d = built.discretisation;
  const auto parts = plane_wave_parts(k, 0.3);
  const auto u = [parts](const Vec2& x) { return Complex(evaluate(parts[0], x).value, evaluate(parts[1], x).value); };
  const auto du = [parts](const Vec2& x, const Vec2& n) {
    return Complex(evaluate(parts[0], x).gradient.dot(n), evaluate(parts[1], x).gradient.dot(n));
  };
  SystemData<Complex> data;
  data.source = {[](const Vec2&, const Vec2&) { return Complex(0.0, 0.0); }};
  std::vector<Index> all(d.domain.segments().size());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = static_cast<Index>(s);
  data.conditions.push_back({BoundaryKind::impedance, all,
                             {[=](const Vec2& x, const Vec2& n) { return du(x, n) - Complex(0.0, k) * u(x); }}});
  PipelineOptions o;
  o.exact = parts;
  o.condition = ConditionMode::none;
  const PipelineResult right = run_pipeline(d, HelmholtzForm(k), data, o);
  const PipelineResult flipped = run_pipeline(d, FlippedImpedance(k), data, o);
  REQUIRE(right.errors);
  REQUIRE(flipped.errors);
  INFO("L2: right sign " << right.errors->l2 << ", flipped " << flipped.errors->l2);
  CHECK(right.errors->l2 < 0.02);
  CHECK(flipped.errors->l2 > 0.3);
  // The same problem through solve_problem (data of kind exact) gives the right sign's numbers.
  const ProblemSolution via_spec = solve_problem(spec);
  CHECK(via_spec.result.errors->l2 == Approx(right.errors->l2).epsilon(1e-10));
}

TEST_CASE("helmholtz: FE P1 converges at rate 2 in L2 and 1 in H1 at k = 4", "[problem][helmholtz]") {
  std::vector<double> h, l2, h1;
  for (Index n : {9, 17, 33, 65}) {
    const ProblemSolution s = solve_problem(wave_problem(n, 4.0, 0.3));
    REQUIRE(s.result.errors);
    h.push_back(1.0 / double(n - 1));
    l2.push_back(s.result.errors->l2);
    h1.push_back(s.result.errors->h1);
  }
  const double r2 = fit_rate(h, l2), r1 = fit_rate(h, h1);
  INFO("L2 " << l2.front() << " .. " << l2.back() << " rate " << r2 << "; H1 rate " << r1);
  CHECK(r2 == Approx(2.0).margin(0.15));
  CHECK(r1 == Approx(1.0).margin(0.1));
}

TEST_CASE("helmholtz: Dirichlet parts by Nitsche, penalty, Lagrange and direct values", "[problem][helmholtz]") {
  // Dirichlet on the left and bottom edges, impedance elsewhere: every method gives the
  // discretisation error of the all-impedance problem's order (FE P1, 17², k = 4). The two edges
  // meet at a corner, where independent multiplier hats on both edges would test the one corner
  // trace value twice (34 multipliers for 33 trace values: singular, and inconsistent for this
  // data, exit 3 before the crosspoint modification of assembly/essential_conditions.hpp).
  const double reference = solve_problem(wave_problem(17, 4.0, 0.3)).result.errors->l2;
  for (EssentialMethod m : {EssentialMethod::nitsche, EssentialMethod::penalty, EssentialMethod::lagrange,
                            EssentialMethod::direct}) {
    ProblemSpec spec = wave_problem(17, 4.0, 0.3);
    spec.boundary = {BoundarySpec{"all", BoundaryKind::impedance, {ScalarData{}}},
                     BoundarySpec{"left", BoundaryKind::dirichlet, {ScalarData{}}},
                     BoundarySpec{"bottom", BoundaryKind::dirichlet, {ScalarData{}}}};
    spec.essential.method = m;
    const ProblemSolution s = solve_problem(spec);
    REQUIRE(s.result.errors);
    INFO("method " << int(m) << ": L2 " << s.result.errors->l2 << " (all impedance " << reference << ")");
    CHECK(s.result.errors->l2 < 2.0 * reference);
    CHECK(s.result.matrix_class == MatrixClass::complex_symmetric);
    // One corner: of its two hats (one per edge), the second is dropped; 17 + 16 remain.
    if (m == EssentialMethod::lagrange) {
      CHECK(s.result.multipliers == 33);
      CHECK(s.result.multipliers_dropped == 1);
    }
  }
}

TEST_CASE("helmholtz: impedance needs a form with one; k must be positive", "[problem][helmholtz]") {
  ProblemSpec spec = wave_problem(5, 4.0, 0.0);
  spec.pde.kind = PdeKind::poisson;
  spec.exact = {plane_wave_parts(4.0, 0.0)[0]};
  CHECK_THROWS_AS(solve_problem(spec), InputError);
  CHECK_THROWS_AS(HelmholtzForm(0.0), InputError);
  CHECK_THROWS_AS(HelmholtzForm(-2.0), InputError);
  CHECK_THROWS_AS(HelmholtzForm(std::numeric_limits<double>::infinity()), InputError);
  CHECK(HelmholtzForm(3.0).name() == "helmholtz(k=3)");
}

TEST_CASE("integration default: at least 10 Gauss points per wavelength, degree at most 30", "[problem][helmholtz]") {
  const Box box{Vec2(0.0, 0.0), Vec2(2.0, 1.0)};
  for (PuKind kind : {PuKind::mls, PuKind::shepard, PuKind::fe_hats})
    for (double k : {1.0, 10.0, 40.0, 160.0}) {
      PuSpec pu;
      pu.kind = kind;
      pu.order = kind == PuKind::shepard ? 0 : 1;
      pu.element = FeElement::q1_quadrilateral;
      const std::array<Index, 2> intervals{8, 4};
      const IntegrationOptions plain = default_integration(pu, intervals, {}, box);
      IntegrationNeeds waves;
      waves.wave_number = k;
      const IntegrationOptions o = default_integration(pu, intervals, waves, box);
      const double h = std::max(box.width() / double(o.cells_x), box.height() / double(o.cells_y));
      const int added = (o.degree + 1) / 2 - (plain.degree + 1) / 2;  // Gauss points per direction
      INFO("pu " << int(kind) << ", k " << k << ": cells " << o.cells_x << "x" << o.cells_y << ", degree " << o.degree);
      CHECK(o.degree <= 30);
      CHECK(o.boundary_degree == o.degree);
      CHECK(o.scheme == IntegrationScheme::background_cells);
      // fe_hats integrate on their elements: the degree stops at 30 (15 added points).
      if (kind != PuKind::fe_hats || o.degree < 30) CHECK(added * 2.0 * std::numbers::pi / (k * h) >= 10.0);
    }
}

TEST_CASE("helmholtz: under-resolved plane waves give a warning, not silence", "[problem][helmholtz]") {
  // FE hats integrate on their elements: at k = 200 on 4 × 4 elements (k·h = 50) the degree cap
  // of 30 leaves about 2 points per wavelength. The run completes (no NaN) and says why its error is O(1).
  const double k = 200.0;
  ProblemSpec spec = wave_problem(5, k, 0.3, FeElement::q1_quadrilateral);
  spec.enrichment.functions.push_back({Enrichment{std::make_shared<PlaneWaveEnrichment>(8, k, 0.0), {}}, {}});
  spec.enrichment.dependencies.options.global = false;
  spec.integration.cells_x = spec.integration.degree = 0;  // the defaults
  const BuiltProblem built = build_problem(spec);
  REQUIRE(built.warnings.size() == 1);
  CHECK_THAT(built.warnings.front(), Catch::Contains("Gauss points per wavelength"));
  // Resolved (k = 10 on the same mesh): no warning.
  ProblemSpec fine = wave_problem(5, 10.0, 0.3, FeElement::q1_quadrilateral);
  fine.enrichment.functions.push_back({Enrichment{std::make_shared<PlaneWaveEnrichment>(8, 10.0, 0.0), {}}, {}});
  fine.integration.cells_x = fine.integration.degree = 0;
  CHECK(build_problem(fine).warnings.empty());
}

TEST_CASE("helmholtz: Shepard x plane waves reproduces the wave too; MLS with Nitsche converges",
          "[problem][helmholtz]") {
  // Shepard on 5 × 5 nodes with quartic-spline rectangle supports (ρ = 1.5 h): on 8 × 8 cells every
  // support edge is a cell line, so the rule sees smooth integrands and the reproduction is exact
  // to the quadrature of the waves (degree 20).
  const double k = 10.0, theta0 = 0.3;
  ProblemSpec spec = wave_problem(5, k, theta0);
  use_shepard_plane_waves(spec, k, theta0);
  spec.integration.cells_x = spec.integration.cells_y = 8;
  spec.integration.degree = spec.integration.boundary_degree = 20;
  const ProblemSolution s = solve_problem(spec);
  REQUIRE(s.result.errors);
  INFO("Shepard x waves: L2 " << s.result.errors->l2);
  CHECK(s.result.errors->l2 < 1e-10);

  // MLS n = 1, Nitsche on the left, impedance elsewhere, k = 4: the L2 error falls at least
  // like h² (MLS on grids converges faster than its asymptotic rate over these meshes).
  std::vector<double> h, l2;
  for (Index n : {9, 17, 33}) {
    ProblemSpec m = wave_problem(n, 4.0, 0.3);
    m.pu = PuSpec{};
    m.pu.dilatation.factor = default_dilatation_factor(PuKind::mls, 1);
    m.boundary.push_back(BoundarySpec{"left", BoundaryKind::dirichlet, {ScalarData{}}});
    const ProblemSolution r = solve_problem(m);
    REQUIRE(r.result.errors);
    h.push_back(1.0 / double(n - 1));
    l2.push_back(r.result.errors->l2);
  }
  INFO("MLS: L2 " << l2.front() << " .. " << l2.back() << ", rate " << fit_rate(h, l2));
  CHECK(fit_rate(h, l2) > 1.9);
  CHECK(l2.back() < 2e-4);
}

TEST_CASE("helmholtz: FE P1 converges to a point-source field from outside the square", "[problem][helmholtz]") {
  // u = (i/4)·H0(k|x − x_s|), x_s = (−0.25, 0.5) outside the unit square, impedance data from it on
  // the whole boundary (the field is not a plane wave, so the impedance condition is not exact
  // for it: the data g = ∇u·n − i·k·u carry the difference).
  std::vector<double> h, l2;
  for (Index n : {9, 17, 33, 65}) {
    ProblemSpec spec = wave_problem(n, 4.0, 0.0);
    spec.exact = point_source_parts(4.0, Vec2(-0.25, 0.5));
    const ProblemSolution s = solve_problem(spec);
    REQUIRE(s.result.errors);
    h.push_back(1.0 / double(n - 1));
    l2.push_back(s.result.errors->l2);
  }
  INFO("L2 " << l2.front() << " .. " << l2.back() << ", rate " << fit_rate(h, l2));
  CHECK(fit_rate(h, l2) == Approx(2.0).margin(0.2));
}

namespace {

/// FE Q1 on cells × cells of the square [0, side]², Q plane waves of wave number k at θ₀ = 0,
/// exact wave at `angle`, impedance all round; local dependency detection only (the plane-wave
/// study's settings), no condition estimate unless asked.
ProblemSpec wave_pum(Index cells, int q, double k, double angle, double side = 1.0, int band_degree = 0) {
  ProblemSpec spec = wave_problem(cells + 1, k, angle, FeElement::q1_quadrilateral);
  spec.domain.box = Box{{0.0, 0.0}, {side, side}};
  spec.enrichment.functions.push_back(
      {Enrichment{std::make_shared<PlaneWaveEnrichment>(q, k, 0.0, band_degree), {}}, {}});
  spec.enrichment.dependencies.options.global = false;
  return spec;
}

bool finite_result(const PipelineResult& r) {
  return r.errors && std::isfinite(r.errors->l2) && std::isfinite(r.errors->h1) && std::isfinite(r.solution_l2) &&
         std::isfinite(r.coefficient_ratio);
}

}  // namespace

TEST_CASE("helmholtz: plane-wave PUM converges in h at fixed Q and in Q at fixed h", "[problem][helmholtz]") {
  // k = 10, wave at π/7 (off every basis direction), FE Q1 × Q waves. Measured (L2): Q = 8 on
  // 2, 3, 4 cells 3.96e-3, 1.04e-3, 2.26e-4 (rate > 4 in h); Q = 8, 12, 16 on 2 × 2 cells 4.0e-3,
  // 9.4e-6, 1.5e-8 (a factor > 100 per 4 directions).
  const double k = 10.0, angle = std::numbers::pi / 7;
  std::vector<double> h, e;
  for (Index cells : {2, 3, 4}) {
    const ProblemSolution s = solve_problem(wave_pum(cells, 8, k, angle));
    REQUIRE(s.result.errors);
    h.push_back(1.0 / double(cells));
    e.push_back(s.result.errors->l2);
  }
  INFO("h-errors " << e[0] << " " << e[1] << " " << e[2]);
  CHECK(fit_rate(h, e) > 3.5);
  double previous = 1.0;
  for (int q : {8, 12, 16}) {
    const ProblemSolution s = solve_problem(wave_pum(2, q, k, angle));
    REQUIRE(s.result.errors);
    INFO("Q = " << q << ": L2 " << s.result.errors->l2);
    CHECK(s.result.errors->l2 < previous / 100.0);
    previous = s.result.errors->l2;
  }
}

TEST_CASE("helmholtz: wave-band bases (band_degree 1) reproduce a wave in the basis", "[problem][helmholtz]") {
  // As the plain reproduction test above: FE Q1 hats (4 × 4 cells) × 8 waves at θ₀ = 0.3, now each
  // times {1, P_1(ξ), P_1(η)}; the wave at 0.3 is still in the space (the band's constant factor).
  const double k = 10.0, theta0 = 0.3;
  ProblemSpec spec = wave_problem(5, k, theta0, FeElement::q1_quadrilateral);
  spec.enrichment.functions.push_back({Enrichment{std::make_shared<PlaneWaveEnrichment>(8, k, theta0, 1), {}}, {}});
  spec.enrichment.dependencies.options.global = false;
  spec.integration.degree = 22;
  spec.integration.boundary_degree = 22;
  const ProblemSolution s = solve_problem(spec);
  REQUIRE(s.result.errors);
  INFO("L2 " << s.result.errors->l2 << ", H1 " << s.result.errors->h1 << ", ratio " << s.result.coefficient_ratio);
  CHECK(s.result.dofs == 25 * (8 * 3 + 1));  // {1} first (the part holds no constant), then 3 Q products
  CHECK(s.result.errors->l2 < 1e-10);
  CHECK(s.result.errors->h1 < 1e-9);
}

TEST_CASE("helmholtz: band_degree 1 beats the plain waves at equal Q off the basis directions",
          "[problem][helmholtz]") {
  // k = 10, wave at π/7, FE Q1 on 2 × 2 cells × 8 waves, the default integration (degree 19, and
  // 21 with the band's 2B). Measured (L2): B = 0 3.960e-3 (81 DOFs), B = 1 4.389e-6 (225 DOFs),
  // a factor 900 at equal Q (docs/results-helmholtz.md: per DOF, Q = 24 plain does better).
  const double k = 10.0, angle = std::numbers::pi / 7;
  const ProblemSolution plain = solve_problem(wave_pum(2, 8, k, angle, 1.0, 0));
  const ProblemSolution band = solve_problem(wave_pum(2, 8, k, angle, 1.0, 1));
  REQUIRE(plain.result.errors);
  REQUIRE(band.result.errors);
  INFO("B = 0: L2 " << plain.result.errors->l2 << " (" << plain.result.dofs << " DOFs); B = 1: L2 "
                    << band.result.errors->l2 << " (" << band.result.dofs << " DOFs)");
  CHECK(plain.result.dofs == 9 * 9);
  CHECK(band.result.dofs == 9 * 25);
  CHECK(plain.result.errors->l2 == Approx(3.960e-3).epsilon(0.02));
  CHECK(band.result.errors->l2 == Approx(4.389e-6).epsilon(0.1));
  CHECK(band.result.errors->l2 < plain.result.errors->l2 / 500.0);
}

TEST_CASE("helmholtz: the per-node SVD at Q = 32, k h = 5 drops what is singular and reports it",
          "[problem][helmholtz]") {
  // FE Q1 2 × 2 cells, k = 10, Q = 32. Measured (docs/results-helmholtz.md): without the SVD
  // L2 2.7e-8, κ ≥ 1e12, ratio 0.27; with it (threshold 1e-8) 40 of 297 functions dropped, the
  // smallest kept relative singular value 2.5e-8, L2 1.5e-7, κ still ≥ 1e12: the near-dependencies
  // that remain are global (between nodes), which a per-node SVD cannot see.
  ProblemSpec spec = wave_pum(2, 32, 10.0, std::numbers::pi / 7);
  spec.enrichment.dependencies.orthonormalise = OrthonormalisationOptions{1e-8};
  const ProblemSolution s = solve_problem(spec);
  REQUIRE(s.built.orthonormalisation);
  REQUIRE(finite_result(s.result));
  const OrthonormalisationReport& o = *s.built.orthonormalisation;
  INFO("L2 " << s.result.errors->l2 << ", dropped " << o.dropped << ", smallest kept " << o.smallest_kept
             << ", ratio " << s.result.coefficient_ratio);
  CHECK(o.nodes == 9);
  CHECK(o.functions_before == 9 * 33);
  CHECK(o.dropped == 40);
  CHECK(o.nodes_with_drops == 8);  // the corner and edge nodes: the centre's support is the widest
  CHECK(s.result.dofs == 9 * 33 - o.dropped);
  CHECK(o.largest_dropped <= 1e-8);
  CHECK(o.smallest_kept > 1e-8);
  CHECK(s.result.errors->l2 < 1e-6);
}

TEST_CASE("helmholtz extremes: k = 200 with Q = 40, k·h ≪ 1 with Q = 32: correct results or typed errors",
          "[problem][helmholtz]") {
  // Each case with and without the per-node SVD: a finite result below the bound, or a typed
  // NumericalError (with the SVD, naming the dropped count), never NaN.
  struct Case {
    const char* what;
    Index cells;
    int q;
    double k, side, bound;
  };
  for (const Case& c : {Case{"k = 200, Q = 40, 2 × 2 cells of a 0.08 square (k·h = 8)", 2, 40, 200.0, 0.08, 1e-6},
                        Case{"k = 1, Q = 32, 4 × 4 cells (k·h = 0.25)", 4, 32, 1.0, 1.0, 2e-2}})
    for (const bool svd : {false, true}) {
      ProblemSpec spec = wave_pum(c.cells, c.q, c.k, std::numbers::pi / 7, c.side);
      if (svd) spec.enrichment.dependencies.orthonormalise = OrthonormalisationOptions{};
      INFO(c.what << (svd ? ", per-node SVD" : ""));
      try {
        const ProblemSolution s = solve_problem(spec);
        REQUIRE(finite_result(s.result));
        INFO("L2 " << s.result.errors->l2 << ", ratio " << s.result.coefficient_ratio);
        CHECK(s.result.errors->l2 < c.bound);
        CHECK(static_cast<bool>(s.built.orthonormalisation) == svd);
      } catch (const NumericalError& e) {
        INFO(e.what());
        if (svd) CHECK_THAT(e.what(), Catch::Contains("had dropped"));
        SUCCEED();
      }
    }
  // k·h ≪ 1 with the SVD and local detection: the kept waves still hold global near-dependencies,
  // and the solve fails with the typed error that says so (measured: UMFPACK singular, SPQR rank
  // 330 of 342; 483 of 825 functions dropped).
  ProblemSpec spec = wave_pum(4, 32, 1.0, std::numbers::pi / 7);
  spec.enrichment.dependencies.orthonormalise = OrthonormalisationOptions{};
  try {
    const ProblemSolution s = solve_problem(spec);
    CHECK(finite_result(s.result));
  } catch (const SolverError& e) {
    CHECK_THAT(e.what(), Catch::Contains("had dropped 483 of 825 functions"));
  }
}

TEST_CASE("helmholtz: a plane wave in the basis is reproduced around a circle hole (arc rules, slivers)",
          "[problem][helmholtz][circle]") {
  // Shepard × 8 waves whose first direction is the wave's, on (−1, 1)² minus a disc: impedance data
  // on the square, Neumann data ∂u/∂n on the circle. The Neumann term lies on the exact arc with its
  // normal, the slivers between the 16-gon and the circle complete the volume rule: the space holds
  // the wave, so the error is the quadrature's. The same 16-gon as a plain polygon hole reproduces the
  // wave to round-off (a plane wave solves the problem on any domain, and there every rule sees cells
  // whose edges are the supports'); around the circle the slivers and the arc cross the Shepard
  // supports' edges (the quartic spline is C²).
  const double k = 6.0, theta0 = 0.3;
  ProblemSpec spec = wave_problem(7, k, theta0);
  const CircleHole circle{{0.1, -0.05}, 0.35, 16};
  spec.domain.kind = DomainKind::polygon;
  spec.domain.outer = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  spec.domain.holes = {circle.polygon()};
  spec.domain.circles = {circle};
  use_shepard_plane_waves(spec, k, theta0);
  spec.boundary = {BoundarySpec{"outer", BoundaryKind::impedance, {ScalarData{}}},
                   BoundarySpec{"hole:0", BoundaryKind::neumann, {ScalarData{}}}};
  spec.integration.cells_x = spec.integration.cells_y = 12;  // support edges on cell lines
  spec.integration.degree = spec.integration.boundary_degree = 16;
  const ProblemSolution s = solve_problem(spec);
  // The same 16-gon as a plain polygon hole: its domain and chord rules.
  spec.domain.circles.clear();
  const ProblemSolution polygon = solve_problem(spec);
  REQUIRE(s.result.errors);
  REQUIRE(polygon.result.errors);
  INFO("circle: L2 " << s.result.errors->l2 << ", H1 " << s.result.errors->h1 << "; 16-gon: L2 "
                     << polygon.result.errors->l2 << ", H1 " << polygon.result.errors->h1);
  CHECK(s.result.errors->l2 < 2e-6);
  CHECK(s.result.errors->h1 < 1e-5);
  CHECK(polygon.result.errors->l2 < 1e-10);
}
