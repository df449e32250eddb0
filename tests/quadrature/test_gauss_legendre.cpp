#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.hpp"
#include "quadrature/gauss_legendre.hpp"

using namespace pum;

namespace {

double integrate_power(const GaussRule1D& g, int k) {
  double s = 0.0;
  for (Index i = 0; i < g.size(); ++i) s += g.weights[i] * std::pow(g.nodes[i], k);
  return s;
}

double exact_power(int k) { return k % 2 == 1 ? 0.0 : 2.0 / (k + 1.0); }

}  // namespace

TEST_CASE("Gauss-Legendre: exact for degree 2n-1 and not for 2n", "[quadrature][gauss]") {
  for (Index n : {1, 2, 3, 4, 5, 8, 11, 16, 20, 32, 50}) {
    INFO("n = " << n);
    const GaussRule1D g = gauss_legendre(n);
    REQUIRE(g.size() == n);
    double sum = 0.0;
    for (Index i = 0; i < n; ++i) {
      CHECK(g.weights[i] > 0.0);
      CHECK(g.nodes[i] == -g.nodes[n - 1 - i]);
      if (i > 0) CHECK(g.nodes[i] > g.nodes[i - 1]);
      sum += g.weights[i];
    }
    CHECK(std::abs(sum - 2.0) < 1e-14);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      INFO("x^" << k);
      CHECK(std::abs(integrate_power(g, k) - exact_power(k)) <= 1e-15 * 2.0 * (n > 16 ? 4 : 1));
    }
    // The rule has exactly degree 2n − 1: its error on x^(2n) is the classical remainder
    // 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2) (resolvable above rounding for n ≤ 10).
    if (n <= 10) {
      double fact_n = 1.0, fact_2n = 1.0;
      for (Index k = 1; k <= n; ++k) fact_n *= double(k);
      for (Index k = 1; k <= 2 * n; ++k) fact_2n *= double(k);
      const double remainder =
          std::pow(2.0, 2 * n + 1) * std::pow(fact_n, 4) / ((2 * n + 1) * fact_2n * fact_2n);
      const double error = exact_power(2 * int(n)) - integrate_power(g, 2 * int(n));
      CHECK(std::abs(error - remainder) <= 1e-9 * remainder);
    }
  }
}

TEST_CASE("Gauss-Legendre: 5-point rule against its closed form", "[quadrature][gauss]") {
  const GaussRule1D g = gauss_legendre(5);
  const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const double nodes[5] = {-b, -a, 0.0, a, b};
  const double weights[5] = {wb, wa, 128.0 / 225.0, wa, wb};
  for (int i = 0; i < 5; ++i) {
    CHECK(std::abs(g.nodes[i] - nodes[i]) < 2e-16);
    CHECK(std::abs(g.weights[i] - weights[i]) < 2e-16 * weights[i] * 4);
  }
}

TEST_CASE("tensor Gauss rule on a box and 1D rule on a segment", "[quadrature][gauss]") {
  const Box box{{0.3, -2.0}, {1.7, 0.5}};
  for (Index n : {1, 2, 4, 6}) {
    const GaussRule1D g = gauss_legendre(n);
    std::vector<QuadraturePoint> pts;
    append_tensor_rule(box, g, pts);
    REQUIRE(Index(pts.size()) == n * n);
    for (int a = 0; a <= 2 * n - 1; ++a) {
      for (int b = 0; b <= 2 * n - 1; ++b) {
        double s = 0.0;
        for (const auto& q : pts) s += q.weight * std::pow(q.x.x(), a) * std::pow(q.x.y(), b);
        const double ex = (std::pow(1.7, a + 1) - std::pow(0.3, a + 1)) / (a + 1) *
                          (std::pow(0.5, b + 1) - std::pow(-2.0, b + 1)) / (b + 1);
        INFO("n " << n << " x^" << a << " y^" << b);
        CHECK(std::abs(s - ex) <= 1e-13 * std::max(1.0, std::abs(ex)) * std::pow(2.0, b));
      }
    }
  }
  // Segment: ∫ over (1,2)→(4,6) (length 5) of x ds = 5 · 2.5.
  std::vector<QuadraturePoint> pts;
  append_segment_rule({1, 2}, {4, 6}, gauss_legendre(3), pts);
  double len = 0.0, mx = 0.0;
  for (const auto& q : pts) {
    len += q.weight;
    mx += q.weight * q.x.x();
  }
  CHECK(std::abs(len - 5.0) < 1e-14);
  CHECK(std::abs(mx - 12.5) < 1e-13);
}

TEST_CASE("Gauss-Legendre: points per degree and bad input", "[quadrature][gauss]") {
  CHECK(gauss_points_for_degree(1) == 1);
  CHECK(gauss_points_for_degree(2) == 2);
  CHECK(gauss_points_for_degree(3) == 2);
  CHECK(gauss_points_for_degree(10) == 6);
  CHECK(gauss_points_for_degree(11) == 6);
  CHECK_THROWS_AS(gauss_legendre(0), InputError);
}
