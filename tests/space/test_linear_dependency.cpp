// Linear-dependency detection (issue 5): every count the detector gives is checked against a dense
// SVD of the scaled evaluation matrix B (singular values below tolerance × σ_max), the set of
// dependent DOFs of the sparse QR against a dense greedy Gram–Schmidt in the same column order, and
// the removal against the rank of B: what is kept has full rank and the same rank as all of B.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/node_selection.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "geometry/domain.hpp"
#include "pu/fe_hats.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/natural_neighbour.hpp"
#include "pu/shepard.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "pu/fe_quadrature.hpp"
#include "space/linear_dependency.hpp"

using namespace pum;

namespace {

/// The rule degree that integrates ψ_i ψ_j exactly: ψ = φ_i × (degree p) has degree p + 1 (P1) or
/// p + 2 (Q1, bilinear hats).
int exact_degree(FeElement element, int p) { return 2 * (p + (element == FeElement::p1_triangle ? 1 : 2)); }

ApproximationSpace uniform_space(std::shared_ptr<const PartitionOfUnity> pu, std::shared_ptr<const LocalBasis> basis) {
  return ApproximationSpace(pu, std::vector<std::shared_ptr<const LocalBasis>>(static_cast<std::size_t>(pu->node_count()), basis));
}

/// Shepard on the regular 6 × 6 grid of the unit square, supports of 2.5 spacings: with {1, ξ, η}
/// no exact dependency, greedy residuals spread over 1e-2..1 (several tests below).
std::shared_ptr<const Shepard> shepard_6x6() {
  const NodeCloud nodes = regular_grid(Box{Vec2(0, 0), Vec2(1, 1)}, 6, 6);
  const Supports supports{nodes, dilatation_from_spacing(nodes, 2.5, 0.2), SupportShape::circle};
  return std::make_shared<const Shepard>(supports, WeightParams{});
}

/// The global check alone at a loose tolerance (0.1: genuinely independent columns declared dead,
/// with residuals far above round-off to compare).
DependencyOptions loose_global() {
  DependencyOptions o;
  o.tolerance = 0.1;
  o.local = false;
  return o;
}

struct Spectrum {
  Index below = 0;              ///< singular values < tol · σ_max
  double largest_below = 0.0;   ///< relative to σ_max
  double smallest_above = 1.0;  ///< relative to σ_max
};

Spectrum spectrum(const Eigen::MatrixXd& b, double tol) {
  // Jacobi resolves tiny singular values to high relative accuracy (BDCSVD deflates them to 0);
  // BDCSVD only where Jacobi would be slow.
  const Eigen::VectorXd s = b.cols() <= 400 ? Eigen::JacobiSVD<Eigen::MatrixXd>(b).singularValues()
                                            : Eigen::BDCSVD<Eigen::MatrixXd>(b).singularValues();  // descending
  Spectrum out;
  // Fewer rows than columns: the missing singular values are zero.
  const Index missing = std::max<Index>(b.cols() - s.size(), 0);
  const double top = s.size() > 0 ? s[0] : 0.0;
  for (Index i = 0; i < s.size(); ++i) {
    const double r = top > 0.0 ? s[i] / top : 0.0;
    if (r < tol) {
      ++out.below;
      out.largest_below = std::max(out.largest_below, r);
    } else {
      out.smallest_above = std::min(out.smallest_above, r);
    }
  }
  out.below += missing;
  return out;
}

Eigen::MatrixXd columns_of(const SparseMatrix& b, const std::vector<Index>& cols) {
  Eigen::MatrixXd out(b.rows(), static_cast<Index>(cols.size()));
  for (std::size_t j = 0; j < cols.size(); ++j) out.col(static_cast<Index>(j)) = Eigen::VectorXd(b.col(cols[j]));
  return out;
}

/// Dense reference of the global check: greedy Gram–Schmidt (twice) over the columns of B in the
/// detector's (k, node) order; returns the dependent DOFs, ascending.
/// `dead_residuals`: the residuals of the dependent ones, in the same order.
std::vector<Index> dense_greedy(const ApproximationSpace& space, const SparseMatrix& b, double tol,
                                std::vector<double>* dead_residuals = nullptr) {
  Index max_k = 0;
  for (Index i = 0; i < space.node_count(); ++i) max_k = std::max(max_k, space.node_dof_count(i));
  std::vector<Index> order;
  for (Index k = 0; k < max_k; ++k)
    for (Index i = 0; i < space.node_count(); ++i)
      if (k < space.node_dof_count(i)) order.push_back(space.first_dof(i) + k);
  const Eigen::MatrixXd a = columns_of(b, order);
  Eigen::MatrixXd q(a.rows(), a.cols());
  Index kept = 0;
  std::vector<Index> dead;
  for (Index j = 0; j < a.cols(); ++j) {
    Eigen::VectorXd v = a.col(j);
    const double norm = v.norm();
    for (int pass = 0; pass < 2; ++pass) v -= q.leftCols(kept) * (q.leftCols(kept).transpose() * v);
    const double residual = norm == 0.0 ? 0.0 : v.norm() / norm;
    if (residual < tol) {
      dead.push_back(order[static_cast<std::size_t>(j)]);
      if (dead_residuals) dead_residuals->push_back(residual);
    } else {
      q.col(kept++) = v / v.norm();
    }
  }
  if (dead_residuals) {  // in DOF order
    std::vector<std::size_t> p(dead.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = i;
    std::sort(p.begin(), p.end(), [&](std::size_t l, std::size_t r) { return dead[l] < dead[r]; });
    std::vector<double> sorted;
    for (std::size_t i : p) sorted.push_back((*dead_residuals)[i]);
    *dead_residuals = sorted;
  }
  std::sort(dead.begin(), dead.end());
  return dead;
}

/// The checks every case shares: the count equals the dense SVD's, the sparse greedy equals the
/// dense greedy, the report is consistent, and the kept functions have full rank = rank(B).
/// Returns the spectrum of B for the gap assertions.
Spectrum check_against_dense(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                             const DependencyReport& report) {
  const double tol = report.tolerance;
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  REQUIRE(b.cols() == space.dof_count());
  REQUIRE(report.functions == space.dof_count());
  const Spectrum all = spectrum(Eigen::MatrixXd(b), tol);
  INFO("SVD: " << all.below << " below tol, largest " << all.largest_below << ", smallest kept " << all.smallest_above);
  CHECK(static_cast<Index>(report.dependent.size()) == all.below);
  for (std::size_t i = 0; i < report.dependent.size(); ++i) {
    const auto& d = report.dependent[i];
    CHECK(d.dof == space.first_dof(d.node) + d.basis_index);
    CHECK(d.basis_index < space.node_dof_count(d.node));
    CHECK(d.residual >= 0.0);
    CHECK(d.residual < tol);
    if (i > 0) CHECK(report.dependent[i - 1].dof < d.dof);
  }
  CHECK(report.local_count() + report.global_count() == static_cast<Index>(report.dependent.size()));
  const auto kept = report.kept_dofs();
  REQUIRE(static_cast<Index>(kept.size()) == space.dof_count() - static_cast<Index>(report.dependent.size()));
  const Spectrum rest = spectrum(columns_of(b, kept), tol);
  INFO("kept: " << rest.below << " below tol, smallest " << rest.smallest_above);
  CHECK(rest.below == 0);
  CHECK(static_cast<Index>(kept.size()) == space.dof_count() - all.below);  // = rank(B): span preserved
  // Without the local pass, the sparse QR alone is the greedy choice of the dense reference.
  DependencyOptions global_only;
  global_only.tolerance = tol;
  global_only.local = false;
  global_only.method = DependencyMethod::exact;  // the QR itself (P1 × P_p would take the closed form)
  const DependencyReport g = detect_linear_dependencies(space, cells, global_only);
  CHECK(g.dependent_dofs() == dense_greedy(space, b, tol));
  CHECK(g.local_count() == 0);
  return all;
}

/// {L_0, ..., L_{k−1}, a·L_0}: node i's basis with a scaled copy of its first function appended.
class DuplicatingBasis final : public LocalBasis {
 public:
  DuplicatingBasis(std::shared_ptr<const LocalBasis> basis, double factor) : basis_(std::move(basis)), factor_(factor) {}
  int size() const override { return basis_->size() + 1; }
  void evaluate(const Vec2& x, const Vec2& c, double r, Derivatives what, BasisEvaluation& out) const override {
    basis_->evaluate(x, c, r, what, out);
    const int k = basis_->size();
    out.values.conservativeResize(k + 1);
    out.values[k] = factor_ * out.values[0];
    if (wants(what, Derivatives::gradients)) {
      out.gradients.conservativeResize(k + 1, 2);
      out.gradients.row(k) = factor_ * out.gradients.row(0);
    }
    if (wants(what, Derivatives::hessians)) {
      out.hessians.conservativeResize(k + 1, 3);
      out.hessians.row(k) = factor_ * out.hessians.row(0);
    }
  }
  std::string name() const override { return "duplicating"; }

 private:
  std::shared_ptr<const LocalBasis> basis_;
  double factor_;
};

IntegrationOptions background(Index cells, int degree) {
  IntegrationOptions o;
  o.cells_x = o.cells_y = cells;
  o.degree = degree;
  return o;
}

const auto linear = std::make_shared<const PolynomialBasis>(1, PolynomialFamily::monomial, true);

}  // namespace

TEST_CASE("P1 hats × {1, ξ, η}: exactly the three rigid-motion dependencies", "[space][dependency]") {
  struct Mesh {
    Box box;
    Index nx, ny;
  };
  const Mesh mesh = GENERATE(Mesh{Box{Vec2(0, 0), Vec2(1, 1)}, 2, 2}, Mesh{Box{Vec2(0, 0), Vec2(1, 1)}, 3, 3},
                             Mesh{Box{Vec2(0, 0), Vec2(1, 1)}, 5, 5}, Mesh{Box{Vec2(0, 0), Vec2(1, 1)}, 8, 8},
                             Mesh{Box{Vec2(0, 0), Vec2(2, 1)}, 4, 2}, Mesh{Box{Vec2(-3e-6, 0), Vec2(1e-6, 5e-6)}, 3, 5},
                             Mesh{Box{Vec2(0, -2e6), Vec2(5e6, 1e6)}, 5, 3});
  const auto pu = std::make_shared<const FiniteElementHats>(mesh.box, mesh.nx, mesh.ny, FeElement::p1_triangle);
  const ApproximationSpace space = uniform_space(pu, linear);
  const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 1));
  const DependencyReport r = detect_linear_dependencies(space, cells);
  CHECK(r.dependent.size() == 3);
  CHECK(r.global_count() == 3);
  CHECK(r.tolerance == 1e-6);
  for (const auto& d : r.dependent) {
    CHECK(d.basis_index >= 1);  // the PU functions themselves are independent
    CHECK(d.residual < 1e-12);
  }
  const Spectrum s = check_against_dense(space, cells, r);
  CHECK(s.below == 3);
  CHECK(s.largest_below < 1e-15);  // measured ≤ 1.7e-16
  CHECK(s.smallest_above > 1e-2);  // measured ≥ 0.027 (8×8)
}

