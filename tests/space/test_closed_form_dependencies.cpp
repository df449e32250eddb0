// The closed-form dependencies of P1 hats × P_p (space/closed_form_dependencies.hpp) against the
// exact check (dependencies.method "exact": the greedy QR of the evaluation matrix B): the same
// count p(p + 2) and the same dependent DOFs on structured, unstructured and irregular meshes for
// p = 1..8 and both polynomial families; what is kept is regular (an L2 projection reproduces a
// polynomial of degree p + 1); spaces outside the theorem's hypotheses take the exact check.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>

#include "enrichment/composite_basis.hpp"
#include "enrichment/plane_wave_basis.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "geometry/domain.hpp"
#include "geometry/mesh_generation.hpp"
#include "pu/fe_hats.hpp"
#include "pu/triangle_mesh_hats.hpp"
#include "space/closed_form_dependencies.hpp"
#include "space/linear_dependency.hpp"

using namespace pum;

namespace {

ApproximationSpace uniform(std::shared_ptr<const PartitionOfUnity> pu, std::shared_ptr<const LocalBasis> basis) {
  return ApproximationSpace(pu, std::vector<std::shared_ptr<const LocalBasis>>(static_cast<std::size_t>(pu->node_count()), basis));
}

std::vector<Index> dofs(const DependencyReport& r) {
  std::vector<Index> out;
  for (const auto& d : r.dependent) out.push_back(d.dof);
  return out;
}

/// A mesh of the unit square by CGAL (unstructured, boundary nodes with one triangle included).
std::shared_ptr<const TriangleMeshHats> generated(double size) {
  MeshGenerationOptions options;
  options.size = size;
  return std::make_shared<const TriangleMeshHats>(generate_mesh(Domain::rectangle(Box{Vec2(0, 0), Vec2(1, 1)}), options));
}

/// 3×3 nodes of [0, 2]×[0, 1] moved irregularly, triangulated by hand with both diagonals' directions,
/// so that the corners (0, 0) and (2, 1) lie in a single triangle each.
std::shared_ptr<const TriangleMeshHats> irregular() {
  std::vector<Vec2> nodes;
  const double shift[9][2] = {{0, 0}, {0.13, 0}, {0, 0}, {0, 0.07}, {0.21, -0.11}, {0, -0.05}, {0, 0}, {-0.17, 0}, {0, 0}};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) nodes.emplace_back(i + shift[3 * j + i][0], 0.5 * j + shift[3 * j + i][1]);
  std::vector<std::array<Index, 3>> t = {{0, 1, 3}, {1, 4, 3}, {1, 2, 4}, {2, 5, 4}, {3, 4, 7}, {3, 7, 6}, {4, 5, 7}, {5, 8, 7}};
  return std::make_shared<const TriangleMeshHats>(TriangleMesh(nodes, t));
}

DependencyOptions exact() {
  DependencyOptions o;
  o.method = DependencyMethod::exact;
  return o;
}

}  // namespace

TEST_CASE("closed form: m(p) = p(p + 2) = 3 dim P_p − dim P_{p+1}", "[space][dependency]") {
  for (int p = 0; p <= 10; ++p)
    CHECK(closed_form_dependency_count(p) == 3 * (p + 1) * (p + 2) / 2 - (p + 2) * (p + 3) / 2);
  CHECK(closed_form_dependency_count(8) == 80);
}

