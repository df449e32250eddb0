// The benchmark references (post/fracture_references.hpp) against the handbook's tabulated
// values and the closed forms they come from.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "post/fracture_references.hpp"

using namespace pum;

TEST_CASE("Tada's edge-crack factor: 1.12 for a shallow crack, the handbook's table at a/W = 0.2..0.6", "[references]") {
  CHECK(tada_edge_crack_factor(1e-9) == Approx(1.12).epsilon(1e-8));
  // Tada, Paris & Irwin 2.10, single edge notch in tension: 1.37, 2.11, 2.83, 4.03.
  CHECK(tada_edge_crack_factor(0.2) == Approx(1.37).epsilon(1e-3));
  CHECK(tada_edge_crack_factor(0.4) == Approx(2.11).epsilon(5e-3));
  CHECK(tada_edge_crack_factor(0.5) == Approx(2.83).epsilon(5e-3));
  CHECK(tada_edge_crack_factor(0.6) == Approx(4.03).epsilon(5e-3));
  CHECK(edge_crack_k_i(2.0, 0.3, 1.0) == Approx(2.0 * std::sqrt(std::numbers::pi * 0.3) * tada_edge_crack_factor(0.3)));
  CHECK_THROWS_AS(tada_edge_crack_factor(0.7), InputError);
  CHECK_THROWS_AS(tada_edge_crack_factor(0.0), InputError);
}

TEST_CASE("the inclined centre crack: K_I = K_II at 45 degrees, pure mode I at 0", "[references]") {
  const double k0 = std::sqrt(std::numbers::pi);
  const PlaneFactors at45 = inclined_centre_crack(1.0, 1.0, std::numbers::pi / 4.0);
  CHECK(at45.k_i == Approx(0.5 * k0));
  CHECK(at45.k_ii == Approx(0.5 * k0));
  const PlaneFactors at0 = inclined_centre_crack(1.0, 1.0, 0.0);
  CHECK(at0.k_i == Approx(k0));
  CHECK(at0.k_ii == 0.0);
  const PlaneFactors at20 = inclined_centre_crack(1.0, 1.0, 20.0 * std::numbers::pi / 180.0);
  CHECK(at20.k_i == Approx(1.5651).epsilon(1e-4));   // √π·cos²20°
  CHECK(at20.k_ii == Approx(0.56966).epsilon(1e-4));  // √π·sin20°·cos20°
}