TEST_CASE("dependency counts agree with the dense SVD for FE, MLS and Shepard PUs", "[space][dependency]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  SECTION("Q1 hats × {1, ξ, η}: one per grid line, (nx + 1) + (ny + 1)") {
    // Q1 hats are products φ_a(x) φ_b(y), so Σ_a φ_a(x)(x − x_a) = 0 holds on each row b of nodes
    // alone (and Σ_b φ_b(y)(y − y_b) = 0 on each column a); the rotation is a combination of them.
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 3, FeElement::q1_quadrilateral);
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::q1_quadrilateral, 1));
    const DependencyReport r = detect_linear_dependencies(space, cells);
    CHECK(r.dependent.size() == 5 + 4);
    const Spectrum s = check_against_dense(space, cells, r);
    CHECK(s.largest_below < 1e-15);
    CHECK(s.smallest_above > 1e-2);
  }
  SECTION("P1 and Q1 hats × degree 2 and 3, monomial and Legendre") {
    const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
    const int degree = GENERATE(2, 3);
    const auto family = GENERATE(PolynomialFamily::monomial, PolynomialFamily::legendre);
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 3, 3, element);
    const ApproximationSpace space = uniform_space(pu, std::make_shared<const PolynomialBasis>(degree, family, true));
    const auto cells = element_quadrature(*pu, exact_degree(element, degree));
    const DependencyReport r = detect_linear_dependencies(space, cells);
    INFO("degree " << degree << ": " << r.dependent.size() << " dependent of " << r.functions);
    CHECK(r.dependent.size() > 3);
    const Spectrum s = check_against_dense(space, cells, r);
    CHECK(s.largest_below < 1e-15);
    CHECK(s.smallest_above > 1e-3);  // measured ≥ 1.1e-3 (P1 × Legendre 3)
  }
  SECTION("MLS order 1 × {1, ξ, η}: reproduces linears, so three up to round-off") {
    const NodeCloud nodes = regular_grid(unit, 6, 6);
    Supports supports{nodes, dilatation_from_spacing(nodes, 2.5, 0.2), SupportShape::circle};
    const auto pu = std::make_shared<const MovingLeastSquares>(supports, WeightParams{}, 1);
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
    const DependencyReport r = detect_linear_dependencies(space, cells);
    CHECK(r.dependent.size() == 3);
    const Spectrum s = check_against_dense(space, cells, r);
    CHECK(s.largest_below < 1e-15);
    CHECK(s.smallest_above > 1e-4);  // measured 3.5e-4
  }
  SECTION("Shepard × {1, ξ, η}: none") {
    const auto pu = shepard_6x6();
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
    const DependencyReport r = detect_linear_dependencies(space, cells);
    CHECK(r.dependent.empty());
    const Spectrum s = check_against_dense(space, cells, r);
    CHECK(s.smallest_above > 1e-4);  // measured 1.7e-4
  }
}