TEST_CASE("closed form: the exact check's dependent set on structured and unstructured meshes, p = 1..8",
          "[space][dependency]") {
  struct Case {
    const char* name;
    std::shared_ptr<const PartitionOfUnity> pu;
    int max_degree;
  };
  const auto structured = std::make_shared<const FiniteElementHats>(Box{Vec2(0, 0), Vec2(1, 1)}, 3, 3, FeElement::p1_triangle);
  const auto wide = std::make_shared<const FiniteElementHats>(Box{Vec2(-2e-6, 1e-6), Vec2(3e-6, 3e-6)}, 4, 2, FeElement::p1_triangle);
  const auto far = std::make_shared<const FiniteElementHats>(Box{Vec2(1e6, 1e6), Vec2(1e6 + 3, 1e6 + 2)}, 3, 2, FeElement::p1_triangle);
  const Case c = GENERATE_COPY(Case{"structured 3x3", structured, 8}, Case{"4x2 scaled 1e-6", wide, 6},
                               Case{"3x2 shifted 1e6", far, 4}, Case{"irregular 3x3", irregular(), 8},
                               Case{"CGAL size 0.4", generated(0.4), 6});
  const PolynomialFamily family = GENERATE(PolynomialFamily::legendre, PolynomialFamily::monomial);
  for (int p = 1; p <= c.max_degree; ++p) {
    const ApproximationSpace space = uniform(c.pu, std::make_shared<const PolynomialBasis>(p, family));
    const auto cells = c.pu->element_quadrature(2 * p + 2);
    INFO(c.name << ", " << family_name(family) << " degree " << p << ", " << space.dof_count() << " functions");
    REQUIRE(closed_form_degree(space, cells) == p);
    const DependencyReport closed = detect_linear_dependencies(space, cells);
    CHECK(closed.closed_form);
    CHECK(closed.screen == ScreenOutcome::none);
    CHECK(static_cast<Index>(closed.dependent.size()) == closed_form_dependency_count(p));
    double worst = 0.0;
    for (const auto& d : closed.dependent) {
      CHECK(d.basis_index > 0);  // never a PU function
      CHECK(d.found_by == DependencyCheck::global);
      worst = std::max(worst, d.residual);
    }
    CHECK(worst < (p <= 5 ? 1e-11 : 1e-7));  // measured ≤ 2e-12 (p ≤ 5), ≤ 9e-9 (p = 8)
    const DependencyReport reference = detect_linear_dependencies(space, cells, exact());
    CHECK_FALSE(reference.closed_form);
    REQUIRE(space.dof_count() <= 2500);  // the exact check keeps the greedy order here (dense path or ≤ greedy_limit)
    CHECK(reference.dependent.size() == closed.dependent.size());
    // The greedy choice from the kernel is the exact check's set: it validates the kernel itself.
    const std::optional<DependencyReport> greedy = closed_form_dependencies(space, cells, 1e-6, ClosedFormChoice::greedy);
    REQUIRE(greedy);
    // Degree 8 rounds the exact check's choice differently (linear_dependency.hpp's header): there
    // the count only (measured: the same set on the irregular mesh with monomials).
    if (p <= 7) CHECK(dofs(reference) == dofs(*greedy));
  }
}

