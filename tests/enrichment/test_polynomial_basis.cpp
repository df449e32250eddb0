// Polynomial local bases (Fries & Matthies 2004, §5.7/§5.8): sizes and ordering, closed-form
// values, analytic derivatives against central differences, monomial and Legendre families spanning
// the same space, the Legendre family's orthogonality, the hp-cloud/PUM relation, input errors.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <random>

#include "basis_checks.hpp"
#include "core/errors.hpp"
#include "enrichment/polynomial_basis.hpp"

using namespace pum;

namespace {

const Vec2 centre(0.3, -0.2);

/// Points in the node's box centre ± scale (ξ, η ∈ [−1, 1]).
std::vector<Vec2> points_in_support(int count, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> x;
  for (int i = 0; i < count; ++i) x.push_back(centre + scale * Vec2(u(rng), u(rng)));
  return x;
}

Eigen::MatrixXd value_matrix(const LocalBasis& basis, const std::vector<Vec2>& x, double scale) {
  Eigen::MatrixXd v(static_cast<Index>(x.size()), basis.size());
  BasisEvaluation e;
  for (std::size_t i = 0; i < x.size(); ++i) {
    basis.evaluate(x[i], centre, scale, Derivatives::values, e);
    v.row(static_cast<Index>(i)) = e.values.transpose();
  }
  return v;
}

/// Gauss–Legendre rule on [−1, 1] by Golub–Welsch (nodes, weights).
std::pair<Eigen::VectorXd, Eigen::VectorXd> gauss_legendre(int n) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) j(k, k - 1) = j(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(j);
  return {es.eigenvalues(), 2.0 * es.eigenvectors().row(0).transpose().array().square().matrix()};
}

/// Gram matrix ∫_{[−1,1]²} L_a L_b of a basis on the reference square (centre 0, scale 1), exact for p ≤ 10.
Eigen::MatrixXd reference_gram(const LocalBasis& basis) {
  const auto [t, w] = gauss_legendre(12);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(basis.size(), basis.size());
  BasisEvaluation e;
  for (Index i = 0; i < t.size(); ++i)
    for (Index j = 0; j < t.size(); ++j) {
      basis.evaluate(Vec2(t[i], t[j]), Vec2::Zero(), 1.0, Derivatives::values, e);
      g += w[i] * w[j] * e.values * e.values.transpose();
    }
  return g;
}

double condition(const Eigen::MatrixXd& symmetric) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(symmetric);
  return es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
}

}  // namespace