TEST_CASE("a basis with a duplicated function is caught locally, at the right node and index", "[space][dependency]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 4, FeElement::p1_triangle);
  const std::vector<Index> doubled{6, 18};
  const auto basis = assign_basis(pu->node_count(), doubled, std::make_shared<const DuplicatingBasis>(linear, -3.0),
                                  std::vector<std::shared_ptr<const LocalBasis>>(25, linear));
  const ApproximationSpace space(pu, basis);
  const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 1));
  const DependencyReport r = detect_linear_dependencies(space, cells);
  CHECK(r.dependent.size() == 5);
  REQUIRE(r.local_count() == 2);
  CHECK(r.global_count() == 3);
  std::vector<DependentFunction> local;
  for (const auto& d : r.dependent)
    if (d.found_by == DependencyCheck::local) local.push_back(d);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(local[i].node == doubled[i]);
    CHECK(local[i].basis_index == 3);
    CHECK(local[i].dof == space.first_dof(doubled[i]) + 3);
    CHECK(local[i].residual < 1e-14);
  }
  check_against_dense(space, cells, r);
  // Without the local pass the global one finds the duplicates as well (5 in all).
  DependencyOptions global_only;
  global_only.local = false;
  CHECK(detect_linear_dependencies(space, cells, global_only).dependent.size() == 5);
}

TEST_CASE("with a loose tolerance SPQR's dead columns and residuals are the dense greedy ones", "[space][dependency]") {
  // Shepard × {1, ξ, η} has no exact dependency; its greedy residuals spread over 1e-2..1, so a
  // tolerance of 0.1 declares genuinely independent columns dead, with residuals far above
  // round-off that the sparse QR must reproduce.
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto pu = shepard_6x6();
  const ApproximationSpace space = uniform_space(pu, linear);
  const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
  DependencyOptions loose = loose_global();
  const DependencyReport r = detect_linear_dependencies(space, cells, loose);
  std::vector<double> expected;
  REQUIRE(r.dependent_dofs() == dense_greedy(space, scaled_evaluation_matrix(space, cells), 0.1, &expected));
  REQUIRE(r.dependent.size() >= 5);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK(r.dependent[i].residual == Approx(expected[i]).epsilon(1e-10));
    CHECK(r.dependent[i].residual > 1e-3);
  }
}

TEST_CASE("a plain PU and switched-off checks report nothing", "[space][dependency]") {
  const auto pu = std::make_shared<const FiniteElementHats>(Box{}, 3, 3, FeElement::p1_triangle);
  const auto cells = element_quadrature(*pu, 2);
  const DependencyReport r = detect_linear_dependencies(ApproximationSpace(pu), cells);
  CHECK(r.functions == 16);
  CHECK(r.dependent.empty());
  CHECK(r.kept_dofs().size() == 16);
  DependencyOptions none;
  none.local = none.global = false;
  CHECK(detect_linear_dependencies(uniform_space(pu, linear), cells, none).dependent.empty());
}

TEST_CASE("degenerate input: no points, nodes without points, bad tolerance", "[space][dependency]") {
  const auto pu = std::make_shared<const FiniteElementHats>(Box{}, 3, 3, FeElement::p1_triangle);
  const ApproximationSpace space = uniform_space(pu, linear);
  SECTION("an empty cell list: every function vanishes, every function is dependent") {
    const DependencyReport r = detect_linear_dependencies(space, {});
    CHECK(r.dependent.size() == 48);
    CHECK(r.kept_dofs().empty());
    for (const auto& d : r.dependent) CHECK(d.residual == 0.0);
    DependencyOptions global_only;
    global_only.local = false;
    CHECK(detect_linear_dependencies(space, {}, global_only).global_count() == 48);
    CHECK(scaled_evaluation_matrix(space, {}).rows() == 0);
  }
  SECTION("points on the first two triangles only: the other nodes' functions are zero columns") {
    auto cells = element_quadrature(*pu, 4);
    cells.resize(2);  // cell (0, 0): nodes 0, 1, 4, 5
    const DependencyReport r = detect_linear_dependencies(space, cells);
    for (const auto& d : r.dependent) CHECK(std::isfinite(d.residual));
    Index zero = 0;
    for (const auto& d : r.dependent) zero += d.residual == 0.0;
    CHECK(zero >= 12 * 3);
    check_against_dense(space, cells, r);
  }
  SECTION("the tolerance must lie in (0, 1)") {
    const auto cells = element_quadrature(*pu, 4);
    for (double t : {0.0, -1.0, 1.0, std::nan("")}) {
      DependencyOptions o;
      o.tolerance = t;
      CHECK_THROWS_AS(detect_linear_dependencies(space, cells, o), InputError);
    }
  }
}