TEST_CASE("closed form: what is kept is regular and better conditioned than the greedy choice", "[space][dependency]") {
  const auto pu = generated(0.3);
  const auto sigma_min = [](const Eigen::MatrixXd& b, const std::vector<Index>& kept) {
    Eigen::MatrixXd bk(b.rows(), static_cast<Index>(kept.size()));
    for (std::size_t a = 0; a < kept.size(); ++a) bk.col(static_cast<Index>(a)) = b.col(kept[a]);
    const Eigen::VectorXd t = Eigen::BDCSVD<Eigen::MatrixXd>(bk).singularValues();
    return t[t.size() - 1] / t[0];
  };
  for (int p : {1, 2, 3, 4}) {
    const ApproximationSpace space = uniform(pu, std::make_shared<const PolynomialBasis>(p, PolynomialFamily::legendre));
    const auto cells = pu->element_quadrature(2 * p + 4);
    const DependencyReport r = detect_linear_dependencies(space, cells);
    REQUIRE(r.closed_form);
    const std::vector<Index> kept = r.kept_dofs();
    INFO("degree " << p << ", " << kept.size() << " kept of " << space.dof_count());
    // σ_min of the kept columns of B against σ_{n−m}(B), the best any choice of m columns can keep.
    const Eigen::MatrixXd b(scaled_evaluation_matrix(space, cells));
    const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(b).singularValues();
    const Index n = b.cols(), m = static_cast<Index>(r.dependent.size());
    CHECK(s[n - m] < 1e-14 * s[0]);  // exactly m at round-off
    const double best = s[n - m - 1] / s[0];
    const double pivoted = sigma_min(b, kept);
    CHECK(pivoted > 0.1 * best);  // measured 0.29..0.67 of it
    if (p >= 2) {
      // The exact check's greedy (k, node) choice keeps far less: 6e-3 × best at p = 2, 7e-5 × at p = 4.
      const std::optional<DependencyReport> greedy = closed_form_dependencies(space, cells, 1e-6, ClosedFormChoice::greedy);
      REQUIRE(greedy);
      CHECK(sigma_min(b, greedy->kept_dofs()) < 0.05 * pivoted);
    }
    // The L2 projection of f = x^(p+1) − 2 x y^p + 1 (in the span: P1 hats × P_p hold P_{p+1}) on
    // the kept functions: a regular solve that reproduces f.
    const auto f = [p](const Vec2& x) { return std::pow(x.x(), p + 1) - 2.0 * x.x() * std::pow(x.y(), p) + 1.0; };
    std::vector<Index> slot(static_cast<std::size_t>(space.dof_count()), -1);
    for (std::size_t a = 0; a < kept.size(); ++a) slot[static_cast<std::size_t>(kept[a])] = static_cast<Index>(a);
    const Index nk = static_cast<Index>(kept.size());
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(nk, nk);
    Eigen::VectorXd load = Eigen::VectorXd::Zero(nk);
    ShapeEvaluation ev;
    for (const auto& cell : cells)
      for (const auto& q : cell.points) {
        space.evaluate(q.x, Derivatives::values, ev);
        for (Index i = 0; i < ev.size(); ++i) {
          const Index a = slot[static_cast<std::size_t>(ev.dofs[static_cast<std::size_t>(i)])];
          if (a < 0) continue;
          load[a] += q.weight * ev.values[i] * f(q.x);
          for (Index j = 0; j < ev.size(); ++j) {
            const Index c = slot[static_cast<std::size_t>(ev.dofs[static_cast<std::size_t>(j)])];
            if (c >= 0) g(a, c) += q.weight * ev.values[i] * ev.values[j];
          }
        }
      }
    const Eigen::LLT<Eigen::MatrixXd> llt(g);
    REQUIRE(llt.info() == Eigen::Success);
    const Eigen::VectorXd c = llt.solve(load);
    CHECK((g * c - load).norm() / load.norm() < 1e-12);  // measured ≤ 4e-16
    Eigen::VectorXd full = Eigen::VectorXd::Zero(space.dof_count());
    for (Index a = 0; a < nk; ++a) full[kept[static_cast<std::size_t>(a)]] = c[a];
    double error = 0.0, norm = 0.0;
    for (const auto& cell : cells)
      for (const auto& q : cell.points) {
        space.evaluate(q.x, Derivatives::values, ev);
        error += q.weight * std::pow(space.value(full, ev) - f(q.x), 2);
        norm += q.weight * f(q.x) * f(q.x);
      }
    CHECK(std::sqrt(error / norm) < 1e-9);
  }
}

