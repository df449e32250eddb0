// Plane waves cos/sin(k d_q·(x − x_i)) over Q/2 directions (Melenk & Babuška 1996): size Q, values
// against the complex waves they span, derivatives against finite differences, every function a
// solution of −Δw − k²w = 0, invalid Q and k typed errors, and the kind's integration needs; the
// wave-band products with Legendre factors (band_degree).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "basis_checks.hpp"
#include "core/errors.hpp"
#include "enrichment/plane_wave_enrichment.hpp"
#include "enrichment/polynomial_basis.hpp"

using namespace pum;

TEST_CASE("plane-wave basis: Q real functions, the parts of the complex waves", "[enrichment][plane_wave]") {
  const double k = 7.0, theta0 = 0.4;
  const Vec2 centre(0.3, -0.2);
  for (int q : {4, 8, 16, 64}) {
    const PlaneWaveBasis basis(q, k, theta0);
    CHECK(basis.size() == q);
    BasisEvaluation e;
    const Vec2 x(0.55, 0.1);
    basis.evaluate(x, centre, 0.1, Derivatives::values, e);
    for (int p = 0; p < q / 2; ++p) {
      const double theta = theta0 + 2.0 * std::numbers::pi * p / q;
      const std::complex<double> w = std::exp(std::complex<double>(0.0, k * Vec2(std::cos(theta), std::sin(theta)).dot(x - centre)));
      CHECK(e.values[2 * p] == Approx(w.real()).margin(1e-14));
      CHECK(e.values[2 * p + 1] == Approx(w.imag()).margin(1e-14));
    }
  }
}

TEST_CASE("plane-wave basis: derivatives against differences, each function solves Helmholtz",
          "[enrichment][plane_wave]") {
  const double k = 12.0;
  const PlaneWaveBasis basis(12, k, 0.25);
  const Vec2 centre(0.5, 0.5);
  BasisEvaluation e;
  for (const Vec2& x : {Vec2(0.51, 0.47), Vec2(0.9, 0.1), Vec2(-0.3, 0.8)}) {
    // Step 1e-3/k: fourth-order stencil error (kh)⁴ ≈ 1e-12 relative.
    CHECK(test::max_derivative_error(basis, x, centre, 0.2, 1e-3 / k) < 1e-8);
    basis.evaluate(x, centre, 0.2, Derivatives::hessians, e);
    for (int a = 0; a < basis.size(); ++a)
      CHECK(std::abs(e.hessians(a, 0) + e.hessians(a, 2) + k * k * e.values[a]) <= 1e-12 * k * k);
  }
}

TEST_CASE("plane-wave enrichment: Q even in 4..64, k > 0 finite, typed errors", "[enrichment][plane_wave]") {
  for (int q : {3, 2, 0, 5, 66, 65, -4}) {
    INFO("Q = " << q);
    CHECK_THROWS_AS(PlaneWaveEnrichment(q, 1.0), EnrichmentError);
    CHECK_THROWS_AS(PlaneWaveBasis(q, 1.0, 0.0), InputError);
  }
  for (double k : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CHECK_THROWS_AS(PlaneWaveEnrichment(8, k), EnrichmentError);
    CHECK_THROWS_AS(PlaneWaveBasis(8, k, 0.0), InputError);
  }
  try {
    PlaneWaveEnrichment(7, 1.0);
  } catch (const EnrichmentError& e) {
    CHECK(e.parameter() == "directions");
    CHECK(e.value == 7.0);
  }
  const PlaneWaveEnrichment wave(8, 20.0, 0.1);
  CHECK(wave.kind() == "plane_wave");
  CHECK(wave.polynomial_degree() == 0);
  CHECK(wave.integration_needs().wave_number == 20.0);
  CHECK(wave.integration_needs().degree_increase == 0);
  const BasisPart part = wave.local_basis({});
  REQUIRE(part.basis);
  CHECK(part.basis->size() == 8);
  CHECK_FALSE(part.starts_with_constant);
  CHECK(combine({IntegrationNeeds{2, false, {}}, wave.integration_needs()}).wave_number == 20.0);
}

TEST_CASE("wave-band basis: W_q times the Legendre products of degree <= B, derivatives by the product rule",
          "[enrichment][plane_wave]") {
  const double k = 9.0, theta0 = 0.2, rho = 0.3;
  const Vec2 centre(0.4, 0.6);
  const PlaneWaveBasis plain(8, k, theta0);
  for (int band : {0, 1, 2}) {
    INFO("band degree " << band);
    const PlaneWaveBasis basis(8, k, theta0, band);
    const PolynomialBasis legendre(band, PolynomialFamily::legendre, true);
    CHECK(basis.band_degree() == band);
    REQUIRE(basis.size() == 8 * (band + 1) * (band + 2) / 2);
    BasisEvaluation e, w, p;
    for (const Vec2& x : {Vec2(0.45, 0.52), Vec2(0.7, 0.85), Vec2(0.1, 0.4)}) {
      basis.evaluate(x, centre, rho, Derivatives::hessians, e);
      plain.evaluate(x, centre, rho, Derivatives::values, w);
      legendre.evaluate(x, centre, rho, Derivatives::values, p);
      for (int m = 0; m < legendre.size(); ++m)
        for (int q = 0; q < 8; ++q) CHECK(e.values[8 * m + q] == w.values[q] * p.values[m]);
      // Step 1e-3/k: fourth-order stencil error ≈ 1e-12 relative (ρ = 0.3 > 1/k: the waves are
      // the faster factor).
      CHECK(test::max_derivative_error(basis, x, centre, rho, 1e-3 / k) < 1e-8);
    }
  }
  // B = 0 is the plain basis, bit for bit, derivatives included.
  BasisEvaluation a, b;
  const Vec2 x(0.9, 0.3);
  PlaneWaveBasis(8, k, theta0, 0).evaluate(x, centre, rho, Derivatives::hessians, a);
  plain.evaluate(x, centre, rho, Derivatives::hessians, b);
  CHECK(a.values == b.values);
  CHECK(a.gradients == b.gradients);
  CHECK(a.hessians == b.hessians);
  CHECK(PlaneWaveBasis(8, k, theta0, 0).name() == plain.name());
  CHECK(PlaneWaveBasis(8, k, theta0, 2).name() == "plane_wave(Q=8, k=9, theta0=0.2, band_degree=2)");

  for (int band : {-1, 3}) {
    CHECK_THROWS_AS(PlaneWaveEnrichment(8, k, 0.0, band), EnrichmentError);
    CHECK_THROWS_AS(PlaneWaveBasis(8, k, 0.0, band), InputError);
  }
  const PlaneWaveEnrichment banded(8, 20.0, 0.1, 2);
  CHECK(banded.integration_needs().wave_number == 20.0);
  CHECK(banded.integration_needs().degree_increase == 4);  // 2B, as the polynomial kind of degree B
  CHECK(banded.polynomial_degree() == 2);
  REQUIRE(banded.local_basis({}).basis);
  CHECK(banded.local_basis({}).basis->size() == 48);
  CHECK_FALSE(banded.local_basis({}).starts_with_constant);
}