TEST_CASE("dependency detection cost on larger spaces", "[space][dependency][slow]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  {
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 33, 33, FeElement::p1_triangle);
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 1));
    const DependencyReport r = detect_linear_dependencies(space, cells);
    std::printf("P1 33x33 cells x {1, xi, eta}: %ld functions, %ld points, %zu dependent, %.3f s\n",
                static_cast<long>(r.functions), static_cast<long>(total_points(cells)), r.dependent.size(), r.seconds);
    CHECK(r.dependent.size() == 3);
  }
  {
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 5, 5, FeElement::p1_triangle);
    const ApproximationSpace space =
        uniform_space(pu, std::make_shared<const PolynomialBasis>(8, PolynomialFamily::legendre, true));
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 8));
    const DependencyReport r = detect_linear_dependencies(space, cells);
    std::printf("P1 5x5 cells x Legendre degree 8: %ld functions, %ld points, %zu dependent, %.3f s\n",
                static_cast<long>(r.functions), static_cast<long>(total_points(cells)), r.dependent.size(), r.seconds);
    // Above the exact dependencies the scaled Gram spectrum is continuous (83 σ below 1e-8 σ_max,
    // 149 below 1e-6), so only the exact ones are a well-defined target.
    const SparseMatrix b = scaled_evaluation_matrix(space, cells);
    const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(Eigen::MatrixXd(b)).singularValues();
    const auto count_below = [&](double t) { return (sv.array() < t * sv[0]).count(); };
    std::printf("  singular values / max below 1e-14: %ld, 1e-12: %ld, 1e-10: %ld, 1e-8: %ld, 1e-6: %ld, 1e-4: %ld\n",
                static_cast<long>(count_below(1e-14)), static_cast<long>(count_below(1e-12)),
                static_cast<long>(count_below(1e-10)), static_cast<long>(count_below(1e-8)),
                static_cast<long>(count_below(1e-6)), static_cast<long>(count_below(1e-4)));
    double largest = 0.0;
    for (const auto& d : r.dependent) largest = std::max(largest, d.residual);
    std::printf("  largest reported residual %.3g\n", largest);
    // 80 exact dependencies (σ ≤ 1e-14 σ_max, then nothing up to 1e-10): all found at the default
    // tolerance; at 1e-8 the greedy keeps 3 of them (measured: 77 found; 73 with SPQR on B before
    // issue 15), because their computed residuals are round-off amplified by the conditioning of
    // the kept functions.
    CHECK(count_below(1e-14) == count_below(1e-10));
    CHECK(static_cast<Index>(r.dependent.size()) == count_below(1e-12));
    CHECK(largest < r.tolerance);
    DependencyOptions strict;
    strict.tolerance = 1e-8;
    std::printf("  at tolerance 1e-8: %zu dependent\n", detect_linear_dependencies(space, cells, strict).dependent.size());
  }
}

TEST_CASE("COLAMD order (above greedy_limit): the same count and a full-rank basis of the same span",
          "[space][dependency]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const int degree = GENERATE(1, 2, 3);
  const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 3, element);
  const ApproximationSpace space =
      uniform_space(pu, std::make_shared<const PolynomialBasis>(degree, PolynomialFamily::legendre, true));
  const auto cells = element_quadrature(*pu, exact_degree(element, degree));
  DependencyOptions colamd;
  colamd.greedy_limit = 0;
  const DependencyReport fixed = detect_linear_dependencies(space, cells);
  const DependencyReport reordered = detect_linear_dependencies(space, cells, colamd);
  INFO("degree " << degree << ": " << fixed.dependent.size() << " dependent of " << fixed.functions);
  CHECK(reordered.dependent.size() == fixed.dependent.size());
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  const Spectrum all = spectrum(Eigen::MatrixXd(b), colamd.tolerance);
  CHECK(static_cast<Index>(reordered.dependent.size()) == all.below);
  const auto kept = reordered.kept_dofs();
  const Spectrum rest = spectrum(columns_of(b, kept), colamd.tolerance);
  CHECK(rest.below == 0);  // the kept functions are independent and, by the count, span the same space
  for (const auto& d : reordered.dependent) {
    CHECK(d.dof == space.first_dof(d.node) + d.basis_index);
    CHECK(d.residual < colamd.tolerance);
  }
}

namespace {

/// The pre-issue-15 global check: SPQR on B itself, no Gram screen, no dense path.
DependencyOptions spqr_only(DependencyOptions o = {}) {
  o.screen = false;
  o.dense_limit = 0;
  o.compress_rows = false;
  return o;
}

/// The default (screen, dense greedy on the row-compressed B) against SPQR on B: the same
/// dependent DOFs, the residuals equal where they carry digits (above 1e-10, relative 1e-8) and
/// both at round-off where they do not. Returns the default report.
DependencyReport check_against_spqr(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                                    DependencyOptions o = {}) {
  const DependencyReport fast = detect_linear_dependencies(space, cells, o);
  const DependencyReport old = detect_linear_dependencies(space, cells, spqr_only(o));
  REQUIRE(fast.dependent_dofs() == old.dependent_dofs());
  for (std::size_t i = 0; i < fast.dependent.size(); ++i) {
    const double a = fast.dependent[i].residual, b = old.dependent[i].residual;
    CHECK(fast.dependent[i].found_by == old.dependent[i].found_by);
    if (std::max(a, b) > 1e-10) CHECK(a == Approx(b).epsilon(1e-8));
    else CHECK(std::max(a, b) < 1e-10);
  }
  return fast;
}

}  // namespace