TEST_CASE("closed form: spaces outside the hypotheses take the exact check", "[space][dependency]") {
  const Box unit{Vec2(0, 0), Vec2(1, 1)};
  const auto p1 = std::make_shared<const FiniteElementHats>(unit, 3, 3, FeElement::p1_triangle);
  const auto q1 = std::make_shared<const FiniteElementHats>(unit, 3, 3, FeElement::q1_quadrilateral);
  const auto p2 = std::make_shared<const PolynomialBasis>(2, PolynomialFamily::legendre);
  const auto cells = p1->element_quadrature(8);
  SECTION("Q1 hats: the Q1 closed form, not the P1 one; a non-polynomial part or too few points: exact") {
    const ApproximationSpace space = uniform(q1, p2);
    CHECK_FALSE(closed_form_degree(space, q1->element_quadrature(8)));
    CHECK(q1_closed_form_degree(space, q1->element_quadrature(8)) == 2);
    CHECK(detect_linear_dependencies(space, q1->element_quadrature(8)).closed_form);
    // P2 needs dim P_3 + 3 = 13 points per element: the 2 × 2 Gauss rule (degree 3) has 4.
    REQUIRE(q1->element_quadrature(3).front().points.size() < 13);
    CHECK_FALSE(q1_closed_form_degree(space, q1->element_quadrature(3)));
    const auto waves = std::make_shared<const CompositeBasis>(
        std::vector<std::shared_ptr<const LocalBasis>>{p2, std::make_shared<const PlaneWaveBasis>(4, 3.0, 0.1)});
    const ApproximationSpace mixed = uniform(q1, waves);
    CHECK_FALSE(q1_closed_form_degree(mixed, q1->element_quadrature(8)));
    CHECK_FALSE(detect_linear_dependencies(mixed, q1->element_quadrature(8)).closed_form);
  }
  SECTION("enrichment on a subset of nodes, mixed degrees, the hp-cloud form") {
    std::vector<std::shared_ptr<const LocalBasis>> subset(static_cast<std::size_t>(p1->node_count()), p2);
    subset[5] = nullptr;
    CHECK_FALSE(closed_form_degree(ApproximationSpace(p1, subset), cells));
    subset[5] = std::make_shared<const PolynomialBasis>(3, PolynomialFamily::legendre);
    CHECK_FALSE(closed_form_degree(ApproximationSpace(p1, subset), cells));
    const ApproximationSpace hp = uniform(p1, std::make_shared<const PolynomialBasis>(PolynomialBasis::with_degrees(1, 2, PolynomialFamily::monomial)));
    CHECK_FALSE(closed_form_degree(hp, cells));
  }
  SECTION("too few points per triangle: the L2 kernel over the points may be larger") {
    CHECK_FALSE(closed_form_degree(uniform(p1, p2), p1->element_quadrature(1)));
    CHECK(closed_form_degree(uniform(p1, p2), cells) == 2);
  }
  SECTION("two triangles meeting at a vertex only: more dependencies than m(p)") {
    const auto bowtie = std::make_shared<const TriangleMeshHats>(
        TriangleMesh({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(2, 1), Vec2(2, 2)}, {{0, 1, 2}, {2, 3, 4}}));
    const ApproximationSpace space = uniform(bowtie, p2);
    const auto bow_cells = bowtie->element_quadrature(8);
    CHECK_FALSE(closed_form_degree(space, bow_cells));
    const DependencyReport r = detect_linear_dependencies(space, bow_cells);
    CHECK_FALSE(r.closed_form);
    CHECK(static_cast<Index>(r.dependent.size()) > closed_form_dependency_count(2));  // 2 × 8 − ... : each triangle its own Q
  }
}

namespace {

/// The hp-cloud basis of a Q1 node (build_node_bases for consistency order 1): {1} + degrees 2..p.
std::shared_ptr<const LocalBasis> hp_cloud(int p, PolynomialFamily family) {
  return std::make_shared<const CompositeBasis>(std::vector<std::shared_ptr<const LocalBasis>>{
      std::make_shared<const ConstantBasis>(),
      std::make_shared<const PolynomialBasis>(PolynomialBasis::with_degrees(2, p, family))});
}

/// The closed-form kernel against B = scaled_evaluation_matrix: its columns in B's scaling are
/// annihilated by B (the largest ‖B k‖ over the orthonormalised columns k, relative to ‖B‖), it has
/// full column rank, and its dimension is B's nullity: then its span is B's null space.
struct SpanCheck {
  Index nullity = 0;   ///< of B, σ < 1e-10 σ_max
  Index kernel = 0;    ///< columns of the closed-form kernel
  Index rank = 0;      ///< of that kernel
  double annihilated = 1.0;
};

SpanCheck span_check(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  SpanCheck out;
  const std::optional<Eigen::MatrixXd> k = closed_form_kernel(space, cells);
  REQUIRE(k);
  Eigen::VectorXd norms;
  const Eigen::MatrixXd bw(weighted_evaluation_matrix(space, cells, norms));
  Eigen::MatrixXd b = bw;
  for (Index j = 0; j < b.cols(); ++j) b.col(j) /= norms[j];
  const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(b).singularValues();
  Index rank_b = 0;
  while (rank_b < s.size() && s[rank_b] > 1e-10 * s[0]) ++rank_b;
  out.nullity = b.cols() - rank_b;
  out.kernel = k->cols();
  if (out.kernel == 0) {
    out.annihilated = 0.0;
    return out;
  }
  const Eigen::MatrixXd scaled = norms.asDiagonal() * *k;  // the kernel in B's coordinates
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  out.rank = qr.rank();
  const Eigen::MatrixXd q = Eigen::MatrixXd(qr.householderQ()).leftCols(out.rank);
  out.annihilated = (b * q).colwise().norm().maxCoeff() / s[0];
  return out;
}

}  // namespace