TEST_CASE("polynomial basis: sizes and ordering by total degree, then a descending", "[enrichment][polynomial]") {
  CHECK(PolynomialBasis(3, PolynomialFamily::monomial).size() == 10);
  CHECK(PolynomialBasis(3, PolynomialFamily::legendre).size() == 10);
  CHECK(PolynomialBasis(3, PolynomialFamily::monomial, false).size() == 9);
  CHECK(PolynomialBasis(0, PolynomialFamily::monomial).size() == 1);
  CHECK(PolynomialBasis(10, PolynomialFamily::legendre).size() == 66);
  const PolynomialBasis b(2, PolynomialFamily::monomial);
  const std::vector<std::pair<int, int>> expected{{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
  for (int k = 0; k < b.size(); ++k) CHECK(b.exponents(k) == expected[static_cast<std::size_t>(k)]);
  CHECK(b.name() == "polynomial(degree=2, family=monomial, constant=true)");
}

TEST_CASE("polynomial basis: closed-form values in shifted, scaled coordinates", "[enrichment][polynomial]") {
  const double scale = 0.8;
  const Vec2 x = centre + scale * Vec2(0.6, -0.35);  // ξ = 0.6, η = −0.35
  const double xi = 0.6, eta = -0.35;
  BasisEvaluation m, l;
  PolynomialBasis(3, PolynomialFamily::monomial).evaluate(x, centre, scale, Derivatives::values, m);
  PolynomialBasis(3, PolynomialFamily::legendre).evaluate(x, centre, scale, Derivatives::values, l);
  // k = 7: (a, b) = (2, 1); k = 6: (3, 0); k = 9: (0, 3).
  CHECK(m.values[7] == Approx(xi * xi * eta).epsilon(1e-14));
  CHECK(m.values[6] == Approx(xi * xi * xi).epsilon(1e-14));
  CHECK(l.values[7] == Approx(0.5 * (3 * xi * xi - 1) * eta).epsilon(1e-14));
  CHECK(l.values[6] == Approx(0.5 * (5 * xi * xi * xi - 3 * xi)).epsilon(1e-14));
  CHECK(l.values[9] == Approx(0.5 * (5 * eta * eta * eta - 3 * eta)).epsilon(1e-14));
  // P_n(1) = 1, P_n(−1) = (−1)^n for every n up to 10.
  BasisEvaluation e;
  const PolynomialBasis p10(10, PolynomialFamily::legendre);
  p10.evaluate(centre + scale * Vec2(1.0, -1.0), centre, scale, Derivatives::values, e);
  for (int k = 0; k < p10.size(); ++k) {
    const auto [a, b] = p10.exponents(k);
    CHECK(e.values[k] == Approx(b % 2 == 0 ? 1.0 : -1.0).margin(1e-13));
    (void)a;
  }
}

TEST_CASE("polynomial basis: gradients and Hessians match central differences", "[enrichment][polynomial]") {
  const auto family = GENERATE(PolynomialFamily::monomial, PolynomialFamily::legendre);
  const int degree = GENERATE(1, 2, 3, 6, 10);
  const double scale = GENERATE(0.7, 1e-3, 1e3);
  const bool constant = GENERATE(true, false);
  const PolynomialBasis basis(degree, family, constant);
  double worst = 0.0;
  for (const Vec2& x : points_in_support(8, scale, 11u + static_cast<unsigned>(degree)))
    worst = std::max(worst, test::max_derivative_error(basis, x, centre, scale, 2e-4 * scale));
  INFO("basis.name() = " << basis.name() << ", scale = " << scale << ", worst = " << worst);
  CHECK(worst < 1e-6);
  // Asking for less gives the same values and leaves the rest unsized.
  BasisEvaluation all, values_only;
  const Vec2 x = centre + scale * Vec2(0.2, 0.9);
  basis.evaluate(x, centre, scale, Derivatives::hessians, all);
  basis.evaluate(x, centre, scale, Derivatives::values, values_only);
  CHECK((all.values - values_only.values).norm() == 0.0);
  CHECK(all.gradients.rows() == basis.size());
  CHECK(all.hessians.rows() == basis.size());
}

TEST_CASE("polynomial basis: monomial and Legendre families span the same space", "[enrichment][polynomial]") {
  const int degree = GENERATE(1, 2, 3, 5, 8, 10);
  const double scale = 0.9;
  const auto x = points_in_support(300, scale, 7u);
  const Eigen::MatrixXd m = value_matrix(PolynomialBasis(degree, PolynomialFamily::monomial), x, scale);
  const Eigen::MatrixXd l = value_matrix(PolynomialBasis(degree, PolynomialFamily::legendre), x, scale);
  // Each family's values are an exact linear combination of the other's (least squares, QR).
  const Eigen::MatrixXd c_ml = m.colPivHouseholderQr().solve(l);
  const Eigen::MatrixXd c_lm = l.colPivHouseholderQr().solve(m);
  const double r_ml = (m * c_ml - l).norm() / l.norm();
  const double r_lm = (l * c_lm - m).norm() / m.norm();
  INFO("degree = " << degree << ", r_ml = " << r_ml << ", r_lm = " << r_lm);
  CHECK(r_ml < 1e-12);
  CHECK(r_lm < 1e-12);
  // ... and neither is rank deficient, so the spans are equal, not just nested.
  CHECK(l.colPivHouseholderQr().rank() == l.cols());
  CHECK(m.colPivHouseholderQr().rank() == m.cols());
}

TEST_CASE("polynomial basis: without the constant the two families span different complements", "[enrichment][polynomial]") {
  // Monomials of degree 1..p vanish at the node; Legendre products of degree 1..p do not (P_2 has
  // a constant term), so the enrichment parts differ although {1} ∪ either is the same space.
  const double scale = 0.9;
  const auto x = points_in_support(300, scale, 7u);
  const Eigen::MatrixXd m = value_matrix(PolynomialBasis(2, PolynomialFamily::monomial, false), x, scale);
  const Eigen::MatrixXd l = value_matrix(PolynomialBasis(2, PolynomialFamily::legendre, false), x, scale);
  const double r = (m * m.colPivHouseholderQr().solve(l) - l).norm() / l.norm();
  INFO("r = " << r);
  CHECK(r > 1e-2);
}

TEST_CASE("polynomial basis: Legendre family is orthogonal on the reference square", "[enrichment][polynomial]") {
  // ∫∫ P_a P_b P_c P_d = δ_ac δ_bd 4/((2a+1)(2b+1)): the Gram matrix is diagonal, and far better
  // conditioned than the monomial one.
  const int degree = 6;
  const PolynomialBasis leg(degree, PolynomialFamily::legendre), mono(degree, PolynomialFamily::monomial);
  const Eigen::MatrixXd g = reference_gram(leg);
  for (int k = 0; k < leg.size(); ++k) {
    const auto [a, b] = leg.exponents(k);
    CHECK(g(k, k) == Approx(4.0 / ((2 * a + 1) * (2 * b + 1))).epsilon(1e-13));
  }
  const Eigen::MatrixXd off = g - Eigen::MatrixXd(g.diagonal().asDiagonal());
  CHECK(off.cwiseAbs().maxCoeff() < 1e-14);
  const double kappa_leg = condition(g), kappa_mono = condition(reference_gram(mono));
  INFO("kappa_leg = " << kappa_leg << ", kappa_mono = " << kappa_mono);
  CHECK(kappa_leg == Approx(49.0).epsilon(1e-10));  // diagonal max 4 (a = b = 0) over min 4/49 (a = b = 3)
  CHECK(kappa_mono > 100 * kappa_leg);  // measured 1.3e4 against 49
}

TEST_CASE("polynomial basis: the hp-cloud form is the constant followed by the enrichment part", "[enrichment][polynomial]") {
  // PolynomialBasis(p, f, true) = {1} ∪ PolynomialBasis(p, f, false), function by function, so the
  // PUM and hp-cloud forms have the same span and DOF layout (u_i is the constant's coefficient).
  const auto family = GENERATE(PolynomialFamily::monomial, PolynomialFamily::legendre);
  const double scale = 0.5;
  BasisEvaluation with, without;
  for (const Vec2& x : points_in_support(20, scale, 5u)) {
    PolynomialBasis(4, family, true).evaluate(x, centre, scale, Derivatives::hessians, with);
    PolynomialBasis(4, family, false).evaluate(x, centre, scale, Derivatives::hessians, without);
    REQUIRE(with.values.size() == without.values.size() + 1);
    CHECK(with.values[0] == 1.0);
    CHECK((with.values.tail(without.values.size()) - without.values).norm() == 0.0);
    CHECK((with.gradients.bottomRows(without.gradients.rows()) - without.gradients).norm() == 0.0);
    CHECK((with.hessians.bottomRows(without.hessians.rows()) - without.hessians).norm() == 0.0);
  }
  // Monomial enrichment functions vanish at the node, so u_i is the nodal value there; Legendre's do not.
  PolynomialBasis(4, PolynomialFamily::monomial, false).evaluate(centre, centre, scale, Derivatives::values, without);
  CHECK(without.values.cwiseAbs().maxCoeff() == 0.0);
  PolynomialBasis(4, PolynomialFamily::legendre, false).evaluate(centre, centre, scale, Derivatives::values, without);
  CHECK(without.values.cwiseAbs().maxCoeff() == Approx(0.5));  // |P_2(0)| = 1/2
}

TEST_CASE("polynomial basis: invalid degrees are input errors", "[enrichment][polynomial]") {
  for (int bad : {-1, 11, 100}) {
    try {
      PolynomialBasis(bad, PolynomialFamily::monomial);
      FAIL("no InputError for degree " << bad);
    } catch (const InputError& e) {
      CHECK(e.path() == "enrichment.degree");
    }
  }
  CHECK_THROWS_AS(PolynomialBasis(0, PolynomialFamily::legendre, false), InputError);
}