TEST_CASE("issue 15: the fast global check finds what SPQR on B finds", "[space][dependency]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  SECTION("P1 × {1, ξ, η}: nullity 3, residuals at round-off") {
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 8, 8, FeElement::p1_triangle);
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 1));
    const DependencyReport r = check_against_spqr(space, cells);
    CHECK(r.dependent.size() == 3);
    for (const auto& d : r.dependent) CHECK(d.residual < 1e-13);
  }
  SECTION("Q1 × {1, ξ, η}: one per grid line") {
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 6, 5, FeElement::q1_quadrilateral);
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::q1_quadrilateral, 1));
    CHECK(check_against_spqr(space, cells).dependent.size() == 7 + 6);
  }
  SECTION("MLS order 1 × {1, ξ, η}: three up to round-off; Shepard × {1, ξ, η}: none (the screen)") {
    const NodeCloud nodes = regular_grid(unit, 6, 6);
    Supports supports{nodes, dilatation_from_spacing(nodes, 2.5, 0.2), SupportShape::circle};
    const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
    const auto mls = std::make_shared<const MovingLeastSquares>(supports, WeightParams{}, 1);
    CHECK(check_against_spqr(uniform_space(mls, linear), cells).dependent.size() == 3);
    const auto shepard = std::make_shared<const Shepard>(supports, WeightParams{});
    CHECK(check_against_spqr(uniform_space(shepard, linear), cells).dependent.empty());
  }
  SECTION("a loose tolerance: residuals far above round-off agree to 1e-8") {
    // Shepard × {1, ξ, η} at tolerance 0.1 (residuals 1e-2..1, see above), global check alone.
    const auto pu = shepard_6x6();
    const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
    DependencyOptions loose = loose_global();
    const DependencyReport r = check_against_spqr(uniform_space(pu, linear), cells, loose);
    CHECK(r.dependent.size() >= 5);
  }
  SECTION("P1 × Legendre degree 8 on 3 × 3 cells: every exact dependency, residuals to 1e-6") {
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 3, 3, FeElement::p1_triangle);
    const ApproximationSpace space =
        uniform_space(pu, std::make_shared<const PolynomialBasis>(8, PolynomialFamily::legendre, true));
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 8));
    const DependencyReport fast = detect_linear_dependencies(space, cells);
    const DependencyReport old = detect_linear_dependencies(space, cells, spqr_only());
    // Dependencies whose computed residuals are round-off amplified by the kept functions'
    // conditioning (up to ~1e-7): the two QRs round differently, so only the sets are compared.
    CHECK(fast.dependent_dofs() == old.dependent_dofs());
    const SparseMatrix b = scaled_evaluation_matrix(space, cells);
    const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(Eigen::MatrixXd(b)).singularValues();
    CHECK(static_cast<Index>(fast.dependent.size()) == (sv.array() < 1e-12 * sv[0]).count());
    for (const auto& d : fast.dependent) CHECK(d.residual < fast.tolerance);
  }
  SECTION("above dense_limit the sparse path (COLAMD, then the fixed order) on the compressed rows") {
    const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 3, FeElement::p1_triangle);
    const ApproximationSpace space =
        uniform_space(pu, std::make_shared<const PolynomialBasis>(4, PolynomialFamily::legendre, true));
    const auto cells = element_quadrature(*pu, exact_degree(FeElement::p1_triangle, 4));
    DependencyOptions sparse;
    sparse.dense_limit = 0;
    const DependencyReport r = check_against_spqr(space, cells, sparse);
    CHECK(r.dependent_dofs() == detect_linear_dependencies(space, cells).dependent_dofs());
    CHECK(r.dependent.size() > 3);
  }
}

namespace {

/// The default screen choice against the screen forced on and off: the same dependent DOFs;
/// returns the default's outcome.
ScreenOutcome default_screen(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells,
                             DependencyOptions o = {}) {
  REQUIRE(!o.screen);
  o.method = DependencyMethod::exact;  // the screen belongs to the exact check
  const DependencyReport chosen = detect_linear_dependencies(space, cells, o);
  o.screen = true;
  const DependencyReport screened = detect_linear_dependencies(space, cells, o);
  o.screen = false;
  const DependencyReport unscreened = detect_linear_dependencies(space, cells, o);
  CHECK(unscreened.screen == ScreenOutcome::skipped);
  CHECK(chosen.dependent_dofs() == screened.dependent_dofs());
  CHECK(chosen.dependent_dofs() == unscreened.dependent_dofs());
  // Where the default skips the screen, the screen would have failed.
  if (chosen.screen == ScreenOutcome::skipped) CHECK(screened.screen == ScreenOutcome::failed);
  return chosen.screen;
}

}  // namespace