TEST_CASE("closed form, Q1 × P_p (PUM): (Nx + Ny) dim P_{p-1} − dim P_{p-2} dependencies, B's null space",
          "[space][dependency]") {
  struct Grid {
    Box box;
    Index nx, ny;     // cells
    double round_off;  // of the cancellation: the hats at 1e6 carry ε·1e6/h ≈ 4e-10 (measured 2e-10)
  };
  const Grid g = GENERATE(Grid{Box{Vec2(0, 0), Vec2(1, 1)}, 1, 1, 1e-12}, Grid{Box{Vec2(0, 0), Vec2(1, 1)}, 2, 3, 1e-12},
                          Grid{Box{Vec2(-2e-6, 1e-6), Vec2(3e-6, 3e-6)}, 4, 2, 1e-12},
                          Grid{Box{Vec2(1e6, 1e6), Vec2(1e6 + 3, 1e6 + 2)}, 5, 4, 1e-9});
  const PolynomialFamily family = GENERATE(PolynomialFamily::legendre, PolynomialFamily::monomial);
  const auto pu = std::make_shared<const FiniteElementHats>(g.box, g.nx, g.ny, FeElement::q1_quadrilateral);
  for (int p = 1; p <= 4; ++p) {
    const ApproximationSpace space = uniform(pu, std::make_shared<const PolynomialBasis>(p, family));
    const auto cells = pu->element_quadrature(2 * p + 4);
    INFO(g.nx << "x" << g.ny << " cells, " << family_name(family) << " degree " << p << ", " << space.dof_count() << " functions");
    REQUIRE(q1_closed_form_degree(space, cells) == p);
    const Index m = q1_pum_dependency_count(g.nx + 1, g.ny + 1, p);
    const SpanCheck span = span_check(space, cells);
    CHECK(span.kernel == m);
    CHECK(span.rank == m);
    CHECK(span.nullity == m);
    CHECK(span.annihilated < g.round_off);
    const DependencyReport closed = detect_linear_dependencies(space, cells);
    REQUIRE(closed.closed_form);
    CHECK(static_cast<Index>(closed.dependent.size()) == m);
    double worst = 0.0;
    for (const auto& d : closed.dependent) {
      CHECK(d.basis_index > 0);
      worst = std::max(worst, d.residual);
    }
    CHECK(worst < g.round_off);
    const DependencyReport reference = detect_linear_dependencies(space, cells, exact());
    CHECK_FALSE(reference.closed_form);
    CHECK(static_cast<Index>(reference.dependent.size()) == m);
  }
}

TEST_CASE("closed form, Q1 × hp-cloud P_p and partial enrichment: the exact check's count, B's null space",
          "[space][dependency]") {
  struct Grid {
    Index nx, ny;
  };
  const Grid g = GENERATE(Grid{1, 1}, Grid{2, 3}, Grid{4, 4}, Grid{6, 5});
  const PolynomialFamily family = GENERATE(PolynomialFamily::legendre, PolynomialFamily::monomial);
  const auto pu = std::make_shared<const FiniteElementHats>(Box{Vec2(0, 0), Vec2(2, 1)}, g.nx, g.ny, FeElement::q1_quadrilateral);
  for (int p = 2; p <= 4; ++p) {
    const auto cells = pu->element_quadrature(2 * p + 4);
    INFO(g.nx << "x" << g.ny << " cells, " << family_name(family) << " degree " << p);
    std::vector<ApproximationSpace> spaces{uniform(pu, hp_cloud(p, family))};
    // P_p on every third node, {1} elsewhere; P_p and P_{p−1} alternating.
    std::vector<std::shared_ptr<const LocalBasis>> some(static_cast<std::size_t>(pu->node_count())), mixed = some;
    for (std::size_t i = 0; i < some.size(); ++i) {
      if (i % 3 == 0) some[i] = std::make_shared<const PolynomialBasis>(p, family);
      mixed[i] = std::make_shared<const PolynomialBasis>(i % 2 == 0 ? p : p - 1, family);
    }
    spaces.emplace_back(pu, some);
    spaces.emplace_back(pu, mixed);
    for (std::size_t c = 0; c < spaces.size(); ++c) {
      const ApproximationSpace& space = spaces[c];
      INFO((c == 0 ? "hp-cloud" : c == 1 ? "every third node" : "degrees p, p - 1"));
      REQUIRE(q1_closed_form_degree(space, cells) == p);
      const SpanCheck span = span_check(space, cells);
      CHECK(span.rank == span.kernel);
      CHECK(span.nullity == span.kernel);
      CHECK(span.annihilated < 1e-12);
      if (c == 0 && family == PolynomialFamily::monomial && g.nx + 1 >= p && g.ny + 1 >= p)
        CHECK(span.kernel == (g.nx + g.ny + 1) * p * (p - 1) / 2);  // q_ij = (x − x_i)(y − y_j)(φ_i + ψ_j)
      const DependencyReport reference = detect_linear_dependencies(space, cells, exact());
      if (span.kernel == 0) {
        CHECK(reference.dependent.empty());
        continue;
      }
      const DependencyReport closed = detect_linear_dependencies(space, cells);
      REQUIRE(closed.closed_form);
      CHECK(closed.dependent.size() == reference.dependent.size());
      CHECK(static_cast<Index>(closed.dependent.size()) == span.kernel);
      double worst = 0.0;
      for (const auto& d : closed.dependent) worst = std::max(worst, d.residual);

      CHECK(worst < (p <= 3 ? 1e-13 : 1e-11));  // measured ≤ 5e-14 (p ≤ 3), ≤ 1.2e-12 (p = 4, Legendre on 6 × 5)
    }
  }
}

