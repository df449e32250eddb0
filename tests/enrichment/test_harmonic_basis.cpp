// Harmonic polynomials Re/Im ((z − z_i)/ρ_i)^k (Melenk & Babuška 1996): size 2p + 1, values
// against complex powers, derivatives against central differences, zero Laplacian.
#include <catch2/catch.hpp>
#include <complex>
#include <random>

#include "basis_checks.hpp"
#include "core/errors.hpp"
#include "enrichment/harmonic_basis.hpp"

using namespace pum;

namespace {
std::vector<Vec2> points_around(const Vec2& c, double scale, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> x;
  for (int i = 0; i < count; ++i) x.push_back(c + scale * Vec2(u(rng), u(rng)));
  return x;
}
}  // namespace

TEST_CASE("harmonic basis: size and values are Re, Im of complex powers", "[enrichment][harmonic]") {
  CHECK(HarmonicBasis(3).size() == 7);
  CHECK(HarmonicBasis(0).size() == 1);
  CHECK(HarmonicBasis(10).size() == 21);
  const Vec2 c(-0.4, 1.1);
  const double scale = 0.6;
  const HarmonicBasis basis(5);
  BasisEvaluation e;
  for (const Vec2& x : points_around(c, scale, 10, 3u)) {
    basis.evaluate(x, c, scale, Derivatives::values, e);
    const std::complex<double> w((x.x() - c.x()) / scale, (x.y() - c.y()) / scale);
    CHECK(e.values[0] == 1.0);
    for (int k = 1; k <= 5; ++k) {
      const std::complex<double> wk = std::pow(w, k);
      CHECK(e.values[2 * k - 1] == Approx(wk.real()).margin(1e-14));
      CHECK(e.values[2 * k] == Approx(wk.imag()).margin(1e-14));
    }
  }
}

TEST_CASE("harmonic basis: gradients and Hessians match central differences", "[enrichment][harmonic]") {
  const int degree = GENERATE(1, 2, 4, 10);
  const double scale = GENERATE(0.6, 1e-4, 1e4);
  const Vec2 c = scale * Vec2(-0.4, 1.1);
  const HarmonicBasis basis(degree);
  double worst = 0.0;
  for (const Vec2& x : points_around(c, scale, 8, 9u)) worst = std::max(worst, test::max_derivative_error(basis, x, c, scale, 2e-4 * scale));
  INFO("degree = " << degree << ", scale = " << scale << ", worst = " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("harmonic basis: every function has zero Laplacian", "[enrichment][harmonic]") {
  const double scale = GENERATE(0.6, 1e-4, 1e4);
  const Vec2 c = scale * Vec2(0.25, -0.5);
  const HarmonicBasis basis(10);
  BasisEvaluation e;
  double worst = 0.0;
  for (const Vec2& x : points_around(c, scale, 20, 13u)) {
    basis.evaluate(x, c, scale, Derivatives::hessians, e);
    for (int k = 1; k < basis.size(); ++k) {
      const double size = std::max(std::abs(e.hessians(k, 0)), std::abs(e.hessians(k, 2)));
      if (size > 0.0) worst = std::max(worst, std::abs(e.hessians(k, 0) + e.hessians(k, 2)) / size);
    }
  }
  INFO("scale = " << scale << ", worst = " << worst);
  CHECK(worst < 1e-10);
}

TEST_CASE("harmonic basis: invalid degrees are input errors", "[enrichment][harmonic]") {
  CHECK_THROWS_AS(HarmonicBasis(-1), InputError);
  CHECK_THROWS_AS(HarmonicBasis(11), InputError);
}