TEST_CASE("issue 15: the Gram screen is skipped where the space shows it must fail", "[space][dependency]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const NodeCloud nodes = regular_grid(unit, 6, 6);
  Supports supports{nodes, dilatation_from_spacing(nodes, 2.5, 0.2), SupportShape::circle};
  const auto mesh_cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
  SECTION("(a) a PU reproducing linears × {1, ξ, η} on every node: skipped") {
    const auto p1 = std::make_shared<const FiniteElementHats>(unit, 8, 8, FeElement::p1_triangle);
    CHECK(default_screen(uniform_space(p1, linear), element_quadrature(*p1, exact_degree(FeElement::p1_triangle, 1))) ==
          ScreenOutcome::skipped);
    const auto mls = std::make_shared<const MovingLeastSquares>(supports, WeightParams{}, 1);
    CHECK(default_screen(uniform_space(mls, linear), mesh_cells) == ScreenOutcome::skipped);
  }
  SECTION("not (a): Shepard (order 0), a node without ξ, P1 × degrees 2..3 only: screened") {
    const auto shepard = std::make_shared<const Shepard>(supports, WeightParams{});
    CHECK(default_screen(uniform_space(shepard, linear), mesh_cells) == ScreenOutcome::passed);
    const auto p1 = std::make_shared<const FiniteElementHats>(unit, 8, 8, FeElement::p1_triangle);
    std::vector<std::shared_ptr<const LocalBasis>> bases(static_cast<std::size_t>(p1->node_count()), linear);
    bases[40] = nullptr;  // one node with {1} only: Σ φ_i (x − x_i) = 0 is not in the space
    const auto p1_cells = element_quadrature(*p1, exact_degree(FeElement::p1_triangle, 1));
    CHECK(default_screen(ApproximationSpace(p1, bases), p1_cells) != ScreenOutcome::skipped);
    // The hp-cloud form adds degrees 2..3: no ξ in the basis. On P1 hats (which do not reproduce
    // xy) (a) does not apply; the screen runs.
    const auto hp = std::make_shared<const CompositeBasis>(std::vector<std::shared_ptr<const LocalBasis>>{
        std::make_shared<const ConstantBasis>(),
        std::make_shared<const PolynomialBasis>(PolynomialBasis::with_degrees(2, 3, PolynomialFamily::legendre))});
    CHECK(default_screen(uniform_space(p1, hp), element_quadrature(*p1, exact_degree(FeElement::p1_triangle, 3))) !=
          ScreenOutcome::skipped);
  }
  SECTION("(a) for Q1 hats: xy is reproduced, ξη on every node (hp-cloud degrees 2..3): skipped") {
    const auto q1 = std::make_shared<const FiniteElementHats>(unit, 4, 4, FeElement::q1_quadrilateral);
    const auto hp = std::make_shared<const CompositeBasis>(std::vector<std::shared_ptr<const LocalBasis>>{
        std::make_shared<const ConstantBasis>(),
        std::make_shared<const PolynomialBasis>(PolynomialBasis::with_degrees(2, 3, PolynomialFamily::legendre))});
    CHECK(default_screen(uniform_space(q1, hp), element_quadrature(*q1, exact_degree(FeElement::q1_quadrilateral, 3))) ==
          ScreenOutcome::skipped);
  }
  SECTION("(b) a kept local residual below 10·tolerance: skipped") {
    // Shepard (order 0, so not (a)) × monomials of degree 5: the smallest residual r of a node's
    // function against the node's functions before it (|R_cc| of the node block's QR). At
    // tolerance r/3 nothing is removed locally, and λ_min(G) ≤ r² < 100·tolerance²: the screen
    // cannot pass, so it is skipped.
    const auto shepard = std::make_shared<const Shepard>(supports, WeightParams{});
    const ApproximationSpace space =
        uniform_space(shepard, std::make_shared<const PolynomialBasis>(5, PolynomialFamily::monomial, true));
    const SparseMatrix b = scaled_evaluation_matrix(space, mesh_cells);
    std::vector<Index> slot(static_cast<std::size_t>(b.rows()), -1);
    double smallest = 1.0;
    for (Index i = 0; i < space.node_count(); ++i) {
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(dense_columns(b, space.first_dof(i), space.node_dof_count(i), slot));
      smallest = std::min(smallest, qr.matrixQR().diagonal().cwiseAbs().minCoeff());
    }
    INFO("smallest local residual " << smallest);
    REQUIRE(smallest > 1e-9);
    REQUIRE(smallest < 0.3);  // tolerance < 0.1, 100·tolerance² < 1: a screen that could pass in principle
    DependencyOptions o;
    o.tolerance = smallest / 3.0;
    CHECK(default_screen(space, mesh_cells, o) == ScreenOutcome::skipped);
    CHECK(detect_linear_dependencies(space, mesh_cells, o).local_count() == 0);
  }
  SECTION("a plain PU runs no check") {
    const auto shepard = std::make_shared<const Shepard>(supports, WeightParams{});
    CHECK(detect_linear_dependencies(ApproximationSpace(shepard), mesh_cells).screen == ScreenOutcome::none);
  }
}

TEST_CASE("issue 15: above greedy_limit the removal keeps a well-conditioned basis (Q1 × Legendre 6)",
          "[space][dependency]") {
  // The speed_k60 regression on a small mesh: Q1 hats on 6 × 6 cells, hp-cloud degrees 2..6 (1,274
  // functions), the pipeline's rule (degree 3 + 2·6). B has 183 exact dependencies; with the dead
  // set of the greedy order the kept B had σ_min/σ_max = 7e-11 (and the k = 60 Helmholtz system on
  // it was singular: rank 1079 of 1091), far below B's smallest non-zero σ (7e-7). The subset
  // selection keeps σ_min(B_K) ≥ σ_min(N_S) σ_r(B): here within 0.1 of σ_r, on both paths.
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto q1 = std::make_shared<const FiniteElementHats>(unit, 6, 6, FeElement::q1_quadrilateral);
  const auto hp = std::make_shared<const CompositeBasis>(std::vector<std::shared_ptr<const LocalBasis>>{
      std::make_shared<const ConstantBasis>(),
      std::make_shared<const PolynomialBasis>(PolynomialBasis::with_degrees(2, 6, PolynomialFamily::legendre))});
  const ApproximationSpace space = uniform_space(q1, hp);
  const auto cells = element_quadrature(*q1, 15);
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  REQUIRE(b.cols() == 1274);
  // A triangular factor of B: the singular values of any column subset are those of R's columns.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr{Eigen::MatrixXd(b)};
  const Eigen::MatrixXd r = qr.matrixQR().topRows(b.cols()).triangularView<Eigen::Upper>();
  const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(r).singularValues();
  const Index zero = (s.array() < 1e-12 * s[0]).count();
  REQUIRE(zero == 183);
  const double sigma_r = s[s.size() - zero - 1] / s[0];
  INFO("smallest non-zero singular value of B, relative: " << sigma_r);
  CHECK(sigma_r < 1e-6);  // genuine near-dependencies below the tolerance: they are kept
  DependencyOptions dense, sparse;
  dense.method = sparse.method = DependencyMethod::exact;
  sparse.greedy_limit = 0;
  sparse.dense_limit = 0;  // SPQR in COLAMD order on the compressed rows (the study's path at 4,864)
  // The default is the Q1 closed form (space/closed_form_dependencies.hpp): the same count, its
  // own residual (the cancellation at two points per element, measured ≤ 4e-10 here).
  for (const DependencyOptions& o : {DependencyOptions{}, dense, sparse}) {
    const DependencyReport report = detect_linear_dependencies(space, cells, o);
    CHECK(report.closed_form == (o.method == DependencyMethod::automatic));
    CHECK(report.dependent.size() == 183);
    const double bound = report.closed_form ? 1e-9 : 1e-12;
    for (const auto& d : report.dependent) CHECK(d.residual < bound);  // against all kept functions
    const auto kept = report.kept_dofs();
    Eigen::MatrixXd rk(r.rows(), static_cast<Index>(kept.size()));
    for (std::size_t j = 0; j < kept.size(); ++j) rk.col(static_cast<Index>(j)) = r.col(kept[j]);
    const Eigen::VectorXd sk = Eigen::BDCSVD<Eigen::MatrixXd>(rk).singularValues();
    INFO((report.closed_form ? "closed form" : "exact") << ", dense_limit " << o.dense_limit << ": kept σ_min/σ_max " << sk[sk.size() - 1] / sk[0]);
    CHECK(sk[sk.size() - 1] / sk[0] > 0.1 * sigma_r);
  }
}