TEST_CASE("closed form, Q1: what is kept is as well conditioned as the best m columns allow", "[space][dependency]") {
  // σ_min of the kept columns of B against σ_{n−m}(B), the best any choice of m removed columns
  // can keep, for the pivoted choice and for the exact check's own set.
  const auto pu = std::make_shared<const FiniteElementHats>(Box{Vec2(0, 0), Vec2(1, 1)}, 5, 5, FeElement::q1_quadrilateral);
  const auto sigma_min = [](const Eigen::MatrixXd& b, const std::vector<Index>& kept) {
    Eigen::MatrixXd bk(b.rows(), static_cast<Index>(kept.size()));
    for (std::size_t a = 0; a < kept.size(); ++a) bk.col(static_cast<Index>(a)) = b.col(kept[a]);
    const Eigen::VectorXd t = Eigen::BDCSVD<Eigen::MatrixXd>(bk).singularValues();
    return t[t.size() - 1] / t[0];
  };
  struct Case {
    const char* name;
    std::shared_ptr<const LocalBasis> basis;
    int p;
  };
  const Case c = GENERATE_COPY(Case{"P2", std::make_shared<const PolynomialBasis>(2, PolynomialFamily::legendre), 2},
                               Case{"P4", std::make_shared<const PolynomialBasis>(4, PolynomialFamily::legendre), 4},
                               Case{"hp-cloud P4", hp_cloud(4, PolynomialFamily::legendre), 4});
  const ApproximationSpace space = uniform(pu, c.basis);
  const auto cells = pu->element_quadrature(2 * c.p + 4);
  const DependencyReport r = detect_linear_dependencies(space, cells);
  REQUIRE(r.closed_form);
  const DependencyReport reference = detect_linear_dependencies(space, cells, exact());
  REQUIRE(reference.dependent.size() == r.dependent.size());
  const Eigen::MatrixXd b(scaled_evaluation_matrix(space, cells));
  const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(b).singularValues();
  const Index n = b.cols(), m = static_cast<Index>(r.dependent.size());
  CHECK(s[n - m] < 1e-13 * s[0]);
  const double best = s[n - m - 1] / s[0];
  const double pivoted = sigma_min(b, r.kept_dofs()), theirs = sigma_min(b, reference.kept_dofs());
  INFO(c.name << ": best " << best << ", pivoted " << pivoted << ", exact check's set " << theirs);
  CHECK(pivoted > 0.3 * best);  // measured 0.43..0.69 of it
  CHECK(pivoted > theirs);      // the exact check's greedy set: 0.005..0.25 of it
}

TEST_CASE("closed form: the pivoted choice in K's coordinates is the dense column-pivoted QR's", "[space][dependency]") {
  // The reference: a QR of the scaled kernel K̃ = QR over all functions, then Eigen's
  // column-pivoted QR of Q's candidate rows transposed (the dense path, which P1's and the
  // hp-cloud's dense kernels take: there the sets must be the same). The PUM Q1 kernel is sparse
  // and takes the greedy in K's coordinates; the uniform grid's symmetries give classes of rows
  // with equal residuals, which round-off breaks differently in the two, so the sets may differ,
  // but not the pivots |R_ss|: their product is the volume |det Q_J| of the removed rows.
  struct Case {
    const char* name;
    std::shared_ptr<const PartitionOfUnity> pu;
    std::shared_ptr<const LocalBasis> basis;
    int p;
    bool dense;  // K dense: the reference's own path
  };
  const auto q1 = std::make_shared<const FiniteElementHats>(Box{Vec2(0, 0), Vec2(2, 1)}, 6, 5, FeElement::q1_quadrilateral);
  const Case c = GENERATE_COPY(
      Case{"P1 mesh × Legendre P4 (dense K)", generated(0.3), std::make_shared<const PolynomialBasis>(4, PolynomialFamily::legendre), 4, true},
      Case{"Q1 × Legendre P2 (sparse K)", q1, std::make_shared<const PolynomialBasis>(2, PolynomialFamily::legendre), 2, false},
      Case{"Q1 × monomial P4 (sparse K)", q1, std::make_shared<const PolynomialBasis>(4, PolynomialFamily::monomial), 4, false},
      Case{"Q1 × hp-cloud Legendre P4 (dense K)", q1, hp_cloud(4, PolynomialFamily::legendre), 4, true});
  INFO(c.name);
  const ApproximationSpace space = uniform(c.pu, c.basis);
  const auto cells = c.pu->element_quadrature(2 * c.p + 4);
  const std::optional<Eigen::MatrixXd> k = closed_form_kernel(space, cells);
  REQUIRE(k);
  const Index m = k->cols();
  const DependencyReport r = detect_linear_dependencies(space, cells);
  REQUIRE(r.closed_form);
  REQUIRE(static_cast<Index>(r.dependent.size()) == m);
  Eigen::VectorXd norms;
  weighted_evaluation_matrix(space, cells, norms);
  const Eigen::MatrixXd scaled = norms.asDiagonal() * *k;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(scaled);
  const Eigen::MatrixXd q = Eigen::MatrixXd(qr.householderQ()).leftCols(m);  // orthonormal, n × m
  std::vector<Index> candidates;
  for (Index i = 0; i < space.node_count(); ++i)
    for (Index kk = 1; kk < space.node_dof_count(i); ++kk) candidates.push_back(space.first_dof(i) + kk);
  Eigen::MatrixXd qc(m, static_cast<Index>(candidates.size()));
  for (std::size_t a = 0; a < candidates.size(); ++a) qc.col(static_cast<Index>(a)) = q.row(candidates[a]).transpose();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted(qc);
  REQUIRE(pivoted.rank() == m);
  double reference_volume = 0.0;  // log Π |R_ss|
  std::vector<Index> reference;
  for (Index s = 0; s < m; ++s) {
    reference_volume += std::log(std::abs(pivoted.matrixQR()(s, s)));
    reference.push_back(candidates[static_cast<std::size_t>(pivoted.colsPermutation().indices()[s])]);
  }
  std::sort(reference.begin(), reference.end());
  Eigen::MatrixXd block(m, m);
  const std::vector<Index> removed = dofs(r);
  for (Index s = 0; s < m; ++s) block.row(s) = q.row(removed[static_cast<std::size_t>(s)]);
  const double volume = block.partialPivLu().matrixLU().diagonal().cwiseAbs().array().log().sum();
  INFO(m << " removed, log volume " << volume << ", minus the reference's " << volume - reference_volume);
  std::printf("%s: %ld removed, log volume %.6f, difference %.3g, same set %d\n", c.name, static_cast<long>(m), volume,
              volume - reference_volume, removed == reference ? 1 : 0);
  CHECK(std::abs(volume - reference_volume) < 1e-10);  // measured ≤ 3e-14 here, 9e-13 at Q1 41² × P2 (q1p2_41)
  if (c.dense) CHECK(removed == reference);
  for (const auto& d : r.dependent) CHECK(d.basis_index > 0);
}