TEST_CASE("issue 15: the dense path's subset selection measures its residuals on the triangle R", "[space][dependency]") {
  // Above greedy_limit the dense path replaces the greedy dead set by the subset selection on the
  // null space and reports residuals against all kept columns; it takes them from the triangle R
  // of the dense greedy (RᵀR = BᵀB, n rows) instead of a QR of B's columns over every quadrature
  // point (3.5 of Sibson × P10's 6.5 CPU-s, docs/benchmarks.md). Checked against the residuals
  // computed here on B itself: dense Householder QR of the kept columns, the tail of Qᵀ b_j.
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  SECTION("Shepard × {1, ξ, η} at tolerance 0.1: residuals with digits agree to 1e-10") {
    const auto pu = shepard_6x6();
    const ApproximationSpace space = uniform_space(pu, linear);
    const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
    DependencyOptions o = loose_global();
    o.greedy_limit = 0;
    o.screen = false;
    const DependencyReport r = detect_linear_dependencies(space, cells, o);
    REQUIRE(r.dependent.size() >= 5);
    DependencyOptions in_order = o;
    in_order.greedy_limit = 1200;
    CHECK(detect_linear_dependencies(space, cells, in_order).dependent_dofs() != r.dependent_dofs());  // it chose
    const SparseMatrix b = scaled_evaluation_matrix(space, cells);
    const std::vector<Index> kept = r.kept_dofs();
    Eigen::MatrixXd bk(b.rows(), static_cast<Index>(kept.size()));
    for (std::size_t j = 0; j < kept.size(); ++j) bk.col(static_cast<Index>(j)) = Eigen::VectorXd(b.col(kept[j]));
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(bk);
    for (const DependentFunction& d : r.dependent) {
      const Eigen::VectorXd c = qr.householderQ().transpose() * Eigen::VectorXd(b.col(d.dof));
      const double on_b = c.tail(c.size() - bk.cols()).norm();
      INFO("dof " << d.dof << ": " << d.residual << " on R, " << on_b << " on B");
      CHECK(d.residual == Approx(on_b).epsilon(1e-10));
      CHECK(d.residual < o.tolerance);
    }
  }
  SECTION("Sibson × Legendre P4 on 4 × 4 nodes: 74 exact dependencies, residuals at round-off") {
    // 240 functions, rows touching ~25 % of them (dense), case (a): no screen.
    const auto sibson = std::make_shared<const NaturalNeighbour>(regular_grid(unit, 4, 4), NaturalNeighbourKind::sibson);
    const ApproximationSpace space =
        uniform_space(sibson, std::make_shared<const PolynomialBasis>(4, PolynomialFamily::legendre, true));
    const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
    DependencyOptions o;
    o.method = DependencyMethod::exact;
    o.greedy_limit = 0;
    const DependencyReport selected = detect_linear_dependencies(space, cells, o);
    o.greedy_limit = 1200;
    const DependencyReport in_order = detect_linear_dependencies(space, cells, o);
    REQUIRE(space.dof_count() == 240);
    CHECK(in_order.dependent.size() == 74);
    CHECK(selected.dependent.size() == 74);
    CHECK(selected.dependent_dofs() != in_order.dependent_dofs());  // the selection did choose
    for (const DependentFunction& d : selected.dependent) CHECK(d.residual < 1e-12);  // against all kept
  }
}

TEST_CASE("issue 15: Shepard × degree 6 skips the screen (c); B filled by columns", "[space][dependency][slow]") {
  // Shepard on 6 × 6 nodes (circles) × Legendre P6: 1,008 functions, near-dependencies only (the
  // screen fails), rows touching ~25 % of the columns (the dense path, B copied straight into the
  // QR's array).
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto shepard = shepard_6x6();
  const ApproximationSpace space =
      uniform_space(shepard, std::make_shared<const PolynomialBasis>(6, PolynomialFamily::legendre, true));
  const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(8, 16));
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  REQUIRE(b.cols() == 1008);
  SECTION("(c) on Shepard 6 × 6 × P6: the corner patch proves λ_min(G) < 100·tol², so no screen") {
    // The corner patch (nodes 0 and 1, 56 functions) has λ_min ≈ 1.5e-12, so λ_min(G) ≤ 1.5e-12 by
    // interlacing; G's own is ≈ 7e-16. No function is dependent at 1e-6 all the same (greedy
    // residuals are only bounded below by √λ_min). A forced screen fails here: its certificate is
    // the Cholesky factorisation of G − 100·tol²·I, which does not exist. (The Lanczos estimate it
    // replaced overestimated λ_min on this G by ~10⁵ and reported "passed".)
    const Eigen::MatrixXd g = Eigen::MatrixXd(b.transpose() * b);
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(g, Eigen::EigenvaluesOnly).eigenvalues()[0];
    INFO("λ_min(G) " << lambda_min);
    CHECK(lambda_min < 1e-12);
    DependencyOptions automatic, screened;
    automatic.method = screened.method = DependencyMethod::exact;
    screened.screen = true;
    CHECK_FALSE(gram_screen_applies(space, cells, automatic));
    const DependencyReport r = detect_linear_dependencies(space, cells, automatic);
    CHECK(r.screen == ScreenOutcome::skipped);
    const DependencyReport forced = detect_linear_dependencies(space, cells, screened);
    CHECK(forced.screen == ScreenOutcome::failed);
    CHECK(r.dependent_dofs() == forced.dependent_dofs());
    // Degree 5 on the same PU is not (c)'s premise: screened.
    const ApproximationSpace p5 =
        uniform_space(shepard, std::make_shared<const PolynomialBasis>(5, PolynomialFamily::legendre, true));
    CHECK(detect_linear_dependencies(p5, cells, automatic).screen != ScreenOutcome::skipped);
  }
}

TEST_CASE("issue 15: Shepard × P8 on 5 × 5 nodes, (c) and the staircase residuals against SPQR and a QR of B",
          "[space][dependency][slow]") {
  // p_enrichment's Shepard row at p = 8: rectangles of 1.5 spacings, the quartic spline, 1,125
  // functions; on these 8 × 8 cells (rule degree 18) 3 near-dependencies. The corner patch (two
  // nodes' 90 functions) has λ_min ≈ 6e-16 against the floor 100·tol² = 1e-10: (c), no screen.
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const NodeCloud nodes = regular_grid(unit, 5, 5);
  WeightParams quartic;
  quartic.kind = WeightKind::quartic_spline;
  const auto pu = std::make_shared<const Shepard>(
      Supports{nodes, dilatation_from_spacing(nodes, 1.5, 0.25), SupportShape::rectangle}, quartic);
  const ApproximationSpace space = uniform_space(pu, std::make_shared<const PolynomialBasis>(8, PolynomialFamily::monomial, true));
  const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(8, 18));
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  REQUIRE(b.cols() == 1125);
  SECTION("(c): skipped; the set and residuals of screen false, and SPQR on B's set and residuals") {
    DependencyOptions automatic, unscreened, old;
    automatic.method = unscreened.method = old.method = DependencyMethod::exact;
    unscreened.screen = false;
    old.screen = false;
    old.dense_limit = 0;
    old.compress_rows = false;
    CHECK_FALSE(gram_screen_applies(space, cells, automatic));  // the assembly does not sum M for it
    const DependencyReport r = detect_linear_dependencies(space, cells, automatic);
    const DependencyReport f = detect_linear_dependencies(space, cells, unscreened);
    const DependencyReport o = detect_linear_dependencies(space, cells, old);
    CHECK(r.screen == ScreenOutcome::skipped);
    CHECK(f.screen == ScreenOutcome::skipped);
    INFO("dependent: " << r.dependent.size() << " (SPQR on B: " << o.dependent.size() << ")");
    REQUIRE(r.dependent.size() >= 3);
    REQUIRE(r.dependent_dofs() == f.dependent_dofs());
    CHECK(r.dependent_dofs() == o.dependent_dofs());
    for (std::size_t i = 0; i < r.dependent.size() && i < o.dependent.size(); ++i) {
      CHECK(r.dependent[i].residual == f.dependent[i].residual);  // the same QR
      INFO("dof " << r.dependent[i].dof << ": " << r.dependent[i].residual << " dense, " << o.dependent[i].residual << " SPQR on B");
      CHECK(r.dependent[i].residual == Approx(o.dependent[i].residual).epsilon(1e-6));
    }
  }
  SECTION("above greedy_limit: the residuals from the staircase of R are those of a QR of B's kept columns") {
    DependencyOptions o;
    o.method = DependencyMethod::exact;
    const DependencyReport in_order = detect_linear_dependencies(space, cells, o);
    o.greedy_limit = 0;
    const DependencyReport r = detect_linear_dependencies(space, cells, o);
    CHECK(r.dependent.size() == in_order.dependent.size());
    CHECK(r.dependent_dofs() != in_order.dependent_dofs());  // the selection chose
    const std::vector<Index> kept = r.kept_dofs();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(columns_of(b, kept));
    double worst = 0.0;
    for (const DependentFunction& d : r.dependent) {
      const Eigen::VectorXd c = qr.householderQ().transpose() * Eigen::VectorXd(b.col(d.dof));
      const double on_b = c.tail(c.size() - static_cast<Index>(kept.size())).norm();
      worst = std::max(worst, std::abs(d.residual - on_b) / on_b);
      CHECK(d.residual < o.tolerance);
    }
    INFO("largest relative difference " << worst);
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("issue 15: B filled column by column is the triplet sum", "[space][dependency]") {
  // Sibson × Legendre P4 on 4 × 4 nodes (240 functions), the dense path's case: the compressed
  // columns written directly (no triplet copy, no sort) hold B's entries in the same places.
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto sibson = std::make_shared<const NaturalNeighbour>(regular_grid(unit, 4, 4), NaturalNeighbourKind::sibson);
  const ApproximationSpace space =
      uniform_space(sibson, std::make_shared<const PolynomialBasis>(4, PolynomialFamily::legendre, true));
  const auto cells = background_cell_quadrature(Domain::rectangle(unit), background(5, 10));
  const SparseMatrix b = scaled_evaluation_matrix(space, cells);
  {
    std::vector<Eigen::Triplet<double>> entries;
    Index row = 0;
    ShapeEvaluation s;
    for (const QuadratureCell& cell : cells)
      for (const QuadraturePoint& q : cell.points) {
        if (q.weight > 0.0) {
          space.evaluate(q.x, Derivatives::values, s);
          for (Index a = 0; a < s.size(); ++a)
            if (s.values[a] != 0.0)
              entries.emplace_back(static_cast<int>(row), static_cast<int>(s.dofs[static_cast<std::size_t>(a)]),
                                   std::sqrt(q.weight) * s.values[a]);
        }
        ++row;
      }
    SparseMatrix reference(row, space.dof_count());
    reference.setFromTriplets(entries.begin(), entries.end());
    for (Index j = 0; j < reference.cols(); ++j) reference.col(j) /= reference.col(j).norm();
    REQUIRE(b.rows() == reference.rows());
    REQUIRE(b.nonZeros() == reference.nonZeros());
    const SparseMatrix difference = b - reference;
    CHECK(difference.nonZeros() == b.nonZeros());  // the same pattern (entries differing by round-off)
    CHECK(difference.coeffs().cwiseAbs().maxCoeff() < 1e-15);  // unit columns: the scaling's round-off
  }
}
